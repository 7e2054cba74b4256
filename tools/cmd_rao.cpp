// `seaflood rao CASE.toml --omegas LIST --out DIR`: one time-domain run per wave frequency
// (threads), harmonic fits once the transient has died out, rao.csv and a plot; resumable.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "core/toml_reader.hpp"
#include "coupling/cfd_floodwater.hpp"
#include "coupling/motion_analysis.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"
#include "tools/mpi_ranks.hpp"
#include "tools/parallel_for.hpp"
#include "tools/progress.hpp"
#include "tools/ship_checkpoint.hpp"
#include "tools/ship_outputs.hpp"

namespace seaflood::cli {

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: seaflood rao CASE.toml --omegas LIST --out DIR [--threads N] [--progress S]\n"
    "                   [--set key=value ...]\n"
    "\n"
    "Runs the ship case (kind \"ship\", waves.type = \"regular\": its height and heading) once "
    "per\n"
    "wave frequency in LIST (rad/s, e.g. 0.3:1.1:0.05 or 0.4,0.48,0.6), N at a time (default:\n"
    "the number of cores), from one shared set-up (equilibrium, database, memory fit). Each\n"
    "frequency's run goes to DIR/omega_<w>/ (motions.csv, loads.csv, flooding.csv, result.toml).\n"
    "The response is the harmonic fit at the wave frequency (at forward speed the frequency\n"
    "the ship meets it at, omega_e) over whole periods at the end of the record, once the\n"
    "amplitude of one-period windows stays within 1% of the last one's for at least 3 periods\n"
    "(the `steady` column says whether that held; lengthen time.end if not; judged on the\n"
    "roll, or on the heave where the roll is below 0.001 deg/m), fitted jointly\n"
    "with a response at half that frequency so that a parametric roll does not leak into it\n"
    "(a result of an older fit is refitted on resuming).\n"
    "Writes DIR/rao.csv (omega rad/s, roll_deg_per_m, heave_m_per_m, sway_m_per_m,\n"
    "pitch_deg_per_m per metre of wave AMPLITUDE, mean_roll_deg, phases in deg relative to the\n"
    "wave elevation at the origin, steady, periods_used, and roll_low_deg_per_m and\n"
    "roll_high_deg_per_m: the least and greatest two-period roll fit (joint with omega/2)\n"
    "over the last 10 periods, the band an unsteady response strays over, and\n"
    "roll_half_frequency_deg: the roll at half the wave frequency over the last 4 periods,\n"
    "in deg, a parametric resonance where it grows, and omega_e_rad_s, the encounter frequency\n"
    "in rad/s) after each frequency, and DIR/rao.png at\n"
    "the end (the band drawn as a bar).\n"
    "A stopped sweep resumes with the same command: finished frequencies are kept, and a CFD\n"
    "frequency continues from its folder's checkpoint.bin (every time.checkpoint_every s).\n"
    "Rerun with a later time.end (--set time.end=T), a finished frequency is continued to T\n"
    "from the checkpoint at its end (CFD) or run again (the other models: seconds).\n"
    "A frequency that runs long (a CFD one: hours) reports a progress line every S s of wall\n"
    "time (--progress, default 60; 0: every output sample): simulated time of time.end, roll,\n"
    "wall time, ETA, and for CFD the mean NS step.\n"
    "\n"
    "  mpirun -np R seaflood rao ...   (seaflood built with Open MPI) deals the frequencies\n"
    "  round-robin over R ranks, on one machine or several that share DIR; each rank runs its\n"
    "  own N threads, and rank 0 gathers rao.csv and the plot at the end.\n";

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr int kSpreadPeriods = 10;  // the periods that roll_low and roll_high look over
constexpr int kHalfPeriods = 4;     // two periods of omega / 2, for roll_half
// deg per metre of wave amplitude: a roll below it is noise (head or following seas on a
// symmetric ship), and the heave's record decides the window and `steady` instead.
constexpr double kNegligibleRoll = 1e-3;
// The fit's version in result.toml (`fit`): 2 fits the response at omega jointly with one at
// omega / 2 (HarmonicFitOptions::with_half_frequency); a result of an older fit (none, 1) is
// refitted from its motions.csv when the sweep resumes.
constexpr int kFitVersion = 2;

struct RaoRow {
  double omega = 0.0;
  // rad/s, the encounter frequency the ship meets the wave at (omega at zero speed, and in
  // beam seas): the fits' frequency, and omega / 2's.
  double omega_e = 0.0;
  double roll = 0, heave = 0, sway = 0, pitch = 0, mean_roll = 0;
  double roll_phase = 0, heave_phase = 0, sway_phase = 0, pitch_phase = 0;
  bool steady = false;
  int periods = 0;
  // The least and greatest roll amplitude (deg/m) of the two-period fits (joint with omega / 2,
  // sliding by one period) over the record's last kSpreadPeriods periods: how far an unsteady
  // (beating) response strays from the fit. (One-period fits at omega alone, before fit 2,
  // took a parametric roll in: 5.3-8.1 deg/m about a 1.3 deg/m response.)
  double roll_low = std::numeric_limits<double>::quiet_NaN();
  double roll_high = std::numeric_limits<double>::quiet_NaN();
  // The roll at half the wave frequency (deg, not per metre: a parametric response is not
  // linear in the wave), fitted with the one at omega over the last kHalfPeriods periods.
  double roll_half = std::numeric_limits<double>::quiet_NaN();
  double end = std::numeric_limits<double>::infinity();  // s, the time.end the run reached
  int fit = kFitVersion;                                 // the fit that made it
};

std::string result_toml(const RaoRow& r) {
  std::ostringstream o;
  o << std::setprecision(17)  // (round-trips: rank 0 gathers rao.csv from these files)
    << "# RAO at one frequency (seaflood rao); per metre of wave amplitude\n"
    << "omega = " << r.omega << "\nomega_e = " << r.omega_e
    << "   # rad/s, the encounter frequency: the responses' (omega at zero speed)"
    << "\nroll_deg_per_m = " << r.roll << "\nheave_m_per_m = " << r.heave
    << "\nsway_m_per_m = " << r.sway << "\npitch_deg_per_m = " << r.pitch
    << "\nmean_roll_deg = " << r.mean_roll << "\nroll_phase_deg = " << r.roll_phase
    << "\nheave_phase_deg = " << r.heave_phase << "\nsway_phase_deg = " << r.sway_phase
    << "\npitch_phase_deg = " << r.pitch_phase << "\nsteady = " << (r.steady ? "true" : "false")
    << "\nperiods_used = " << r.periods << "\nroll_low_deg_per_m = " << r.roll_low
    << "\nroll_high_deg_per_m = " << r.roll_high
    << "   # least and greatest two-period fit over the last " << kSpreadPeriods << " periods"
    << "\nfit = " << r.fit << "   # the fit's version: 2, at omega jointly with omega / 2\n";
  if (std::isfinite(r.end)) {  // (none for a result from before end_s was recorded)
    o << "end_s = " << r.end
      << "   # s, the time.end its run reached: a rerun with a later one continues it\n";
  }
  if (std::isfinite(r.roll_half)) {  // (none when the record holds fewer periods)
    o << "roll_half_frequency_deg = " << r.roll_half
      << "   # deg: the roll at omega / 2 (a parametric resonance), last " << kHalfPeriods
      << " periods\n";
  }
  return o.str();
}

RaoRow read_result(const fs::path& file) {
  const auto v = core::parse_toml_file(file);
  const core::TomlTable t(v, file.string());
  RaoRow r;
  r.omega = t.number("omega");
  r.omega_e = t.number_or("omega_e", r.omega);  // (older results: zero speed or beam seas)
  r.roll = t.number("roll_deg_per_m");
  r.heave = t.number("heave_m_per_m");
  r.sway = t.number("sway_m_per_m");
  r.pitch = t.number("pitch_deg_per_m");
  r.mean_roll = t.number("mean_roll_deg");
  r.roll_phase = t.number("roll_phase_deg");
  r.heave_phase = t.number("heave_phase_deg");
  r.sway_phase = t.number("sway_phase_deg");
  r.pitch_phase = t.number("pitch_phase_deg");
  r.steady = t.boolean_or("steady", false);
  r.periods = static_cast<int>(t.integer("periods_used"));
  // (Results of an older fit may lack these: nan until refitted on resuming, kFitVersion.)
  r.roll_low = t.number_or("roll_low_deg_per_m", std::numeric_limits<double>::quiet_NaN());
  r.roll_high = t.number_or("roll_high_deg_per_m", std::numeric_limits<double>::quiet_NaN());
  r.roll_half = t.number_or("roll_half_frequency_deg", std::numeric_limits<double>::quiet_NaN());
  // (A result written before end_s was recorded counts as finished at any time.end.)
  r.end = t.number_or("end_s", std::numeric_limits<double>::infinity());
  r.fit = static_cast<int>(t.integer_or("fit", 1));
  return r;
}

void write_rao_csv(const fs::path& file, const std::map<double, RaoRow>& rows) {
  std::ostringstream o;
  o << std::setprecision(8)
    << "omega,roll_deg_per_m,heave_m_per_m,sway_m_per_m,pitch_deg_per_m,mean_roll_deg,"
       "roll_phase_deg,heave_phase_deg,sway_phase_deg,pitch_phase_deg,steady,periods_used,"
       "roll_low_deg_per_m,roll_high_deg_per_m,roll_half_frequency_deg,omega_e_rad_s\n";
  for (const auto& [w, r] : rows) {
    o << r.omega << "," << r.roll << "," << r.heave << "," << r.sway << "," << r.pitch << ","
      << r.mean_roll << "," << r.roll_phase << "," << r.heave_phase << "," << r.sway_phase << ","
      << r.pitch_phase << "," << (r.steady ? 1 : 0) << "," << r.periods << "," << r.roll_low << ","
      << r.roll_high << "," << r.roll_half << "," << r.omega_e << "\n";
  }
  core::write_text_atomically(file, o.str());
}

// The encounter frequency (rad/s) of the case's regular wave of omega: the one its responses
// and wave record oscillate at in the ship's advancing frame (omega at zero speed).
double encounter_omega_of(const coupling::ShipScenario& sc, double gravity, double omega) {
  const auto wave = coupling::case_wave(sc, gravity, omega);
  return wave.encounter_omega(wave.components.front());
}

// The fit of a frequency's record, DIR/motions.csv, per metre of wave amplitude zeta (m): the
// wave of omega met at the encounter frequency omega_e, at which the responses are fitted.
RaoRow fit_frequency(double omega_wave, double omega, double zeta, const fs::path& dir) {
  const auto m = read_motion_columns(dir / "motions.csv",
                                     {"sway", "heave", "roll_deg", "pitch_deg", "wave_m"});
  const std::vector<double>& t = m.t;
  const std::vector<double>& eta = m.columns[4];
  std::array<std::vector<double>, seakeeping::kDofs> x;
  x[seakeeping::Sway] = m.columns[0];
  x[seakeeping::Heave] = m.columns[1];
  x[seakeeping::Roll] = m.columns[2];
  x[seakeeping::Pitch] = m.columns[3];
  for (auto dof : {seakeeping::Roll, seakeeping::Pitch}) {
    for (double& v : x[static_cast<std::size_t>(dof)]) v /= kDeg;
  }
  RaoRow r;
  r.omega = omega_wave;
  r.omega_e = omega;
  coupling::HarmonicFitOptions options;
  options.with_half_frequency = true;
  // The window and the steadiness come from the roll, unless the roll is negligible (a
  // symmetric ship in head or following seas rolls only by round-off): then from the heave.
  const auto roll = coupling::fit_harmonic(t, x[seakeeping::Roll], omega, options);
  const auto window = roll.amplitude * kDeg / zeta < kNegligibleRoll
                          ? coupling::fit_harmonic(t, x[seakeeping::Heave], omega, options)
                          : roll;
  const auto ref = coupling::fit_harmonic_window(t, eta, omega, window.t_start, window.t_end, true);
  auto fit = [&](int dof, double scale, double* amp, double* phase) {
    const auto f = coupling::fit_harmonic_window(t, x[static_cast<std::size_t>(dof)], omega,
                                                 window.t_start, window.t_end, true);
    *amp = f.amplitude * scale / zeta;
    *phase = coupling::relative_phase(f, ref) * kDeg;
  };
  fit(seakeeping::Roll, kDeg, &r.roll, &r.roll_phase);
  fit(seakeeping::Heave, 1.0, &r.heave, &r.heave_phase);
  fit(seakeeping::Sway, 1.0, &r.sway, &r.sway_phase);
  fit(seakeeping::Pitch, kDeg, &r.pitch, &r.pitch_phase);
  r.mean_roll = roll.mean * kDeg;
  r.steady = window.steady;
  r.periods = window.periods_used;
  const double period = 2.0 * std::numbers::pi / omega, end = t.back();
  const int slides = std::min(kSpreadPeriods, window.windows_available) - 1;
  for (int j = 0; j < std::max(slides, 1); ++j) {
    const double from = std::max(end - (j + 2) * period, t.front());
    const double a =
        coupling::fit_harmonic_window(t, x[seakeeping::Roll], omega, from, end - j * period, true)
            .amplitude *
        kDeg / zeta;
    r.roll_low = j == 0 ? a : std::min(r.roll_low, a);
    r.roll_high = j == 0 ? a : std::max(r.roll_high, a);
  }
  if (window.windows_available >= kHalfPeriods) {
    r.roll_half = coupling::half_frequency_amplitude(
                      t, x[seakeeping::Roll], omega,
                      end - kHalfPeriods * 2.0 * std::numbers::pi / omega, end) *
                  kDeg;
  }
  return r;
}

// One frequency: run, write its folder, fit. A CFD frequency checkpoints as `seaflood run`
// does (time.checkpoint_every) and continues from its folder's checkpoint when a stopped
// sweep is resumed; the fit reads the motions back from motions.csv, so that a continued
// frequency gives the result of an unbroken one.
// A progress line (tools/progress.hpp) goes to `say` each time progress_every s of wall
// time have passed in this frequency (0: after every output sample).
RaoRow run_frequency(const coupling::ShipSetup& setup, double omega, const fs::path& dir,
                     double progress_every, const std::function<void(const std::string&)>& say) {
  const auto& sc = setup.scenario;
  const auto wave = coupling::case_wave(sc, setup.hull.gravity, omega);
  coupling::ShipSimulation sim(setup, wave);
  const bool cfd = sc.floodwater == "cfd";
  const fs::path checkpoint_file = dir / "checkpoint.bin";
  std::optional<coupling::CouplingState> resume;
  double t_start = 0.0;  // s, where this run begins (a resumed one at its checkpoint)
  if (cfd && fs::exists(checkpoint_file) && fs::exists(dir / "motions.csv")) {
    resume = read_ship_checkpoint(checkpoint_file, sim.floodwater());
    t_start = static_cast<double>(resume->step) * sc.coupling_step;
    std::ostringstream m;
    m << "omega " << omega << " rad/s: continuing from its checkpoint at t = " << t_start << " s";
    say(m.str());
    keep_ship_rows_up_to(dir, t_start, sc.output_every);
  } else {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ShipOutputs outputs(dir, sim.floodwater().output_columns(), resume.has_value());
  const coupling::CouplingCheckpoint checkpoint =
      ship_checkpointing(sc, checkpoint_file, sim.floodwater(), resume ? &*resume : nullptr);
  const auto* cfd_model = dynamic_cast<const coupling::CfdFloodwater*>(&sim.floodwater());
  const long ns_steps_at_start = cfd_model ? cfd_model->ns_step_count() : 0;
  const auto wall0 = std::chrono::steady_clock::now();
  auto last = wall0;
  std::ostringstream label;
  label << "omega " << omega << " rad/s: ";
  sim.run(
      [&](const coupling::ShipMotionSample& s) {
        outputs.write(s, wave.elevation(0.0, 0.0, s.t));  // unramped: the phase reference
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last).count() >= progress_every &&
            s.t < sc.end_time - 1e-9) {
          last = now;
          say(label.str() + ship_progress_line(s.t, sc.end_time, s.x(seakeeping::Roll) * kDeg,
                                               std::chrono::duration<double>(now - wall0).count(),
                                               t_start, cfd_model ? cfd_model->ns_step_count() : -1,
                                               ns_steps_at_start));
        }
      },
      cfd ? &checkpoint : nullptr);
  RaoRow r = fit_frequency(omega, wave.encounter_omega(wave.components.front()),
                           0.5 * sc.waves.height, dir);
  r.end = sc.end_time;  // (the run reached it; the last sample may lie up to output_every before)
  core::write_text_atomically(dir / "result.toml", result_toml(r));
  return r;
}

}  // namespace

int cmd_rao(const std::vector<std::string>& argv) {
  // --set may repeat: take those out before the one-value-per-option parser.
  std::vector<std::string> rest;
  const std::vector<std::string> sets = take_set_options(argv, &rest);
  Args args(rest, {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const fs::path out = args.string("--out");
  const auto omegas = args.numbers("--omegas");
  const int threads = args.integer_or(
      "--threads", std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  const double progress_every = args.number_or("--progress", 60.0);
  args.reject_unknown();
  if (args.positional().size() != 1) throw UsageError("give one case file");
  if (threads < 1) throw UsageError("--threads must be >= 1");
  if (!(progress_every >= 0.0)) throw UsageError("--progress is a wall time in s, >= 0");
  for (double w : omegas) {
    if (!(w > 0.0) || !std::isfinite(w)) throw UsageError("--omegas: frequencies are > 0 (rad/s)");
  }
  const fs::path case_file = args.positional().front();
  // Under mpirun each rank runs its share of the frequencies (dealt round-robin), with its
  // own threads; rank 0 writes resolved.toml, rao.csv and the plot.
  const MpiRanks ranks;
  const auto scenario = coupling::read_ship_scenario(case_file, sets);
  if (scenario.waves.type != "regular") {
    throw core::InputError(case_file.string(), 0, "waves.type",
                           "an RAO sweep needs regular waves (their height and heading are used)");
  }
  const std::string who = ranks.size() > 1 ? "seaflood rao [rank " + std::to_string(ranks.rank()) +
                                                 " of " + std::to_string(ranks.size()) + "]: "
                                           : std::string("seaflood rao: ");
  auto say = [&who](const std::string& s) { std::cerr << who << s << "\n"; };
  const auto setup = coupling::prepare_ship(scenario, say);
  const auto& dbw = setup.database.omegas;
  for (double w : omegas) {
    // (At speed the ship meets the wave at omega_e: the radiation's frequency, and the one
    // strip theory at speed needs positive.)
    const double we = encounter_omega_of(scenario, setup.hull.gravity, w);
    if (!(we > 0.0)) {
      std::ostringstream m;
      m << "the wave of " << w << " rad/s is met at the encounter frequency " << we << " rad/s at "
        << scenario.speed << " m/s from " << scenario.waves.heading_deg
        << " deg: the ship overtakes it; strip theory at speed needs it positive";
      throw core::InputError(case_file.string(), 0, "motion.speed_m_s", m.str());
    }
    for (double f : {w, we}) {
      if (f < dbw.front() - 1e-12 || f > dbw.back() + 1e-12) {
        std::ostringstream m;
        m << "the sweep needs " << f << " rad/s" << (f == w ? "" : " (the encounter frequency)")
          << ", outside the database's frequencies [" << dbw.front() << ", " << dbw.back()
          << "] rad/s";
        throw core::InputError(case_file.string(), 0, "database.omegas", m.str());
      }
    }
  }
  // A free yaw that the Munk moment makes unstable at speed would fail every frequency
  // alike: refused once, by key, before anything is written (ShipMotion's check; the
  // frequency does not enter it).
  if (scenario.speed != 0.0) {
    make_simulation(setup, coupling::case_wave(scenario, setup.hull.gravity, omegas.front()));
  }
  if (ranks.rank() == 0) {
    fs::create_directories(out);
    core::write_text_atomically(out / "resolved.toml", coupling::resolved_toml(scenario));
  }
  ranks.barrier();

  // The finished frequencies (result.toml) are kept; every rank reads the same list before
  // any of them writes a new one. One whose record ends before this time.end is not
  // finished: run_frequency continues it from its checkpoint (CFD) or runs it again.
  auto finished = [&] {
    std::map<double, RaoRow> done;
    for (double w : omegas) {
      const fs::path result = out / rao_frequency_folder(w) / "result.toml";
      if (!fs::exists(result)) continue;
      RaoRow r = read_result(result);
      if (r.end < scenario.end_time - 1e-6) continue;
      // A result of an older fit is refitted from its record, and its result.toml rewritten
      // (by rank 0; every rank refits the same record alike).
      if (r.fit < kFitVersion && fs::exists(out / rao_frequency_folder(w) / "motions.csv")) {
        const double end = r.end;
        r = fit_frequency(w, encounter_omega_of(scenario, setup.hull.gravity, w),
                          0.5 * scenario.waves.height, out / rao_frequency_folder(w));
        r.end = end;
        if (ranks.rank() == 0) core::write_text_atomically(result, result_toml(r));
      }
      done[w] = r;
    }
    return done;
  };
  std::map<double, RaoRow> rows = finished();
  std::vector<double> pending;
  std::size_t dealt = 0;
  for (double w : omegas) {
    if (rows.count(w) == 0 && ranks.owns(dealt++)) pending.push_back(w);
  }
  ranks.barrier();
  if (!rows.empty() && ranks.rank() == 0) {
    say("resuming: " + std::to_string(rows.size()) + " frequencies already done");
  }
  std::mutex lock;
  std::vector<std::string> failures;
  parallel_for(pending.size(), threads, [&](std::size_t i) {
    const double w = pending[i];
    try {
      const RaoRow r = run_frequency(setup, w, out / rao_frequency_folder(w), progress_every,
                                     [&](const std::string& m) {
                                       std::lock_guard<std::mutex> g(lock);
                                       say(m);
                                     });
      std::lock_guard<std::mutex> g(lock);
      rows[w] = r;
      if (ranks.rank() == 0) write_rao_csv(out / "rao.csv", rows);
      std::ostringstream m;
      m << "omega " << w << " rad/s: roll " << r.roll << " deg/m, heave " << r.heave
        << " m/m, mean roll " << r.mean_roll << " deg" << (r.steady ? "" : " (NOT steady)");
      // A roll at omega / 2 beyond a tenth of the one at omega: say so (parametric roll).
      if (r.roll_half > 0.1 * r.roll * 0.5 * scenario.waves.height) {
        m << ", roll at omega/2 " << r.roll_half << " deg (parametric?)";
      }
      m << " [" << rows.size() << "/" << omegas.size() << "]";
      say(m.str());
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> g(lock);
      std::ostringstream m;
      m << "omega " << w << " rad/s failed: " << e.what();
      failures.push_back(m.str());
      say(m.str());
      std::ofstream(out / rao_frequency_folder(w) / "error.txt") << e.what() << "\n";
    }
  });
  const long failed = ranks.sum(static_cast<long>(failures.size()));  // (waits for every rank)
  if (ranks.rank() == 0) {
    if (ranks.size() > 1) rows = finished();  // the other ranks' frequencies too
    write_rao_csv(out / "rao.csv", rows);
    // (No plot of an empty table: the script would only fail beside the real error.)
    if (!rows.empty()) {
      run_plot_script("plot_rao.py", shell_quote((out / "rao.csv").string()) + " --out " +
                                         shell_quote((out / "rao.png").string()) +
                                         " --dof roll --title " + shell_quote(scenario.title));
    }
    say("wrote " + (out / "rao.csv").string());
    if (failed > 0) {
      say(std::to_string(failed) + " frequencies failed; run the same command again to retry them");
    }
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace seaflood::cli
