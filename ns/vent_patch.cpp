// The cells a vent draws its air from (see vent_patch.hpp).
#include "ns/vent_patch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace seaflood::ns {

VentPatch vent_patch(const RectilinearGrid& grid, const FaceTopology& faces,
                     const Eigen::Vector3d& at, double area) {
  if (!(area > 0.0)) throw std::invalid_argument("vent patch: the area must be positive");
  const int start = grid.cell_containing(at);
  if (start < 0) throw std::invalid_argument("vent patch: the vent lies outside the grid");
  if (grid.is_solid(start))
    throw std::invalid_argument("vent patch: the vent lies in a solid cell");
  // The horizontal axes the grid resolves: a square of side sqrt(A) over two, a slot of
  // width A (per metre of the other) over one.
  std::array<bool, 2> resolved{grid.cells(0) > 1, grid.cells(1) > 1};
  const double side = resolved[0] && resolved[1] ? std::sqrt(area) : area;
  auto overlap = [&](int axis, int index) {
    if (!resolved[static_cast<std::size_t>(axis)]) return 1.0;
    const Eigen::VectorXd& nodes = grid.nodes(axis);
    const double lo = std::max(nodes[index], at[axis] - 0.5 * side);
    const double hi = std::min(nodes[index + 1], at[axis] + 0.5 * side);
    return std::max(hi - lo, 0.0);
  };
  const auto [i0, j0, k0] = grid.cell_ijk(start);
  // Breadth-first through the interior x and y faces of layer k0, to cells under the square.
  VentPatch patch;
  std::vector<double> weights;
  std::vector<unsigned char> seen(static_cast<std::size_t>(grid.cells(0) * grid.cells(1)), 0);
  auto mark = [&](int i, int j) -> unsigned char& {
    return seen[static_cast<std::size_t>(j * grid.cells(0) + i)];
  };
  std::vector<std::array<int, 2>> queue{{i0, j0}};
  mark(i0, j0) = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto [i, j] = queue[q];
    const double w = overlap(0, i) * overlap(1, j);
    patch.cells.push_back(grid.cell_index(i, j, k0));
    weights.push_back(w);
    for (int axis = 0; axis < 2; ++axis) {
      for (int step : {-1, 1}) {
        std::array<int, 2> next{i, j};
        next[static_cast<std::size_t>(axis)] += step;
        const auto [ni, nj] = next;
        if (ni < 0 || nj < 0 || ni >= grid.cells(0) || nj >= grid.cells(1) || mark(ni, nj)) {
          continue;
        }
        // The face between the two cells: the upper one's lower face.
        const int f = grid.face_index(axis, std::max(i, ni), std::max(j, nj), k0);
        if (faces.kind(axis, f) != FaceKind::kInterior || overlap(0, ni) * overlap(1, nj) <= 0.0) {
          continue;
        }
        mark(ni, nj) = 1;
        queue.push_back(next);
      }
    }
  }
  double total = 0.0;
  for (double w : weights) total += w;
  for (double w : weights) patch.areas.push_back(area * w / total);
  return patch;
}

}  // namespace seaflood::ns
