// Unit tests of the rectilinear grid and the face classification of the staggered layout.
#include "ns/face_topology.hpp"
#include "ns/grid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace seaflood::ns {
namespace {

TEST(RectilinearGrid, UniformGridHasCellsCentresAndFaces) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {3.22, 1.0, 1.8}, {161, 1, 90});
  EXPECT_EQ(grid.cell_count(), 161 * 90);
  EXPECT_TRUE(grid.two_dimensional());
  EXPECT_NEAR(grid.widths(0)[7], 0.02, 1e-14);
  EXPECT_NEAR(grid.centres(2)[0], 0.01, 1e-14);
  EXPECT_EQ(grid.face_count(0), 162 * 90);
  EXPECT_EQ(grid.face_count(2), 161 * 91);
  EXPECT_EQ(grid.cell_index(3, 0, 2), 3 + 161 * 2);
  const auto ijk = grid.cell_ijk(grid.cell_index(5, 0, 7));
  EXPECT_EQ(ijk[0], 5);
  EXPECT_EQ(ijk[2], 7);
  EXPECT_EQ(grid.face_index(2, 4, 0, 3) - grid.face_index(2, 4, 0, 2), grid.face_stride(2, 2));
}

TEST(RectilinearGrid, NonUniformSpacingGivesWidthsAndCentres) {
  Eigen::VectorXd x(4), y(2), z(3);
  x << 0.0, 0.1, 0.3, 0.7;
  y << 0.0, 1.0;
  z << -1.0, 0.0, 0.5;
  const RectilinearGrid grid(x, y, z);
  EXPECT_NEAR(grid.widths(0)[2], 0.4, 1e-15);
  EXPECT_NEAR(grid.centres(0)[1], 0.2, 1e-15);
  EXPECT_NEAR(grid.cell_volume(2, 0, 1), 0.4 * 1.0 * 0.5, 1e-15);
  EXPECT_NEAR(grid.min_width(), 0.1, 1e-15);
}

void expect_rejected(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& z,
                     const std::string& axis_text) {
  try {
    RectilinearGrid grid(x, y, z);
    FAIL() << "accepted a non-monotonic axis";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(axis_text), std::string::npos) << error.what();
  }
}

TEST(RectilinearGrid, RejectsNonMonotonicCoordinatesNamingTheAxis) {
  Eigen::VectorXd good(3), bad(3), repeated(3), y(2);
  good << 0.0, 0.5, 1.0;
  bad << 0.0, 0.6, 0.4;
  repeated << 0.0, 0.5, 0.5;
  y << 0.0, 1.0;
  expect_rejected(bad, y, good, "axis x");
  expect_rejected(good, y, repeated, "axis z");
  expect_rejected(good, Eigen::VectorXd::Zero(1), good, "axis y");
  EXPECT_NO_THROW(RectilinearGrid(good, y, good));
}

TEST(FaceTopology, SolidCellsMakeWallsAndAnOpenTopMakesOpenFaces) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {4, 1, 4});
  grid.set_solid(1, 0, 1);
  DomainBoundaries boundaries;
  boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  const FaceTopology faces(grid, boundaries);
  // x-faces on either side of the solid cell (1, 0, 1) are walls, the next one interior.
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 1, 0, 1)), FaceKind::kWall);
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 2, 0, 1)), FaceKind::kWall);
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 3, 0, 1)), FaceKind::kInterior);
  // Domain sides: walls, except the open top.
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 0, 0, 2)), FaceKind::kWall);
  EXPECT_EQ(faces.kind(2, grid.face_index(2, 2, 0, 0)), FaceKind::kWall);
  EXPECT_EQ(faces.kind(2, grid.face_index(2, 2, 0, 4)), FaceKind::kOpen);
  // 2-D: the y-faces are all walls (free-slip by default).
  EXPECT_EQ(faces.kind(1, grid.face_index(1, 2, 0, 2)), FaceKind::kWall);
  EXPECT_EQ(faces.kind(1, grid.face_index(1, 2, 1, 2)), FaceKind::kWall);
}

// A partly open face (RectilinearGrid::set_open_fraction) is an interior face whose area in
// every face sum is its open share; a share of 0 blocks it, 1 opens it whole again.
TEST(FaceTopology, APartlyOpenFaceCountsItsOpenShareOfTheArea) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {4, 1, 4});
  EXPECT_FALSE(grid.has_partly_open_faces());
  grid.set_open_fraction(0, 2, 0, 1, 0.25);
  grid.set_open_fraction(0, 2, 0, 2, 0.0);
  grid.set_open_fraction(0, 2, 0, 3, 0.6);
  grid.set_open_fraction(0, 2, 0, 3, 1.0);
  EXPECT_TRUE(grid.has_partly_open_faces());
  EXPECT_DOUBLE_EQ(grid.open_fraction(0, grid.face_index(0, 2, 0, 1)), 0.25);
  EXPECT_TRUE(grid.is_blocked_face(0, grid.face_index(0, 2, 0, 2)));
  EXPECT_DOUBLE_EQ(grid.open_fraction(0, grid.face_index(0, 2, 0, 3)), 1.0);
  const FaceTopology faces(grid, DomainBoundaries{});
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 2, 0, 1)), FaceKind::kInterior);
  EXPECT_EQ(faces.kind(0, grid.face_index(0, 2, 0, 2)), FaceKind::kWall);
  int seen = 0;
  for_each_open_face(grid, faces, [&](const OpenFace& of) {
    if (of.axis != 0 || of.ijk[0] != 2) return;
    ++seen;
    const double whole = 1.0 * 0.25;  // dy dz (one cell of 1 m along y)
    EXPECT_DOUBLE_EQ(of.area, (of.ijk[2] == 1 ? 0.25 : 1.0) * whole) << "k = " << of.ijk[2];
    EXPECT_DOUBLE_EQ(of.open_fraction, of.ijk[2] == 1 ? 0.25 : 1.0);
  });
  EXPECT_EQ(seen, 3);  // k = 0, 1, 3; k = 2 is blocked
}

}  // namespace
}  // namespace seaflood::ns
