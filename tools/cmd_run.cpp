// `seaflood run CASE.toml --out DIR`: runs a case file. Kind "tank" (the NS solver on a fixed
// or prescribed-moving tank) writes resolved.toml, monitors.csv, VTK snapshots, checkpoints.
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "coupling/tank_scenario.hpp"
#include "ns/checkpoint.hpp"
#include "ns/vtk_writer.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"
#include "tools/csv_rows.hpp"
#include "tools/vtk_snapshot.hpp"

namespace seaflood::cli {

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: seaflood run CASE.toml --out DIR [--set key=value ...] [--restart]\n"
    "\n"
    "Runs a case file (scenarios/*.toml).\n"
    "\n"
    "Kind \"ship\": the 5-DOF ship motion (Cummins equation) in calm water or waves with a\n"
    "floodwater model (none | frozen | quasi_static | cfd). It finds the floating equilibrium, "
    "builds\n"
    "the hydrodynamic database at that condition, and writes into DIR:\n"
    "  resolved.toml   every setting of the run, defaults included\n"
    "  motions.csv     t (s), sway, heave (m), roll_deg, pitch_deg, yaw_deg, their rates, wave_m\n"
    "  loads.csv       heave force (N) and roll moment (N m): wave excitation, radiation (with\n"
    "                  viscous), floodwater, hydrostatic (calm-water buoyancy + weight)\n"
    "  flooding.csv    per compartment volume_m3, mass_kg, level_m, centroid xc/yc/zc_m; per\n"
    "                  opening flow_m3s (positive into the first compartment it names), volume_m3\n"
    "                  (cfd: then the floodwater's pressure load per DOF, N or N m about O,\n"
    "                  split into floodwater.<dof>_hydrostatic (flat surfaces, same volumes)\n"
    "                  and floodwater.<dof>_dynamic (the rest), and cfd.steps, the NS steps)\n"
    "  run.log         equilibrium, database and fit summary (cfd: the grid and its openings)\n"
    "  fields.pvd      cfd only, with time.vtk_every > 0: ParaView series of vtk/*.vtr (alpha,\n"
    "                  p in Pa, velocity in m/s relative to the ship; ship axes, m)\n"
    "  stopped.vtr     cfd only, when the run stops on a fault: the CFD's fields there\n"
    "  checkpoint.bin  cfd only: the last checkpoint (every time.checkpoint_every s, default\n"
    "                  10, and at the end), for --restart\n"
    "\n"
    "Kind \"tank\": the two-phase VOF Navier-Stokes solver in a fixed or prescribed-moving tank.\n"
    "Writes into DIR:\n"
    "  resolved.toml   every setting of the run, defaults included\n"
    "  monitors.csv    t (s), then one column per [[monitor]] (m, Pa, m^3, N)\n"
    "  fields.pvd      ParaView series of vtk/fields_NNNNNN.vtr (alpha, p, velocity), every\n"
    "                  output.vtk_every seconds\n"
    "  checkpoint.bin  the last checkpoint (every output.checkpoint_every s and at the end)\n"
    "\n"
    "  --set key=value  override a case entry, e.g. --set time.end=0.5 (repeatable)\n"
    "  --restart        continue the run in DIR from its checkpoint (tank runs, ship runs with\n"
    "                   the cfd floodwater); the result is the same as an uninterrupted run;\n"
    "                   --set time.end=... runs a finished run further\n"
    "A run that diverges stops with the reason and keeps its last checkpoint (exit status 1).\n";

std::string csv_row(double t, const std::vector<double>& values) {
  std::ostringstream s;
  s << std::setprecision(10) << t;
  for (double v : values) s << "," << v;
  s << "\n";
  return s.str();
}

int run_tank(const fs::path& case_file, const fs::path& out, const std::vector<std::string>& sets,
             bool restart) {
  const auto scenario = coupling::read_tank_scenario(case_file, sets);
  const fs::path monitors_file = out / "monitors.csv", checkpoint_file = out / "checkpoint.bin";
  if (!restart && fs::exists(monitors_file)) {
    throw UsageError(out.string() +
                     " already holds a run (monitors.csv): use --restart to continue it, "
                     "or choose another --out");
  }
  fs::create_directories(out / "vtk");
  core::write_text_atomically(out / "resolved.toml", coupling::resolved_toml(scenario));

  ns::Solver solver(scenario.ns_case());
  const auto columns = coupling::monitor_columns(scenario);
  std::unique_ptr<ns::PvdSeries> series;
  if (restart) {
    const auto state = ns::read_checkpoint(checkpoint_file, solver.grid());
    solver.restore(state.fields, state.time, state.step_count);
    solver.set_passed_water(state.passed_water);  // (the flow monitors' exact sums)
    keep_rows_up_to(monitors_file, solver.time());
    series =
        std::make_unique<ns::PvdSeries>(ns::PvdSeries::reopen(out / "fields.pvd", solver.time()));
    std::cerr << "seaflood run: restarting " << scenario.title << " at t = " << solver.time()
              << " s (step " << solver.step_count() << ")\n";
  } else {
    std::ostringstream header;
    header << "t";
    for (const auto& c : columns) header << "," << c;
    header << "\n";
    core::write_text_atomically(
        monitors_file, header.str() + csv_row(0.0, coupling::evaluate_monitors(scenario, solver)));
    series = std::make_unique<ns::PvdSeries>(out / "fields.pvd");
  }
  std::ofstream monitors(monitors_file, std::ios::app);

  // Output times are whole multiples of their intervals, counted (not accumulated).
  auto next_multiple = [&](double every) {
    return every > 0.0 ? (std::floor(solver.time() / every + 1e-9) + 1.0) * every : INFINITY;
  };
  int vtk_index = static_cast<int>(series->entries().size());
  if (!restart && scenario.vtk_every > 0.0) write_snapshot(out, solver, *series, vtk_index++);
  double t_monitor = next_multiple(scenario.output_every);
  double t_vtk = next_multiple(scenario.vtk_every);
  double t_checkpoint = next_multiple(scenario.checkpoint_every);
  double last_checkpoint = solver.time();

  const auto wall0 = std::chrono::steady_clock::now();
  auto last_report = wall0;
  const double t_start = solver.time();
  const bool terminal = isatty(fileno(stderr)) != 0;
  try {
    while (solver.time() < scenario.end_time - 1e-12) {
      const double target = std::min({t_monitor, t_vtk, t_checkpoint, scenario.end_time});
      // (advance_to: the last two steps to a boundary are equal when under two Courant
      // steps, so no sliver step stalls the pressure solver; ns/solver.hpp)
      solver.advance_to(target);
      const double t = solver.time();
      if (t >= t_monitor - 1e-12) {
        monitors << csv_row(t, coupling::evaluate_monitors(scenario, solver)) << std::flush;
        t_monitor = next_multiple(scenario.output_every);
      }
      if (t >= t_vtk - 1e-12) {
        write_snapshot(out, solver, *series, vtk_index++);
        t_vtk = next_multiple(scenario.vtk_every);
      }
      if (t >= t_checkpoint - 1e-12) {
        ns::SolverState state(solver.grid());
        state.time = t;
        state.step_count = solver.step_count();
        state.fields = solver.fields();
        state.passed_water = solver.passed_water();
        ns::write_checkpoint(checkpoint_file, solver.grid(), state);
        last_checkpoint = t;
        t_checkpoint = next_multiple(scenario.checkpoint_every);
      }
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_report).count() > (terminal ? 0.5 : 10.0)) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        const double eta = wall / std::max(t - t_start, 1e-12) * (scenario.end_time - t);
        char line[200];
        std::snprintf(
            line, sizeof line,
            "seaflood run: t = %.4f of %.4f s, step %ld, dt %.3g s, wall %.0f s, ETA %.0f s", t,
            scenario.end_time, solver.step_count(), solver.last_step(), wall, eta);
        std::cerr << (terminal ? "\r" : "") << line << (terminal ? "   " : "\n") << std::flush;
      }
    }
  } catch (const std::runtime_error& e) {
    std::cerr << (terminal ? "\n" : "") << "seaflood run: stopped: " << e.what() << "\n"
              << "seaflood run: the last good checkpoint (t = " << last_checkpoint
              << " s) is kept in " << checkpoint_file.string()
              << "; monitors.csv holds the rows written before\n";
    return 1;
  }
  ns::SolverState state(solver.grid());
  state.time = solver.time();
  state.step_count = solver.step_count();
  state.fields = solver.fields();
  ns::write_checkpoint(checkpoint_file, solver.grid(), state);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::cerr << (terminal ? "\n" : "") << "seaflood run: " << scenario.title
            << ": reached t = " << solver.time() << " s in " << solver.step_count() << " steps, "
            << wall << " s wall; wrote " << out.string() << "\n";
  return 0;
}

}  // namespace

int cmd_run(const std::vector<std::string>& argv) {
  // --set may repeat: take those out before the one-value-per-option parser.
  std::vector<std::string> rest;
  const std::vector<std::string> sets = take_set_options(argv, &rest);
  Args args(rest, {"--restart"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const fs::path out = args.string("--out");
  const bool restart = args.flag("--restart");
  args.reject_unknown();
  if (args.positional().size() != 1) throw UsageError("give one case file");
  const fs::path case_file = args.positional().front();
  const auto kind = coupling::scenario_kind(case_file);
  if (kind == "ship") return run_ship(case_file, out, sets, restart);
  return run_tank(case_file, out, sets, restart);
}

}  // namespace seaflood::cli
