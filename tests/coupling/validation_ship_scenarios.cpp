// The intact prr1-like ship cases of scenarios/ run as the user runs them: roll decay from
// 7 deg (thesis Sec. 9.2.1) and the small-amplitude roll RAO against the frequency domain.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "coupling/motion_analysis.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"
#include "seakeeping/frequency_response.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;
using namespace seaflood::seakeeping;

namespace {
const fs::path kScenarios = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios";
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

// scenarios/prr1-like-intact-decay.toml as it stands: released from 7 deg in calm water,
// all five DOFs free, radiation memory and Ikeda damping. The thesis computes and measures
// 0.483 rad/s (Sec. 9.2.1); the issue asks for it within 3%: the hull was fitted to 0.483
// rad/s in the frequency domain (linear restoring, A44 at that frequency, sway free), and a
// 7 deg decay sees the exact-surface restoring (GZ/phi within 1% of GM to 3 deg, a little
// more beyond) and A44 over the decay's band, which move the frequency by about 1%.
TEST(ShipScenarios, IntactRollDecayAtTheNaturalFrequency) {
  const auto sc = read_ship_scenario(kScenarios / "prr1-like-intact-decay.toml");
  const auto setup = prepare_ship(sc);
  ShipSimulation sim(setup, IncidentWave{});
  std::vector<double> t, roll;
  sim.run([&](const ShipMotionSample& s) {
    t.push_back(s.t);
    roll.push_back(s.x(Roll));
  });
  const auto d = analyse_roll_decay(t, roll);
  std::printf(
      "intact decay from 7 deg: natural frequency %.4f rad/s (damped %.4f), damping "
      "ratio %.4f, p1 %.4f, p2 %.4f /rad over %d extrema\n",
      d.natural_frequency, d.damped_frequency, d.damping_ratio, d.p1, d.p2, d.extrema_used);
  EXPECT_NEAR(d.natural_frequency / 0.483, 1.0, 0.03);
  EXPECT_GT(d.damping_ratio, 0.005);  // Ikeda's viscous damping is in
  EXPECT_NEAR(roll.front(), 7.0 * kDeg, 1e-12);
}

// The key consistency check of the time-domain model (issue 4): in the small-amplitude
// limit (H = 0.02 m) the roll and heave RAOs of scenarios/prr1-like-intact-rao.toml must
// equal those of the frequency-domain model (compute_raos, `seaflood hydro rao`) with the
// same hull and panels and the same Ikeda damping linearised at the same roll amplitude.
// Both then solve the same linear problem: the time domain through the fitted memory (1%
// L2 fit error in K(iw)), the exact-surface Froude-Krylov and restoring (linear at this
// amplitude), diffraction interpolated between database frequencies, station keeping at G
// (about 1% of sway at 0.3 rad/s), and the harmonic fit after the transient (1800 s, the
// 1% steady criterion). Tolerance 2% for roll and heave, as the issue states, except that
// near a zero of the roll RAO (1.0 rad/s: 0.06 deg/m against a 41 deg/m peak) a relative
// error means little and the bound is 0.2% of the peak; phases within 3 deg, and 6 deg
// where the RAO is above half its peak: there the phase turns by 1 / (zeta w_n) = 200 deg
// per rad/s of natural frequency (zeta ~ 0.01 at this amplitude), so the 0.1% between the
// exact-surface and the linear restoring is worth a few degrees. A wrong sign
// of a coupling, of the diffraction phase or a memory missing the sway-roll terms gives
// 10-100%.
namespace {
// The time-domain and frequency-domain RAOs of scenarios/prr1-like-intact-rao.toml at
// H = 0.02 m and forward speed `speed` (m/s), frequency by frequency, two at a time: the
// checks of the two tests below (their comments give the tolerances). With check_yaw the
// yaw RAO is compared too (within yaw_tolerance; at speed it carries the speed terms'
// coupling), with check_pitch the pitch RAO (2%, as heave). The fits are at the encounter
// frequency.
void expect_raos_equal(const std::vector<double>& omegas, double speed, bool check_yaw,
                       const std::vector<std::string>& more_sets = {}, bool check_pitch = false,
                       double yaw_tolerance = 0.03) {
  std::vector<std::string> sets = {"waves.height_m=0.02", "time.end=1800", "time.output_every=0.2"};
  if (speed > 0.0) sets.push_back("motion.speed_m_s=" + std::to_string(speed));
  sets.insert(sets.end(), more_sets.begin(), more_sets.end());
  const auto base = read_ship_scenario(kScenarios / "prr1-like-intact-rao.toml", sets);
  const double zeta = 0.5 * base.waves.height;
  RaoOptions ro;
  ro.wave_amplitude = zeta;
  ro.heading_rad = base.waves.heading_deg * kDeg;
  ro.speed = speed;
  ro.bem.body_panels = base.panels;
  ro.bem.rho = 1025.0;
  const auto setup0 = prepare_ship(base);
  ro.bem.rho = setup0.hull.water_density;
  if (check_yaw) {
    // The frequency domain with the time domain's station keeping (at zero speed it moves
    // sway by about 1% and is left out, as before).
    const ShipSimulation probe(setup0, case_wave(setup0.scenario, setup0.hull.gravity, omegas[0]));
    ro.mooring_stiffness = probe.motion().station_stiffness();
    ro.mooring_damping = probe.motion().station_damping();
  }
  const auto fd = compute_raos(setup0.hull, omegas, ro);
  std::vector<HarmonicFit> roll(omegas.size()), heave(omegas.size()), yaw(omegas.size()),
      pitch(omegas.size()), eta(omegas.size());
  std::mutex lock;
  auto run_one = [&](std::size_t i) {
    ShipSetup setup = setup0;  // own copy: the Ikeda amplitude is per frequency
    setup.scenario.ikeda_amplitude_deg = std::abs(fd[i].response(Roll)) * zeta / kDeg;
    const auto wave = case_wave(setup.scenario, setup.hull.gravity, omegas[i]);
    ShipSimulation sim(setup, wave);
    std::vector<double> t, x4, x2, x5, x6, e;
    sim.run([&](const ShipMotionSample& s) {
      t.push_back(s.t);
      x4.push_back(s.x(Roll));
      x2.push_back(s.x(Heave));
      x5.push_back(s.x(Pitch));
      x6.push_back(s.x(Yaw));
      e.push_back(wave.elevation(0.0, 0.0, s.t));  // (in the ship's advancing frame)
    });
    const double we = wave.encounter_omega(wave.components.front());
    EXPECT_NEAR(we, fd[i].omega_e, 1e-12);
    const auto r = fit_harmonic(t, x4, we);
    const auto h = fit_harmonic_window(t, x2, we, r.t_start, r.t_end);
    const auto p = fit_harmonic_window(t, x5, we, r.t_start, r.t_end);
    const auto y = fit_harmonic_window(t, x6, we, r.t_start, r.t_end);
    const auto w = fit_harmonic_window(t, e, we, r.t_start, r.t_end);
    std::lock_guard<std::mutex> g(lock);
    roll[i] = r;
    heave[i] = h;
    pitch[i] = p;
    yaw[i] = y;
    eta[i] = w;
  };
  std::vector<std::thread> pool;
  std::size_t next = 0;
  std::mutex take;
  for (int k = 0; k < 2; ++k) {
    pool.emplace_back([&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard<std::mutex> g(take);
          if (next >= omegas.size()) return;
          i = next++;
        }
        run_one(i);
      }
    });
  }
  for (auto& th : pool) th.join();
  double peak = 0.0;
  for (const auto& p : fd) peak = std::max(peak, std::abs(p.response(Roll)));
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const double r_td = roll[i].amplitude / zeta, r_fd = std::abs(fd[i].response(Roll));
    const double h_td = heave[i].amplitude / zeta, h_fd = std::abs(fd[i].response(Heave));
    const double y_td = yaw[i].amplitude / zeta, y_fd = std::abs(fd[i].response(Yaw));
    const double p_td = pitch[i].amplitude / zeta, p_fd = std::abs(fd[i].response(Pitch));
    const double dphase =
        std::remainder(relative_phase(roll[i], eta[i]) - std::arg(fd[i].response(Roll)),
                       2.0 * std::numbers::pi) /
        kDeg;
    std::printf(
        "U %.1f m/s, w %.3f: roll %.4f against %.4f deg/m (%+.2f%%, phase %+.2f deg, steady "
        "%d, %d periods); heave %.4f against %.4f m/m (%+.2f%%); pitch %.5f against %.5f deg/m "
        "(%+.2f%%); yaw %.5f against %.5f deg/m (%+.2f%%); omega_e %.4f\n",
        speed, omegas[i], r_td / kDeg, r_fd / kDeg, 100.0 * (r_td / r_fd - 1.0), dphase,
        roll[i].steady ? 1 : 0, roll[i].periods_used, h_td, h_fd, 100.0 * (h_td / h_fd - 1.0),
        p_td / kDeg, p_fd / kDeg, 100.0 * (p_td / p_fd - 1.0), y_td / kDeg, y_fd / kDeg,
        100.0 * (y_td / y_fd - 1.0), fd[i].omega_e);
    EXPECT_TRUE(roll[i].steady) << omegas[i];
    EXPECT_LT(std::abs(r_td - r_fd), std::max(0.02 * r_fd, 0.002 * peak)) << omegas[i];
    EXPECT_NEAR(h_td / h_fd, 1.0, 0.02) << omegas[i];
    if (check_yaw) {
      EXPECT_NEAR(y_td / y_fd, 1.0, yaw_tolerance) << omegas[i];
    }
    if (check_pitch) {
      EXPECT_NEAR(p_td / p_fd, 1.0, 0.02) << omegas[i];
    }
    if (r_fd > 0.05 * peak) {
      EXPECT_LT(std::abs(dphase), r_fd > 0.5 * peak ? 6.0 : 3.0) << omegas[i];
    }
  }
}
}  // namespace

TEST(ShipScenarios, IntactRaoEqualsTheFrequencyDomainAtSmallAmplitude) {
  expect_raos_equal({0.3, 0.4, 0.483, 0.55, 0.7, 1.0}, 0.0, false);
}

// The same at forward speed U0 = 5 m/s (Fn 0.13 on the prr1-like's 158 m; ship_motion.hpp,
// "Forward speed"): the time domain carries STF's speed terms through A(inf) and the
// memory driven by the displacement, the frequency domain through apply_forward_speed; both
// take the Ikeda damping at speed (its lift part) and the same station keeping, here at a
// 30 s period: at speed the Munk moment makes the free yaw unstable under the 200 s spring
// (ShipMotion refuses that case). The tolerances are those at zero speed, and 3% for yaw.
// The speed moves the yaw RAO to 5.0, 0.43 and 1.5 times its zero-speed value at 0.4, 0.483
// and 0.7 rad/s; a time domain without the memory's speed copies is off in yaw by 15-56%,
// one without the A(inf) terms by 10-52% (both checked).
TEST(ShipScenarios, IntactRaoAtForwardSpeedEqualsTheFrequencyDomain) {
  expect_raos_equal({0.4, 0.483, 0.7}, 5.0, true, {"motion.station_keeping_period_s=30"});
}

// The same at 5 m/s in bow-quartering seas (heading 135 deg, from 45 deg off the port bow):
// the ship meets each wave at its encounter frequency w + K U / sqrt(2) (0.458, 0.590 and
// 0.877 rad/s here), which the exact-surface Froude-Krylov load takes from the wave seen in
// the advancing frame (IncidentWave::frame_speed) and the diffraction from strip theory
// solved at that frequency (ShipMotion, "Forward speed"); the frequency domain solves the
// same at omega_e. Every mode is excited: roll, heave, pitch and yaw are compared, with the
// tolerances above (pitch as heave) but yaw's, 5%: the two models integrate a moment arm x
// along the hull differently (the exact-surface load takes the section forces linear between
// the hull's 21 stations and integrates x F exactly, hydrostatics.hpp; strip theory applies
// the trapezoidal rule to x F), and in oblique seas that moves the Froude-Krylov yaw moment
// by 3.8-4.0% at these frequencies (measured at zero pose; in beam seas it is small). The
// yaw agrees to 2.1-3.2%. Measured: roll +0.6 to +0.9%, heave within 0.5%, pitch within
// 0.9%.
TEST(ShipScenarios, IntactRaoAtForwardSpeedInBowQuarteringSeasEqualsTheFrequencyDomain) {
  expect_raos_equal({0.4, 0.5, 0.7}, 5.0, true,
                    {"motion.station_keeping_period_s=30", "waves.heading_deg=135"}, true, 0.05);
}

// At 5 m/s the Munk moment's negative yaw stiffness U0^2 A22 (2.0e8 N m/rad here) is
// far above the scenario's 200 s yaw spring (3.4e7): a free yaw would diverge (it
// did: roll 21 deg at 261 s), so the run is refused before it starts, with the remedy.
TEST(ShipScenarios, FreeYawAtSpeedUnderASoftSpringIsRefused) {
  const auto sc = read_ship_scenario(kScenarios / "prr1-like-intact-rao.toml",
                                     {"motion.speed_m_s=5", "waves.height_m=0.02"});
  const auto setup = prepare_ship(sc);
  const auto wave = case_wave(setup.scenario, setup.hull.gravity, 0.5);
  try {
    ShipSimulation sim(setup, wave);
    ADD_FAILURE() << "a free yaw at 5 m/s under the 200 s spring was accepted";
  } catch (const UnstableYawError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Munk"), std::string::npos) << what;
    EXPECT_NE(what.find("station_keeping_period_s"), std::string::npos) << what;
  }
}

// scenarios/prr1-like-damaged-decay-quasistatic.toml as it stands (thesis Sec. 9.2.2): the
// lower compartments flooded to the outside level through the port damage, released from
// +1.8 deg. The reconstructed compartments were sized for the thesis's flooded draft
// (7.02 m) and heel (-3.2 deg), so those are not results; what is checked is that the
// time-domain run with flow through the opening settles about the static equilibrium
// that find_equilibrium gives (within 0.05 deg: the decay's mean from its extrema, with
// the water moving in and out through the opening each cycle) and rolls clearly slower
// than the intact ship (0.483 rad/s; the thesis: 0.403-0.432 rad/s), with the drop the
// restoring and inertia about the equilibrium predict (the set-up's estimate, within 3%).
// A model that lost the floodwater's weight, its free-surface effect or the flow would
// settle upright or at another heel, or roll near the intact frequency.
TEST(ShipScenarios, DamagedDecaySettlesAtTheFloodedEquilibriumAndRollsSlower) {
  const auto sc = read_ship_scenario(kScenarios / "prr1-like-damaged-decay-quasistatic.toml");
  const auto setup = prepare_ship(sc);
  ShipSimulation sim(setup, IncidentWave{});
  std::vector<double> t, roll;
  sim.run([&](const ShipMotionSample& s) {
    t.push_back(s.t);
    roll.push_back(s.x(Roll));
  });
  const auto d = analyse_roll_decay(t, roll);
  std::printf(
      "damaged decay: draft %.3f m, equilibrium heel %.3f deg, decay mean %.3f deg, "
      "natural frequency %.4f rad/s (estimate %.4f), damping ratio %.4f\n",
      setup.equilibrium.draft, setup.equilibrium.x(Roll) / kDeg, d.mean / kDeg, d.natural_frequency,
      setup.natural_roll_omega, d.damping_ratio);
  EXPECT_LT(setup.equilibrium.x(Roll), -2.0 * kDeg);  // toward the damage (port down)
  EXPECT_NEAR(d.mean, setup.equilibrium.x(Roll), 0.05 * kDeg);
  EXPECT_LT(d.natural_frequency, 0.9 * 0.483);
  EXPECT_NEAR(d.natural_frequency / setup.natural_roll_omega, 1.0, 0.03);
  EXPECT_NEAR(roll.front(), 1.8 * kDeg, 1e-12);
}
