// A progress line for long runs on stderr: rewritten in place on a terminal, one line per
// tenth of the work otherwise (so logs and CI output stay readable).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace seaflood::cli {

class Progress {
 public:
  // what: e.g. "seaflood hydro rao"; unit: e.g. "frequencies".
  Progress(std::string what, std::string unit);
  // Reports done of total, with elapsed wall time and an estimate of what is left.
  void update(std::size_t done, std::size_t total);

 private:
  std::string what_, unit_;
  bool terminal_;
  std::size_t last_decile_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// One line on a time-stepping ship run: "t = 95.0 of 300.0 s, roll -3.40 deg, wall 1200 s,
// ETA 3000 s", and for a CFD run ", NS step 8.1 ms" (the mean over this process's steps, so
// that a user sees what the Courant limit allows). t_start: the time this process began at
// (a restart's); ns_steps < 0: no CFD.
std::string ship_progress_line(double t, double end, double roll_deg, double wall_s, double t_start,
                               long ns_steps, long ns_steps_at_start);

}  // namespace seaflood::cli
