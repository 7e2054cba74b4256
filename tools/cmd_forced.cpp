// `seaflood forced CASE.toml --dof roll --amplitude A --omegas LIST --out DIR`: the forced-
// oscillation test of a ship case's floodwater (coupling/forced_oscillation.hpp), one run per
// frequency, and the water's moment against the motion and against the apparent heel.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "core/toml_reader.hpp"
#include "coupling/floodwater_drive.hpp"
#include "coupling/forced_oscillation.hpp"
#include "coupling/motion_analysis.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"
#include "tools/parallel_for.hpp"
#include "tools/ship_outputs.hpp"

namespace seaflood::cli {

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: seaflood forced CASE.toml --dof sway|heave|roll --amplitude A --omegas LIST\n"
    "                      --out DIR [--periods N] [--ramp-periods R] [--threads T]\n"
    "                      [--set key=value ...]\n"
    "\n"
    "The forced-oscillation test of a ship case's floodwater, as an anti-roll tank is tested:\n"
    "the ship held at its calm-water equilibrium (of the case's flooded condition) and moved\n"
    "harmonically in one DOF, x = A sin(w t), the amplitude ramped up smoothly over the first\n"
    "R periods (default 3) from rest; N periods in all (default 10). The floodwater model\n"
    "must be \"cfd\" (the quasi-static one answers the pose alone); the hull's own loads are\n"
    "not computed. A is in m for sway and heave, in deg for roll. One run per frequency in\n"
    "LIST (rad/s, e.g. 0.4:1.0:0.1), T at a time (default: the number of cores), each into\n"
    "DIR/omega_<w>/ (motions.csv, loads.csv: the floodwater's load; flooding.csv;\n"
    "result.toml). Over the whole periods after the ramp, the harmonic fits at w give\n"
    "DIR/forced.csv, one row per frequency:\n"
    "  omega_rad_s, dof, amplitude (m or deg)\n"
    "  roll_moment_per_unit (N m per m or per deg of the motion) and roll_moment_phase_deg:\n"
    "      the floodwater's whole roll moment about O against the motion\n"
    "  apparent_heel_per_unit (deg per m or per deg): the heel of the gravity the water\n"
    "      feels, the roll plus the lateral acceleration at the water's centroid over g\n"
    "  free_surface_per_heel_Nm_per_deg, free_surface_phase_deg: the moment beyond the same\n"
    "      water frozen, per degree of apparent heel, and its phase to it (0 in the\n"
    "      quasi-static limit, where it is rho g i; -90 at the tank's resonance)\n"
    "  periods_used\n"
    "A finished frequency (its result.toml) is kept when the command is run again.\n";

constexpr double kDeg = std::numbers::pi / 180.0;

struct ForcedRow {
  double omega = 0.0, amplitude = 0.0;                  // rad/s; m or deg
  double moment = 0.0, moment_phase = 0.0;              // N m per m or per deg; deg
  double apparent = 0.0;                                // deg per m or per deg
  double free_surface = 0.0, free_surface_phase = 0.0;  // N m/deg; deg
  int periods = 0;
};

std::string result_toml(const ForcedRow& r, const std::string& dof) {
  std::ostringstream o;
  o << std::setprecision(17) << "# Forced oscillation at one frequency (seaflood forced)\n"
    << "omega = " << r.omega << "\ndof = \"" << dof << "\"\namplitude = " << r.amplitude
    << "\nroll_moment_per_unit = " << r.moment << "\nroll_moment_phase_deg = " << r.moment_phase
    << "\napparent_heel_per_unit = " << r.apparent
    << "\nfree_surface_per_heel_Nm_per_deg = " << r.free_surface
    << "\nfree_surface_phase_deg = " << r.free_surface_phase << "\nperiods_used = " << r.periods
    << "\n";
  return o.str();
}

ForcedRow read_result(const fs::path& file) {
  const toml::value parsed = core::parse_toml_file(file);
  const core::TomlTable t(parsed, file.string());
  ForcedRow r;
  r.omega = t.number("omega");
  r.amplitude = t.number("amplitude");
  r.moment = t.number("roll_moment_per_unit");
  r.moment_phase = t.number("roll_moment_phase_deg");
  r.apparent = t.number("apparent_heel_per_unit");
  r.free_surface = t.number("free_surface_per_heel_Nm_per_deg");
  r.free_surface_phase = t.number("free_surface_phase_deg");
  r.periods = static_cast<int>(t.integer("periods_used"));
  return r;
}

void write_forced_csv(const fs::path& file, const std::map<double, ForcedRow>& rows,
                      const std::string& dof) {
  std::ostringstream o;
  o << std::setprecision(8)
    << "omega_rad_s,dof,amplitude,roll_moment_per_unit,roll_moment_phase_deg,"
       "apparent_heel_per_unit,free_surface_per_heel_Nm_per_deg,free_surface_phase_deg,"
       "periods_used\n";
  for (const auto& [w, r] : rows) {
    o << r.omega << "," << dof << "," << r.amplitude << "," << r.moment << "," << r.moment_phase
      << "," << r.apparent << "," << r.free_surface << "," << r.free_surface_phase << ","
      << r.periods << "\n";
  }
  core::write_text_atomically(file, o.str());
}

// The fit of a forced run's samples: the motion itself is the reference (per unit of it).
ForcedRow fit_forced(const std::vector<coupling::ShipMotionSample>& samples,
                     const std::vector<std::string>& columns, const coupling::ForcedOscillation& f,
                     double unit, const coupling::ShipSetup& setup, int periods) {
  const double z_o = setup.hull.draft, gravity = setup.hull.gravity;
  coupling::FloodwaterDriveRecord r;
  std::vector<double> motion;
  for (const auto& s : samples) {
    r.t.push_back(s.t);
    r.sway.push_back(s.x(seakeeping::Sway));
    r.heave.push_back(s.x(seakeeping::Heave));
    r.roll.push_back(s.x(seakeeping::Roll));
    r.moment.push_back(s.loads.floodwater(seakeeping::Roll));
    motion.push_back(s.x(f.dof));
  }
  r.wave = motion;  // (the reference: amplitudes per unit of the motion, phases to it)
  const double end = r.t.back(), start = end - periods * 2.0 * std::numbers::pi / f.omega;
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                    columns.begin());
  };
  std::vector<coupling::CompartmentWaterSeries> waters;
  for (const auto& part : flooding_compartments(columns)) {
    const std::size_t m = column(part + ".mass_kg"), y = column(part + ".yc_m"),
                      z = column(part + ".zc_m");
    coupling::CompartmentWaterSeries w;
    const int c = setup.compartments ? setup.compartments->index_of(part) : -1;
    if (c >= 0) w.compartment = &setup.compartments->compartments[c];
    w.density = setup.hull.water_density;
    for (const auto& s : samples) {
      w.mass.push_back(s.floodwater[m]);
      w.y.push_back(s.floodwater[y]);
      w.z.push_back(s.floodwater[z]);
    }
    waters.push_back(std::move(w));
  }
  r.frozen = coupling::frozen_water(r.t, r.roll, waters, start, z_o);
  r.centroid_height = r.frozen.mass > 0.0 ? r.frozen.first_z / r.frozen.mass : 0.0;
  const auto d = coupling::floodwater_drive(r, f.omega, start, end, gravity);
  const auto m = coupling::fit_harmonic_window(r.t, r.moment, f.omega, start, end, true);
  const auto x = coupling::fit_harmonic_window(r.t, motion, f.omega, start, end, true);
  ForcedRow row;
  row.omega = f.omega;
  row.amplitude = f.amplitude / unit;
  row.moment = m.amplitude / x.amplitude * unit;
  row.moment_phase = coupling::relative_phase(m, x) / kDeg;
  row.apparent = d.apparent_heel / kDeg * unit;
  row.free_surface = d.free_surface_per_heel * kDeg;
  row.free_surface_phase = d.free_surface_phase / kDeg;
  row.periods = periods;
  return row;
}

}  // namespace

int cmd_forced(const std::vector<std::string>& argv) {
  std::vector<std::string> rest;
  const std::vector<std::string> sets = take_set_options(argv, &rest);
  Args args(rest, {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const fs::path out = args.string("--out");
  const std::string dof_name = args.string("--dof");
  const double amplitude = args.number("--amplitude");
  const auto omegas = args.numbers("--omegas");
  const int periods = args.integer_or("--periods", 10);
  const int ramp_periods = args.integer_or("--ramp-periods", 3);
  const int threads = args.integer_or(
      "--threads", std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  args.reject_unknown();
  if (args.positional().size() != 1) throw UsageError("give one case file");
  const std::map<std::string, int> dofs = {
      {"sway", seakeeping::Sway}, {"heave", seakeeping::Heave}, {"roll", seakeeping::Roll}};
  if (dofs.count(dof_name) == 0) throw UsageError("--dof is sway, heave or roll");
  if (!(amplitude > 0.0) || !std::isfinite(amplitude)) {
    throw UsageError("--amplitude must be > 0 (m for sway and heave, deg for roll)");
  }
  if (ramp_periods < 0 || periods < ramp_periods + 2) {
    throw UsageError("--periods must exceed --ramp-periods by 2 or more (the fitted periods)");
  }
  if (threads < 1) throw UsageError("--threads must be >= 1");
  for (double w : omegas) {
    if (!(w > 0.0) || !std::isfinite(w)) throw UsageError("--omegas: frequencies are > 0 (rad/s)");
  }
  const fs::path case_file = args.positional().front();
  const auto scenario = coupling::read_ship_scenario(case_file, sets);
  if (scenario.floodwater != "cfd") {
    throw core::InputError(case_file.string(), 0, "floodwater.model",
                           "a forced oscillation drives a floodwater model with a solver of its "
                           "own (\"cfd\"), not \"" +
                               scenario.floodwater + "\"");
  }
  auto say = [](const std::string& s) { std::cerr << "seaflood forced: " << s << "\n"; };
  const auto setup = coupling::prepare_ship(scenario, say);
  const int dof = dofs.at(dof_name);
  const double unit = dof == seakeeping::Roll ? kDeg : 1.0;  // the amplitude's unit in SI
  fs::create_directories(out);
  core::write_text_atomically(out / "resolved.toml", coupling::resolved_toml(scenario));

  std::map<double, ForcedRow> rows;
  std::vector<double> pending;
  for (double w : omegas) {
    const fs::path result = out / rao_frequency_folder(w) / "result.toml";
    if (fs::exists(result)) {
      rows[w] = read_result(result);
    } else {
      pending.push_back(w);
    }
  }
  if (!rows.empty()) say("resuming: " + std::to_string(rows.size()) + " frequencies already done");
  std::mutex lock;
  std::vector<std::string> failures;
  parallel_for(pending.size(), threads, [&](std::size_t i) {
    const double w = pending[i];
    const fs::path dir = out / rao_frequency_folder(w);
    try {
      coupling::ForcedOscillation f;
      f.dof = dof;
      f.amplitude = amplitude * unit;
      f.omega = w;
      const double period = 2.0 * std::numbers::pi / w;
      f.ramp = ramp_periods * period;
      f.end = periods * period;
      f.output_step = scenario.output_every;
      fs::create_directories(dir);
      const auto model = coupling::make_floodwater(setup, setup.equilibrium.x, {});
      const auto columns = model->output_columns();
      if (i == 0) {
        std::lock_guard<std::mutex> g(lock);
        if (const auto line = model->describe(); !line.empty()) say(line);
      }
      ShipOutputs files(dir, columns);
      std::vector<coupling::ShipMotionSample> samples;
      const auto wall = std::chrono::steady_clock::now();
      double last_report = 0.0;
      coupling::run_forced_oscillation(setup, *model, f, [&](const coupling::ShipMotionSample& s) {
        files.write(s, 0.0);
        samples.push_back(s);
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
        if (elapsed - last_report >= 60.0) {
          last_report = elapsed;
          std::ostringstream m;
          m << "omega " << w << " rad/s: " << std::fixed << std::setprecision(1) << "t = " << s.t
            << " of " << f.end << " s, wall " << elapsed << " s, ETA "
            << (s.t > 0.0 ? elapsed * (f.end - s.t) / s.t : 0.0) << " s";
          std::lock_guard<std::mutex> g(lock);
          say(m.str());
        }
      });
      const ForcedRow r = fit_forced(samples, columns, f, unit, setup, periods - ramp_periods);
      core::write_text_atomically(dir / "result.toml", result_toml(r, dof_name));
      std::lock_guard<std::mutex> g(lock);
      rows[w] = r;
      write_forced_csv(out / "forced.csv", rows, dof_name);
      std::ostringstream m;
      m << std::setprecision(4) << "omega " << w << " rad/s: roll moment " << r.moment
        << " N m per " << (dof == seakeeping::Roll ? "deg" : "m") << " at " << r.moment_phase
        << " deg; free surface " << r.free_surface / 1e6 << " MN m/deg of apparent heel at "
        << r.free_surface_phase << " deg, wall "
        << std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count() << " s ["
        << rows.size() << "/" << omegas.size() << "]";
      say(m.str());
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> g(lock);
      failures.push_back(e.what());
      say("omega " + std::to_string(w) + " rad/s failed: " + e.what());
      fs::create_directories(dir);
      std::ofstream(dir / "error.txt") << e.what() << "\n";
    }
  });
  write_forced_csv(out / "forced.csv", rows, dof_name);
  say("wrote " + (out / "forced.csv").string());
  if (!failures.empty()) {
    say(std::to_string(failures.size()) +
        " frequencies failed; run the same command again to retry them");
  }
  return failures.empty() ? 0 : 1;
}

}  // namespace seaflood::cli
