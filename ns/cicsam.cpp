// CICSAM volume-fraction transport with flux-corrected transport limiting (see cicsam.hpp).
#include "ns/cicsam.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace seaflood::ns {

double cicsam_normalised_face_value(double alpha_tilde_donor, double courant_donor, double weight) {
  if (alpha_tilde_donor < 0.0 || alpha_tilde_donor > 1.0) return alpha_tilde_donor;  // upwind
  const double courant = std::max(courant_donor, 1e-12);
  // Eq. (B.26): HYPER-C, the compressive bound of the convection boundedness criterion.
  const double hyper_c = std::min(1.0, alpha_tilde_donor / courant);
  // Eq. (B.27): ULTIMATE-QUICKEST.
  const double ultimate_quickest = std::min(
      hyper_c,
      (8.0 * courant * alpha_tilde_donor + (1.0 - courant) * (6.0 * alpha_tilde_donor + 3.0)) /
          8.0);
  // Eq. (B.25).
  return weight * hyper_c + (1.0 - weight) * ultimate_quickest;
}

double hric_normalised_face_value(double alpha_tilde_donor, double courant_donor,
                                  double cos_theta) {
  if (alpha_tilde_donor < 0.0 || alpha_tilde_donor > 1.0) return alpha_tilde_donor;  // upwind
  // Bounded downwind (the normalised-variable diagram's upper bound at Co = 1/2).
  const double bounded = alpha_tilde_donor < 0.5 ? 2.0 * alpha_tilde_donor : 1.0;
  // Interface-orientation correction: compressive where the interface is normal to the
  // flow (cos theta = 1), upwind where it is parallel to it.
  const double root = std::sqrt(std::clamp(cos_theta, 0.0, 1.0));
  const double oriented = bounded * root + alpha_tilde_donor * (1.0 - root);
  // Courant-number correction.
  if (courant_donor < 0.3) return oriented;
  if (courant_donor > 0.7) return alpha_tilde_donor;
  return alpha_tilde_donor + (oriented - alpha_tilde_donor) * (0.7 - courant_donor) / 0.4;
}

CicsamAdvection::CicsamAdvection(const RectilinearGrid& grid, const FaceTopology& faces,
                                 FaceScheme scheme, TimeScheme time_scheme)
    : grid_(grid), faces_(faces), scheme_(scheme), time_scheme_(time_scheme) {
  const int n = grid.cell_count();
  volume_.resize(n);
  for (int c = 0; c < n; ++c) {
    const auto [i, j, k] = grid.cell_ijk(c);
    volume_[c] = grid.cell_volume(i, j, k);
  }
  cell_courant_.setZero(n);
  gradient_.setZero(3, n);
  for (int axis = 0; axis < 3; ++axis) {
    low_flux_[axis].setZero(grid.face_count(axis));
    antidiffusive_flux_[axis].setZero(grid.face_count(axis));
  }
}

void CicsamAdvection::advance(const std::array<Eigen::VectorXd, 3>& velocity, double dt,
                              Eigen::VectorXd& alpha, const OpenBoundaryValues* open) {
  donor_courant_and_gradient(velocity, dt, alpha);
  face_fluxes(velocity, dt, alpha, open);
  if (time_scheme_ == TimeScheme::kCrankNicolson) crank_nicolson_fluxes(alpha);
  limit_and_update(alpha);
}

void CicsamAdvection::donor_courant_and_gradient(const std::array<Eigen::VectorXd, 3>& velocity,
                                                 double dt, const Eigen::VectorXd& alpha) {
  const RectilinearGrid& g = grid_;
  const int n = g.cell_count();

  // Donor-cell Courant numbers, Eq. (5.15), and the interface normal grad(alpha) by
  // central differences (a missing neighbour is replaced by the cell itself).
  cell_courant_.setZero();
  gradient_.setZero();
  for_each_open_face(g, faces_, [&](const OpenFace& of) {
    const double q = velocity[of.axis][of.face] * of.area;
    if (q > 0.0 && of.lower >= 0) cell_courant_[of.lower] += q;
    if (q < 0.0 && of.upper >= 0) cell_courant_[of.upper] -= q;
  });
  cell_courant_.array() *= dt / volume_.array();

  for (int c = 0; c < n; ++c) {
    if (g.is_solid(c)) continue;
    const auto ijk = g.cell_ijk(c);
    for (int axis = 0; axis < 3; ++axis) {
      if (g.cells(axis) == 1) continue;
      std::array<int, 3> lo = ijk, hi = ijk;
      --lo[axis];
      ++hi[axis];
      const int f_lo = g.face_index(axis, ijk[0], ijk[1], ijk[2]);
      const int f_hi = g.face_index(axis, hi[0], hi[1], hi[2]);
      const bool has_lo = faces_.kind(axis, f_lo) == FaceKind::kInterior;
      const bool has_hi = faces_.kind(axis, f_hi) == FaceKind::kInterior;
      const double a_lo = has_lo ? alpha[c - g.cell_stride(axis)] : alpha[c];
      const double a_hi = has_hi ? alpha[c + g.cell_stride(axis)] : alpha[c];
      const double x_lo = has_lo ? g.centres(axis)[lo[axis]] : g.centres(axis)[ijk[axis]];
      const double x_hi = has_hi ? g.centres(axis)[hi[axis]] : g.centres(axis)[ijk[axis]];
      if (x_hi > x_lo) gradient_(axis, c) = (a_hi - a_lo) / (x_hi - x_lo);
    }
  }
}

void CicsamAdvection::face_fluxes(const std::array<Eigen::VectorXd, 3>& velocity, double dt,
                                  const Eigen::VectorXd& alpha, const OpenBoundaryValues* open) {
  const RectilinearGrid& g = grid_;
  const bool implicit = time_scheme_ == TimeScheme::kCrankNicolson;
  implicit_faces_.clear();

  // Face fluxes (volume of water crossing in +axis direction over dt): first-order upwind
  // and the CICSAM minus upwind difference. For Crank-Nicolson each interior face with flow
  // is also listed with its weight kappa_f of Eq. (B.23), alpha_f = (1 - kappa_f) alpha_D +
  // kappa_f alpha_A, which crank_nicolson_fluxes() applies to alpha^{n+1}.
  for (int axis = 0; axis < 3; ++axis) {
    const auto dims = g.face_dims(axis);
    const int other1 = (axis + 1) % 3, other2 = (axis + 2) % 3;
    const int stride = g.cell_stride(axis);
    const int face_stride = g.face_stride(axis, axis);
    Eigen::VectorXd& low = low_flux_[axis];
    Eigen::VectorXd& anti = antidiffusive_flux_[axis];
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const int f = g.face_index(axis, i, j, k);
          low[f] = 0.0;
          anti[f] = 0.0;
          const FaceKind kind = faces_.kind(axis, f);
          if (kind == FaceKind::kWall) continue;
          const std::array<int, 3> ijk{i, j, k};
          const double area = g.open_fraction(axis, f) * g.widths(other1)[ijk[other1]] *
                              g.widths(other2)[ijk[other2]];
          const double volume_flux = velocity[axis][f] * area * dt;
          const int lower = faces_.lower_cell(axis, i, j, k);
          const int upper = faces_.upper_cell(axis, i, j, k);
          if (kind == FaceKind::kOpen) {
            // What leaves carries the donor's alpha; what enters, the outside's: air through
            // an atmospheric side, water below the level through a hydrostatic one. (Explicit
            // upwind in both time schemes: the open faces have no acceptor for the limiter.)
            const int inside = lower >= 0 ? lower : upper;
            const bool outflow = (lower >= 0) == (volume_flux > 0.0);
            double alpha_in = 0.0;
            if (!outflow && open != nullptr) {
              alpha_in = open->inflow_alpha(axis, f, lower >= 0, ijk[2]);
            }
            low[f] = volume_flux * (outflow ? alpha[inside] : alpha_in);
            continue;
          }
          const bool forward = volume_flux >= 0.0;
          const int donor = forward ? lower : upper;
          const int acceptor = forward ? upper : lower;
          const double alpha_d = alpha[donor];
          const double alpha_a = alpha[acceptor];
          low[f] = volume_flux * alpha_d;
          // kappa_f of Eq. (B.23) for the Crank-Nicolson sweeps; upwind (0) unless set below.
          double kappa = 0.0;
          auto list_implicit = [&] {
            if (implicit && volume_flux != 0.0) {
              implicit_faces_.push_back(
                  {axis, f, donor, acceptor, forward, std::abs(volume_flux), kappa});
            }
          };
          if (scheme_ == FaceScheme::kUpwind) {
            list_implicit();
            continue;
          }
          if (scheme_ == FaceScheme::kDownwind) {
            anti[f] = volume_flux * (alpha_a - alpha_d);
            kappa = 1.0;
            list_implicit();
            continue;
          }
          // Upwind value: the structured neighbour behind the donor, or Eq. (B.30).
          const int behind_face = forward ? f - face_stride : f + face_stride;
          // (an interior face always has a face behind its donor: index 1..n-1 along axis)
          double alpha_u;
          if (faces_.kind(axis, behind_face) == FaceKind::kInterior) {
            alpha_u = alpha[forward ? donor - stride : donor + stride];
          } else {
            const double da = g.centres(axis)[forward ? ijk[axis] : ijk[axis] - 1] -
                              g.centres(axis)[forward ? ijk[axis] - 1 : ijk[axis]];
            alpha_u = std::clamp(alpha_a - 2.0 * gradient_(axis, donor) * da, 0.0, 1.0);
          }
          const double span = alpha_a - alpha_u;
          if (std::abs(span) < 1e-12) {  // no interface here: upwind
            list_implicit();
            continue;
          }
          const double alpha_tilde_d = (alpha_d - alpha_u) / span;  // Eq. (B.21)
          // Eqs. (B.28)-(B.29): (1 + cos 2 psi) / 2 = cos^2 psi, psi the angle between the
          // interface normal and the donor-acceptor direction (this axis).
          const double grad_sq = gradient_.col(donor).squaredNorm();
          const double weight =
              grad_sq > 0.0
                  ? std::min(1.0, gradient_(axis, donor) * gradient_(axis, donor) / grad_sq)
                  : 1.0;
          const double alpha_tilde_f =
              scheme_ == FaceScheme::kHric
                  ? hric_normalised_face_value(alpha_tilde_d, cell_courant_[donor],
                                               std::sqrt(weight))
                  : cicsam_normalised_face_value(alpha_tilde_d, cell_courant_[donor], weight);
          // Eq. (B.22) inverted (equivalent to Eqs. B.23-B.24).
          const double alpha_f = alpha_u + alpha_tilde_f * span;
          anti[f] = volume_flux * (alpha_f - alpha_d);
          // Eq. (B.24); outside [0, 1) the scheme is upwind (and at alpha_tilde_D = 1 the
          // donor and acceptor agree, so any weight gives the same face value).
          if (alpha_tilde_d >= 0.0 && alpha_tilde_d < 1.0) {
            kappa = std::clamp((alpha_tilde_f - alpha_tilde_d) / (1.0 - alpha_tilde_d), 0.0, 1.0);
          }
          list_implicit();
        }
  }
}

// Eq. (5.13) on one step. The face value (alpha_f^n + alpha_f^{n+1}) / 2 makes the update
// implicit; with kappa_f frozen at t^n (Ubbink and Issa 1999; CICSAM's NVD switches make the
// weights non-smooth functions of alpha, and re-evaluating them at alpha^{n+1} would make
// the system nonlinear) it is the linear system
//   alpha^{n+1} + dt/(2V) sum_f E_f alpha_f(alpha^{n+1}) = alpha^n - dt/(2V) sum_f E_f alpha_f^n
// (open faces explicit upwind), solved by Jacobi fixed-point sweeps rather than a sparse
// factorisation: the sweep operator has infinity norm dt/(2V) sum_f |E_f| = Co (Eq. 5.15,
// with kappa_f in [0, 1]), so each sweep gains at least a factor Co (at the usual limit 0.25:
// 15-18 sweeps to kSweepTolerance on the unit tests' squares, 8 on the Zhou dam break), each
// is one pass over the listed faces, and the first two sweeps are already forward Euler and
// Heun's second-order step. The sweeps only produce the face
// values; the update itself stays in flux form, so the volume is kept whatever the
// convergence. The Crank-Nicolson flux minus the explicit upwind one is then the
// antidiffusive flux of the limiter, which keeps alpha bounded as in the explicit scheme.
void CicsamAdvection::crank_nicolson_fluxes(const Eigen::VectorXd& alpha) {
  solve_crank_nicolson(alpha);
  const Eigen::VectorXd& next = iterate_;
  for (const ImplicitFace& f : implicit_faces_) {
    const double old_face = (1.0 - f.kappa) * alpha[f.donor] + f.kappa * alpha[f.acceptor];
    const double new_face = (1.0 - f.kappa) * next[f.donor] + f.kappa * next[f.acceptor];
    const double volume_flux = f.forward ? f.volume : -f.volume;  // signed along +axis
    antidiffusive_flux_[f.axis][f.face] =
        volume_flux * (0.5 * (old_face + new_face) - alpha[f.donor]);
  }
}

void CicsamAdvection::solve_crank_nicolson(const Eigen::VectorXd& alpha) {
  const RectilinearGrid& g = grid_;
  // The right-hand side: alpha^n less the open faces' flux and half the interior faces'
  // flux at t^n.
  explicit_part_ = alpha;
  for_each_open_face(g, faces_, [&](const OpenFace& of) {
    if (of.kind != FaceKind::kOpen) return;
    const double q = low_flux_[of.axis][of.face];
    if (of.lower >= 0) explicit_part_[of.lower] -= q / volume_[of.lower];
    if (of.upper >= 0) explicit_part_[of.upper] += q / volume_[of.upper];
  });
  for (const ImplicitFace& f : implicit_faces_) {
    const double half =
        0.5 * f.volume * ((1.0 - f.kappa) * alpha[f.donor] + f.kappa * alpha[f.acceptor]);
    explicit_part_[f.donor] -= half / volume_[f.donor];
    explicit_part_[f.acceptor] += half / volume_[f.acceptor];
  }
  iterate_ = alpha;
  last_sweeps_ = 0;
  last_sweep_change_ = 0.0;
  while (last_sweeps_ < kMaxSweeps) {
    next_iterate_ = explicit_part_;
    for (const ImplicitFace& f : implicit_faces_) {
      const double half =
          0.5 * f.volume * ((1.0 - f.kappa) * iterate_[f.donor] + f.kappa * iterate_[f.acceptor]);
      next_iterate_[f.donor] -= half / volume_[f.donor];
      next_iterate_[f.acceptor] += half / volume_[f.acceptor];
    }
    ++last_sweeps_;
    last_sweep_change_ = (next_iterate_ - iterate_).lpNorm<Eigen::Infinity>();
    std::swap(iterate_, next_iterate_);
    if (last_sweep_change_ <= kSweepTolerance) break;
  }
}

void CicsamAdvection::limit_and_update(Eigen::VectorXd& alpha) {
  const RectilinearGrid& g = grid_;
  const int n = g.cell_count();

  // Low-order solution and the Zalesak (1979) limiter on the antidiffusive fluxes.
  alpha_low_ = alpha;
  positive_in_.setZero(n);
  negative_out_.setZero(n);
  upper_bound_ = alpha;
  lower_bound_ = alpha;
  for_each_open_face(g, faces_, [&](const OpenFace& of) {
    const int lower = of.lower, upper = of.upper;
    if (lower >= 0) alpha_low_[lower] -= low_flux_[of.axis][of.face] / volume_[lower];
    if (upper >= 0) alpha_low_[upper] += low_flux_[of.axis][of.face] / volume_[upper];
    if (of.kind != FaceKind::kInterior) return;
    upper_bound_[lower] = std::max(upper_bound_[lower], alpha[upper]);
    upper_bound_[upper] = std::max(upper_bound_[upper], alpha[lower]);
    lower_bound_[lower] = std::min(lower_bound_[lower], alpha[upper]);
    lower_bound_[upper] = std::min(lower_bound_[upper], alpha[lower]);
    const double a = antidiffusive_flux_[of.axis][of.face];
    if (a > 0.0) {
      positive_in_[upper] += a;
      negative_out_[lower] += a;
    } else {
      positive_in_[lower] -= a;
      negative_out_[upper] -= a;
    }
  });
  // R+ and R-: the fraction of the antidiffusive in/outflow each cell can take.
  for (int c = 0; c < n; ++c) {
    const double hi = std::min(1.0, std::max(upper_bound_[c], alpha_low_[c]));
    const double lo = std::max(0.0, std::min(lower_bound_[c], alpha_low_[c]));
    const double room_up = std::max(0.0, hi - alpha_low_[c]) * volume_[c];
    const double room_down = std::max(0.0, alpha_low_[c] - lo) * volume_[c];
    positive_in_[c] = positive_in_[c] > 0.0 ? std::min(1.0, room_up / positive_in_[c]) : 0.0;
    negative_out_[c] = negative_out_[c] > 0.0 ? std::min(1.0, room_down / negative_out_[c]) : 0.0;
  }
  alpha = alpha_low_;
  for (int axis = 0; axis < 3; ++axis) {
    const auto dims = g.face_dims(axis);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const int f = g.face_index(axis, i, j, k);
          if (faces_.kind(axis, f) != FaceKind::kInterior) continue;
          const double a = antidiffusive_flux_[axis][f];
          if (a == 0.0) continue;
          const int lower = faces_.lower_cell(axis, i, j, k);
          const int upper = faces_.upper_cell(axis, i, j, k);
          const double limiter = a > 0.0 ? std::min(positive_in_[upper], negative_out_[lower])
                                         : std::min(positive_in_[lower], negative_out_[upper]);
          const double limited = limiter * a;
          alpha[lower] -= limited / volume_[lower];
          alpha[upper] += limited / volume_[upper];
          low_flux_[axis][f] += limited;  // now the face's whole water volume (passed_water)
        }
  }
}

}  // namespace seaflood::ns
