// The uniform stream of a ship at forward speed (thesis Sec. 6.1.6; ns/boundary_conditions.hpp,
// stream sides): a 2-D channel of water under air whose two ends carry the stream's normal
// velocity. A uniform stream under a flat surface is an exact steady state, which the solver
// must keep to round-off; started from rest by the ramp, the stream must pass the channel
// without losing or gaining water.
#include "ns/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace seaflood::ns {
namespace {

constexpr double kLevel = 0.5;   // m, still-water level (on a node of the grid)
constexpr double kSpeed = 0.5;   // m/s, the stream along +x
constexpr double kLength = 2.0;  // m

// 2 m x 0.5 m x 1 m, 40 x 5 x 20 cells: water below 0.5 m, air above, free-slip floor and
// y_min side, atmospheric top, both ends stream sides at the level 0.5 m, and the y_max side
// hydrostatic at that level (the sea beyond, which fixes the level as the sea box's outer
// side does; with streams alone nothing would).
NsCase stream_channel(double ramp) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {kLength, 0.5, 1.0}, {40, 5, 20})};
  c.initial_water = [](const Eigen::Vector3d& x) { return x.z() < kLevel ? 1.0 : 0.0; };
  c.boundaries[Side::kZMin] = BoundaryKind::kFreeSlipWall;
  c.boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  c.boundaries[Side::kYMin] = BoundaryKind::kFreeSlipWall;
  c.boundaries.set_hydrostatic(Side::kYMax, kLevel);
  c.boundaries.set_stream(Side::kXMin, kLevel);
  c.boundaries.set_stream(Side::kXMax, kLevel);
  c.boundaries.stream_velocity = {kSpeed, 0.0, 0.0};
  c.boundaries.stream_ramp = ramp;
  c.time_step.max_step = 0.01;
  return c;
}

double water_volume(const Solver& s) {
  double v = 0.0;
  const auto& g = s.grid();
  for (int c = 0; c < g.cell_count(); ++c) {
    const auto [i, j, k] = g.cell_ijk(c);
    v += s.fields().alpha[c] * g.cell_volume(i, j, k);
  }
  return v;
}

// Started as the uniform stream itself (no ramp), the flow stays uniform: u = U on every x
// face and w = 0 to round-off over 1 s, and the surface stays where it was. A
// stream face whose flux the projection corrected, or left out of the divergence, gives a
// non-uniform u at the first step.
TEST(StreamSide, AUniformStreamUnderAFlatSurfaceIsSteady) {
  Solver solver(stream_channel(0.0));
  solver.fields().velocity[0].setConstant(kSpeed);
  const double v0 = water_volume(solver);
  solver.advance_to(1.0);
  const Eigen::VectorXd& u = solver.fields().velocity[0];
  const Eigen::VectorXd& w = solver.fields().velocity[2];
  EXPECT_LT((u.array() - kSpeed).abs().maxCoeff(), 1e-9 * kSpeed);
  EXPECT_LT(w.cwiseAbs().maxCoeff(), 1e-9 * kSpeed);
  EXPECT_NEAR(water_volume(solver), v0, 1e-12 * v0);
}

// Ramped up from rest over 1 s, the stream accelerates the channel's water and air, whose
// densities differ, so the surface tilts while the ramp lasts and waves run on after it.
// The hydrostatic side lets the level settle back; continuity holds exactly (the same flux
// enters and leaves), so the water in the channel changes only by the difference of the
// water fractions at the two ends (the inflow's from the level, the outflow's from the
// cell), that is by the waves there. At 4 s: water -0.07%, mean water velocity -0.7% of
// the stream's (the waves' orbital motion); tolerances 0.2% and 2%. With only the two stream
// sides (no hydrostatic side) the level is free and the water grew 1.0% in 4 s.
TEST(StreamSide, ARampedStreamPassesTheChannelWithoutLosingWater) {
  Solver solver(stream_channel(1.0));
  const double v0 = water_volume(solver);
  solver.advance_to(4.0);
  const auto& g = solver.grid();
  double u_water = 0.0, water_faces = 0.0;
  const auto dims = g.face_dims(0);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 1; i + 1 < dims[0]; ++i) {
        const int left = g.cell_index(i - 1, j, k), right = g.cell_index(i, j, k);
        const double a = 0.5 * (solver.fields().alpha[left] + solver.fields().alpha[right]);
        u_water += a * solver.fields().velocity[0][g.face_index(0, i, j, k)];
        water_faces += a;
      }
  u_water /= water_faces;
  std::printf("ramped stream: water %.6f against %.6f m^3 (%+.3f%%), mean water u %.4f m/s\n",
              water_volume(solver), v0, 100.0 * (water_volume(solver) / v0 - 1.0), u_water);
  EXPECT_NEAR(water_volume(solver), v0, 0.002 * v0);
  EXPECT_NEAR(u_water, kSpeed, 0.02 * kSpeed);
}

}  // namespace
}  // namespace seaflood::ns
