// The CSV files of a ship run (motions.csv, loads.csv, flooding.csv), written row by row as
// the samples arrive, so that a run that stops keeps every row before the stop.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coupling/motion_analysis.hpp"
#include "coupling/ship_motion.hpp"

namespace seaflood::cli {

class ShipOutputs {
 public:
  // Creates the files in `out` with their headers; flooding_columns from the floodwater
  // model (none: no flooding.csv). append: add rows to the files there (a restart).
  ShipOutputs(const std::filesystem::path& out, const std::vector<std::string>& flooding_columns,
              bool append = false);
  void write(const coupling::ShipMotionSample& s, double wave_elevation);

 private:
  std::ofstream motions_, loads_, flooding_;
};

// Roll angle (deg) and time columns of a motions.csv, for the decay and RAO analyses.
struct MotionSeries {
  std::vector<double> t;
  std::vector<std::vector<double>> columns;  // as named
};
MotionSeries read_motion_columns(const std::filesystem::path& motions_csv,
                                 const std::vector<std::string>& names);

// The roll decay of a run's motions.csv (coupling::analyse_roll_decay with `seaflood decay`'s
// settings): skip the first skip_extrema extrema, stop below min_amplitude_deg.
coupling::RollDecay roll_decay_of(const std::filesystem::path& motions_csv, int skip_extrema,
                                  double min_amplitude_deg);

// s in single quotes for the shell (a ' inside becomes '\'').
std::string shell_quote(const std::string& s);

// Runs a plot script of tools/ (plot_rao.py, plot_decay.py) with python3 if it is
// installed; returns false (and says why on stderr) when it cannot.
bool run_plot_script(const std::string& script, const std::string& arguments);

}  // namespace seaflood::cli
