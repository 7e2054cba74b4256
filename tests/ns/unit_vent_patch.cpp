// The cells a vent draws from (ns/vent_patch.hpp): the square of its area under it, split by
// overlap, bounded by walls and plates; one cell for a vent smaller than its cell.
#include "ns/vent_patch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace seaflood::ns {
namespace {

double total(const VentPatch& p) { return std::accumulate(p.areas.begin(), p.areas.end(), 0.0); }

double area_of(const VentPatch& p, int cell) {
  const auto it = std::find(p.cells.begin(), p.cells.end(), cell);
  return it == p.cells.end() ? 0.0 : p.areas[static_cast<std::size_t>(it - p.cells.begin())];
}

// 1 m cube of 0.1 m cells; a vent of 0.04 m^2 (a 0.2 m square) at (0.5, 0.45) in the top
// layer covers x 0.4-0.6 (two whole columns) and y 0.35-0.55 (half, whole, half): six cells,
// 0.01 or 0.005 m^2 each, in the layer of its point only.
TEST(VentPatch, TheSquareOfItsAreaSplitByOverlap) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 10, 10});
  const FaceTopology faces(grid, DomainBoundaries{});
  const auto p = vent_patch(grid, faces, {0.5, 0.45, 0.95}, 0.04);
  ASSERT_EQ(p.cells.size(), 6u);
  EXPECT_EQ(p.cells.front(), grid.cell_containing({0.5, 0.45, 0.95}));
  EXPECT_NEAR(total(p), 0.04, 1e-15);
  for (int i : {4, 5}) {
    EXPECT_NEAR(area_of(p, grid.cell_index(i, 3, 9)), 0.005, 1e-15);
    EXPECT_NEAR(area_of(p, grid.cell_index(i, 4, 9)), 0.01, 1e-15);
    EXPECT_NEAR(area_of(p, grid.cell_index(i, 5, 9)), 0.005, 1e-15);
  }
}

// A vent smaller than its cell, away from the cell's edges, draws from that cell alone; one
// that straddles a node splits there.
TEST(VentPatch, ASmallVentTakesItsCellOrTheTwoItStraddles) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 10, 10});
  const FaceTopology faces(grid, DomainBoundaries{});
  const auto one = vent_patch(grid, faces, {0.55, 0.55, 0.95}, 1e-4);  // a 10 mm square
  ASSERT_EQ(one.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(one.areas[0], 1e-4);
  const auto two = vent_patch(grid, faces, {0.5025, 0.55, 0.95}, 1e-4);  // x 0.4975-0.5075
  ASSERT_EQ(two.cells.size(), 2u);
  EXPECT_NEAR(area_of(two, grid.cell_index(4, 5, 9)), 0.25e-4, 1e-18);
  EXPECT_NEAR(area_of(two, grid.cell_index(5, 5, 9)), 0.75e-4, 1e-18);
}

// A plate (blocked faces) across the square keeps the patch on the vent's side, and the
// vent's whole area goes to the cells there; a solid cell is never taken.
TEST(VentPatch, APlateOrASolidBoundsIt) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 10, 10});
  for (int j = 0; j < 10; ++j) grid.set_blocked_face(0, 5, j, 9);  // the plate x = 0.5
  grid.set_solid(3, 4, 9);
  const FaceTopology faces(grid, DomainBoundaries{});
  const auto p = vent_patch(grid, faces, {0.45, 0.45, 0.95}, 0.09);  // x, y 0.3-0.6
  EXPECT_NEAR(total(p), 0.09, 1e-15);
  for (int c : p.cells) {
    const auto [i, j, k] = grid.cell_ijk(c);
    EXPECT_LE(i, 4) << "crossed the plate";
    EXPECT_FALSE(grid.is_solid(c));
    EXPECT_EQ(k, 9);
  }
  EXPECT_EQ(p.cells.size(), 5u);  // i 3-4, j 3-5, less the solid (3, 4)
}

// 2-D (one cell across y): the area is per metre of y, a slot of that width along x.
TEST(VentPatch, InTwoDimensionsASlotAlongX) {
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 1, 10});
  const FaceTopology faces(grid, DomainBoundaries{});
  const auto p = vent_patch(grid, faces, {0.5, 0.5, 0.95}, 0.2);  // x 0.4-0.6
  ASSERT_EQ(p.cells.size(), 2u);
  EXPECT_NEAR(area_of(p, grid.cell_index(4, 0, 9)), 0.1, 1e-15);
  EXPECT_NEAR(area_of(p, grid.cell_index(5, 0, 9)), 0.1, 1e-15);
  EXPECT_THROW(vent_patch(grid, faces, {0.5, 0.5, 1.5}, 0.2), std::invalid_argument);
  EXPECT_THROW(vent_patch(grid, faces, {0.5, 0.5, 0.5}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace seaflood::ns
