// Plates (blocked faces, zero-thickness walls): a plate behaves as a no-slip wall on both
// sides, carries the pressure difference across it, and lets nothing through.
#include <gtest/gtest.h>

#include "ns/monitors.hpp"
#include "ns/solver.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace seaflood::ns {
namespace {

constexpr double kG = 9.81;

// 2-D tank [0, width] x [0, 1] with an open (atmospheric) top and a full-height plate on the
// x-face at x = plate_x; the water stands at left_depth left of the plate and right_depth
// right of it.
NsCase divided_tank(double width, double plate_x, double left_depth, double right_depth, int nx,
                    int nz) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {width, 1.0, 1.0}, {nx, 1, nz})};
  const int plate_i = static_cast<int>(std::lround(plate_x / width * nx));
  for (int k = 0; k < nz; ++k) c.grid.set_blocked_face(0, plate_i, 0, k);
  c.boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  c.initial_water = [=](const Eigen::Vector3d& p) {
    return p.z() < (p.x() < plate_x ? left_depth : right_depth) ? 1.0 : 0.0;
  };
  c.time_step.courant_limit = 0.25;
  c.time_step.max_step = 2e-3;
  return c;
}

double max_speed(const FlowFields& fields) {
  double speed = 0.0;
  for (const auto& component : fields.velocity)
    if (component.size() > 0) speed = std::max(speed, component.cwiseAbs().maxCoeff());
  return speed;
}

// Two pools at different levels either side of a full-height plate stay at rest: the
// plate passes no water, the pressure either side is the pool's own hydrostatic one, and
// the plate's load is the difference of the two hydrostatic forces,
// rho g (h1^2 - h2^2) / 2 per metre. Levels on cell faces (0.6 and 0.3 on 0.02 m cells),
// so the exact discrete load equals the continuous one; 0.2% covers the wall-pressure
// extrapolation over the half cell (exact for a linear pressure) and round-off.
TEST(Plates, TwoPoolsAtDifferentLevelsStayAtRestAndLoadThePlateByTheirDifference) {
  Solver solver(divided_tank(1.0, 0.5, 0.6, 0.3, 50, 50));
  const auto& g = solver.grid();
  const double left0 = water_inventory(g, solver.fields().alpha, {0, 0, 0}, {0.5, 1, 1}).volume;
  const double right0 = water_inventory(g, solver.fields().alpha, {0.5, 0, 0}, {1, 1, 1}).volume;
  solver.advance_to(0.5);
  const double left = water_inventory(g, solver.fields().alpha, {0, 0, 0}, {0.5, 1, 1}).volume;
  const double right = water_inventory(g, solver.fields().alpha, {0.5, 0, 0}, {1, 1, 1}).volume;
  EXPECT_NEAR(left, left0, 1e-12 * left0);
  EXPECT_NEAR(right, right0, 1e-12 * right0);
  EXPECT_LT(max_speed(solver.fields()), 1e-3);

  const double rho = solver.ns_case().fluids.water_density;
  const auto load = wall_load(g, solver.face_topology(), solver.fields().pressure,
                              solver.mixture().density, Eigen::Vector3d(0, 0, -kG), {0.499, -1, -1},
                              {0.501, 2, 2}, -1, Eigen::Vector3d::Zero());
  const double expected = rho * kG * (0.6 * 0.6 - 0.3 * 0.3) / 2.0;  // N/m, along +x
  EXPECT_NEAR(load.force.x(), expected, 2e-3 * expected);
  // Moment about the floor: rho g (h1^3 - h2^3) / 6, the hydrostatic centres of pressure.
  const double moment = rho * kG * (std::pow(0.6, 3) - std::pow(0.3, 3)) / 6.0;
  EXPECT_NEAR(load.moment.y(), moment, 5e-3 * moment);  // M_y = z F_x
}

// The half of a tank behind a full-height plate is the same flow as a tank as wide as that
// half: a dam break in [0, 0.5] m computed with the plate at x = 0.5 m of a 1 m tank (its
// right half all air, open above) and in a 0.5 m tank with a no-slip wall there. The plate
// and the wall give the same wall shear and no flux, and the two pressure systems decouple,
// so the results agree to the solvers' round-off; 1e-6 m on the water heights allows for
// the different orderings of the two sparse factorisations accumulated over 400 steps.
TEST(Plates, APlateIsTheSameAsADomainWall) {
  const double column = 0.25, depth = 0.4;
  NsCase with_plate = divided_tank(1.0, 0.5, 0.0, 0.0, 50, 50);
  with_plate.initial_water = [=](const Eigen::Vector3d& p) {
    return p.x() < column && p.z() < depth ? 1.0 : 0.0;
  };
  NsCase walled{RectilinearGrid::uniform({0, 0, 0}, {0.5, 1.0, 1.0}, {25, 1, 50})};
  walled.boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  walled.initial_water = with_plate.initial_water;
  walled.time_step = with_plate.time_step;
  walled.time_step.fixed_step = 1e-3;
  with_plate.time_step.fixed_step = 1e-3;

  Solver a(with_plate), b(walled);
  a.advance_to(0.4);
  b.advance_to(0.4);
  ASSERT_EQ(a.step_count(), b.step_count());
  for (const double x : {0.05, 0.25, 0.45}) {
    EXPECT_NEAR(water_height(a.grid(), a.fields().alpha, x, 0.5),
                water_height(b.grid(), b.fields().alpha, x, 0.5), 1e-6)
        << "x = " << x;
  }
  // The flow has reached the plate (the front runs at about 2 sqrt(g h)): it is tested.
  EXPECT_GT(water_height(b.grid(), b.fields().alpha, 0.45, 0.5), 0.05);
  // Nothing crossed into the right half.
  EXPECT_LT(water_inventory(a.grid(), a.fields().alpha, {0.5, 0, 0}, {1, 1, 1}).volume, 1e-14);
}

// A plate with a gap at its foot (an opening 0.1 m high, 5 cells) joins the two pools: the
// water flows from the high pool (0.5 m) to the low one (0.4 m) and the levels meet at
// 0.45 m, mass conserved. The two pools then swing as a U-tube (period about 2 s, decaying
// slowly): after 4 s both levels are within 0.03 m (1.5 cells) of 0.45 m, against the
// 0.05 m they would keep with the opening closed; the water volume is unchanged to
// round-off (the open top passes air only: the pools never reach it).
TEST(Plates, AnOpeningInThePlateLetsTheLevelsMeet) {
  NsCase c = divided_tank(1.0, 0.5, 0.5, 0.4, 50, 50);
  for (int k = 0; k < 5; ++k) c.grid.set_blocked_face(0, 25, 0, k, false);
  Solver solver(c);
  const double total0 = water_inventory(solver.grid(), solver.fields().alpha).volume;
  solver.advance_to(4.0);
  const auto& g = solver.grid();
  const double left = water_height(g, solver.fields().alpha, 0.25, 0.5);
  const double right = water_height(g, solver.fields().alpha, 0.75, 0.5);
  EXPECT_NEAR(left, 0.45, 0.03);
  EXPECT_NEAR(right, 0.45, 0.03);
  EXPECT_NEAR(water_inventory(g, solver.fields().alpha).volume, total0, 1e-9 * total0);
}

// A partly open face's plate share carries the pressure difference across it; where the
// wetted cells end at the face (a damage opening to the sea) the whole face is loaded from
// the wetted side, as a whole open face is. Two cells of 0.5 x 1 x 1 m, 1000 Pa in the
// first, 0 in the second, no density (no half-cell extrapolation): a quarter open leaves
// 750 N on the plate.
TEST(Plates, APartlyOpenFaceLoadsItsPlateShare) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {2, 1, 1});
  grid.set_open_fraction(0, 1, 0, 0, 0.25);
  const FaceTopology faces(grid, DomainBoundaries{});
  const Eigen::VectorXd pressure = (Eigen::VectorXd(2) << 1000.0, 0.0).finished();
  const Eigen::VectorXd density = Eigen::VectorXd::Zero(2);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // Only the inner face: the domain's walls at x = 0 and 1 are outside the box.
  const Eigen::Vector3d lower(0.4, -1, -1), upper(0.6, 2, 2);
  const auto plate = wall_load(grid, faces, pressure, density, zero, lower, upper, -1, zero);
  EXPECT_NEAR(plate.force.x(), 750.0, 1e-9);
  const std::vector<std::uint8_t> first_only{1, 0};
  const auto opening =
      wall_load(grid, faces, pressure, density, zero, lower, upper, -1, zero, &first_only);
  EXPECT_NEAR(opening.force.x(), 1000.0, 1e-9);
}

// An opening whose edges cut faces passes the water of an opening of its area. Two pools
// (0.6 and 0.2 m) either side of a plate on 0.02 m cells, a gap in the plate near its foot,
// water through it over the first 0.3 s (the head falls from 0.4 to about 0.3 m):
// - 0.01 to 0.05 m (faces half, whole, half open) against 0.02 to 0.06 m (two whole faces),
//   the same 0.04 m: within 5% (measured 2.3%; the gaps differ in their clearance above the
//   floor and in how their edges contract the jet on two or three cells, which a gap at the
//   floor changes by 9%);
// - 0.02 to 0.05 m (whole, half): between the gaps of one and two whole faces, its water
//   within a quarter of their difference of their mean (measured 9% of it above: the water per area
//   falls as a gap widens, 0.58, 0.58 and 0.54 m^2/m^2 here), where whole faces, open where
//   their centre lies in the gap, could only give one of the two.
TEST(Plates, APartlyOpenGapPassesTheWaterOfAGapOfItsArea) {
  auto passed = [](const std::vector<double>& shares) {
    NsCase c = divided_tank(1.0, 0.5, 0.6, 0.2, 50, 50);
    for (int k = 0; k < static_cast<int>(shares.size()); ++k)
      c.grid.set_open_fraction(0, 25, 0, k, shares[static_cast<std::size_t>(k)]);
    Solver solver(c);
    const auto right = [&] {
      return water_inventory(solver.grid(), solver.fields().alpha, {0.5, 0, 0}, {1, 1, 1}).volume;
    };
    const double right0 = right();
    solver.advance_to(0.3);
    return right() - right0;
  };
  const double partly_04 = passed({0.5, 1, 0.5}), whole_04 = passed({0, 1, 1});
  EXPECT_NEAR(partly_04, whole_04, 0.05 * whole_04);
  const double one = passed({0, 1}), two = whole_04, partly_03 = passed({0, 1, 0.5});
  EXPECT_GT(partly_03, one);
  EXPECT_LT(partly_03, two);
  EXPECT_NEAR(partly_03, 0.5 * (one + two), 0.25 * (two - one));
  std::cout << "water through the gap in 0.3 s (m^2 per m of y): 0.04 m partly open " << partly_04
            << ", whole " << whole_04 << "; 0.02 m " << one << ", 0.03 m partly open " << partly_03
            << "\n";
}

}  // namespace
}  // namespace seaflood::ns
