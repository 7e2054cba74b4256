// Linear frequency-domain motions of the intact ship in regular waves (thesis Eq. C.4):
// RAOs from strip theory, hydrostatic restoring, and Ikeda roll damping by iteration.
#pragma once

#include <vector>

#include "seakeeping/dof.hpp"
#include "seakeeping/hull.hpp"
#include "seakeeping/hydrostatics.hpp"
#include "seakeeping/ikeda_roll_damping.hpp"
#include "seakeeping/section_bem.hpp"

namespace seaflood::seakeeping {

// All 5x5 matrices refer to the reference point of strip_theory.hpp: the centreline
// point on the design waterline amidships, body (0, 0, draft); earth-aligned axes.

// Rigid-body mass matrix of the ship about that point: [m I, -m [rG]x; m [rG]x, I_O]
// restricted to sway..yaw, with I_O = I_G + m (|rG|^2 I - rG rG^T) (parallel axes).
Matrix5d rigid_body_mass(const Hull& hull);

// Linear hydrostatic restoring about the reference point from the waterplane moments
// (e.g. Newman 1977, Sec. 6.16): C33 = rho g Awp, C35 = -rho g Awp xF, C44 = rho g
// (IT + Awp yF^2) + rho g V zB - m g zG, C55 = rho g (IL + Awp xF^2) + rho g V zB - m g zG,
// with z measured from the waterline. Uses hs at the design draft, upright.
Matrix5d hydrostatic_restoring(const Hull& hull, const Hydrostatics& hs);

struct RaoOptions {
  double wave_amplitude = 0.6;  // m (half the wave height): sets the roll amplitude at which
                                // Ikeda's damping is linearised
  double heading_rad = 1.5707963267948966;  // 90 deg, beam seas (strip_theory.hpp)
  double speed = 0.0;                       // m/s forward speed
  BemOptions bem;
  bool viscous_roll_damping = true;  // Ikeda (Himeno 1981) equivalent linear damping
  IkedaInput ikeda;
  int max_iterations = 100;
  double tolerance = 1e-6;  // relative change of the roll amplitude that ends the iteration
  // An external linear spring and damper on the ship (a model basin's soft mooring, a
  // course-keeping autopilot's yaw spring): force -mooring_stiffness x - mooring_damping x'.
  Matrix5d mooring_stiffness = Matrix5d::Zero();  // N/m, N m/rad
  Matrix5d mooring_damping = Matrix5d::Zero();    // N s/m, N m s/rad
};

struct RaoPoint {
  double omega = 0.0;                 // rad/s, wave frequency
  double omega_e = 0.0;               // rad/s, encounter frequency
  Vector5cd response;                 // complex amplitude per unit wave amplitude: m/m, rad/m
  Vector5cd excitation;               // N/m, N m/m
  Matrix5d added_mass, damping;       // at omega_e, damping without the viscous part
  double viscous_roll_damping = 0.0;  // N m s/rad (Ikeda, equivalent linear), added to B44
  int iterations = 0;
  bool converged = true;
};

// Solves [-w^2 (M + A) + i w B + C] X = F (thesis Eq. C.4) at each wave frequency; the
// roll damping is B44 + B44_Ikeda(w, |X4| zeta_a), iterated to a fixed point.
// progress(done, total) after each frequency.
std::vector<RaoPoint> compute_raos(
    const Hull& hull, const std::vector<double>& omegas, const RaoOptions& options,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace seaflood::seakeeping
