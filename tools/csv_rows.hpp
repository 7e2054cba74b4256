// CSV files of time rows (monitors.csv, motions.csv, ...) cut back to a restart's time, so
// that a restarted run appends what an unbroken one would have written after it.
#pragma once

#include <filesystem>

namespace seaflood::cli {

// Keeps the header and the rows whose first column (t) is <= time; a last line cut short
// by a crash (no newline) is dropped too. Rewritten atomically. Throws std::runtime_error
// naming the file when it is missing.
void keep_rows_up_to(const std::filesystem::path& file, double time);

}  // namespace seaflood::cli
