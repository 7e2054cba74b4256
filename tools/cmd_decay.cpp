// `seaflood decay DIR`: the natural roll frequency and damping of a roll-decay run
// (motions.csv), by coupling::analyse_roll_decay (peaks, zero crossings, Himeno's fit).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include "core/atomic_file.hpp"
#include "coupling/motion_analysis.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"
#include "tools/ship_outputs.hpp"

namespace seaflood::cli {

namespace fs = std::filesystem;

namespace {
const char* kUsage =
    "usage: seaflood decay DIR [--skip N] [--min-amplitude DEG] [--no-plot]\n"
    "\n"
    "Analyses the roll of a decay run (DIR/motions.csv of `seaflood run`): the mean heel it\n"
    "decays to, the damped and natural roll frequencies from the zero crossings and peaks,\n"
    "the equivalent linear damping ratio and the linear + quadratic coefficients of\n"
    "zeta_eq = p1 + p2 phi_a (Himeno 1981). Prints them, writes DIR/decay.toml, and plots\n"
    "DIR/decay.png (python3 + matplotlib).\n"
    "With DIR/loads.csv beside it (a ship run), it also splits the damping over the roll\n"
    "moment's components (radiation with viscous, floodwater, hydrostatic, wave excitation):\n"
    "over each whole roll cycle of the analysed span each component is fitted as\n"
    "a - K (phi - mean) - B phi', B its damping (N m s/rad, positive: it takes energy out of\n"
    "the roll) and K its restoring less its in-phase inertia (N m/rad). The mean B, its share\n"
    "of the sum and that share of the damping ratio go to the printout and decay.toml, the\n"
    "cycles to DIR/decay_components.csv.\n"
    "  --skip N            leave out the first N extrema (release transient); default 0\n"
    "  --min-amplitude DEG stop at the first extremum below this amplitude; default 0.05 deg\n";
constexpr double kDeg = std::numbers::pi / 180.0;

// decay.toml's section of the damping split over the roll moment's components, and the
// cycles into DIR/decay_components.csv.
std::string damping_by_component(const fs::path& dir, const coupling::RollDecay& d) {
  const RollDampingSplit split = roll_damping_split_of(dir, d);
  const auto& names = split.components;
  std::ostringstream csv;
  csv << std::setprecision(9) << "t_start,t_end,amplitude_deg";
  for (const auto& c : names) csv << ",B_" << c << "_Nms_per_rad";
  for (const auto& c : names) csv << ",K_" << c << "_Nm_per_rad";
  csv << "\n";
  for (const auto& c : split.cycles) {
    csv << c.t_start << "," << c.t_end << "," << c.amplitude / kDeg;
    for (double b : c.damping) csv << "," << b;
    for (double k : c.restoring) csv << "," << k;
    csv << "\n";
  }
  core::write_text_atomically(dir / "decay_components.csv", csv.str());
  std::ostringstream r;
  r << std::setprecision(6) << "\n[damping_by_component]   # mean over " << split.cycles.size()
    << " whole roll cycles";
  if (split.cycles.empty()) return r.str() + " (none inside the analysed span)\n";
  r << ", " << split.cycles.front().t_start << "-" << split.cycles.back().t_end
    << " s; B in N m s/rad (positive: dissipative)\n";
  for (std::size_t j = 0; j < names.size(); ++j) {
    r << names[j] << "_Nms_per_rad = " << split.mean_damping[j] << "\n"
      << names[j] << "_damping_ratio = " << split.damping_ratio[j] << "   # "
      << std::setprecision(3) << 100.0 * split.damping_ratio[j] / d.damping_ratio
      << std::setprecision(6) << "% of the damping ratio\n";
  }
  return r.str();
}
}  // namespace

int cmd_decay(const std::vector<std::string>& argv) {
  Args args(argv, {"--no-plot"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const int skip = args.integer_or("--skip", 0);
  const double min_amp = args.number_or("--min-amplitude", 0.05);
  const bool plot = !args.flag("--no-plot");
  args.reject_unknown();
  if (args.positional().size() != 1) throw UsageError("give one run folder");
  const fs::path dir = args.positional().front();
  const auto d = roll_decay_of(dir / "motions.csv", skip, min_amp);
  std::ostringstream r;
  r << std::setprecision(6);
  r << "# Roll decay of " << (dir / "motions.csv").string() << " (seaflood decay)\n"
    << "mean_heel_deg = " << d.mean / kDeg << "\n"
    << "extrema_used = " << d.extrema_used << "\n"
    << "damped_period_s = " << d.period_from_crossings << "\n"
    << "damped_period_from_peaks_s = " << d.period_from_extrema << "\n"
    << "damped_frequency_rad_s = " << d.damped_frequency << "\n"
    << "natural_frequency_rad_s = " << d.natural_frequency << "\n"
    << "damping_ratio = " << d.damping_ratio << "      # equivalent linear, mean over half-cycles\n"
    << "log_decrement = " << d.log_decrement << "      # per full cycle\n"
    << "p1 = " << d.p1 << "                 # zeta_eq = p1 + p2 phi_a (phi_a in rad)\n"
    << "p2_per_rad = " << d.p2 << "\n"
    << "quadratic_coefficient_per_rad = " << d.quadratic_coefficient << "\n";
  if (fs::exists(dir / "loads.csv")) r << damping_by_component(dir, d);
  std::cout << r.str();
  core::write_text_atomically(dir / "decay.toml", r.str());
  if (plot) {
    std::string components;
    if (fs::exists(dir / "loads.csv")) {
      components = " --components " + shell_quote((dir / "decay_components.csv").string());
    }
    run_plot_script("plot_decay.py", shell_quote((dir / "motions.csv").string()) + " --out " +
                                         shell_quote((dir / "decay.png").string()) + components);
  }
  return 0;
}

}  // namespace seaflood::cli
