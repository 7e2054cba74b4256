// The water each face passed (ns::Solver::passed_water): the VOF transport's own face
// fluxes summed over the steps, so the water on one side of a plane changes by exactly what
// the plane's faces passed. The CFD floodwater takes its openings' flows from it
// (coupling/cfd_floodwater.cpp), where a face's donor alpha times its volume flux is off
// wherever the free surface crosses the face (2.3% on the coarse Cho compartment).
#include <gtest/gtest.h>

#include <cmath>

#include "ns/solver.hpp"

namespace seaflood::ns {
namespace {

// A 2-D dam break, 1 m x 0.5 m on 20 x 10 cells, the column 0.3 m wide and 0.4 m high; by
// 0.6 s the surge has crossed the plane x = 0.5 m with its surface across the faces there.
TEST(PassedWater, ThePlanesFacesPassExactlyTheWaterThatCrossedIt) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {1.0, 1.0, 0.5}, {20, 1, 10})};
  c.initial_water = [](const Eigen::Vector3d& p) { return p.x() < 0.3 && p.z() < 0.4 ? 1.0 : 0.0; };
  Solver solver(c);
  const RectilinearGrid& g = solver.grid();
  auto water_beyond = [&] {  // cells with x > 0.5 m (i >= 10)
    double v = 0.0;
    for (int k = 0; k < g.cells(2); ++k)
      for (int i = 10; i < g.cells(0); ++i)
        v += solver.fields().alpha[g.cell_index(i, 0, k)] * g.cell_volume(i, 0, k);
    return v;
  };
  auto passed_through_plane = [&] {
    double v = 0.0;
    for (int k = 0; k < g.cells(2); ++k) v += solver.passed_water()[0][g.face_index(0, 10, 0, k)];
    return v;
  };
  EXPECT_EQ(passed_through_plane(), 0.0);
  solver.advance_to(0.6);
  const double beyond = water_beyond();
  ASSERT_GT(beyond, 0.02);  // a real surge (the column holds 0.12 m^3)
  EXPECT_NEAR(passed_through_plane(), beyond, 1e-12);
  // Reset, the sum restarts: over the next 0.1 s it is again the change beyond the plane.
  solver.reset_passed_water();
  solver.advance_to(0.7);
  EXPECT_NEAR(passed_through_plane(), water_beyond() - beyond, 1e-12);
}

}  // namespace
}  // namespace seaflood::ns
