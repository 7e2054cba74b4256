// Inflow through open sides at total pressure (ns/boundary_conditions.hpp, OpenInflow): a
// channel open at both ends to the same still water, started with a uniform flow. With
// static pressure at both ends that flow is an exact steady state and never decays; at total
// pressure the inflow loses its dynamic pressure and the flow decays as Bernoulli says.
#include "ns/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace seaflood::ns {
namespace {

constexpr double kLength = 2.0;  // m
constexpr double kSpeed = 1.0;   // m/s at t = 0

// 2-D channel 2 m x 0.5 m full of water, free-slip floor and roof, both ends hydrostatic to
// the roof (the same column either side), 20 x 5 cells, uniform flow u0 in +x.
std::unique_ptr<Solver> started_channel(OpenInflow inflow) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {kLength, 1.0, 0.5}, {20, 1, 5})};
  c.initial_water = [](const Eigen::Vector3d&) { return 1.0; };
  c.boundaries[Side::kZMin] = BoundaryKind::kFreeSlipWall;
  c.boundaries[Side::kZMax] = BoundaryKind::kFreeSlipWall;
  c.boundaries.set_hydrostatic(Side::kXMin, 0.5);
  c.boundaries.set_hydrostatic(Side::kXMax, 0.5);
  c.boundaries.inflow = inflow;
  c.time_step.max_step = 0.005;
  auto solver = std::make_unique<Solver>(c);
  solver->fields().velocity[0].setConstant(kSpeed);
  return solver;
}

double mean_speed(const Solver& solver) { return solver.fields().velocity[0].mean(); }

// Static pressure at both ends: the uniform flow is steady (no loss, no pressure difference),
// so it keeps its speed to round-off: the free through-flow that grew 9 m/s currents in the
// sea box of the damaged prr1-like (docs/validation/cfd-coupling.md).
TEST(OpenInflow, AtStaticPressureAThroughFlowNeverDecays) {
  auto solver = started_channel(OpenInflow::kStatic);
  solver->advance_to(4.0);
  EXPECT_NEAR(mean_speed(*solver), kSpeed, 1e-9);
}

// Total pressure: the entering water's pressure is p_h - rho u^2 / 2, the leaving water's
// p_h, so rho L du/dt = -rho u^2 / 2 and u(t) = u0 / (1 + u0 t / (2 L)): 0.5 m/s at 4 s. The
// solver lags the dynamic pressure by a step: forward Euler on this ODE, whose error is of
// order dt u0 / (4 L) = 0.06% here (measured 0.02%, 0.03%, 0.04% at 1, 2, 4 s); 0.2%
// tolerance. Without the deduction the speed stays 1 m/s: 100% off at 4 s.
TEST(OpenInflow, AtTotalPressureAThroughFlowDecaysAsBernoulliSays) {
  auto solver = started_channel(OpenInflow::kTotalPressure);
  for (double t : {1.0, 2.0, 4.0}) {
    solver->advance_to(t);
    const double exact = kSpeed / (1.0 + kSpeed * t / (2.0 * kLength));
    EXPECT_NEAR(mean_speed(*solver), exact, 0.002 * exact) << "t = " << t << " s";
    // The flow stays uniform along the channel (continuity).
    const Eigen::VectorXd& u = solver->fields().velocity[0];
    EXPECT_LT(u.maxCoeff() - u.minCoeff(), 1e-9 * exact) << "t = " << t << " s";
  }
}

// Reversed, the flow makes the other end the inlet: by mirror symmetry the decay is the same,
// so the condition tells inflow from outflow on either side.
TEST(OpenInflow, TheDecayIsTheSameEitherWay) {
  auto forward = started_channel(OpenInflow::kTotalPressure);
  auto backward = started_channel(OpenInflow::kTotalPressure);
  backward->fields().velocity[0].setConstant(-kSpeed);
  forward->advance_to(2.0);
  backward->advance_to(2.0);
  EXPECT_NEAR(mean_speed(*backward), -mean_speed(*forward), 1e-9);
}

}  // namespace
}  // namespace seaflood::ns
