// Variable-density pressure projection (see projection.hpp).
#include "ns/projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seaflood::ns {

PressureProjection::PressureProjection(const RectilinearGrid& grid, const FaceTopology& faces,
                                       std::unique_ptr<PressureSolver> solver,
                                       const std::array<bool, 6>& prescribed_sides)
    : grid_(grid), solver_(std::move(solver)) {
  row_of_cell_.assign(static_cast<size_t>(grid.cell_count()), -1);
  for (int c = 0; c < grid.cell_count(); ++c) {
    if (grid.is_solid(c)) continue;
    row_of_cell_[c] = static_cast<int>(cell_of_row_.size());
    cell_of_row_.push_back(c);
  }
  const int rows = static_cast<int>(cell_of_row_.size());
  if (rows == 0) throw std::invalid_argument("pressure projection: the grid has no fluid cell");

  std::vector<Eigen::Triplet<double>> triplets;
  for (int r = 0; r < rows; ++r) triplets.emplace_back(r, r, 1.0);
  for_each_open_face(grid, faces, [&](const OpenFace& of) {
    FaceEntry e{of.axis,
                of.face,
                of.lower >= 0 ? row_of_cell_[of.lower] : -1,
                of.upper >= 0 ? row_of_cell_[of.upper] : -1,
                of.area,
                0.0,
                -1,
                -1,
                -1,
                -1,
                false};
    const int ia = of.ijk[of.axis];
    if (of.kind != FaceKind::kInterior &&
        prescribed_sides[static_cast<std::size_t>(side_index(of.axis, of.lower >= 0))]) {
      e.prescribed = true;  // its flux only: no coefficient, no Dirichlet pressure
    } else if (of.kind == FaceKind::kInterior) {
      e.distance = grid.centres(of.axis)[ia] - grid.centres(of.axis)[ia - 1];
      triplets.emplace_back(e.lower_row, e.upper_row, 0.0);
      triplets.emplace_back(e.upper_row, e.lower_row, 0.0);
    } else {
      e.distance = 0.5 * grid.widths(of.axis)[of.lower >= 0 ? ia - 1 : ia];
      side_entries_.push_back(
          {static_cast<int>(entries_.size()), side_index(of.axis, of.lower >= 0), of.ijk[2], 0.0});
    }
    entries_.push_back(e);
  });
  matrix_.resize(rows, rows);
  matrix_.setFromTriplets(triplets.begin(), triplets.end());
  matrix_.makeCompressed();
  const double* base = matrix_.valuePtr();
  auto slot = [&](int r, int c) { return static_cast<int>(&matrix_.coeffRef(r, c) - base); };
  for (FaceEntry& e : entries_) {
    if (e.lower_row >= 0) e.lower_diag = slot(e.lower_row, e.lower_row);
    if (e.upper_row >= 0) e.upper_diag = slot(e.upper_row, e.upper_row);
    if (e.lower_row >= 0 && e.upper_row >= 0) {
      e.off_lu = slot(e.lower_row, e.upper_row);
      e.off_ul = slot(e.upper_row, e.lower_row);
    }
  }
  diagonal_slot_.resize(static_cast<size_t>(rows));
  row_volume_.resize(static_cast<size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    diagonal_slot_[r] = slot(r, r);
    const auto [i, j, k] = grid.cell_ijk(cell_of_row_[r]);
    row_volume_[r] = grid.cell_volume(i, j, k);
  }
  // Components of the interior-face graph (union-find), and a reference row for each one
  // without an open face: the last row of the component, the top corner of a tank as
  // before when the whole domain is one closed component.
  std::vector<int> parent(static_cast<size_t>(rows));
  for (int r = 0; r < rows; ++r) parent[r] = r;
  auto find = [&](int r) {
    while (parent[r] != r) r = parent[r] = parent[parent[r]];
    return r;
  };
  for (const FaceEntry& e : entries_) {
    if (e.lower_row >= 0 && e.upper_row >= 0) {
      const int a = find(e.lower_row), b = find(e.upper_row);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  component_of_row_.assign(static_cast<size_t>(rows), -1);
  std::vector<int> component_of_root(static_cast<size_t>(rows), -1);
  int components = 0;
  for (int r = 0; r < rows; ++r) {
    const int root = find(r);
    if (component_of_root[root] < 0) component_of_root[root] = components++;
    component_of_row_[r] = component_of_root[root];
  }
  std::vector<char> open_component(static_cast<size_t>(components), 0);
  for (const FaceEntry& e : entries_) {
    if ((e.lower_row < 0 || e.upper_row < 0) && !e.prescribed) {
      open_component[component_of_row_[e.lower_row >= 0 ? e.lower_row : e.upper_row]] = 1;
    }
  }
  reference_of_component_.assign(static_cast<size_t>(components), -1);
  std::vector<int> last_row(static_cast<size_t>(components), -1);
  for (int r = 0; r < rows; ++r) last_row[component_of_row_[r]] = r;
  for (int c = 0; c < components; ++c) {
    if (open_component[c]) continue;
    reference_of_component_[c] = static_cast<int>(reference_rows_.size());
    reference_rows_.push_back(last_row[c]);
    reference_diags_.push_back(slot(last_row[c], last_row[c]));
  }
  component_air_.assign(static_cast<size_t>(components), 0.0);
  component_laplacian_.assign(static_cast<size_t>(components), 0.0);
  rhs_.setZero(rows);
  solution_.setZero(rows);
}

void PressureProjection::assemble(const MixtureProperties& mixture, double dt,
                                  const std::array<Eigen::VectorXd, 3>& velocity,
                                  const OpenBoundaryValues* open, const AirTerms* air,
                                  const Eigen::VectorXd* old_pressure,
                                  const std::array<Eigen::VectorXd, 3>* last_velocity) {
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  rhs_.setZero();
  const double inverse_dt = 1.0 / dt;
  for (const FaceEntry& e : entries_) {
    // Coefficient A_f / (rho_f d) of -div((1/rho_f) grad p) and the flux u*_f A_f.
    const double flux = velocity[e.axis][e.face] * e.area;
    if (e.prescribed) {
      rhs_[e.lower_row >= 0 ? e.lower_row : e.upper_row] +=
          (e.lower_row >= 0 ? -flux : flux) * inverse_dt;
      continue;
    }
    const double coefficient = e.area / (mixture.face_density[e.axis][e.face] * e.distance);
    if (e.lower_row >= 0) {
      values[e.lower_diag] += coefficient;
      rhs_[e.lower_row] -= flux * inverse_dt;  // outflow of the lower cell
    }
    if (e.upper_row >= 0) {
      values[e.upper_diag] += coefficient;
      rhs_[e.upper_row] += flux * inverse_dt;
    }
    if (e.off_lu >= 0) {
      values[e.off_lu] -= coefficient;
      values[e.off_ul] -= coefficient;
    }
  }
  // Dirichlet faces with p_b != 0: coefficient (p_c - p_b) in the row, p_b's part on the
  // right-hand side.
  for (SideEntry& s : side_entries_) {
    const FaceEntry& fe = entries_[s.entry];
    const double u = last_velocity != nullptr ? (*last_velocity)[fe.axis][fe.face] : 0.0;
    s.pressure = open != nullptr
                     ? open->projection_pressure(fe.axis, fe.face, s.side % 2 == 1, s.row_k, u)
                     : 0.0;
    if (s.pressure == 0.0) continue;
    const FaceEntry& e = entries_[s.entry];
    const double coefficient = e.area / (mixture.face_density[e.axis][e.face] * e.distance);
    rhs_[e.lower_row >= 0 ? e.lower_row : e.upper_row] += coefficient * s.pressure;
  }
  // Compressible air and vents (AirTerms): their diagonal, and its size against the
  // Laplacian's, which decides whether the reference cell is still needed.
  double air_diagonal = 0.0;
  std::fill(component_air_.begin(), component_air_.end(), 0.0);
  if (air != nullptr) {
    if (air->alpha == nullptr || old_pressure == nullptr) {
      throw std::invalid_argument("pressure projection: the air terms need alpha and p^n");
    }
    const Eigen::VectorXd& alpha = *air->alpha;
    const Eigen::VectorXd& p_old = *old_pressure;
    double laplacian_diagonal = 0.0;
    for (int slot : diagonal_slot_) laplacian_diagonal += values[slot];
    if (air->polytropic_index > 0.0) {
      const double scale = 1.0 / (air->polytropic_index * dt * dt);
      const double p_floor = AirTerms::kMinAbsoluteFraction * air->atmospheric_pressure;
      for (size_t r = 0; r < cell_of_row_.size(); ++r) {
        const int c = cell_of_row_[r];
        const double air_fraction = 1.0 - std::clamp(alpha[c], 0.0, 1.0);
        if (air_fraction <= 0.0) continue;
        const double p_abs = std::max(air->atmospheric_pressure + p_old[c], p_floor);
        const double coefficient = air_fraction * row_volume_[r] * scale / p_abs;
        values[diagonal_slot_[r]] += coefficient;
        rhs_[static_cast<Eigen::Index>(r)] += coefficient * p_old[c];
        air_diagonal += coefficient;
        component_air_[component_of_row_[r]] += coefficient;
      }
    }
    vent_secant_.assign(air->vents.size(), 0.0);
    for (size_t v = 0; v < air->vents.size(); ++v) {
      const AirTerms::VentCell& vent = air->vents[v];
      const int r = row_of_cell_.at(static_cast<size_t>(vent.cell));
      if (r < 0) throw std::invalid_argument("pressure projection: a vent in a solid cell");
      const double air_fraction = 1.0 - std::clamp(alpha[vent.cell], 0.0, 1.0);
      const double dp = std::max(std::abs(p_old[vent.cell] - vent.outside_pressure),
                                 AirTerms::kVentSmallPressure);
      const double secant = air_fraction * vent.discharge_coefficient * vent.area *
                            std::sqrt(2.0 / (air->air_density * dp));
      vent_secant_[v] = secant;
      values[diagonal_slot_[r]] += secant * inverse_dt;
      rhs_[r] += secant * inverse_dt * vent.outside_pressure;
      air_diagonal += secant * inverse_dt;
      component_air_[component_of_row_[r]] += secant * inverse_dt;
    }
    // A diagonal this small against the Laplacian's leaves the matrix numerically singular
    // (the air almost gone from a closed domain): keep the pin then.
    if (!(air_diagonal > 1e-12 * laplacian_diagonal)) air_diagonal = 0.0;
  }
  // Pin each closed component whose air terms are absent or too small against its
  // Laplacian (per component: a sealed pocket fixes its own level, not another's).
  pinned_ = false;
  if (!reference_rows_.empty()) {
    std::fill(component_laplacian_.begin(), component_laplacian_.end(), 0.0);
    for (size_t r = 0; r < diagonal_slot_.size(); ++r) {
      component_laplacian_[component_of_row_[r]] += values[diagonal_slot_[r]];
    }
    for (size_t c = 0; c < reference_of_component_.size(); ++c) {
      const int ref = reference_of_component_[c];
      if (ref < 0) continue;
      // (the Laplacian sum above includes the component's air diagonal: subtract it)
      const double laplacian = component_laplacian_[c] - component_air_[c];
      if (air_diagonal > 0.0 && component_air_[c] > 1e-12 * laplacian) continue;
      const double diagonal = values[reference_diags_[static_cast<size_t>(ref)]];
      values[reference_diags_[static_cast<size_t>(ref)]] += diagonal > 0.0 ? diagonal : 1.0;
      pinned_ = true;
    }
  }
}

void PressureProjection::project(const MixtureProperties& mixture, double dt,
                                 std::array<Eigen::VectorXd, 3>& velocity,
                                 Eigen::VectorXd& pressure, const OpenBoundaryValues* open,
                                 const AirTerms* air,
                                 const std::array<Eigen::VectorXd, 3>* last_velocity) {
  assemble(mixture, dt, velocity, open, air, &pressure, last_velocity);
  for (size_t r = 0; r < cell_of_row_.size(); ++r) solution_[r] = pressure[cell_of_row_[r]];
  solver_->solve(matrix_, rhs_, solution_);
  for (size_t r = 0; r < cell_of_row_.size(); ++r) pressure[cell_of_row_[r]] = solution_[r];
  vent_flows_.clear();
  if (air != nullptr) {
    for (size_t v = 0; v < air->vents.size(); ++v) {
      const AirTerms::VentCell& vent = air->vents[v];
      vent_flows_.push_back(vent_secant_[v] * (pressure[vent.cell] - vent.outside_pressure));
    }
  }
  // u = u* - dt / rho_f grad p on every non-wall face (p = 0 beyond an open face).
  for (const FaceEntry& e : entries_) {
    if (e.prescribed) continue;
    const double p_lower = e.lower_row >= 0 ? solution_[e.lower_row] : 0.0;
    const double p_upper = e.upper_row >= 0 ? solution_[e.upper_row] : 0.0;
    velocity[e.axis][e.face] -=
        dt / mixture.face_density[e.axis][e.face] * (p_upper - p_lower) / e.distance;
  }
  // ... and p_b instead of 0 beyond a hydrostatic side's face.
  for (const SideEntry& s : side_entries_) {
    if (s.pressure == 0.0) continue;
    const FaceEntry& e = entries_[s.entry];
    const double outside_upper = e.upper_row < 0 ? 1.0 : -1.0;
    velocity[e.axis][e.face] -=
        dt / mixture.face_density[e.axis][e.face] * outside_upper * s.pressure / e.distance;
  }
}

}  // namespace seaflood::ns
