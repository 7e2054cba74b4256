// CSV rows cut back to a restart's time (see csv_rows.hpp).
#include "tools/csv_rows.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"

namespace seaflood::cli {

void keep_rows_up_to(const std::filesystem::path& file, double time) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": missing; cannot restart");
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (in.eof() && !line.empty()) break;  // no newline: a partial last row
    if (header) {
      kept += line + "\n";
      header = false;
      continue;
    }
    const double t = std::stod(line.substr(0, line.find(',')));
    if (t <= time + 1e-12) kept += line + "\n";
  }
  in.close();
  core::write_text_atomically(file, kept);
}

}  // namespace seaflood::cli
