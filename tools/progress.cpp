#include "tools/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace seaflood::cli {

Progress::Progress(std::string what, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(std::size_t done, std::size_t total) {
  if (total == 0) return;
  const std::size_t decile = done * 10 / total;
  if (!terminal_ && decile == last_decile_ && done != total) return;
  last_decile_ = decile;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta =
      done > 0 ? s / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %zu/%zu %s, %.1f s elapsed, about %.0f s left",
                what_.c_str(), done, total, unit_.c_str(), s, eta);
  if (terminal_) {
    std::cerr << "\r" << line << "   " << (done == total ? "\n" : "") << std::flush;
  } else {
    std::cerr << line << "\n";
  }
}

std::string ship_progress_line(double t, double end, double roll_deg, double wall_s, double t_start,
                               long ns_steps, long ns_steps_at_start) {
  const double done = t - t_start;
  char line[200];
  int n =
      std::snprintf(line, sizeof line, "t = %.1f of %.1f s, roll %.2f deg, wall %.1f s, ETA %.0f s",
                    t, end, roll_deg, wall_s, done > 0.0 ? wall_s / done * (end - t) : 0.0);
  const long steps = ns_steps - ns_steps_at_start;
  if (ns_steps >= 0 && steps > 0 && n > 0 && n < static_cast<int>(sizeof line)) {
    std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), ", NS step %.2g ms",
                  1e3 * done / static_cast<double>(steps));
  }
  return line;
}

}  // namespace seaflood::cli
