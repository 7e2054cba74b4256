// The momentum predictor's face values: first-order upwind in deep air keeps the predicted
// velocity within its neighbours' range up to Co = 1; the van Leer TVD values do not above 0.5.
#include "ns/face_topology.hpp"
#include "ns/fluid_properties.hpp"
#include "ns/grid.hpp"
#include "ns/mixture.hpp"
#include "ns/momentum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace seaflood::ns {
namespace {

constexpr double kPi = std::numbers::pi;

// Air in a 1-D channel of 40 cells, 0.05 m, open at both ends: a wave of velocity between
// 0.2 and 1 m/s moving right (two periods), taken 20 predictor steps at a cell Courant
// number `courant` in its fastest cells (no gravity, no viscosity, no projection).
struct AirChannel {
  RectilinearGrid grid = RectilinearGrid::uniform({0, 0, 0}, {2.0, 0.05, 0.05}, {40, 1, 1});
  DomainBoundaries sides;
  FluidProperties fluids;
  MixtureProperties mixture;
  std::array<Eigen::VectorXd, 3> velocity;

  AirChannel() {
    sides[Side::kXMin] = sides[Side::kXMax] = BoundaryKind::kAtmosphere;
    fluids.air_viscosity = 0.0;
    fluids.water_viscosity = 0.0;
    velocity = {Eigen::VectorXd::Zero(41), Eigen::VectorXd::Zero(grid.face_count(1)),
                Eigen::VectorXd::Zero(grid.face_count(2))};
    for (int i = 0; i <= 40; ++i) velocity[0][i] = 0.6 + 0.4 * std::sin(2.0 * kPi * i / 20.0);
  }

  // The x-velocity's range over all faces and steps.
  std::pair<double, double> predicted_range(bool upwind, double courant) {
    const FaceTopology faces(grid, sides);
    mixture.update(grid, faces, fluids, Eigen::VectorXd::Zero(grid.cell_count()));
    FrameMotion still;
    still.gravity.setZero();
    const MomentumPredictor predictor(grid, faces, sides);
    const std::vector<unsigned char> all(static_cast<size_t>(grid.cell_count()), 1);
    std::array<Eigen::VectorXd, 3> predicted;
    const double dt = courant * 0.05 / 1.0;  // the fastest cells, 1 m/s
    double low = 1e300, high = -1e300;
    for (int step = 0; step < 20; ++step) {
      predictor.predict(velocity, mixture, mixture, still, Eigen::Vector3d::Zero(), dt, predicted,
                        upwind ? &all : nullptr);
      velocity = predicted;
      low = std::min(low, velocity[0].minCoeff());
      high = std::max(high, velocity[0].maxCoeff());
    }
    return {low, high};
  }
};

TEST(MomentumFaceValues, UpwindStaysWithinTheNeighboursRangeAtCourant09) {
  AirChannel channel;
  const auto [low, high] = channel.predicted_range(true, 0.9);
  EXPECT_GE(low, 0.2 - 1e-12);
  EXPECT_LE(high, 1.0 + 1e-12);
}

// Why the deep air needs the upwind values: the TVD values stay in the range at Co = 0.45
// and leave it at 0.9 (forward Euler with them is bounded only up to Co = 0.5). Measured:
// 0.2005 .. 0.998, and 0.2009 .. 1.102 (10% over).
TEST(MomentumFaceValues, TvdStaysInTheRangeAtCourant045AndLeavesItAt09) {
  AirChannel below;
  const auto [low, high] = below.predicted_range(false, 0.45);
  EXPECT_GE(low, 0.2 - 1e-12);
  EXPECT_LE(high, 1.0 + 1e-12);
  AirChannel above;
  const auto [low09, high09] = above.predicted_range(false, 0.9);
  EXPECT_GT(high09, 1.05) << "range " << low09 << " .. " << high09;
}

}  // namespace
}  // namespace seaflood::ns
