// `seaflood run CASE.toml --out DIR` for kind "ship": the 5-DOF motion of the ship in calm
// water or waves with a floodwater model; writes motions.csv, loads.csv, flooding.csv.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "coupling/cfd_floodwater.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"
#include "tools/progress.hpp"
#include "tools/ship_checkpoint.hpp"
#include "tools/ship_outputs.hpp"
#include "tools/vtk_snapshot.hpp"

namespace seaflood::cli {

namespace fs = std::filesystem;

std::unique_ptr<coupling::ShipSimulation> make_simulation(const coupling::ShipSetup& setup,
                                                          const seakeeping::IncidentWave& wave) {
  try {
    return std::make_unique<coupling::ShipSimulation>(setup, wave);
  } catch (const coupling::UnstableYawError& e) {
    throw core::InputError(setup.scenario.source.string(), 0, "motion.station_keeping_period_s",
                           e.what());
  } catch (const std::invalid_argument& e) {
    throw core::InputError(setup.scenario.source.string(), 0, "waves / database", e.what());
  }
}

int run_ship(const fs::path& case_file, const fs::path& out, const std::vector<std::string>& sets,
             bool restart) {
  const auto scenario = coupling::read_ship_scenario(case_file, sets);
  const bool cfd_case = scenario.floodwater == "cfd";
  if (restart && !cfd_case) {
    throw UsageError(
        "--restart continues tank runs and ship runs with the cfd floodwater model; a ship run "
        "with the " +
        scenario.floodwater +
        " model takes seconds: run it again into a new --out (seaflood rao resumes sweeps by "
        "frequency)");
  }
  const fs::path checkpoint_file = out / "checkpoint.bin";
  if (!restart && fs::exists(out / "motions.csv")) {
    throw UsageError(out.string() + " already holds a run (motions.csv): " +
                     (cfd_case ? "use --restart to continue it, or " : "") +
                     "choose another --out");
  }
  if (restart && !fs::exists(checkpoint_file)) {
    throw UsageError(out.string() + " holds no checkpoint.bin to restart from");
  }
  std::ostringstream log;
  auto say = [&](const std::string& s) {
    std::cerr << "seaflood run: " << s << "\n";
    log << s << "\n";
  };
  const auto setup = coupling::prepare_ship(scenario, say);
  const auto wave = coupling::case_wave(scenario, setup.hull.gravity);
  auto sim = make_simulation(setup, wave);
  if (const auto line = sim->floodwater().describe(); !line.empty()) say(line);
  std::optional<coupling::CouplingState> resume;
  double t_start = 0.0;
  if (restart) {
    resume = read_ship_checkpoint(checkpoint_file, sim->floodwater());
    t_start = static_cast<double>(resume->step) * scenario.coupling_step;
    if (t_start >= scenario.end_time - 1e-9) {
      throw UsageError(out.string() + ": its checkpoint is at t = " + std::to_string(t_start) +
                       " s, not before time.end = " + std::to_string(scenario.end_time) +
                       " s: nothing to continue (--set time.end=... runs it further)");
    }
    keep_ship_rows_up_to(out, t_start, scenario.output_every);
    say("restarting at t = " + std::to_string(t_start) + " s from " + checkpoint_file.string());
  }
  fs::create_directories(out);
  core::write_text_atomically(out / "resolved.toml", coupling::resolved_toml(scenario));
  ShipOutputs outputs(out, sim->floodwater().output_columns(), restart);
  // CFD snapshots (alpha, pressure, velocity in the ship-fixed frame) every vtk_every s.
  const auto* cfd = dynamic_cast<const coupling::CfdFloodwater*>(&sim->floodwater());
  std::unique_ptr<ns::PvdSeries> series;
  int vtk_index = 0;
  double t_vtk = 0.0;
  if (cfd != nullptr && scenario.vtk_every > 0.0) {
    fs::create_directories(out / "vtk");
    if (restart && fs::exists(out / "fields.pvd")) {
      series = std::make_unique<ns::PvdSeries>(ns::PvdSeries::reopen(out / "fields.pvd", t_start));
      vtk_index = static_cast<int>(series->entries().size());
      t_vtk = (std::floor(t_start / scenario.vtk_every + 1e-9) + 1.0) * scenario.vtk_every;
    } else {
      series = std::make_unique<ns::PvdSeries>(out / "fields.pvd");
    }
  }
  // Checkpoints of a CFD run: every checkpoint_every s (in whole output samples) and at
  // the end; the last one stays when the run stops.
  double last_checkpoint = restart ? t_start : -1.0;
  const coupling::CouplingCheckpoint checkpoint =
      ship_checkpointing(scenario, checkpoint_file, sim->floodwater(), resume ? &*resume : nullptr,
                         [&](double t) { last_checkpoint = t; });

  const auto wall0 = std::chrono::steady_clock::now();
  auto last = wall0;
  const long ns_steps_at_start = cfd ? cfd->ns_step_count() : 0;
  const bool terminal = isatty(fileno(stderr)) != 0;
  const double end = scenario.end_time;
  double ramp_t = scenario.waves.ramp;
  coupling::ShipMotionResult stats;
  try {
    stats = sim->run(
        [&](const coupling::ShipMotionSample& s) {
          double r = 1.0;
          if (ramp_t > 0 && s.t < ramp_t) {
            r = 0.5 * (1.0 - std::cos(std::numbers::pi * s.t / ramp_t));
          }
          outputs.write(s, r * wave.elevation(0.0, 0.0, s.t));  // at O's mean position
          if (series && s.t >= t_vtk - 1e-9) {
            write_snapshot(out, cfd->solver(), *series, vtk_index++);
            t_vtk += scenario.vtk_every;
          }
          const auto now = std::chrono::steady_clock::now();
          if (std::chrono::duration<double>(now - last).count() > (terminal ? 0.5 : 10.0)) {
            last = now;
            const double wall = std::chrono::duration<double>(now - wall0).count();
            const std::string line =
                ship_progress_line(s.t, end, s.x(seakeeping::Roll) * 180 / std::numbers::pi, wall,
                                   t_start, cfd ? cfd->ns_step_count() : -1, ns_steps_at_start);
            std::cerr << (terminal ? "\r" : "") << "seaflood run: " << line
                      << (terminal ? "   " : "\n") << std::flush;
          }
        },
        cfd_case ? &checkpoint : nullptr);
  } catch (const std::runtime_error& e) {
    std::cerr << (terminal ? "\n" : "") << "seaflood run: stopped: " << e.what() << "\n"
              << "seaflood run: the rows before the stop are kept in " << out.string() << "\n";
    if (cfd != nullptr) {
      // The CFD's fields where it stopped (a step too short: before that step), to see where.
      ns::write_vtr(out / "stopped.vtr", snapshot_data(cfd->solver()));
      std::cerr << "seaflood run: the CFD's fields at the stop (t = " << cfd->solver().time()
                << " s) are in " << (out / "stopped.vtr").string() << "\n";
      if (last_checkpoint >= 0.0) {
        std::cerr << "seaflood run: its last checkpoint (t = " << last_checkpoint
                  << " s) is kept: `seaflood run CASE --out " << out.string()
                  << " --restart` continues from it (--set changes the numerics)\n";
      }
    }
    core::write_text_atomically(out / "run.log", log.str() + "stopped: " + e.what() + "\n");
    return 1;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::ostringstream done;
  done << "reached t = " << end << " s: " << stats.steps << " CVODE steps, "
       << stats.rhs_evaluations << " right-hand sides, " << stats.jacobian_evaluations
       << " Jacobians, " << stats.error_test_failures << " error-test and "
       << stats.convergence_failures << " convergence failures, " << wall << " s wall";
  say(done.str());
  const fs::path log_file = out / "run.log";
  std::string earlier;
  if (restart && fs::exists(log_file)) {
    std::ifstream in(log_file);
    std::stringstream ss;
    ss << in.rdbuf();
    earlier = ss.str();
  }
  core::write_text_atomically(log_file, earlier + log.str());
  std::cerr << (terminal ? "" : "") << "seaflood run: wrote " << out.string()
            << " (motions.csv, loads.csv"
            << (sim->floodwater().output_columns().empty() ? "" : ", flooding.csv")
            << (series ? ", fields.pvd with vtk/*.vtr" : "") << (cfd_case ? ", checkpoint.bin" : "")
            << "); `seaflood decay " << out.string() << "` analyses a decay\n";
  return 0;
}

}  // namespace seaflood::cli
