// Explicit momentum predictor (see momentum.hpp).
#include "ns/momentum.hpp"

#include <cmath>

namespace seaflood::ns {

namespace {

// van Leer TVD face value between donor D and acceptor A with far-upwind U.
inline double tvd_value(double upwind, double donor, double acceptor) {
  const double jump = acceptor - donor;
  if (std::abs(jump) < 1e-300) return donor;
  const double r = (donor - upwind) / jump;
  const double limiter = (r + std::abs(r)) / (1.0 + std::abs(r));
  return donor + 0.5 * limiter * jump;
}

}  // namespace

MomentumPredictor::MomentumPredictor(const RectilinearGrid& grid, const FaceTopology& faces,
                                     const DomainBoundaries& boundaries)
    : grid_(grid),
      faces_(faces),
      boundaries_(boundaries),
      has_plates_(grid.blocked_face_count() > 0) {}

double MomentumPredictor::interpolate_component(const std::array<Eigen::VectorXd, 3>& velocity,
                                                int a, int b, const std::array<int, 3>& ijk) const {
  // Average of the four b-faces around the a-face: cells i-1 and i along a, faces
  // j and j+1 along b (summed in that order).
  std::array<int, 3> face = ijk;
  face[a] -= 1;
  const int first = grid_.face_index(b, face[0], face[1], face[2]);
  const int along_a = grid_.face_stride(b, a), along_b = grid_.face_stride(b, b);
  const Eigen::VectorXd& v = velocity[b];
  double sum = 0.0;
  sum += v[first];
  sum += v[first + along_b];
  sum += v[first + along_a];
  sum += v[first + along_a + along_b];
  return 0.25 * sum;
}

void MomentumPredictor::predict(const std::array<Eigen::VectorXd, 3>& velocity,
                                const MixtureProperties& mixture,
                                const MixtureProperties& new_mixture, const FrameMotion& motion,
                                const Eigen::Vector3d& frame_origin, double dt,
                                std::array<Eigen::VectorXd, 3>& predicted,
                                const std::vector<unsigned char>* upwind_cells) const {
  const RectilinearGrid& g = grid_;
  const bool rotating = motion.angular_velocity.squaredNorm() > 0.0 ||
                        motion.angular_acceleration.squaredNorm() > 0.0;
  const Eigen::Vector3d uniform_acceleration = motion.gravity - motion.acceleration;
  // The rotation's part of Eq. (E.4) alone; the uniform part is added face by face.
  FrameMotion rotation_only = motion;
  rotation_only.gravity.setZero();
  rotation_only.acceleration.setZero();

  for (int a = 0; a < 3; ++a) {
    predicted[a].setZero(g.face_count(a));
    if (g.cells(a) == 1 && a == 1) continue;  // 2-D: no y-velocity unknowns
    const Eigen::VectorXd& u = velocity[a];
    const Eigen::VectorXd& rho_face = mixture.face_density[a];
    // The uniform acceleration g - dU/dt of face f (kLevel: as mixture.hpp has it for the
    // x and y faces next to the interface).
    const Eigen::VectorXd& level = new_mixture.level_acceleration[a];
    auto uniform_at = [&](int f) { return level.size() > 0 ? level[f] : uniform_acceleration[a]; };
    const auto dims = g.face_dims(a);
    const int fa = g.face_stride(a, a);
    const int na = g.cells(a);
    const Eigen::VectorXd& xc = g.centres(a);
    const Eigen::VectorXd& wa = g.widths(a);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const int f = g.face_index(a, i, j, k);
          if (faces_.kind(a, f) != FaceKind::kInterior) continue;
          const std::array<int, 3> ijk{i, j, k};
          const int ia = ijk[a];
          const int upper = faces_.upper_cell(a, i, j, k);
          const int lower = faces_.lower_cell(a, i, j, k);
          const double length = xc[ia] - xc[ia - 1];
          const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
          const double cross_area = g.widths(b1)[ijk[b1]] * g.widths(b2)[ijk[b2]];
          const double volume = length * cross_area;

          // --- Along a: fluxes through the cell centres of `upper` and `lower`.
          const double u0 = u[f];
          const double u_next = u[f + fa];
          const double u_prev = u[f - fa];
          // The far values of the TVD stencil stop at a wall or plate (as at the domain's).
          const double u_next2 = ia + 2 <= na && faces_.kind(a, f + fa) == FaceKind::kInterior
                                     ? u[f + 2 * fa]
                                     : u_next;
          const double u_prev2 =
              ia - 2 >= 0 && faces_.kind(a, f - fa) == FaceKind::kInterior ? u[f - 2 * fa] : u_prev;
          const double carrier_up = 0.5 * (u0 + u_next);
          const double carrier_lo = 0.5 * (u_prev + u0);
          // The face value: van Leer TVD, or the donor's (first-order upwind) in deep air.
          const bool upwind =
              upwind_cells != nullptr && ((*upwind_cells)[upper] || (*upwind_cells)[lower]);
          auto face_value = [upwind](double far, double donor, double acceptor) {
            return upwind ? donor : tvd_value(far, donor, acceptor);
          };
          const double value_up =
              carrier_up >= 0.0 ? face_value(u_prev, u0, u_next) : face_value(u_next2, u_next, u0);
          const double value_lo =
              carrier_lo >= 0.0 ? face_value(u_prev2, u_prev, u0) : face_value(u_next, u0, u_prev);
          // Mass fluxes carry the density of the cell the control-volume face lies in.
          const double mass_up = mixture.density[upper] * carrier_up * cross_area;
          const double mass_lo = mixture.density[lower] * carrier_lo * cross_area;
          double mass_out = mass_up - mass_lo;
          double momentum_out = mass_up * value_up - mass_lo * value_lo;
          double diffusion = cross_area * (mixture.viscosity[upper] * (u_next - u0) / wa[ia] -
                                           mixture.viscosity[lower] * (u0 - u_prev) / wa[ia - 1]);

          // --- Along the two other axes: fluxes through the edges of the control volume.
          for (const int b : {b1, b2}) {
            if (g.cells(b) == 1 && b == 1) continue;  // 2-D: y sides are free-slip, no flux
            const int c3 = 3 - a - b;
            const double side_area = length * g.widths(c3)[ijk[c3]];
            const int fb = g.face_stride(a, b);
            const int nb = g.cells(b);
            const int jb = ijk[b];
            const Eigen::VectorXd& xb = g.centres(b);
            const double w_lower = wa[ia - 1], w_upper = wa[ia];
            for (int dir = -1; dir <= 1; dir += 2) {
              // Carrier: the b-velocity on the b-faces of `lower` and `upper` on this side,
              // interpolated linearly to the a-face position.
              std::array<int, 3> face_lo = ijk, face_up = ijk;
              face_lo[a] -= 1;
              if (dir > 0) {
                face_lo[b] += 1;
                face_up[b] += 1;
              }
              const int bf_lo = g.face_index(b, face_lo[0], face_lo[1], face_lo[2]);
              const int bf_up = g.face_index(b, face_up[0], face_up[1], face_up[2]);
              const double v_lo = velocity[b][bf_lo];
              const double v_up = velocity[b][bf_up];
              // A plate (blocked b-face) on this edge of the control volume is a no-slip
              // wall between the two a-faces, though both are interior faces.
              const bool plate =
                  has_plates_ && (g.is_blocked_face(b, bf_lo) || g.is_blocked_face(b, bf_up));
              // The same for the edge on side d of the a-faces at b-index jcell (the TVD
              // stencil's further faces must not reach across a plate either).
              auto plate_beside = [&](int jcell, int d) {
                if (!has_plates_) return false;  // (the usual case: no lookups in the hot loop)
                std::array<int, 3> lo = ijk, up = ijk;
                lo[a] -= 1;
                lo[b] = up[b] = jcell + (d > 0 ? 1 : 0);
                if (lo[b] < 0 || lo[b] > nb) return false;
                return g.is_blocked_face(b, g.face_index(b, lo[0], lo[1], lo[2])) ||
                       g.is_blocked_face(b, g.face_index(b, up[0], up[1], up[2]));
              };
              // Neighbour face along b in direction dir and the one beyond it.
              const int jn = jb + dir;
              const bool inside = jn >= 0 && jn < nb;
              const bool usable =
                  inside && !plate && faces_.kind(a, f + dir * fb) == FaceKind::kInterior;
              // Beyond a solid cell's or a plate's face normal to a (a convex corner of a
              // wall: the fluid that passes the corner along b comes from beside that face)
              // the a-velocity is the wall's, 0; zero-gradient only beyond the domain.
              const bool wall_beside = inside && !plate && !usable;
              const double u_n = usable ? u[f + dir * fb] : wall_beside ? 0.0 : u0;
              const int jnn = jb + 2 * dir;
              const bool usable2 = usable && jnn >= 0 && jnn < nb && !plate_beside(jn, dir) &&
                                   faces_.kind(a, f + 2 * dir * fb) == FaceKind::kInterior;
              const double u_nn = usable2 ? u[f + 2 * dir * fb] : u_n;
              const int jbehind = jb - dir;
              const bool usable_behind = jbehind >= 0 && jbehind < nb && !plate_beside(jb, -dir) &&
                                         faces_.kind(a, f - dir * fb) == FaceKind::kInterior;
              const double u_behind = usable_behind ? u[f - dir * fb] : u0;
              const double carrier = (v_lo * w_upper + v_up * w_lower) / (w_lower + w_upper);
              // Outward carrier along dir (positive = leaving the control volume).
              const double outward = dir * carrier;
              const double value =
                  outward >= 0.0 ? face_value(u_behind, u0, u_n) : face_value(u_nn, u_n, u0);
              // Mass flux through the edge: upwind face density (n).
              const double rho_edge =
                  outward >= 0.0 || !usable ? rho_face[f] : rho_face[f + dir * fb];
              const double mass = rho_edge * side_area * outward;
              mass_out += mass;
              momentum_out += mass * value;
              // Viscous stress on this side.
              double gradient = 0.0;
              double mu_edge;
              if (usable) {
                gradient = (u_n - u0) / std::abs(xb[jn] - xb[jb]);
                const int s = dir * g.cell_stride(b);
                mu_edge = 0.25 * (mixture.viscosity[lower] + mixture.viscosity[upper] +
                                  mixture.viscosity[lower + s] + mixture.viscosity[upper + s]);
              } else {
                mu_edge = 0.5 * (mixture.viscosity[lower] + mixture.viscosity[upper]);
                const bool domain_side = !inside;
                const BoundaryKind kind =
                    domain_side && !plate ? boundaries_.at(b, dir > 0) : BoundaryKind::kNoSlipWall;
                if (kind == BoundaryKind::kNoSlipWall) gradient = -u0 / (0.5 * g.widths(b)[jb]);
              }
              diffusion += side_area * mu_edge * gradient;
            }
          }

          // --- External acceleration per unit mass, Eq. (E.4); with FaceWeight::kLevel the
          // gravity of the x and y faces next to the interface as mixture.hpp has it.
          double body = uniform_at(f);
          if (rotating) {
            Eigen::Vector3d position(g.centres(0)[std::min(ijk[0], g.cells(0) - 1)],
                                     g.centres(1)[std::min(ijk[1], g.cells(1) - 1)],
                                     g.centres(2)[std::min(ijk[2], g.cells(2) - 1)]);
            position[a] = g.nodes(a)[ia];
            Eigen::Vector3d face_velocity;
            face_velocity[a] = u0;
            face_velocity[b1] = interpolate_component(velocity, a, b1, ijk);
            face_velocity[b2] = interpolate_component(velocity, a, b2, ijk);
            body += external_acceleration(rotation_only, position - frame_origin, face_velocity)[a];
          }

          // Mass of the control volume after the step, from the same mass fluxes (the
          // consistent transport); a non-positive value (Co beyond the limit) falls back
          // on the density from the advected alpha.
          double rho_new = rho_face[f] - dt * mass_out / volume;
          if (!(rho_new > 0.5 * std::min(rho_face[f], new_mixture.face_density[a][f]))) {
            rho_new = new_mixture.face_density[a][f];
          }
          predicted[a][f] =
              (rho_face[f] * u0 - dt * (momentum_out - diffusion) / volume) / rho_new + dt * body;
        }
    // Open faces: zero-gradient prediction from the face inside the domain (of all but the
    // uniform acceleration, which is the face's own).
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const int f = g.face_index(a, i, j, k);
          if (faces_.kind(a, f) != FaceKind::kOpen) continue;
          const int ia = std::array<int, 3>{i, j, k}[a];
          if (na == 1) continue;
          const int inner = ia == 0 ? f + fa : f - fa;
          predicted[a][f] = predicted[a][inner];
          if (level.size() > 0) predicted[a][f] += dt * (uniform_at(f) - uniform_at(inner));
        }
  }
}

}  // namespace seaflood::ns
