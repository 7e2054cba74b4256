// Time-step selection: the cell Courant limit of thesis Eq. (5.15), its bounds, the
// viscous limit, the rejection of a non-positive Courant limit, and the air's own limit.
#include "ns/face_topology.hpp"
#include "ns/time_step.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace seaflood::ns {
namespace {

TEST(TimeStep, CourantLimitOfEq515) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 1, 10});
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  const FaceTopology faces(grid, open);
  std::array<Eigen::VectorXd, 3> velocity{Eigen::VectorXd::Constant(grid.face_count(0), 2.0),
                                          Eigen::VectorXd::Zero(grid.face_count(1)),
                                          Eigen::VectorXd::Constant(grid.face_count(2), -1.0)};
  // Each cell: outflow (2 + 1) m/s * 0.1 m * 1 m over 0.01 m^3 = 30 1/s.
  EXPECT_NEAR(max_courant_rate(grid, faces, velocity), 30.0, 1e-12);
  TimeStepControl control;
  control.courant_limit = 0.3;
  EXPECT_NEAR(choose_time_step(grid, faces, velocity, FluidProperties{}, control), 0.01, 1e-15);
  control.max_step = 0.004;
  EXPECT_NEAR(choose_time_step(grid, faces, velocity, FluidProperties{}, control), 0.004, 1e-15);
  control.min_step = 0.004;
  control.courant_limit = 0.03;  // needs 0.001 s < min_step: a blow-up
  EXPECT_THROW(choose_time_step(grid, faces, velocity, FluidProperties{}, control),
               std::runtime_error);
  control.courant_limit = 0.0;
  EXPECT_THROW(choose_time_step(grid, faces, velocity, FluidProperties{}, control),
               std::invalid_argument);
}

// Through a partly open face the velocity is the open part's: the limit counts that
// velocity over the face's whole area, as the momentum advection needs, not its smaller
// flux; the cells' flux sums take the flux, so a cell fed through it and through a whole
// face is not counted twice.
TEST(TimeStep, APartlyOpenFaceCountsItsVelocityOverTheWholeFace) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {2, 1, 2});
  grid.set_open_fraction(0, 1, 0, 1, 0.1);  // between cells (0, 0, 1) and (1, 0, 1)
  const FaceTopology faces(grid, DomainBoundaries{});
  std::array<Eigen::VectorXd, 3> velocity{Eigen::VectorXd::Zero(grid.face_count(0)),
                                          Eigen::VectorXd::Zero(grid.face_count(1)),
                                          Eigen::VectorXd::Zero(grid.face_count(2))};
  velocity[0][grid.face_index(0, 1, 0, 1)] = 3.0;  // into (1, 0, 1) through the open tenth
  // 3 m/s over the 0.5 m cell: 6 1/s, not the 0.6 of the open tenth's flux.
  EXPECT_NEAR(max_courant_rate(grid, faces, velocity), 6.0, 1e-12);
  // (1, 0, 1) also fed from below at 1 m/s: its inflow is 0.15 + 0.5 m^3/s, under the
  // partly open face's 3 m/s x 0.5 m^2 = 1.5, so still 6 1/s (counted whole into the sum,
  // 2 m^3/s: 8 1/s).
  velocity[2][grid.face_index(2, 1, 0, 1)] = 1.0;
  EXPECT_NEAR(max_courant_rate(grid, faces, velocity), 6.0, 1e-12);
}

TEST(TimeStep, ViscousLimitUsesTheLargestKinematicViscosity) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {100, 1, 100});
  // Air: nu = 1.8e-5 m^2/s; h = 0.01 m, two resolved axes: dt = h^2 / (4 nu).
  EXPECT_NEAR(viscous_step_limit(grid, FluidProperties{}), 1e-4 / (4 * 1.8e-5), 1e-12);
}

// A column of water 0.3 m deep under air, open at the top and on its right side: the cells
// deep in air are those two or more rows above the interface's cells, away from the open
// sides and from a wisp of 2% of water.
TEST(TimeStep, DeepAirCellsAreThoseWhoseNeighboursHoldNoWater) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 1, 10});
  DomainBoundaries sides;  // walls, then:
  sides[Side::kZMax] = BoundaryKind::kAtmosphere;
  sides.set_hydrostatic(Side::kXMax, 0.3);
  const FaceTopology faces(grid, sides);
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(grid.cell_count());
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 10; ++i) alpha[grid.cell_index(i, 0, k)] = 1.0;
  alpha[grid.cell_index(4, 0, 3)] = 0.02;   // a wisp of water above the surface,
  alpha[grid.cell_index(7, 0, 6)] = 0.005;  // and one of less than 1%, which counts as air
  const auto deep = deep_air_cells(grid, faces, alpha);
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 10; ++i) {
      const bool next_to_water = k <= 3 || (k == 4 && i == 4);
      const bool open_face = i == 9 || k == 9;
      EXPECT_EQ(deep[grid.cell_index(i, 0, k)], !next_to_water && !open_face ? 1 : 0)
          << "cell " << i << ", " << k;
    }
}

// Air at 2 m/s over still water: with the air's limit on, the deep-air cells take it and
// the rest the ordinary one; without it (or without flags) every cell takes the ordinary one.
TEST(TimeStep, TheAirLimitAppliesToTheDeepAirCellsOnly) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 1, 10});
  DomainBoundaries sides;
  sides[Side::kXMin] = sides[Side::kXMax] = BoundaryKind::kAtmosphere;
  const FaceTopology faces(grid, sides);
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(grid.cell_count());
  for (int i = 0; i < 10; ++i) alpha[grid.cell_index(i, 0, 0)] = 1.0;
  std::array<Eigen::VectorXd, 3> velocity{Eigen::VectorXd::Zero(grid.face_count(0)),
                                          Eigen::VectorXd::Zero(grid.face_count(1)),
                                          Eigen::VectorXd::Zero(grid.face_count(2))};
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i <= 10; ++i)
      velocity[0][grid.face_index(0, i, 0, k)] = k >= 3 ? 2.0 : k >= 1 ? 1.0 : 0.5;
  const auto deep = deep_air_cells(grid, faces, alpha);
  const CourantRates rates = courant_rates(grid, faces, velocity, deep);
  EXPECT_NEAR(rates.deep_air, 20.0, 1e-12);  // 2 m/s over 0.1 m
  EXPECT_NEAR(rates.other, 20.0, 1e-12);     // the cells beside the open sides
  // Rows 2 and up of the inner columns are deep air; the columns at the open sides are
  // not, so slow their air to 1 m/s to see the split.
  for (int k = 3; k < 10; ++k)
    for (int i : {0, 1, 9, 10}) velocity[0][grid.face_index(0, i, 0, k)] = 1.0;
  const CourantRates split = courant_rates(grid, faces, velocity, deep);
  EXPECT_NEAR(split.deep_air, 20.0, 1e-12);
  EXPECT_NEAR(split.other, 10.0, 1e-12);
  TimeStepControl control;
  control.courant_limit = 0.5;
  control.max_step = 1.0;
  EXPECT_NEAR(choose_time_step(grid, faces, velocity, FluidProperties{}, control, &deep), 0.025,
              1e-15);  // 0.5 / 20: the air limit is off
  control.air_courant_limit = 0.9;
  EXPECT_NEAR(choose_time_step(grid, faces, velocity, FluidProperties{}, control, &deep), 0.045,
              1e-15);  // min(0.5 / 10, 0.9 / 20)
  EXPECT_NEAR(choose_time_step(grid, faces, velocity, FluidProperties{}, control), 0.025, 1e-15);
  control.air_courant_limit = 1.5;
  EXPECT_THROW(choose_time_step(grid, faces, velocity, FluidProperties{}, control, &deep),
               std::invalid_argument);
}

}  // namespace
}  // namespace seaflood::ns
