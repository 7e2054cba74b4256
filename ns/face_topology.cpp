// Classification of the staggered-grid faces (see face_topology.hpp).
#include "ns/face_topology.hpp"

namespace seaflood::ns {

FaceTopology::FaceTopology(const RectilinearGrid& grid, const DomainBoundaries& boundaries)
    : grid_(&grid) {
  for (int axis = 0; axis < 3; ++axis) {
    kind_[axis].assign(static_cast<std::size_t>(grid.face_count(axis)),
                       static_cast<std::uint8_t>(FaceKind::kWall));
    const auto dims = grid.face_dims(axis);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const int lower = lower_cell(axis, i, j, k);
          const int upper = upper_cell(axis, i, j, k);
          const bool lower_fluid = lower >= 0 && !grid.is_solid(lower);
          const bool upper_fluid = upper >= 0 && !grid.is_solid(upper);
          FaceKind kind = FaceKind::kWall;
          if (grid.is_blocked_face(axis, grid.face_index(axis, i, j, k))) {
            kind = FaceKind::kWall;  // a plate (zero-thickness wall)
          } else if (lower_fluid && upper_fluid) {
            kind = FaceKind::kInterior;
          } else if ((lower < 0 && upper_fluid && is_open(boundaries.at(axis, false))) ||
                     (upper < 0 && lower_fluid && is_open(boundaries.at(axis, true)))) {
            kind = FaceKind::kOpen;
          }
          kind_[axis][grid.face_index(axis, i, j, k)] = static_cast<std::uint8_t>(kind);
        }
  }
}

}  // namespace seaflood::ns
