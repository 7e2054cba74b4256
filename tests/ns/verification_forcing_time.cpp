// When in a step the frame's motion is felt (ns::ForcingTime): the Liu-Lin tank forced as in
// the non-resonant case, the order of the time error of its free-surface response.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ns/monitors.hpp"
#include "ns/solver.hpp"
#include "tests/ns/sloshing_reference.hpp"

namespace seaflood::ns {
namespace {

// The elevation at 2 cm from the left wall every 0.04 s over `end` s, fixed steps of dt.
std::vector<double> forced_elevation(double dt, ForcingTime forcing, double end) {
  test::SloshingTank tank;
  tank.omega = 0.583 * test::natural_frequency(1, tank);
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {0.57, 1.0, 0.30}, {57, 1, 30})};
  c.time_step.fixed_step = dt;
  c.time_step.max_step = dt;
  c.forcing_time = forcing;
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.15 ? 1.0 : 0.0; };
  c.frame_motion = horizontal_oscillation(-tank.amplitude, tank.omega, {0, 0, -tank.gravity});
  Solver solver(c);
  std::vector<double> eta;
  for (int n = 1; 0.04 * n < end + 1e-9; ++n) {
    solver.advance_to(0.04 * n);
    eta.push_back(water_height(solver.grid(), solver.fields().alpha, 0.025, 0.5) - 0.15);
  }
  return eta;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n) worst = std::max(worst, std::abs(a[n] - b[n]));
  return worst;
}

// The non-resonant Liu-Lin case (w = 0.583 w1, a = 5 mm, from rest) on 1 cm cells for 2 s,
// the elevation 2.5 cm from the left wall against the same run in steps of 1 ms (the same
// grid, so the grid's error drops out and what is left is the time step's). Felt at the
// step's start the forcing lags by a step: the error is first order, measured 8.2% of the
// response's amplitude at dt = 0.02 s and 4.0% at 0.01 (order 1.05); felt at the end, as
// the kick-drift leapfrog that the step is takes it (ns_case.hpp), 2.8% and 2.3%, and at
// the middle 4.3% and 2.4%. What is left at the end is not the forcing's: it hardly falls
// with the step (CICSAM's face values depend on the cell Courant number, so the surface's
// sharpening does too). Limits: the start's order within 0.75-1.35 (first order, as a lag
// of one step gives), and the end's error at dt = 0.02 s under half the start's. A forcing
// taken at the wrong instant, or the start's lag not removed, fails one or the other.
TEST(ForcingTime, FeltAtTheStepsEndTheForcedSloshingLosesTheStartsLag) {
  const double end = 2.0;
  const auto fine = forced_elevation(1e-3, ForcingTime::kStepEnd, end);
  double amplitude = 0.0;
  for (double e : fine) amplitude = std::max(amplitude, std::abs(e));
  ASSERT_GT(amplitude, 3e-3);  // a response worth comparing (3.7 mm)
  double coarse[3] = {0, 0, 0}, order[3] = {0, 0, 0};
  const ForcingTime forcings[3] = {ForcingTime::kStepStart, ForcingTime::kStepMiddle,
                                   ForcingTime::kStepEnd};
  const char* names[3] = {"start", "middle", "end"};
  for (int f = 0; f < 3; ++f) {
    coarse[f] = largest_difference(forced_elevation(0.02, forcings[f], end), fine);
    const double finer = largest_difference(forced_elevation(0.01, forcings[f], end), fine);
    order[f] = std::log2(coarse[f] / finer);
    std::printf(
        "forcing at the step's %s: error %.2f%% of the amplitude at dt = 0.02 s, %.2f%% at "
        "0.01 s (order %.2f)\n",
        names[f], 100.0 * coarse[f] / amplitude, 100.0 * finer / amplitude, order[f]);
  }
  EXPECT_GT(order[0], 0.75);
  EXPECT_LT(order[0], 1.35);
  EXPECT_LT(coarse[2], 0.5 * coarse[0]);
}

}  // namespace
}  // namespace seaflood::ns
