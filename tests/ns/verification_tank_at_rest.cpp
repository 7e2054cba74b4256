// Tank at rest (issue 3, scenario tank-at-rest): a closed 2-D tank half full of water must
// stay at rest with hydrostatic pressure, and keep its water volume to round-off.
#include "ns/monitors.hpp"
#include "ns/solver.hpp"
#include "tests/ns/ns_test_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seaflood::ns {
namespace {

double max_speed(const FlowFields& fields) {
  double speed = 0.0;
  for (const auto& component : fields.velocity)
    speed = std::max(speed, component.lpNorm<Eigen::Infinity>());
  return speed;
}

// Depth 0.5 m in a 1 m x 1 m tank on 40 x 40 cells, interface on a cell face, and with the
// depth 0.4875 m the interface runs through the middle of a cell row (alpha = 0.5 there).
class TankAtRest : public ::testing::TestWithParam<double> {};

TEST_P(TankAtRest, StaysAtRestWithHydrostaticPressure) {
  const double depth = GetParam();
  NsCase tank = testing::still_tank_case(1.0, 1.0, depth, 40, 40);
  Solver solver(tank);
  const double volume0 = water_inventory(solver.grid(), solver.fields().alpha).volume;
  solver.advance_to(2.0);
  ASSERT_NEAR(solver.time(), 2.0, 1e-12);

  // Spurious velocity: the limit is 1e-3 m/s; the discrete hydrostatic balance is
  // exact, so what remains is solver round-off (expect ~1e-12 m/s).
  EXPECT_LT(max_speed(solver.fields()), 1e-3);
  EXPECT_LT(max_speed(solver.fields()), 1e-9);

  // Bottom pressure, extrapolated to z = 0 from the two lowest centres, relative to the
  // reference p = 0 at the top cell centre: rho_w g h + rho_a g (H - h - dz/2). The issue
  // asks for 0.5% of rho g h.
  const auto& grid = solver.grid();
  const double dz = grid.widths(2)[0];
  const double p1 = pressure_at(grid, solver.fields().pressure, {0.5, 0.5, 0.5 * dz});
  const double p2 = pressure_at(grid, solver.fields().pressure, {0.5, 0.5, 1.5 * dz});
  const double bottom = p1 + 0.5 * (p1 - p2);
  const double g = 9.81;
  const double rho_g_h = tank.fluids.water_density * g * depth;
  EXPECT_NEAR(bottom, rho_g_h, 0.005 * rho_g_h);
  const double expected = rho_g_h + tank.fluids.air_density * g * (1.0 - depth - 0.5 * dz);
  // The discrete column integrates rho_f g exactly; 1e-6 relative leaves room for the
  // half-cell interface row, where the linear extrapolation is exact too.
  EXPECT_NEAR(bottom, expected, 1e-6 * rho_g_h);

  // Water volume: the flux-form update changes it only through open faces (none here).
  const double volume = water_inventory(grid, solver.fields().alpha).volume;
  EXPECT_NEAR(volume, volume0, 1e-10 * volume0);
}

INSTANTIATE_TEST_SUITE_P(InterfaceOnFaceAndMidCell, TankAtRest, ::testing::Values(0.5, 0.4875));

}  // namespace
}  // namespace seaflood::ns

namespace seaflood::ns {
namespace {

// Open top at atmospheric pressure (p = 0 on the top faces): the same rest state, now
// with the absolute gauge pressure rho_w g h + rho_a g (H - h) at the bottom.
TEST(TankAtRestOpenTop, StaysAtRestWithAbsoluteHydrostaticPressure) {
  NsCase tank = testing::still_tank_case(1.0, 1.0, 0.5, 40, 40);
  tank.boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  Solver solver(tank);
  const double volume0 = water_inventory(solver.grid(), solver.fields().alpha).volume;
  solver.advance_to(2.0);
  EXPECT_LT(max_speed(solver.fields()), 1e-9);
  const auto& grid = solver.grid();
  const double dz = grid.widths(2)[0];
  const double p1 = pressure_at(grid, solver.fields().pressure, {0.5, 0.5, 0.5 * dz});
  const double p2 = pressure_at(grid, solver.fields().pressure, {0.5, 0.5, 1.5 * dz});
  const double bottom = p1 + 0.5 * (p1 - p2);
  const double expected = 1000.0 * 9.81 * 0.5 + 1.0 * 9.81 * 0.5;
  EXPECT_NEAR(bottom, expected, 1e-6 * expected);
  // No water leaves through the top (it never gets there).
  EXPECT_NEAR(water_inventory(grid, solver.fields().alpha).volume, volume0, 1e-10 * volume0);
}

}  // namespace
}  // namespace seaflood::ns

namespace seaflood::ns {
namespace {

// The same rest state in 3-D (12 x 8 x 12 cells, no-slip walls all round), with an
// obstacle block on the floor: the discrete balance does not depend on the dimension.
TEST(TankAtRest3D, StaysAtRestAroundAnObstacle) {
  NsCase tank{RectilinearGrid::uniform({0, 0, 0}, {1.0, 0.6, 1.0}, {12, 8, 12})};
  tank.boundaries.kind.fill(BoundaryKind::kNoSlipWall);
  tank.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.45 ? 1.0 : 0.0; };
  for (int i = 4; i < 7; ++i)
    for (int j = 2; j < 5; ++j) tank.grid.set_solid(i, j, 0);
  Solver solver(tank);
  const double volume0 = water_inventory(solver.grid(), solver.fields().alpha).volume;
  solver.advance_to(1.0);
  EXPECT_LT(max_speed(solver.fields()), 1e-9);
  EXPECT_NEAR(water_inventory(solver.grid(), solver.fields().alpha).volume, volume0,
              1e-10 * volume0);
}

}  // namespace
}  // namespace seaflood::ns

namespace seaflood::ns {
namespace {

// A run restored from a saved state mid-way continues to the same answer bit for bit.
TEST(SolverRestore, ContinuesToTheSameAnswerAsAnUnbrokenRun) {
  NsCase column = testing::zhou_dambreak_case(0.1);
  Solver unbroken(column);
  unbroken.advance_to(0.2);
  const FlowFields saved = unbroken.fields();
  const double saved_time = unbroken.time();
  const long saved_steps = unbroken.step_count();
  unbroken.advance_to(0.4);

  Solver restarted(column);
  restarted.restore(saved, saved_time, saved_steps);
  restarted.advance_to(0.4);
  EXPECT_EQ(restarted.step_count(), unbroken.step_count());
  EXPECT_EQ((restarted.fields().alpha - unbroken.fields().alpha).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(
      (restarted.fields().velocity[0] - unbroken.fields().velocity[0]).lpNorm<Eigen::Infinity>(),
      0.0);
  EXPECT_EQ((restarted.fields().pressure - unbroken.fields().pressure).lpNorm<Eigen::Infinity>(),
            0.0);
}

}  // namespace
}  // namespace seaflood::ns

namespace seaflood::ns {
namespace {

// advance_to in coupling steps (as the CFD floodwater model steps): a tank at rest, where
// only max_step bounds the step, takes exactly 0.05 / 0.01 = 5 steps per 0.05 s. The time's
// sum is not exact; before what is left within round-off of one step counted as one, four
// steps of 0.01 left 0.0100000000000002, which became two steps of 0.005 (six where five do,
// in some of the intervals: 11-12 steps per 0.1 s on the prr1-like CFD in waves).
TEST(TankAtRestSteps, CouplingIntervalsTakeWholeStepsDespiteRoundOff) {
  NsCase tank = testing::still_tank_case(1.0, 1.0, 0.5, 20, 20);
  tank.time_step.max_step = 0.01;
  Solver solver(tank);
  for (int k = 1; k <= 40; ++k) solver.advance_to(0.05 * k);
  EXPECT_EQ(solver.step_count(), 200);
  EXPECT_NEAR(solver.time(), 2.0, 1e-12);
}

}  // namespace
}  // namespace seaflood::ns
