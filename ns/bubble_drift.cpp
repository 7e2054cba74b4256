// Drift flux of the volume fraction along the apparent gravity (ns/bubble_drift.hpp).
#include "ns/bubble_drift.hpp"

#include <algorithm>
#include <cmath>

namespace seaflood::ns {

namespace {

// alpha as the drift sees it: within e of pure water or air, pure (bubble_drift.hpp).
double drift_alpha(double alpha, double e) {
  return e > 0.0 ? std::clamp((alpha - e) / (1.0 - 2.0 * e), 0.0, 1.0) : alpha;
}

// e of a cell with the given aspect ratios, q the other axes' |g_b / g_axis|.
double resolved_surface_margin(const std::array<double, 2>& aspect,
                               const std::array<double, 2>& q) {
  return std::min(0.25 * (aspect[0] * q[0] + aspect[1] * q[1]), 0.2);
}

double mixture_flux(double alpha) {
  const double a = std::clamp(alpha, 0.0, 1.0);
  return a * (1.0 - a);
}

}  // namespace

double drift_godunov_flux(double from, double to) {
  if (from <= to) return std::min(mixture_flux(from), mixture_flux(to));
  if (to <= 0.5 && from >= 0.5) return 0.25;  // f's maximum lies between them
  return std::max(mixture_flux(from), mixture_flux(to));
}

BubbleDriftTransport::BubbleDriftTransport(const RectilinearGrid& grid, const FaceTopology& faces)
    : volume_(grid.cell_count()) {
  for (int cell = 0; cell < grid.cell_count(); ++cell) {
    const auto [i, j, k] = grid.cell_ijk(cell);
    volume_[cell] = grid.cell_volume(i, j, k);
  }
  std::array<Eigen::VectorXd, 3> area_sum;
  for (auto& a : area_sum) a.setZero(grid.cell_count());
  for_each_open_face(grid, faces, [&](const OpenFace& of) {
    if (of.kind != FaceKind::kInterior || of.lower < 0 || of.upper < 0 || !(of.area > 0.0)) return;
    const int b1 = (of.axis + 1) % 3, b2 = (of.axis + 2) % 3;
    auto aspect = [&](int cell) -> std::array<double, 2> {
      const auto ijk = grid.cell_ijk(cell);
      const double along = grid.widths(of.axis)[ijk[of.axis]];
      return {grid.widths(b1)[ijk[b1]] / along, grid.widths(b2)[ijk[b2]] / along};
    };
    faces_[of.axis].push_back(
        {of.face, of.lower, of.upper, of.area, aspect(of.lower), aspect(of.upper)});
    area_sum[of.axis][of.lower] += of.area;
    area_sum[of.axis][of.upper] += of.area;
  });
  for (int axis = 0; axis < 3; ++axis) {
    largest_rate_[axis] = (area_sum[axis].array() / volume_.array()).maxCoeff();
  }
}

int BubbleDriftTransport::advance(const BubbleDrift& drift, const Eigen::Vector3d& gravity,
                                  double dt, Eigen::VectorXd& alpha,
                                  std::array<Eigen::VectorXd, 3>& passed) {
  if (!(drift.slip_speed > 0.0) || !(dt > 0.0) || !(gravity.norm() > 0.0)) return 0;
  int axis = 0;
  gravity.cwiseAbs().maxCoeff(&axis);
  const std::vector<DriftFace>& list = faces_[axis];
  if (list.empty()) return 0;
  const bool forward = gravity[axis] > 0.0;  // the water drifts towards +axis
  const std::array<double, 2> q = {std::abs(gravity[(axis + 1) % 3] / gravity[axis]),
                                   std::abs(gravity[(axis + 2) % 3] / gravity[axis])};
  const bool oblique = q[0] > 0.0 || q[1] > 0.0;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(2.0 * dt * drift.slip_speed * largest_rate_[axis])));
  const double volume_rate = drift.slip_speed * dt / steps;  // m per sub-step
  flux_.resize(list.size());
  Eigen::VectorXd& moved = passed[axis];
  for (int step = 0; step < steps; ++step) {
    // All fluxes from the same alpha, then applied: the monotone update (with e <= 0.2 the
    // mapped alpha's slope is at most 1 / 0.6, so the cell rate 1/2 keeps it monotone).
    for (std::size_t f = 0; f < list.size(); ++f) {
      const DriftFace& d = list[f];
      const int from = forward ? d.lower : d.upper, to = forward ? d.upper : d.lower;
      double a_from = alpha[from], a_to = alpha[to];
      if (oblique) {
        const double e_lower = resolved_surface_margin(d.lower_aspect, q);
        const double e_upper = resolved_surface_margin(d.upper_aspect, q);
        a_from = drift_alpha(a_from, forward ? e_lower : e_upper);
        a_to = drift_alpha(a_to, forward ? e_upper : e_lower);
      }
      flux_[f] = volume_rate * d.area * drift_godunov_flux(a_from, a_to);
    }
    for (std::size_t f = 0; f < list.size(); ++f) {
      if (flux_[f] == 0.0) continue;
      const DriftFace& d = list[f];
      const int from = forward ? d.lower : d.upper, to = forward ? d.upper : d.lower;
      alpha[from] -= flux_[f] / volume_[from];
      alpha[to] += flux_[f] / volume_[to];
      moved[d.face] += forward ? flux_[f] : -flux_[f];
    }
  }
  return steps;
}

}  // namespace seaflood::ns
