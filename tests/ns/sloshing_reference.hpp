// Linear potential-flow reference for sloshing in a two-dimensional rectangular tank moved
// horizontally as x_T(t) = -a sin(w t), starting from rest: the VOF solver's sloshing check.
#pragma once

// Problem (Faltinsen 1978, J. Ship Res. 22(3), 193-202; Faltinsen & Timokha 2009,
// "Sloshing", Cambridge University Press, Ch. 5; the case of Liu & Lin 2008, J. Comput.
// Phys. 227, 3921-3939, used in the thesis Sec. 7.2): tank length L, still depth h,
// tank-fixed coordinates with x from the left wall (0 <= x <= L) and z up from the still
// surface (-h <= z <= 0). Assumptions: inviscid, incompressible, irrotational flow relative
// to the tank, linearised free-surface conditions (small a/L and small wave slope), no
// damping, no surface tension.
//
// In the tank frame the fluid feels the inertial body force -x_T''(t) along x. The relative
// velocity potential phi(x, z, t) and the elevation eta(x, t) satisfy
//   Laplace                 phi_xx + phi_zz = 0,
//   walls, bottom           phi_x = 0 at x = 0, L;   phi_z = 0 at z = -h,
//   kinematic (z = 0)       eta_t = phi_z,
//   dynamic (z = 0)         phi_t + g eta + x_T''(t) (x - L/2) = 0,
// where the x-independent part of the body-force potential, x_T'' L/2, was absorbed in phi
// (it carries no velocity). Expanding in the tank's sloshing modes, k_n = n pi / L,
//   eta = sum_n A_n(t) cos(k_n x),
//   phi = sum_n B_n(t) cos(k_n x) cosh(k_n (z + h)) / cosh(k_n h),       n = 1, 2, ...
// (no n = 0 term: the integral of eta over the tank, the fluid volume, stays zero), and
// projecting x - L/2 = sum_n c_n cos(k_n x), c_n = -4 L / (n pi)^2 for odd n, 0 for even n,
// the two surface conditions give B_n' + g A_n + c_n x_T'' = 0 and A_n' = k_n tanh(k_n h) B_n,
// that is, one forced oscillator per mode,
//   A_n'' + w_n^2 A_n = -(w_n^2 / g) c_n x_T''(t) = F_n sin(w t),
//   w_n^2 = g k_n tanh(k_n h),        F_n = -(w_n^2 / g) c_n a w^2.
// Only the odd modes, antisymmetric about mid-tank, are forced. With the fluid at rest
// relative to the tank at t = 0 (A_n(0) = A_n'(0) = 0; the tank moves with velocity -a w
// then and the fluid with it, x_T''(0) = 0), the solution is the forced response plus the
// free (transient) oscillation that cancels its initial velocity:
//   A_n(t) = F_n G_n(t),   G_n(t) = [sin(w t) - (w / w_n) sin(w_n t)] / (w_n^2 - w^2),
//   G_n'(t) = w [cos(w t) - cos(w_n t)] / (w_n^2 - w^2),
//   B_n(t) = F_n G_n'(t) / (k_n tanh(k_n h)).
// Without damping the transient never decays. At resonance (w = w_n) G_n has the limit
// [sin(w t) - w t cos(w t)] / (2 w^2), growing linearly in time; the forms below are the same
// expressions rewritten with s = (w_n + w)/2, d = (w_n - w)/2 and sinc(u) = sin(u)/u,
//   G_n = [sin(w_n t) / w_n - t cos(s t) sinc(d t)] / (w_n + w),
//   G_n' = w t sin(s t) sinc(d t) / (w_n + w),
// which have no cancellation as w -> w_n and stay exact there. Note that the linear answer
// is valid only while eta stays small; at resonance it is a check of the first periods.

#include <cmath>
#include <numbers>

namespace seaflood::test {

struct SloshingTank {
  double length = 0.57;      // L [m], Liu & Lin (2008)
  double depth = 0.15;       // still-water depth h [m]
  double amplitude = 0.005;  // a [m] in x_T(t) = -a sin(w t)
  double omega = 6.0578;     // w [rad/s]; Liu & Lin's case is the first natural frequency
  double gravity = 9.81;     // g [m/s^2], the value that gives w_1 = 6.0578 rad/s
};

namespace sloshing_detail {

inline double sinc(double u) { return std::abs(u) < 1e-4 ? 1.0 - u * u / 6.0 : std::sin(u) / u; }

inline double wavenumber(int n, const SloshingTank& tank) {
  return n * std::numbers::pi / tank.length;
}

// F_n of the modal equation A_n'' + w_n^2 A_n = F_n sin(w t); zero for even n.
inline double modal_forcing(int n, double wn, const SloshingTank& tank) {
  if (n % 2 == 0) return 0.0;
  const double npi = n * std::numbers::pi;
  const double c_n = -4.0 * tank.length / (npi * npi);
  return -(wn * wn / tank.gravity) * c_n * tank.amplitude * tank.omega * tank.omega;
}

// G_n(t) and G_n'(t) in the cancellation-free forms of the header comment.
inline double response(double wn, double w, double t) {
  const double s = 0.5 * (wn + w), d = 0.5 * (wn - w);
  return (std::sin(wn * t) / wn - t * std::cos(s * t) * sinc(d * t)) / (wn + w);
}
inline double response_rate(double wn, double w, double t) {
  const double s = 0.5 * (wn + w), d = 0.5 * (wn - w);
  return w * t * std::sin(s * t) * sinc(d * t) / (wn + w);
}
// G_n''(t) = w [s t cos(s t) sinc(d t) + sin(s t) cos(d t)] / (w_n + w), the derivative of
// G_n' = w sin(s t) sin(d t) / (d (w_n + w)), in the same cancellation-free form.
inline double response_acceleration(double wn, double w, double t) {
  const double s = 0.5 * (wn + w), d = 0.5 * (wn - w);
  return w * (s * t * std::cos(s * t) * sinc(d * t) + std::sin(s * t) * std::cos(d * t)) / (wn + w);
}

}  // namespace sloshing_detail

// w_n = sqrt(g k_n tanh(k_n h)), k_n = n pi / L: the n-th natural sloshing frequency
// (Faltinsen & Timokha 2009, Ch. 4), n >= 1.
inline double natural_frequency(int n, const SloshingTank& tank) {
  const double k = sloshing_detail::wavenumber(n, tank);
  return std::sqrt(tank.gravity * k * std::tanh(k * tank.depth));
}

// The modal amplitude A_n(t) of eta = sum A_n cos(k_n x) (zero for even n).
inline double sloshing_modal_amplitude(int n, double t, const SloshingTank& tank) {
  const double wn = natural_frequency(n, tank);
  return sloshing_detail::modal_forcing(n, wn, tank) * sloshing_detail::response(wn, tank.omega, t);
}

// Free-surface elevation eta(x, t) [m] in the tank frame, x from the left wall, summing the
// modes n = 1 .. modes (even n contribute nothing). The series converges like 1/modes at
// the walls and faster inside the tank.
inline double sloshing_elevation(double x_from_left_wall, double t, const SloshingTank& tank,
                                 int modes = 50) {
  double eta = 0.0;
  for (int n = 1; n <= modes; n += 2) {
    const double k = sloshing_detail::wavenumber(n, tank);
    eta += sloshing_modal_amplitude(n, t, tank) * std::cos(k * x_from_left_wall);
  }
  return eta;
}

// Velocity potential phi(x, z, t) [m^2/s] of the flow relative to the tank (z up from the
// still surface, -h <= z <= 0), same modes; its gradient is the relative velocity.
// cosh(k (z + h)) / cosh(k h) is evaluated as (e^{k z} + e^{-k (z + 2h)}) / (1 + e^{-2 k h}),
// which does not overflow for high modes.
inline double sloshing_potential(double x_from_left_wall, double z, double t,
                                 const SloshingTank& tank, int modes = 50) {
  double phi = 0.0;
  for (int n = 1; n <= modes; n += 2) {
    const double k = sloshing_detail::wavenumber(n, tank);
    const double wn = natural_frequency(n, tank);
    const double b = sloshing_detail::modal_forcing(n, wn, tank) *
                     sloshing_detail::response_rate(wn, tank.omega, t) /
                     (k * std::tanh(k * tank.depth));
    const double vertical = (std::exp(k * z) + std::exp(-k * (z + 2.0 * tank.depth))) /
                            (1.0 + std::exp(-2.0 * k * tank.depth));
    phi += b * std::cos(k * x_from_left_wall) * vertical;
  }
  return phi;
}

// The roll moment (N m per metre of tank width across the plane of motion, about a point O on
// the tank's centre line x = L/2 at a height z_o above the still surface) of the linear
// solution's dynamic pressure on the walls and the bottom, less the moment of the rigid
// water's inertia -m x_T'' acting at its centroid: the free surface's moment of
// coupling/floodwater_drive.hpp (the water's moment beyond the same water frozen). Axes: y = x -
// L/2 along the motion, z up, the moment M = y F_z - (z - z_o) F_y of the loads F on the walls (the
// fluid's pressure p times the wall's normal out of the fluid). The linear pressure less the
// hydrostatic part is p_d = -rho (phi_t + x_T'' (x - L/2)); integrated to the still surface (the
// elevation's part is of second order):
//   bottom:  int y (-p_d) dx = rho x_T'' L^3 / 12 + rho sum_n B_n' c_n (L / 2) / cosh(k_n h),
//   walls:   int (z - z_o) [p_d(x=0) - p_d(x=L)] dz = rho x_T'' L h (-h/2 - z_o)
//            + 2 rho sum_n B_n' [z_o sinh(k_n h) / k_n + (cosh(k_n h) - 1) / k_n^2] / cosh(k_n h),
// where the first wall term is the rigid inertia's moment, left out. In the quasi-static
// limit (w -> 0, B_n' ~ w^4) the rest is rho x_T'' L^3 / 12 = rho g i (x_T'' / g): the free
// surface's moment at the tilt of the apparent gravity.
inline double sloshing_free_surface_roll_moment(double t, double z_o, const SloshingTank& tank,
                                                double density, int modes = 50) {
  const double L = tank.length, h = tank.depth;
  double m = tank.amplitude * tank.omega * tank.omega * std::sin(tank.omega * t) * L * L * L / 12.0;
  for (int n = 1; n <= modes; n += 2) {
    const double k = sloshing_detail::wavenumber(n, tank);
    const double wn = natural_frequency(n, tank);
    const double npi = n * std::numbers::pi;
    const double c_n = -4.0 * L / (npi * npi);
    const double b_rate = sloshing_detail::modal_forcing(n, wn, tank) *
                          sloshing_detail::response_acceleration(wn, tank.omega, t) /
                          (k * std::tanh(k * h));
    // (1 / cosh, sinh / cosh and (cosh - 1) / cosh, which do not overflow for high modes)
    const double sech = 2.0 * std::exp(-k * h) / (1.0 + std::exp(-2.0 * k * h));
    m += b_rate *
         (c_n * 0.5 * L * sech + 2.0 * (z_o * std::tanh(k * h) / k + (1.0 - sech) / (k * k)));
  }
  return density * m;
}

// Tank displacement x_T(t) = -a sin(w t) and acceleration x_T''(t) = a w^2 sin(w t).
inline double tank_displacement(double t, const SloshingTank& tank) {
  return -tank.amplitude * std::sin(tank.omega * t);
}
inline double tank_acceleration(double t, const SloshingTank& tank) {
  return tank.amplitude * tank.omega * tank.omega * std::sin(tank.omega * t);
}

}  // namespace seaflood::test
