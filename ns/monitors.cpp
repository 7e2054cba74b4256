// Monitors of the NS solution (see monitors.hpp).
#include "ns/monitors.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace seaflood::ns {

namespace {

int locate_cell(const Eigen::VectorXd& nodes, double x, const char* what) {
  if (x < nodes[0] || x > nodes[nodes.size() - 1]) {
    throw std::invalid_argument(std::string(what) + " " + std::to_string(x) +
                                " lies outside the grid [" + std::to_string(nodes[0]) + ", " +
                                std::to_string(nodes[nodes.size() - 1]) + "]");
  }
  const auto it = std::upper_bound(nodes.data(), nodes.data() + nodes.size(), x);
  return std::clamp(static_cast<int>(it - nodes.data()) - 1, 0, static_cast<int>(nodes.size()) - 2);
}

// Lower centre index and weight of the upper one for linear interpolation along an axis.
std::pair<int, double> centre_weights(const Eigen::VectorXd& centres, double x) {
  const int n = static_cast<int>(centres.size());
  if (n == 1 || x <= centres[0]) return {0, 0.0};
  if (x >= centres[n - 1]) return {n - 2, 1.0};
  const auto it = std::upper_bound(centres.data(), centres.data() + n, x);
  const int lo = static_cast<int>(it - centres.data()) - 1;
  return {lo, (x - centres[lo]) / (centres[lo + 1] - centres[lo])};
}

}  // namespace

double water_height(const RectilinearGrid& grid, const Eigen::VectorXd& alpha, double x, double y) {
  const int i = locate_cell(grid.nodes(0), x, "water-height probe x");
  const int j = locate_cell(grid.nodes(1), y, "water-height probe y");
  double height = 0.0;
  for (int k = 0; k < grid.cells(2); ++k) {
    const int c = grid.cell_index(i, j, k);
    if (!grid.is_solid(c)) height += std::clamp(alpha[c], 0.0, 1.0) * grid.widths(2)[k];
  }
  return height;
}

double pressure_at(const RectilinearGrid& grid, const Eigen::VectorXd& pressure,
                   const Eigen::Vector3d& point) {
  static constexpr const char* kWhat[3] = {"pressure probe x", "pressure probe y",
                                           "pressure probe z"};
  std::array<std::pair<int, double>, 3> w;
  for (int axis = 0; axis < 3; ++axis) {
    locate_cell(grid.nodes(axis), point[axis], kWhat[axis]);
    w[axis] = centre_weights(grid.centres(axis), point[axis]);
  }
  double value = 0.0, weight_sum = 0.0;
  for (int dk = 0; dk <= 1; ++dk)
    for (int dj = 0; dj <= 1; ++dj)
      for (int di = 0; di <= 1; ++di) {
        const int i = std::min(w[0].first + di, grid.cells(0) - 1);
        const int j = std::min(w[1].first + dj, grid.cells(1) - 1);
        const int k = std::min(w[2].first + dk, grid.cells(2) - 1);
        const double weight = (di ? w[0].second : 1.0 - w[0].second) *
                              (dj ? w[1].second : 1.0 - w[1].second) *
                              (dk ? w[2].second : 1.0 - w[2].second);
        const int c = grid.cell_index(i, j, k);
        if (weight == 0.0 || grid.is_solid(c)) continue;
        value += weight * pressure[c];
        weight_sum += weight;
      }
  return weight_sum > 0.0 ? value / weight_sum : 0.0;
}

Eigen::Vector3d wall_pressure_force(const RectilinearGrid& grid, const Eigen::VectorXd& pressure,
                                    Side side, const Eigen::Vector3d& lower,
                                    const Eigen::Vector3d& upper) {
  const int axis = static_cast<int>(side) / 2;
  const bool at_upper = static_cast<int>(side) % 2 == 1;
  const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  std::array<int, 3> ijk{};
  ijk[axis] = at_upper ? grid.cells(axis) - 1 : 0;
  for (ijk[b2] = 0; ijk[b2] < grid.cells(b2); ++ijk[b2])
    for (ijk[b1] = 0; ijk[b1] < grid.cells(b1); ++ijk[b1]) {
      const double y1 = grid.centres(b1)[ijk[b1]], y2 = grid.centres(b2)[ijk[b2]];
      if (y1 < lower[b1] || y1 > upper[b1] || y2 < lower[b2] || y2 > upper[b2]) continue;
      const int c = grid.cell_index(ijk[0], ijk[1], ijk[2]);
      if (grid.is_solid(c)) continue;
      const double area = grid.widths(b1)[ijk[b1]] * grid.widths(b2)[ijk[b2]];
      force[axis] += (at_upper ? 1.0 : -1.0) * pressure[c] * area;
    }
  return force;
}

namespace {

bool in_box(const Eigen::Vector3d& point, const Eigen::Vector3d& lower,
            const Eigen::Vector3d& upper) {
  return (point.array() >= lower.array()).all() && (point.array() <= upper.array()).all();
}

Eigen::Vector3d face_centre(const RectilinearGrid& grid, int axis, const std::array<int, 3>& ijk) {
  Eigen::Vector3d centre;
  for (int a = 0; a < 3; ++a) {
    centre[a] = a == axis ? grid.nodes(a)[ijk[a]] : grid.centres(a)[ijk[a]];
  }
  return centre;
}

}  // namespace

WallLoad wall_load(const RectilinearGrid& grid, const FaceTopology& faces,
                   const Eigen::VectorXd& pressure, const Eigen::VectorXd& density,
                   const Eigen::Vector3d& acceleration, const Eigen::Vector3d& lower,
                   const Eigen::Vector3d& upper, int side, const Eigen::Vector3d& about,
                   const std::vector<std::uint8_t>* wetted_by) {
  WallLoad load;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == 1 && grid.two_dimensional()) continue;
    if (side >= 0 && side / 2 != axis) continue;
    const auto dims = grid.face_dims(axis);
    const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const std::array<int, 3> ijk{i, j, k};
          if (side >= 0 && ijk[axis] != (side % 2 == 1 ? grid.cells(axis) : 0)) continue;
          const int face = grid.face_index(axis, i, j, k);
          const FaceKind kind = faces.kind(axis, face);
          // The plate's share of a partly open interior face (RectilinearGrid::open_fraction).
          const double plate_share =
              kind == FaceKind::kInterior ? 1.0 - grid.open_fraction(axis, face) : 1.0;
          if (kind == FaceKind::kOpen ||
              (kind == FaceKind::kInterior && wetted_by == nullptr && plate_share == 0.0)) {
            continue;
          }
          const int lo = faces.lower_cell(axis, i, j, k), up = faces.upper_cell(axis, i, j, k);
          const bool lo_fluid =
              lo >= 0 && !grid.is_solid(lo) && (wetted_by == nullptr || (*wetted_by)[lo] != 0);
          const bool up_fluid =
              up >= 0 && !grid.is_solid(up) && (wetted_by == nullptr || (*wetted_by)[up] != 0);
          if (!lo_fluid && !up_fluid) continue;  // inside a solid, or not wetted by those cells
          // An interior face is loaded whole where it bounds the wetted cells (lo_fluid !=
          // up_fluid): a compartment's damage opening to the sea. Between two wetted cells
          // only the plate's share of a partly open face is loaded, from both sides.
          if (kind == FaceKind::kInterior && lo_fluid == up_fluid && plate_share == 0.0) continue;
          const Eigen::Vector3d centre = face_centre(grid, axis, ijk);
          if (!in_box(centre, lower, upper)) continue;
          const double area =
              (kind == FaceKind::kInterior && lo_fluid == up_fluid ? plate_share : 1.0) *
              grid.widths(b1)[ijk[b1]] * grid.widths(b2)[ijk[b2]];
          // Each wetted side of the face pushes on it: one side for a wall face of a solid
          // cell or the domain, both sides for a plate (a blocked face between two fluid
          // cells), whose load is the pressure difference across it.
          Eigen::Vector3d force = Eigen::Vector3d::Zero();
          for (const bool from_lower : {true, false}) {
            if (!(from_lower ? lo_fluid : up_fluid)) continue;
            const int cell = from_lower ? lo : up;
            const double normal = from_lower ? 1.0 : -1.0;  // out of the fluid along axis
            const double half = 0.5 * grid.widths(axis)[from_lower ? ijk[axis] - 1 : ijk[axis]];
            const double p_wall =
                pressure[cell] + density[cell] * normal * acceleration[axis] * half;
            force[axis] += normal * p_wall * area;
          }
          load.force += force;
          load.moment += (centre - about).cross(force);
        }
  }
  return load;
}

OpenSideFlow open_side_flow(const RectilinearGrid& grid, const FaceTopology& faces,
                            const std::array<Eigen::VectorXd, 3>& velocity,
                            const Eigen::VectorXd& alpha, const OpenBoundaryValues& open, Side side,
                            const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                            const std::array<Eigen::VectorXd, 3>* passed) {
  const int s = static_cast<int>(side);
  const int axis = s / 2;
  const bool at_upper = s % 2 == 1;
  const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
  OpenSideFlow flow;
  std::array<int, 3> ijk{};
  ijk[axis] = at_upper ? grid.cells(axis) : 0;
  for (ijk[b2] = 0; ijk[b2] < grid.cells(b2); ++ijk[b2])
    for (ijk[b1] = 0; ijk[b1] < grid.cells(b1); ++ijk[b1]) {
      const int f = grid.face_index(axis, ijk[0], ijk[1], ijk[2]);
      if (faces.kind(axis, f) != FaceKind::kOpen) continue;
      if (!in_box(face_centre(grid, axis, ijk), lower, upper)) continue;
      const int inside = at_upper ? faces.lower_cell(axis, ijk[0], ijk[1], ijk[2])
                                  : faces.upper_cell(axis, ijk[0], ijk[1], ijk[2]);
      const double area =
          grid.open_fraction(axis, f) * grid.widths(b1)[ijk[b1]] * grid.widths(b2)[ijk[b2]];
      const double inflow = (at_upper ? -1.0 : 1.0) * velocity[axis][f] * area;
      // The same choice of alpha as CicsamAdvection::advance on an open face.
      const double alpha_f = inflow > 0.0
                                 ? (axis == 2 ? 0.0 : open.inflow_alpha(axis, f, at_upper, ijk[2]))
                                 : alpha[inside];
      flow.volume += inflow;
      flow.water += inflow * alpha_f;
      if (passed != nullptr) flow.passed_water += (at_upper ? -1.0 : 1.0) * (*passed)[axis][f];
    }
  return flow;
}

WaterInventory water_inventory(const RectilinearGrid& grid, const Eigen::VectorXd& alpha) {
  WaterInventory inventory;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int c = 0; c < grid.cell_count(); ++c) {
    if (grid.is_solid(c)) continue;
    const auto [i, j, k] = grid.cell_ijk(c);
    const double water = alpha[c] * grid.cell_volume(i, j, k);
    inventory.volume += water;
    moment += water * grid.cell_centre(i, j, k);
  }
  if (inventory.volume > 0.0) inventory.centroid = moment / inventory.volume;
  return inventory;
}

WaterInventory water_inventory(const RectilinearGrid& grid, const Eigen::VectorXd& alpha,
                               const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  WaterInventory inventory;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int c = 0; c < grid.cell_count(); ++c) {
    if (grid.is_solid(c)) continue;
    const auto [i, j, k] = grid.cell_ijk(c);
    const Eigen::Vector3d centre = grid.cell_centre(i, j, k);
    if (!in_box(centre, lower, upper)) continue;
    const double water = alpha[c] * grid.cell_volume(i, j, k);
    inventory.volume += water;
    moment += water * centre;
  }
  if (inventory.volume > 0.0) inventory.centroid = moment / inventory.volume;
  return inventory;
}

int nearest_node(const RectilinearGrid& grid, int axis, double at) {
  const auto& nodes = grid.nodes(axis);
  Eigen::Index best = 0;
  (nodes.array() - at).abs().minCoeff(&best);
  return static_cast<int>(best);
}

OpenSideFlow section_flow(const RectilinearGrid& grid, const FaceTopology& faces,
                          const std::array<Eigen::VectorXd, 3>& velocity,
                          const Eigen::VectorXd& alpha, int axis, double at,
                          const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                          const std::array<Eigen::VectorXd, 3>* passed) {
  const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
  OpenSideFlow flow;
  std::array<int, 3> ijk{};
  ijk[axis] = nearest_node(grid, axis, at);
  for (ijk[b2] = 0; ijk[b2] < grid.cells(b2); ++ijk[b2])
    for (ijk[b1] = 0; ijk[b1] < grid.cells(b1); ++ijk[b1]) {
      const int f = grid.face_index(axis, ijk[0], ijk[1], ijk[2]);
      if (faces.kind(axis, f) != FaceKind::kInterior) continue;
      if (!in_box(face_centre(grid, axis, ijk), lower, upper)) continue;
      const double area =
          grid.open_fraction(axis, f) * grid.widths(b1)[ijk[b1]] * grid.widths(b2)[ijk[b2]];
      const double q = velocity[axis][f] * area;
      const int donor = q >= 0.0 ? faces.lower_cell(axis, ijk[0], ijk[1], ijk[2])
                                 : faces.upper_cell(axis, ijk[0], ijk[1], ijk[2]);
      flow.volume += q;
      flow.water += q * alpha[donor];
      if (passed != nullptr) flow.passed_water += (*passed)[axis][f];
    }
  return flow;
}

double surge_front(const RectilinearGrid& grid, const Eigen::VectorXd& alpha) {
  int last = -1;
  for (int i = 0; i < grid.cells(0); ++i)
    if (alpha[grid.cell_index(i, 0, 0)] > 0.5) last = i;
  if (last < 0) return grid.nodes(0)[0];
  double front = grid.nodes(0)[last + 1];
  if (last + 1 < grid.cells(0)) {
    front +=
        std::clamp(alpha[grid.cell_index(last + 1, 0, 0)], 0.0, 1.0) * grid.widths(0)[last + 1];
  }
  return front;
}

}  // namespace seaflood::ns
