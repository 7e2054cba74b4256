// The bubbles' drift (ns/bubble_drift.hpp): a mixture of water and air separates as Kynch's
// (1952) batch settling does, its two fronts where the exact Riemann solution puts them, with
// the water kept and alpha in [0, 1]; still water and a free surface are left alone; in the
// solver an emulsion in a closed tank settles into a layer at its water's depth, where without
// the drift it stands; still water oblique to the grid stays at rest.
#include "ns/bubble_drift.hpp"
#include "ns/monitors.hpp"
#include "ns/plane_fraction.hpp"
#include "ns/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seaflood::ns {
namespace {

TEST(BubbleDrift, GodunovFluxOfTheMixture) {
  // f(a) = a (1 - a); the drift leaves `from` for `to` (from above to below, for water).
  EXPECT_EQ(drift_godunov_flux(0.0, 1.0), 0.0);   // a free surface: air above water
  EXPECT_EQ(drift_godunov_flux(0.0, 0.0), 0.0);   // pure air
  EXPECT_EQ(drift_godunov_flux(1.0, 1.0), 0.0);   // pure water
  EXPECT_EQ(drift_godunov_flux(1.0, 0.0), 0.25);  // water over air: f's maximum
  EXPECT_DOUBLE_EQ(drift_godunov_flux(0.4, 0.4), 0.24);
  EXPECT_DOUBLE_EQ(drift_godunov_flux(0.3, 0.7), 0.21);  // min over [0.3, 0.7]
  EXPECT_DOUBLE_EQ(drift_godunov_flux(0.2, 0.9), 0.09);
  EXPECT_DOUBLE_EQ(drift_godunov_flux(0.9, 0.6), 0.24);  // max over [0.6, 0.9]
  EXPECT_DOUBLE_EQ(drift_godunov_flux(0.45, 0.1), 0.2475);
}

// The height (m) at which alpha, sampled at the cell centres of a column, first crosses
// `level` from below going up (linear between centres).
double crossing_height(const RectilinearGrid& g, const Eigen::VectorXd& alpha, double level,
                       bool rising) {
  for (int k = 0; k + 1 < g.cells(2); ++k) {
    const double a = alpha[g.cell_index(0, 0, k)], b = alpha[g.cell_index(0, 0, k + 1)];
    if (rising ? (a < level && b >= level) : (a > level && b <= level)) {
      const double z0 = g.centres(2)[k], z1 = g.centres(2)[k + 1];
      return z0 + (level - a) / (b - a) * (z1 - z0);
    }
  }
  return std::nan("");
}

// A column 1 m high of 200 cells, the mixture alpha0 = 0.4 throughout, slip 0.25 m/s
// downwards for the water. Kynch: the air clears from the top down at s (1 - alpha0) and the
// water settles from the floor up at s alpha0 (the two shocks' Rankine-Hugoniot speeds,
// f(alpha0) / alpha0 and f(alpha0) / (1 - alpha0)), the mixture between them unchanged,
// until they meet at t = H / s = 4 s with the water alpha0 H = 0.4 m deep.
TEST(BubbleDrift, AMixtureSettlesAsKynchsBatchSettling) {
  const RectilinearGrid g = RectilinearGrid::uniform({0, 0, 0}, {0.1, 0.1, 1.0}, {1, 1, 200});
  const FaceTopology faces(g, DomainBoundaries{});
  BubbleDriftTransport drift(g, faces);
  const double alpha0 = 0.4, s = 0.25, dz = 0.005, dt = 0.004;
  Eigen::VectorXd alpha = Eigen::VectorXd::Constant(g.cell_count(), alpha0);
  std::array<Eigen::VectorXd, 3> passed;
  for (int axis = 0; axis < 3; ++axis) passed[axis].setZero(g.face_count(axis));
  const double volume0 = water_inventory(g, alpha).volume;
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  double lowest = 1.0, highest = 0.0;
  int steps = 0;
  for (int n = 0; n < 500; ++n) {  // to 2 s
    steps += drift.advance({s}, gravity, dt, alpha, passed);
    lowest = std::min(lowest, alpha.minCoeff());
    highest = std::max(highest, alpha.maxCoeff());
  }
  EXPECT_EQ(steps, 500);  // cell rate dt s (2 dz^2) / dz^3 = 0.4 <= 1/2: one sub-step each
  // The fronts at 2 s, at their half-way values, within half a cell (measured: 0.06 and 0.014
  // of a cell; a first-order shock is spread over about two cells, centred on the exact one).
  const double t = 2.0;
  EXPECT_NEAR(crossing_height(g, alpha, 0.5 * alpha0, false), 1.0 - s * (1.0 - alpha0) * t,
              0.5 * dz);
  EXPECT_NEAR(crossing_height(g, alpha, 0.5 * (1.0 + alpha0), false), s * alpha0 * t, 0.5 * dz);
  // The mixture between the fronts is exactly the constant state (the flux is uniform there).
  EXPECT_NEAR(alpha[g.cell_index(0, 0, 100)], alpha0, 1e-12);
  // The water below z = 0.5 m grew by what the face there passed down (passed is +z).
  double below = 0.0;
  for (int k = 0; k < 100; ++k) below += alpha[g.cell_index(0, 0, k)] * g.cell_volume(0, 0, k);
  EXPECT_NEAR(below - 0.5 * alpha0 * 0.01, -passed[2][g.face_index(2, 0, 0, 100)], 1e-15);
  // Past 4 s: separated, the water's surface at alpha0 H within a cell.
  for (int n = 0; n < 750; ++n) {  // to 5 s
    drift.advance({s}, gravity, dt, alpha, passed);
    lowest = std::min(lowest, alpha.minCoeff());
    highest = std::max(highest, alpha.maxCoeff());
  }
  EXPECT_NEAR(crossing_height(g, alpha, 0.5, false), alpha0 * 1.0, dz);
  EXPECT_NEAR(water_inventory(g, alpha).volume, volume0, 1e-15);
  EXPECT_GE(lowest, -1e-15);
  EXPECT_LE(highest, 1.0 + 1e-15);
  // And from there nothing moves: still water under air.
  const Eigen::VectorXd settled = alpha;
  for (int n = 0; n < 100; ++n) drift.advance({s}, gravity, dt, alpha, passed);
  EXPECT_LT((alpha - settled).cwiseAbs().maxCoeff(), 1e-12);
}

// The drift follows the apparent gravity: the same column under gravity along +z settles
// its water against the lid, and gravity along x (the column has one cell across) moves
// nothing.
TEST(BubbleDrift, FollowsTheGravitysDirection) {
  const RectilinearGrid g = RectilinearGrid::uniform({0, 0, 0}, {0.1, 0.1, 1.0}, {1, 1, 100});
  const FaceTopology faces(g, DomainBoundaries{});
  BubbleDriftTransport drift(g, faces);
  Eigen::VectorXd alpha = Eigen::VectorXd::Constant(g.cell_count(), 0.3);
  std::array<Eigen::VectorXd, 3> passed;
  for (int axis = 0; axis < 3; ++axis) passed[axis].setZero(g.face_count(axis));
  EXPECT_EQ(drift.advance({0.25}, {9.81, 0.0, 0.0}, 0.01, alpha, passed), 0);  // no x faces
  EXPECT_EQ(alpha.minCoeff(), 0.3);
  EXPECT_EQ(drift.advance({0.0}, {0.0, 0.0, -9.81}, 0.01, alpha, passed), 0);  // off
  for (int n = 0; n < 600; ++n) drift.advance({0.25}, {0.0, 0.0, 9.81}, 0.01, alpha, passed);
  EXPECT_NEAR(crossing_height(g, alpha, 0.5, true), 0.7, 0.01);  // the water on top, 0.3 m
}

// In the solver: a closed 2-D tank 0.4 m x 0.4 m on 20 x 20 cells, 0.1 m of water under a
// 0.2 m layer (10 rows) of mixture alpha = 0.5 (a jet's splash), air above. With bubbles rising at
// 0.25 m/s the layer has cleared by 0.2 / 0.25 = 0.8 s: by 1.5 s the water stands 0.2 m deep
// within a cell, sharp, and the tank is at rest (the drift keeps the mixture's volume flux, so
// it drives no flow in a column). Without the drift the mixture stands.
NsCase emulsion_tank(double slip) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {0.4, 1.0, 0.4}, {20, 1, 20})};
  c.initial_water = [](const Eigen::Vector3d& p) {
    return p.z() < 0.1 ? 1.0 : p.z() < 0.3 ? 0.5 : 0.0;
  };
  c.initial_subsamples = 1;
  c.time_step.max_step = 0.005;
  c.bubble_drift.slip_speed = slip;
  return c;
}

TEST(BubbleDrift, AnEmulsionInAClosedTankSettles) {
  Solver with(emulsion_tank(0.25)), without(emulsion_tank(0.0));
  const double volume0 = water_inventory(with.grid(), with.fields().alpha).volume;
  with.advance_to(1.5);
  without.advance_to(1.5);
  const RectilinearGrid& g = with.grid();
  int mixed_with = 0, mixed_without = 0;
  for (int c = 0; c < g.cell_count(); ++c) {
    const double a = with.fields().alpha[c], b = without.fields().alpha[c];
    mixed_with += (a > 1e-3 && a < 1.0 - 1e-3) ? 1 : 0;
    mixed_without += (b > 1e-3 && b < 1.0 - 1e-3) ? 1 : 0;
  }
  EXPECT_EQ(mixed_with, 0);           // sharp: every cell water or air
  EXPECT_EQ(mixed_without, 20 * 10);  // the layer's 10 rows, as they started
  const WaterInventory water = water_inventory(g, with.fields().alpha);
  EXPECT_NEAR(water.volume, volume0, 1e-14);
  EXPECT_NEAR(water.volume / 0.4, 0.2, 1e-12);  // the layer's depth: 0.08 m^3 over 0.4 m
  for (int i = 0; i < 20; ++i) {                // every column: water to 0.2 m, air above
    EXPECT_GT(with.fields().alpha[g.cell_index(i, 0, 9)], 1.0 - 1e-3);
    EXPECT_LT(with.fields().alpha[g.cell_index(i, 0, 10)], 1e-3);
  }
  double fastest = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (with.fields().velocity[axis].size() > 0) {
      fastest = std::max(fastest, with.fields().velocity[axis].cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(fastest, 1e-9);
}

// Gravity of 9.81 m/s^2 tilted by `deg` in the x-z plane.
Eigen::Vector3d tilted_gravity(double deg) {
  const double r = deg * std::numbers::pi / 180.0;
  return 9.81 * Eigen::Vector3d(-std::sin(r), 0.0, -std::cos(r));
}

// Still water under gravity oblique to the grid (a heeled ship's): the surface cuts cells
// side by side, and where it crosses a grid plane two cells of a column: no mixture. A closed
// 2-D tank, 1 m x 1 m on 40 x 40 cells, half full with the exact fractions below the plane,
// the level face weight, bubbles rising at 0.25 m/s: at rest to round-off as without the
// drift (tests/ns/verification_oblique_gravity.cpp; measured the same to every digit, the
// drift moving nothing). Without the margin of bubble_drift.hpp the drift sharpened the
// crossings into steps and drove 0.04 m/s at 3 deg and 0.2-0.36 m/s at 20 deg.
TEST(BubbleDrift, StillWaterObliqueToTheGridStaysAtRest) {
  for (const double tilt : {3.0, 20.0}) {
    NsCase tank{RectilinearGrid::uniform({0, 0, 0}, {1.0, 1.0, 1.0}, {40, 1, 40})};
    tank.gravity = tilted_gravity(tilt);
    tank.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.5 ? 1.0 : 0.0; };
    tank.bubble_drift.slip_speed = 0.25;
    Solver solver(tank);
    const RectilinearGrid& g = solver.grid();
    const Eigen::Vector3d up = -tank.gravity.normalized(), centre(0.5, 0.5, 0.5);
    FlowFields fields = solver.fields();
    for (int c = 0; c < g.cell_count(); ++c) {
      const auto [i, j, k] = g.cell_ijk(c);
      fields.alpha[c] =
          box_fraction_below(up, up.dot(centre), {g.nodes(0)[i], g.nodes(1)[j], g.nodes(2)[k]},
                             {g.nodes(0)[i + 1], g.nodes(1)[j + 1], g.nodes(2)[k + 1]});
    }
    solver.restore(fields, 0.0, 0);
    solver.advance_to(2.0);
    double fastest = 0.0;
    for (const auto& u : solver.fields().velocity)
      fastest = std::max(fastest, u.lpNorm<Eigen::Infinity>());
    EXPECT_LT(fastest, 1e-8) << tilt << " deg";
    EXPECT_LT((solver.fields().alpha - fields.alpha).cwiseAbs().maxCoeff(), 1e-11)
        << tilt << " deg";
  }
}

// The emulsion of AnEmulsionInAClosedTankSettles under gravity tilted by 3 deg (the layers
// start level with the grid, so the water sloshes as it settles): by 3 s only the cells the
// oblique surface cuts are mixed (measured 20, one a column; 6 of them between 0.2 and 0.8),
// where without the drift 225 are.
TEST(BubbleDrift, AnEmulsionUnderObliqueGravitySettlesToo) {
  auto mixed_cells = [](double slip) {
    NsCase c = emulsion_tank(slip);
    c.gravity = tilted_gravity(3.0);
    Solver solver(c);
    solver.advance_to(3.0);
    int mixed = 0;
    for (int cell = 0; cell < solver.grid().cell_count(); ++cell) {
      const double a = solver.fields().alpha[cell];
      mixed += (a > 0.02 && a < 0.98) ? 1 : 0;
    }
    return mixed;
  };
  EXPECT_LE(mixed_cells(0.25), 2 * 20);
  EXPECT_GE(mixed_cells(0.0), 200);
}

TEST(BubbleDrift, TheSolverRefusesANegativeOrAbsurdSlip) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {0.4, 1.0, 0.4}, {4, 1, 4})};
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.1 ? 1.0 : 0.0; };
  c.bubble_drift.slip_speed = -0.1;
  EXPECT_THROW(Solver{c}, std::invalid_argument);
  c.bubble_drift.slip_speed = std::nan("");
  EXPECT_THROW(Solver{c}, std::invalid_argument);
  c.bubble_drift.slip_speed = 10.0;  // bubbles rise at tenths of a metre a second
  EXPECT_THROW(Solver{c}, std::invalid_argument);
  c.bubble_drift.slip_speed = 0.25;
  EXPECT_NO_THROW(Solver{c});
}

}  // namespace
}  // namespace seaflood::ns
