#include "seakeeping/frequency_response.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

#include "seakeeping/strip_theory.hpp"

namespace seaflood::seakeeping {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// G relative to the reference point (0, 0, draft) in body axes.
Eigen::Vector3d cog_from_reference(const Hull& hull) {
  return hull.mass.cog - Eigen::Vector3d(0.0, 0.0, hull.draft);
}

}  // namespace

Matrix5d rigid_body_mass(const Hull& hull) {
  const double m = hull.mass.mass;
  const Eigen::Vector3d r = cog_from_reference(hull);
  Eigen::Matrix<double, 6, 6> M;
  M.setZero();
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -m * skew(r);
  M.bottomLeftCorner<3, 3>() = m * skew(r);
  M.bottomRightCorner<3, 3>() =
      hull.mass.inertia + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M.bottomRightCorner<5, 5>();  // drop surge (Appendix D.3)
}

Matrix5d hydrostatic_restoring(const Hull& hull, const Hydrostatics& hs) {
  const double rg = hull.water_density * hull.gravity;
  const double m = hull.mass.mass, g = hull.gravity;
  const double awp = hs.waterplane_area;
  const double xf = hs.flotation_centre.x(), yf = hs.flotation_centre.y();
  const double zb = hs.buoyancy_centre.z() - hs.plane.draft;
  const double zg = hull.mass.cog.z() - hs.plane.draft;
  const double xb = hs.buoyancy_centre.x(), yb = hs.buoyancy_centre.y();
  Matrix5d C = Matrix5d::Zero();
  C(Heave, Heave) = rg * awp;
  C(Heave, Roll) = C(Roll, Heave) = rg * awp * yf;
  C(Heave, Pitch) = C(Pitch, Heave) = -rg * awp * xf;
  C(Roll, Roll) = rg * (hs.it + awp * yf * yf) + rg * hs.volume * zb - m * g * zg;
  C(Roll, Pitch) = C(Pitch, Roll) = -rg * awp * xf * yf;  // product of inertia about F taken as 0
  C(Pitch, Pitch) = rg * (hs.il + awp * xf * xf) + rg * hs.volume * zb - m * g * zg;
  C(Roll, Yaw) = -rg * hs.volume * xb + m * g * hull.mass.cog.x();
  C(Pitch, Yaw) = -rg * hs.volume * yb + m * g * hull.mass.cog.y();
  return C;
}

std::vector<RaoPoint> compute_raos(const Hull& hull, const std::vector<double>& omegas,
                                   const RaoOptions& options,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!(options.wave_amplitude > 0.0))
    throw std::invalid_argument("wave amplitude must be positive");
  const Matrix5d M = rigid_body_mass(hull);
  const auto hs = compute_hydrostatics(hull, Waterplane{hull.draft, 0.0, 0.0});
  if (hs.volume <= 0.0) throw std::invalid_argument("hull has no displacement at its draft");
  const Matrix5d C = hydrostatic_restoring(hull, hs);
  const auto sections = cut_sections(hull, SectionCondition{hull.draft, 0.0});
  BemOptions bem = options.bem;
  bem.rho = hull.water_density;
  bem.gravity = hull.gravity;
  const auto solvers = prepare_strips(sections, bem);
  const double g = hull.gravity;
  IkedaInput ikeda = options.ikeda;
  ikeda.speed = options.speed;

  std::vector<RaoPoint> out;
  out.reserve(omegas.size());
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const double w0 = omegas[i];
    if (!(w0 > 0.0) || !std::isfinite(w0))
      throw std::invalid_argument("RAO frequencies must be finite and positive");
    RaoPoint p;
    p.omega = w0;
    p.omega_e = encounter_frequency(w0, options.speed, options.heading_rad, g);
    const double we = std::abs(p.omega_e);
    if (!(we > 0.0))
      throw std::invalid_argument("encounter frequency is zero at omega = " + std::to_string(w0));
    const auto strips = solve_strips(solvers, we);
    const auto zero = integrate_strips(sections, strips, we, {}, bem.rho, g);
    p.added_mass = zero.added_mass;
    p.damping = zero.damping;
    apply_forward_speed(p.added_mass, p.damping, we, options.speed);
    Vector5cd fk, diff;
    strip_excitation(sections, strips, we, w0, options.heading_rad, options.speed, bem.rho, g, fk,
                     diff);
    p.excitation = fk + diff;

    const std::complex<double> iw(0.0, we);
    Matrix5cd base = (-we * we * (M + p.added_mass) + C + options.mooring_stiffness)
                         .cast<std::complex<double>>() +
                     iw * (p.damping + options.mooring_damping).cast<std::complex<double>>();
    auto solve = [&](double b_visc) {
      Matrix5cd lhs = base;
      lhs(Roll, Roll) += iw * b_visc;
      return Vector5cd(lhs.fullPivLu().solve(p.excitation));
    };
    p.response = solve(0.0);
    if (options.viscous_roll_damping) {
      // Fixed point on the roll amplitude phi_a = |X4| zeta_a: the damping falls as the
      // amplitude it is linearised at grows, so an under-relaxed update converges
      // monotonically where the plain one can oscillate near resonance.
      double amp = std::max(std::abs(p.response[Roll]) * options.wave_amplitude, 1e-6);
      p.converged = false;
      for (int it = 1; it <= options.max_iterations; ++it) {
        const auto ik = ikeda_roll_damping(hull, ikeda, we, amp);
        p.viscous_roll_damping = ik.equivalent_linear.total();
        p.response = solve(p.viscous_roll_damping);
        const double next = std::max(std::abs(p.response[Roll]) * options.wave_amplitude, 1e-9);
        p.iterations = it;
        if (std::abs(next - amp) <= options.tolerance * amp) {
          p.converged = true;
          amp = next;
          break;
        }
        amp = 0.5 * (amp + next);
      }
    }
    out.push_back(p);
    if (progress) progress(i + 1, omegas.size());
  }
  return out;
}

}  // namespace seaflood::seakeeping
