// What each face of the staggered grid is: an interior face between two fluid cells (its
// velocity is an unknown), a wall (velocity zero), or an open (atmospheric or hydrostatic)
// boundary face.
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/grid.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace seaflood::ns {

enum class FaceKind : std::uint8_t { kWall = 0, kInterior = 1, kOpen = 2 };

class FaceTopology {
 public:
  FaceTopology(const RectilinearGrid& grid, const DomainBoundaries& boundaries);

  FaceKind kind(int axis, int face) const { return static_cast<FaceKind>(kind_[axis][face]); }
  // Cells on the lower and upper side of face (i, j, k) normal to axis; -1 outside.
  // (Defined here: the solver's face loops call them for every face, every step.)
  int lower_cell(int axis, int i, int j, int k) const {
    std::array<int, 3> ijk{i, j, k};
    if (ijk[axis] == 0) return -1;
    --ijk[axis];
    return grid_->cell_index(ijk[0], ijk[1], ijk[2]);
  }
  int upper_cell(int axis, int i, int j, int k) const {
    if (std::array<int, 3>{i, j, k}[axis] == grid_->cells(axis)) return -1;
    return grid_->cell_index(i, j, k);
  }

 private:
  const RectilinearGrid* grid_;
  std::array<std::vector<std::uint8_t>, 3> kind_;
};

// One open (non-wall) face as the loops over faces need it.
struct OpenFace {
  int axis = 0;              // normal of the face
  int face = 0;              // index in the velocity array of that axis
  std::array<int, 3> ijk{};  // face position; ijk[axis] runs 0..cells(axis)
  FaceKind kind = FaceKind::kInterior;
  int lower = -1, upper = -1;  // cells either side, -1 outside the domain
  double area = 0.0;           // m^2, the open part (open_fraction x the face's area)
  double open_fraction = 1.0;  // RectilinearGrid::open_fraction
};

// Calls visit(const OpenFace&) for every face that is not a wall, axis by axis in
// face-index order: the one order every face sum of the solver uses, so that results
// are the same bit for bit whichever loop produced them.
template <class Visit>
void for_each_open_face(const RectilinearGrid& grid, const FaceTopology& faces, Visit&& visit) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto dims = grid.face_dims(axis);
    const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
    OpenFace of;
    of.axis = axis;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          of.face = grid.face_index(axis, i, j, k);
          of.kind = faces.kind(axis, of.face);
          if (of.kind == FaceKind::kWall) continue;
          of.ijk = {i, j, k};
          of.lower = faces.lower_cell(axis, i, j, k);
          of.upper = faces.upper_cell(axis, i, j, k);
          of.open_fraction = grid.open_fraction(axis, of.face);
          of.area = of.open_fraction * grid.widths(b1)[of.ijk[b1]] * grid.widths(b2)[of.ijk[b2]];
          visit(of);
        }
  }
}

}  // namespace seaflood::ns
