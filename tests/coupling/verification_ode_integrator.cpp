// The CVODE integrator against exact solutions: exponential decay and a harmonic
// oscillator to 1e-8, error falling with the tolerance, exact output times over a long
// grid, restarts at non-smooth boundaries and at located switches, failures that name the
// CVODE flag; a supplied Jacobian against CVODE's difference quotients, alone and in
// ShipMotion (a beam-sea run, a quasi-static flooding run): the same solution to the
// solver's tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/ode_integrator.hpp"
#include "coupling/quasi_static_flooding.hpp"
#include "coupling/ship_motion.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;

namespace {

OdeRhs decay(double lambda) {
  return [lambda](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
    f = -lambda * y;
  };
}

OdeRhs oscillator(double omega) {
  return [omega](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
    f(0) = y(1);
    f(1) = -omega * omega * y(0);
  };
}

// Max error of the oscillator x(t) = cos(w t) over 0..20 s at the given tolerance.
double oscillator_error(OdeMethod method, double tol) {
  const double w = 2.0;
  OdeOptions o;
  o.method = method;
  o.rel_tol = tol;
  o.abs_tol = tol * 1e-2;
  CvodeIntegrator ode(oscillator(w), 0.0, Eigen::Vector2d(1.0, 0.0), o);
  double err = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.1 * k;
    const auto& y = ode.advance_to(t);
    err = std::max(err, std::abs(y(0) - std::cos(w * t)));
    err = std::max(err, std::abs(y(1) + w * std::sin(w * t)) / w);
  }
  return err;
}

}  // namespace

TEST(CvodeIntegrator, ExponentialDecayExact) {
  OdeOptions o;
  o.rel_tol = 1e-11;
  o.abs_tol = 1e-14;
  const Eigen::Vector3d y0(1.0, -2.0, 0.5);
  CvodeIntegrator ode(decay(0.7), 0.0, y0, o);
  double err = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.05 * k;
    const auto& y = ode.advance_to(t);
    err = std::max(err, (y - y0 * std::exp(-0.7 * t)).cwiseAbs().maxCoeff());
  }
  std::printf("exponential decay, rtol 1e-11: max error %.2e\n", err);
  EXPECT_LT(err, 1e-8);
}

TEST(CvodeIntegrator, HarmonicOscillatorExactAndConverging) {
  for (auto method : {OdeMethod::Bdf, OdeMethod::Adams}) {
    const double e6 = oscillator_error(method, 1e-6);
    const double e8 = oscillator_error(method, 1e-8);
    const double e11 = oscillator_error(method, 1e-11);
    std::printf("oscillator %s: error %.2e (tol 1e-6), %.2e (1e-8), %.2e (1e-11)\n",
                method == OdeMethod::Bdf ? "BDF" : "Adams", e6, e8, e11);
    EXPECT_LT(e11, 1e-8);
    EXPECT_LT(e8, 0.2 * e6);
    EXPECT_LT(e11, 0.2 * e8);
  }
}

TEST(CvodeIntegrator, OutputTimesExactOnLongGrid) {
  // 1e5 outputs at t_k = k dt (computed as a product, never accumulated): the returned
  // time is exactly the requested one whatever the internal steps (max step 0.3 s is
  // much longer than dt).
  OdeOptions o;
  o.rel_tol = 1e-10;
  o.abs_tol = 1e-12;
  o.max_step = 0.3;
  CvodeIntegrator ode(oscillator(1.0), 0.0, Eigen::Vector2d(1.0, 0.0), o);
  const double dt = 0.01;
  int exact = 0;
  for (int k = 1; k <= 100000; ++k) {
    const double t = k * dt;
    ode.advance_to(t);
    exact += ode.time() == t ? 1 : 0;
  }
  EXPECT_EQ(exact, 100000);
  EXPECT_LT(ode.steps(), 100000);  // far fewer internal steps than outputs
  EXPECT_NEAR(ode.state()(0), std::cos(1000.0), 1e-5);
}

TEST(CvodeIntegrator, RestartAtNonSmoothBoundaries) {
  // y' = u(t), u piecewise constant on steps of 0.25 s (a coupling load held per step):
  // stopping exactly at each boundary and restarting gives the exact piecewise-linear y.
  double u = 0.0;
  auto rhs = [&u](double, Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd> f) {
    f(0) = u;
  };
  OdeOptions o;
  o.rel_tol = 1e-10;
  o.abs_tol = 1e-12;
  CvodeIntegrator ode(rhs, 0.0, Eigen::VectorXd::Zero(1), o);
  double exact = 0.0;
  for (int n = 0; n < 40; ++n) {
    u = (n % 2 == 0) ? 1.0 : -3.0 + 0.1 * n;
    const double t1 = 0.25 * (n + 1);
    ode.advance_to_boundary(t1);
    exact += 0.25 * u;
    EXPECT_EQ(ode.time(), t1);
    ode.restart();
  }
  EXPECT_NEAR(ode.state()(0), exact, 1e-9);
  // A restart with a changed state (an impulse) is honoured.
  Eigen::VectorXd y = ode.state();
  y(0) += 2.0;
  ode.restart(y);
  u = 0.0;
  EXPECT_NEAR(ode.advance_to(11.0)(0), exact + 2.0, 1e-9);
}

// A tank filling at 1 m^3/s that stops when it holds 1 m^3, decaying radiation-like states
// beside it (so the error test has more than the tank to weigh), integrated to t = 3 s in
// one call. With the stop as a mode switched at the event y = 1 (OdeOptions::switches) the
// integrator restarts there once and the tank holds 1 to 1e-9 (CVODE places the root to
// ~1e-13 s; the solution is linear, so BDF is exact on it). Chosen from the trial state
// instead (rate 1 below y = 1, 0 above), BDF's history keeps the old rate and the tank goes
// over: printed, not tested (it is what the switches are for).
TEST(CvodeIntegrator, SwitchRestartsWhereTheRateStops) {
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(4);
  y0.tail(3) << 1.0, 1.0, 1.0;
  bool full = false;
  auto rhs = [&full](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
    f(0) = full ? 0.0 : 1.0;
    f.tail(3) = -Eigen::Vector3d(0.5, 2.0, 8.0).cwiseProduct(y.tail(3));
  };
  OdeOptions o;
  o.switch_count = 1;
  o.switches = [&full](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = full ? 1.0 : y(0) - 1.0;
  };
  int events = 0;
  o.on_switch = [&](double t, const Eigen::VectorXd& y, const std::vector<int>& crossed) {
    ++events;
    EXPECT_EQ(crossed.at(0), 1);
    EXPECT_NEAR(t, 1.0, 1e-9);
    EXPECT_NEAR(y(0), 1.0, 1e-9);
    full = true;
  };
  CvodeIntegrator ode(rhs, 0.0, y0, o);
  const Eigen::VectorXd y = ode.advance_to(3.0);
  EXPECT_EQ(events, 1);
  EXPECT_EQ(ode.switch_restarts(), 1);
  EXPECT_NEAR(y(0), 1.0, 1e-9);
  EXPECT_NEAR(y(3), std::exp(-24.0), 1e-6);  // the other states go on across the restart
  EXPECT_GT(ode.steps(), 10);                // counted through the restart

  OdeOptions plain;
  CvodeIntegrator naive(
      [](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
        f(0) = y(0) < 1.0 ? 1.0 : 0.0;
        f.tail(3) = -Eigen::Vector3d(0.5, 2.0, 8.0).cwiseProduct(y.tail(3));
      },
      0.0, y0, plain);
  std::printf("[ measured ] tank at t = 3 s: %.12f with the switch, %.12f without\n", y(0),
              naive.advance_to(3.0)(0));
}

TEST(CvodeIntegrator, NonFiniteRightHandSideNamesFunctionAndFlag) {
  auto rhs = [](double t, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
    f = -y;
    if (t > 1.0) f(0) = std::nan("");
  };
  CvodeIntegrator ode(rhs, 0.0, Eigen::Vector2d(1.0, 1.0));
  ode.advance_to(0.5);
  try {
    ode.advance_to(5.0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    std::printf("NaN rhs: %s\n", what.c_str());
    EXPECT_NE(what.find("CVode failed"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_RHSFUNC_FAIL"), std::string::npos) << what;
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  }
}

TEST(CvodeIntegrator, RhsExceptionIsRethrownAndBadArgumentsRejected) {
  auto rhs = [](double t, Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd> f) {
    if (t > 0.2) throw std::domain_error("floodwater solver diverged");
    f.setZero();
  };
  CvodeIntegrator ode(rhs, 0.0, Eigen::VectorXd::Ones(3));
  EXPECT_THROW(ode.advance_to(1.0), std::domain_error);
  CvodeIntegrator ok(decay(1.0), 0.0, Eigen::VectorXd::Ones(2));
  ok.advance_to(1.0);
  EXPECT_THROW(ok.advance_to(0.5), std::invalid_argument);
  OdeOptions bad;
  bad.rel_tol = -1.0;
  try {
    CvodeIntegrator neg(decay(1.0), 0.0, Eigen::VectorXd::Ones(2), bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CVodeSStolerances failed: CV_ILL_INPUT"),
              std::string::npos)
        << e.what();
  }
}

// A stiff linear system y' = A y (eigenvalues -1, -10, -1e4 with coupling): with its exact
// Jacobian supplied, BDF gives the exact solution as with difference quotients, spends no
// right-hand sides on the Jacobian, and an exception thrown by the Jacobian reaches the caller.
TEST(CvodeIntegrator, SuppliedJacobianSameSolutionNoDifferenceQuotients) {
  Eigen::Matrix3d v;
  v << 1.0, 0.5, 0.0, 0.0, 1.0, 0.3, 0.2, 0.0, 1.0;
  const Eigen::Matrix3d a = v * Eigen::Vector3d(-1.0, -10.0, -1e4).asDiagonal() * v.inverse();
  auto rhs = [a](double, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> f) {
    f = a * y;
  };
  auto jac = [a](double, Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<const Eigen::VectorXd>,
                 Eigen::Ref<const Eigen::VectorXd> inc, Eigen::Ref<Eigen::MatrixXd> j) {
    EXPECT_TRUE((inc.array() > 0.0).all());
    j = a;
  };
  OdeOptions o;
  o.rel_tol = 1e-9;
  o.abs_tol = 1e-12;
  const Eigen::Vector3d y0(1.0, -1.0, 2.0);
  CvodeIntegrator dq(rhs, 0.0, y0, o);
  CvodeIntegrator exact(rhs, 0.0, y0, o, jac);
  double err = 0.0, diff = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d ye =
        v * (Eigen::Vector3d(-1.0, -10.0, -1e4) * t).array().exp().matrix().asDiagonal() *
        v.inverse() * y0;
    const auto& y1 = dq.advance_to(t);
    const auto& y2 = exact.advance_to(t);
    err = std::max(err, (y2 - ye).cwiseAbs().maxCoeff());
    diff = std::max(diff, (y2 - y1).cwiseAbs().maxCoeff());
  }
  std::printf(
      "stiff linear: error %.2e with the Jacobian, %.2e from difference quotients; "
      "%ld / %ld Jacobians, %ld / %ld difference rhs\n",
      err, diff, exact.jacobian_evaluations(), dq.jacobian_evaluations(),
      exact.jacobian_rhs_evaluations(), dq.jacobian_rhs_evaluations());
  EXPECT_LT(err, 1e-7);
  EXPECT_LT(diff, 1e-7);
  EXPECT_GT(exact.jacobian_evaluations(), 0);
  EXPECT_EQ(exact.jacobian_rhs_evaluations(), 0);
  EXPECT_GT(dq.jacobian_rhs_evaluations(), 0);

  auto bad = [](double t, Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<const Eigen::VectorXd>,
                Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<Eigen::MatrixXd> j) {
    if (t > 0.05) throw std::domain_error("no Jacobian here");
    j.setIdentity();
    j *= -1.0;
  };
  CvodeIntegrator failing(rhs, 0.0, y0, o, bad);
  EXPECT_THROW(failing.advance_to(5.0), std::domain_error);
}

namespace {

// ShipMotion's options for a prepared case, as ShipSimulation sets them (ship_run.cpp).
ShipMotionOptions options_of(const ShipSetup& setup, const seaflood::seakeeping::IncidentWave& wave,
                             bool analytic) {
  const auto& sc = setup.scenario;
  ShipMotionOptions o;
  o.condition_draft = setup.equilibrium.draft;
  o.condition_heel = setup.equilibrium.x(seaflood::seakeeping::Roll);
  o.radiation_memory = sc.radiation_memory;
  if (sc.radiation_memory) o.radiation_model = setup.memory;
  o.diffraction = sc.diffraction;
  o.free = sc.free;
  o.wave_ramp_time = sc.waves.ramp;
  o.station_keeping_period = sc.station_keeping_period;
  o.station_keeping_damping = sc.station_keeping_damping;
  o.ode.rel_tol = sc.rel_tol;
  if (sc.viscous_roll == "ikeda") {
    o.viscous.kind = ViscousRollDampingOptions::Kind::ikeda;
    o.viscous.omega =
        wave.components.empty() ? setup.natural_roll_omega : wave.components.front().omega;
    o.viscous.amplitude_rad = sc.ikeda_amplitude_deg * std::numbers::pi / 180.0;
    o.viscous.ikeda.draft = setup.equilibrium.draft;
  }
  o.analytic_jacobian = analytic;
  return o;
}

struct Trajectory {
  std::vector<Vector5d> x;
  std::vector<std::vector<double>> floodwater;
  ShipMotionResult stats;
  double wall = 0.0;
};

// The case run with the analytic or the difference-quotient Jacobian; the quasi-static
// floodwater model when the case has compartments.
Trajectory run_case(const ShipSetup& setup, const seaflood::seakeeping::IncidentWave& wave,
                    bool analytic, double rel_tol = 0.0) {
  std::unique_ptr<FloodwaterModel> water;
  if (setup.scenario.floodwater == "quasi_static") {
    QuasiStaticOptions q;
    q.rho = setup.hull.water_density;
    q.gravity = setup.hull.gravity;
    q.design_draft = setup.hull.draft;
    q.wave = wave;
    q.wave_ramp_time = setup.scenario.waves.ramp;
    water = std::make_unique<QuasiStaticFloodwater>(
        *setup.compartments, flooded_volumes(setup.hull, setup.flood, setup.equilibrium.x), q);
  } else {
    water = std::make_unique<NoFloodwater>();
  }
  ShipMotionOptions o = options_of(setup, wave, analytic);
  if (rel_tol > 0.0) {
    o.ode.rel_tol = rel_tol;
    o.ode.abs_tol = 1e-3 * rel_tol;
  }
  ShipMotion sm(setup.hull, setup.database, wave, *water, o);
  ShipMotionInitial init;
  init.x = setup.equilibrium.x;
  Trajectory tr;
  const auto t0 = std::chrono::steady_clock::now();
  tr.stats = sm.run(init, setup.scenario.end_time, setup.scenario.output_every,
                    [&](const ShipMotionSample& s) {
                      tr.x.push_back(s.x);
                      tr.floodwater.push_back(s.floodwater);
                    });
  tr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return tr;
}

// Largest difference of each DOF's displacement (and of each floodwater output) between
// two runs, relative to that quantity's range over the run (its largest deviation from
// the start); quantities that do not move (frozen DOFs, a dry compartment) are skipped.
double relative_difference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.x.size(), b.x.size());
  const std::size_t n = std::min(a.x.size(), b.x.size());
  double worst = 0.0;
  for (int j = 0; j < kDofs; ++j) {
    double range = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      range = std::max(range, std::abs(a.x[k](j) - a.x[0](j)));
      diff = std::max(diff, std::abs(a.x[k](j) - b.x[k](j)));
    }
    if (range > 1e-9) worst = std::max(worst, diff / range);
  }
  const std::size_t m = a.floodwater.empty() ? 0 : a.floodwater[0].size();
  for (std::size_t i = 0; i < m; ++i) {
    double range = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double va = a.floodwater[k][i], vb = b.floodwater[k][i];
      if (std::isnan(va) || std::isnan(vb)) continue;  // e.g. the centroid of a dry one
      range = std::max(range, std::abs(va - a.floodwater[0][i]));
      diff = std::max(diff, std::abs(va - vb));
    }
    if (range > 1e-9) worst = std::max(worst, diff / range);
  }
  return worst;
}

void print_pair(const char* name, const Trajectory& analytic, const Trajectory& dq, double rel) {
  std::printf(
      "%s: analytic Jacobian %ld steps, %ld rhs, %ld Jacobians, %.2f s; difference "
      "quotients %ld steps, %ld rhs, %ld Jacobians, %.2f s; largest difference %.2e of the "
      "range\n",
      name, analytic.stats.steps, analytic.stats.rhs_evaluations,
      analytic.stats.jacobian_evaluations, analytic.wall, dq.stats.steps, dq.stats.rhs_evaluations,
      dq.stats.jacobian_evaluations, dq.wall, rel);
}

}  // namespace

// The intact prr1-like in regular beam waves (scenarios/prr1-like-intact-rao.toml: H = 1.2
// m at 0.5 rad/s, all five DOFs, station keeping, Ikeda roll damping, memory) over 60 s,
// with a lighter database (25 frequencies, 20 panels; the same for every run). The
// analytic Jacobian (and the block solve of the Newton matrix it allows) changes only the
// Newton iterations, so the two solutions differ by the solver's error control, and the
// difference falls with the tolerance: largest difference over the run relative to each
// motion's range, measured 2.4e-4 at the case's rel_tol 1e-7 (abs_tol 1e-9; there each
// solution lies ~1e-4 from the converged one, mostly in the slow, softly moored sway),
// 4.0e-6 at rel_tol 1e-9 (abs_tol 1e-12) and 3.7e-7 at 1e-10 (80 s). Asserted: 1e-3 and
// 2e-5. A
// wrong Jacobian entry of order one changes the steps and the solution far more, or fails
// the Newton iteration.
TEST(ShipMotionJacobian, BeamSeaSameAsDifferenceQuotients) {
  auto sc =
      read_ship_scenario(fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-intact-rao.toml");
  sc.omegas.clear();
  for (int i = 1; i <= 25; ++i) sc.omegas.push_back(0.1 * i);
  sc.panels = 20;
  sc.end_time = 60.0;
  sc.waves.ramp = 20.0;
  // new T(prvalue) builds in place: ShipSetup::flood may point into the setup.
  const std::unique_ptr<ShipSetup> setup(new ShipSetup(prepare_ship(sc)));
  const auto wave = case_wave(setup->scenario, setup->hull.gravity, 0.5);
  const Trajectory analytic = run_case(*setup, wave, true);
  const Trajectory dq = run_case(*setup, wave, false);
  const double loose = relative_difference(analytic, dq);
  print_pair("beam sea, rel_tol 1e-7", analytic, dq, loose);
  const Trajectory analytic_tight = run_case(*setup, wave, true, 1e-9);
  const Trajectory dq_tight = run_case(*setup, wave, false, 1e-9);
  const double tight = relative_difference(analytic_tight, dq_tight);
  print_pair("beam sea, rel_tol 1e-9", analytic_tight, dq_tight, tight);
  EXPECT_LT(tight, 2e-5);
  EXPECT_LT(loose, 1e-3);
  EXPECT_LT(analytic.stats.steps, 1.1 * static_cast<double>(dq.stats.steps));
}

// The box barge (scenarios/box-barge-flooding-quasistatic.toml, light database as in
// verification_quasi_static_flooding.cpp), dry at t = 0 with the bottom damage into DB2,
// free in heave, roll and pitch, over 40 s: the stiff flow through the damage, the
// compartment volumes and opening integrals as ODE states, the floodwater's pose-dependent
// mass matrix, frozen DOFs. Same bound as above; measured ~1e-7.
TEST(ShipMotionJacobian, QuasiStaticFloodingSameAsDifferenceQuotients) {
  auto sc = read_ship_scenario(fs::path(SEAFLOOD_SOURCE_DIR) /
                               "scenarios/box-barge-flooding-quasistatic.toml");
  sc.omegas.clear();
  for (int i = 1; i <= 20; ++i) sc.omegas.push_back(0.75 * i);
  sc.panels = 12;
  sc.end_time = 40.0;
  sc.output_every = 0.5;
  for (int j = 0; j < kDofs; ++j) sc.free[static_cast<std::size_t>(j)] = false;
  sc.free[seaflood::seakeeping::Heave] = true;
  sc.free[seaflood::seakeeping::Roll] = true;
  sc.free[seaflood::seakeeping::Pitch] = true;
  const std::unique_ptr<ShipSetup> setup(new ShipSetup(prepare_ship(sc)));
  const seaflood::seakeeping::IncidentWave calm;
  const Trajectory analytic = run_case(*setup, calm, true);
  const Trajectory dq = run_case(*setup, calm, false);
  const double rel = relative_difference(analytic, dq);
  print_pair("quasi-static flooding", analytic, dq, rel);
  EXPECT_LT(rel, 1e-5);
}
