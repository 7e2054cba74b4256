// Rectilinear grid construction and index helpers (see grid.hpp).
#include "ns/grid.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace seaflood::ns {

namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

void check_axis(const Eigen::VectorXd& nodes, int axis) {
  const std::string name = kAxisNames[axis];
  if (nodes.size() < 2) {
    throw std::invalid_argument("grid axis " + name +
                                ": needs at least two node coordinates, got " +
                                std::to_string(nodes.size()));
  }
  for (Eigen::Index n = 1; n < nodes.size(); ++n) {
    if (!(nodes[n] > nodes[n - 1])) {
      throw std::invalid_argument(
          "grid axis " + name + ": node coordinates must increase strictly, but node " +
          std::to_string(n) + " (" + std::to_string(nodes[n]) + ") does not exceed node " +
          std::to_string(n - 1) + " (" + std::to_string(nodes[n - 1]) + ")");
    }
  }
}

}  // namespace

RectilinearGrid::RectilinearGrid(Eigen::VectorXd x_nodes, Eigen::VectorXd y_nodes,
                                 Eigen::VectorXd z_nodes)
    : nodes_{std::move(x_nodes), std::move(y_nodes), std::move(z_nodes)} {
  for (int axis = 0; axis < 3; ++axis) {
    check_axis(nodes_[axis], axis);
    const Eigen::Index n = nodes_[axis].size() - 1;
    cell_counts_[axis] = static_cast<int>(n);
    widths_[axis] = nodes_[axis].tail(n) - nodes_[axis].head(n);
    centres_[axis] = 0.5 * (nodes_[axis].tail(n) + nodes_[axis].head(n));
  }
  cell_strides_ = {1, cell_counts_[0], cell_counts_[0] * cell_counts_[1]};
  solid_.assign(static_cast<std::size_t>(cell_count()), 0);
  for (int axis = 0; axis < 3; ++axis)
    blocked_[axis].assign(static_cast<std::size_t>(face_count(axis)), 0);
}

long RectilinearGrid::blocked_face_count() const {
  long count = 0;
  for (const auto& mask : blocked_)
    for (auto b : mask) count += b;
  return count;
}

RectilinearGrid RectilinearGrid::uniform(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                         const std::array<int, 3>& cells) {
  std::array<Eigen::VectorXd, 3> nodes;
  for (int axis = 0; axis < 3; ++axis) {
    if (cells[axis] < 1) {
      throw std::invalid_argument(std::string("grid axis ") + kAxisNames[axis] +
                                  ": needs at least one cell");
    }
    nodes[axis] = Eigen::VectorXd::LinSpaced(cells[axis] + 1, lower[axis], upper[axis]);
  }
  return RectilinearGrid(nodes[0], nodes[1], nodes[2]);
}

int RectilinearGrid::cell_containing(const Eigen::Vector3d& point) const {
  std::array<int, 3> ijk{};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::VectorXd& n = nodes_[axis];
    const double x = point[axis];
    if (!(x >= n[0] && x <= n[n.size() - 1])) return -1;
    const auto upper = std::upper_bound(n.data(), n.data() + n.size(), x);
    ijk[axis] = std::clamp(static_cast<int>(upper - n.data()) - 1, 0, cell_counts_[axis] - 1);
  }
  return cell_index(ijk[0], ijk[1], ijk[2]);
}

void RectilinearGrid::set_open_fraction(int axis, int i, int j, int k, double share) {
  const int face = face_index(axis, i, j, k);
  blocked_[axis][face] = share <= 0.0 ? 1 : 0;
  const double open = share > 0.0 && share < 1.0 ? share : 1.0;
  if (open < 1.0 && open_fraction_[axis].empty()) {
    open_fraction_[axis].assign(static_cast<std::size_t>(face_count(axis)), 1.0);
  }
  if (open_fraction_[axis].empty()) return;
  double& stored = open_fraction_[axis][face];
  partly_open_count_ += (open < 1.0 ? 1 : 0) - (stored < 1.0 ? 1 : 0);
  stored = open;
}

int RectilinearGrid::face_count(int axis) const {
  const auto dims = face_dims(axis);
  return dims[0] * dims[1] * dims[2];
}

double RectilinearGrid::min_width() const {
  double smallest = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (cell_counts_[axis] > 1 || axis != 1)
      smallest = std::min(smallest, widths_[axis].minCoeff());
  }
  return smallest;
}

}  // namespace seaflood::ns
