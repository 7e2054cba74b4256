// Rectilinear finite-volume grid of the NS solver: per-axis node coordinates (non-uniform
// spacing allowed), a solid-cell mask, and the index maps of the staggered (MAC) layout.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <vector>

namespace seaflood::ns {

// Cells (i, j, k) along x, y, z; a 2-D (x-z) grid has one cell along y. Cell-centred
// fields (alpha, p) are indexed by cell_index; the velocity component along `axis` lives
// on the faces normal to that axis, indexed by face_index(axis, i, j, k) with the index
// along `axis` running 0..cells(axis) (faces 0 and cells(axis) lie on the domain boundary).
class RectilinearGrid {
 public:
  // Throws std::invalid_argument naming the axis when an axis has fewer than two nodes
  // or its coordinates do not strictly increase.
  RectilinearGrid(Eigen::VectorXd x_nodes, Eigen::VectorXd y_nodes, Eigen::VectorXd z_nodes);

  // Equal spacing: `cells` cells between `lower` and `upper` on each axis.
  static RectilinearGrid uniform(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                 const std::array<int, 3>& cells);

  int cells(int axis) const { return cell_counts_[axis]; }
  int cell_count() const { return cell_counts_[0] * cell_counts_[1] * cell_counts_[2]; }
  bool two_dimensional() const { return cell_counts_[1] == 1; }

  int cell_index(int i, int j, int k) const {
    return i + cell_counts_[0] * (j + cell_counts_[1] * k);
  }
  // Distance in the cell array between neighbours along `axis`.
  int cell_stride(int axis) const { return cell_strides_[axis]; }
  std::array<int, 3> cell_ijk(int cell) const {
    const int i = cell % cell_counts_[0];
    const int rest = cell / cell_counts_[0];
    return {i, rest % cell_counts_[1], rest / cell_counts_[1]};
  }
  // The cell whose box holds the point (a point on a node belongs to the cell above it, the
  // last node to the last cell); -1 outside the grid.
  int cell_containing(const Eigen::Vector3d& point) const;

  std::array<int, 3> face_dims(int axis) const {
    std::array<int, 3> dims = cell_counts_;
    ++dims[axis];
    return dims;
  }
  int face_count(int axis) const;
  int face_index(int axis, int i, int j, int k) const {
    const auto dims = face_dims(axis);
    return i + dims[0] * (j + dims[1] * k);
  }
  // Distance in the face array of component `axis` between neighbours along `direction`.
  int face_stride(int axis, int direction) const {
    const auto dims = face_dims(axis);
    if (direction == 0) return 1;
    if (direction == 1) return dims[0];
    return dims[0] * dims[1];
  }

  const Eigen::VectorXd& nodes(int axis) const { return nodes_[axis]; }
  const Eigen::VectorXd& centres(int axis) const { return centres_[axis]; }
  const Eigen::VectorXd& widths(int axis) const { return widths_[axis]; }
  Eigen::Vector3d cell_centre(int i, int j, int k) const {
    return {centres_[0][i], centres_[1][j], centres_[2][k]};
  }
  Eigen::Vector3d cell_centre(int cell) const {
    const auto [i, j, k] = cell_ijk(cell);
    return cell_centre(i, j, k);
  }
  double cell_volume(int i, int j, int k) const {
    return widths_[0][i] * widths_[1][j] * widths_[2][k];
  }
  // Smallest cell width over all axes that have more than one cell (for time-step limits).
  double min_width() const;

  // Solid cells are walls or obstacles: no fluid, no unknowns; the faces between a solid
  // and a fluid cell are no-slip walls.
  void set_solid(int i, int j, int k, bool solid = true) {
    solid_[cell_index(i, j, k)] = solid ? 1 : 0;
  }
  bool is_solid(int cell) const { return solid_[cell] != 0; }
  const std::vector<std::uint8_t>& solid_mask() const { return solid_; }

  // A blocked face is a zero-thickness wall (a plate: a deck, a bulkhead, the shell) on the
  // face normal to `axis` at face position (i, j, k), ijk[axis] in 0..cells(axis): no flow
  // through it and no-slip on both sides, while the cells either side stay fluid. An
  // opening in a plate is the set of its faces left unblocked (DESIGN.md, ns/).
  void set_blocked_face(int axis, int i, int j, int k, bool blocked = true) {
    blocked_[axis][face_index(axis, i, j, k)] = blocked ? 1 : 0;
  }
  bool is_blocked_face(int axis, int face) const { return blocked_[axis][face] != 0; }
  const std::vector<std::uint8_t>& blocked_mask(int axis) const { return blocked_[axis]; }
  // Number of blocked faces over all axes.
  long blocked_face_count() const;

  // A partly open face (an opening whose edge cuts the face, or smaller than it): the share
  // of its area that is open, 1 for every face not set. The solver's face sums (volume flux,
  // the pressure equation's coefficient, the flow monitors) take share x area, area
  // porosity at the faces as in Hirt and Sicilian's FAVOR (1985); the face's velocity is the
  // velocity through the open part, and the rest of the face is a plate, loaded as one
  // (ns::wall_load). A share <= 0 blocks the face, >= 1 opens it whole; docs/architecture.md.
  void set_open_fraction(int axis, int i, int j, int k, double share);
  double open_fraction(int axis, int face) const {
    return open_fraction_[axis].empty() ? 1.0 : open_fraction_[axis][face];
  }
  // Whether any face is partly open.
  bool has_partly_open_faces() const { return partly_open_count_ > 0; }

 private:
  std::array<Eigen::VectorXd, 3> nodes_, centres_, widths_;
  std::array<int, 3> cell_counts_{};
  std::array<int, 3> cell_strides_{};
  std::vector<std::uint8_t> solid_;
  std::array<std::vector<std::uint8_t>, 3> blocked_;
  std::array<std::vector<double>, 3> open_fraction_;  // empty until a face is partly open
  long partly_open_count_ = 0;
};

}  // namespace seaflood::ns
