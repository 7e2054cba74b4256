// Linear potential-flow reference for a two-dimensional rectangular tank swayed and rolled in
// any small motion from rest: its modal equations in time, and the roll moment on its walls.
#pragma once

// Problem (Faltinsen & Timokha 2009, "Sloshing", Cambridge University Press, Ch. 5, the
// linear modal theory; Faltinsen 1978, J. Ship Res. 22(3)): tank length L across, still depth
// h, tank-fixed axes y from the centre line (-L/2 <= y <= L/2) and z up from the still
// surface (-h <= z <= 0). The tank sways by eta(t) (the axis point O, earth-horizontal) and
// rolls by theta(t) about O, on the centre line at the height z_o above the still surface;
// theta > 0 turns y towards z (the ship's roll, port up, when y is to port). A tank point
// (y, z) then moves by (eta - theta (z - z_o), theta y). Inviscid, irrotational in the earth
// frame, linearised; the fluid at rest at t = 0 with the tank at rest (eta' = theta' = 0:
// a tank already turning would hold water in rigid rotation, which has vorticity).
//
// The absolute velocity potential is split (Faltinsen & Timokha 2009, Sec. 5.2) as
//   Phi = eta' y + theta' Psi(y, z) + sum_n B_n(t) cos(k_n x) cosh(k_n (z + h)) / cosh(k_n h),
// x = y + L/2, k_n = n pi / L, with Psi the Stokes-Joukowski potential of the closed rectangle:
// harmonic, its normal derivative that of the rotation's velocity (-(z - z_o), y) on all four
// sides (the free surface's mean position included; the flux sums to zero). For this rectangle
//   Psi = z_o y - y z + sum_n g_n(z) cos(k_n x),
//   g_n(z) = (2 c_n / k_n) sinh(k_n (z + h/2)) / cosh(k_n h / 2),
// with y = sum_n c_n cos(k_n x), c_n = -4 L / (n pi)^2 for odd n and 0 for even n: -y z
// carries the side walls, g_n the rest at the top and bottom (dg_n/dz = 2 c_n at both).
// The kinematic condition gives zeta = sum A_n cos(k_n x) in the tank frame with
// A_n' = k_n tanh(k_n h) B_n; the dynamic one at the still surface, Phi_t + g (zeta + theta y)
// = 0 (the earth height of a tank point is z + theta y), projected on the modes,
//   A_n'' + w_n^2 A_n = -(w_n^2 / g) [c_n (eta'' + g theta) + psi_n theta''],
//   w_n^2 = g k_n tanh(k_n h),   psi_n = (2 c_n / k_n) tanh(k_n h / 2) + z_o c_n,
// psi_n the n-th coefficient of Psi(y, 0). A sway forces a mode through the apparent gravity's
// lateral part alone; a roll also through psi_n theta'', and psi_n is not c_n times the
// water's centroid arm (-h/2 - z_o): mode 1 of a tank with k h = 0.6 feels the roll's lateral
// acceleration as at 0.97 h below the surface, not at h/2. Only odd modes are forced.
//
// The pressure less the tank-frame hydrostatic -rho g z is p' = -rho (Phi_t + g theta y); its
// roll moment about O, M = int y F_z - (z - z_o) F_y over the bottom and side walls (F the
// fluid's force, p' times the normal out of the fluid), per metre of tank width, in closed form
// (m = rho L h, z_c = -h/2, Y = eta'' + g theta, tanh2 = tanh(k_n h / 2)):
//   M = rho Y L^3 / 12 + m Y (z_c - z_o)                                      (eta' y, g theta y)
//     + rho theta'' [z_o (L^3/12 - L h (h/2 + z_o)) + h L^3 / 12 - L (h^3/3 + z_o h^2/2)]
//     - rho theta'' sum_n [c_n^2 (L / k_n) tanh2 + (8 c_n / k_n) (h / (2 k_n) - tanh2 / k_n^2)]
//     + rho sum_n B_n' [c_n (L/2) / cosh(k_n h) + 2 (z_o tanh(k_n h) / k_n
//                                                    + (1 - 1 / cosh(k_n h)) / k_n^2)].
// The same water frozen (a rigid body in the tank) would give
//   M_rigid = m Y (z_c - z_o) - I_O theta'',   I_O = rho int (y^2 + (z - z_o)^2) dA,
// its weight turned with the roll and its inertia about O. In the quasi-static limit
// M - M_rigid = rho g (L^3 / 12) theta, the free-surface effect; at any frequency M - M_rigid
// holds the sloshing and, in roll, the water's smaller rotational inertia than the solid's.
// Checked against a finite-difference solution of the same boundary-value problem
// (tests/ns/verification_sloshing_roll_reference.cpp).

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace seaflood::test {

struct RolledTank {
  double length = 0.57;       // L [m], Liu & Lin (2008)
  double depth = 0.15;        // h [m]
  double axis_height = 0.25;  // z_o [m] of O above the still surface
  double gravity = 9.81;      // g [m/s^2]
  double density = 1000.0;    // rho [kg/m^3]
  int modes = 49;             // the odd modes 1, 3, ..., modes
};

// The tank's motion at one instant: sway acceleration (m/s^2), roll (rad), roll acceleration
// (rad/s^2). The sway itself does not enter the linear loads.
struct TankMotion {
  double sway_acceleration = 0.0, roll = 0.0, roll_acceleration = 0.0;
};

namespace sloshing_roll_detail {

inline double wavenumber(int n, const RolledTank& t) { return n * std::numbers::pi / t.length; }
inline double projection(int n, const RolledTank& t) {  // c_n of y = sum c_n cos(k_n x)
  const double npi = n * std::numbers::pi;
  return n % 2 == 0 ? 0.0 : -4.0 * t.length / (npi * npi);
}
inline double natural_frequency_squared(int n, const RolledTank& t) {
  const double k = wavenumber(n, t);
  return t.gravity * k * std::tanh(k * t.depth);
}
// The right-hand side of mode n's equation at a motion.
inline double modal_forcing(int n, const RolledTank& t, const TankMotion& m) {
  const double k = wavenumber(n, t), c = projection(n, t);
  const double psi = 2.0 * c / k * std::tanh(0.5 * k * t.depth) + t.axis_height * c;
  return -(natural_frequency_squared(n, t) / t.gravity) *
         (c * (m.sway_acceleration + t.gravity * m.roll) + psi * m.roll_acceleration);
}
// The moment's part of the rigid motion and of Psi, given Y and theta''.
inline double kinematic_moment(const RolledTank& t, double y_force, double roll_acc) {
  const double L = t.length, h = t.depth, zo = t.axis_height, rho = t.density;
  double m = rho * y_force * L * L * L / 12.0 + rho * L * h * y_force * (-0.5 * h - zo);
  m += rho * roll_acc *
       (zo * (L * L * L / 12.0 - L * h * (0.5 * h + zo)) + h * L * L * L / 12.0 -
        L * (h * h * h / 3.0 + 0.5 * zo * h * h));
  for (int n = 1; n <= t.modes; n += 2) {
    const double k = wavenumber(n, t), c = projection(n, t), tanh2 = std::tanh(0.5 * k * h);
    m -= rho * roll_acc * (c * c * L / k * tanh2 + 8.0 * c / k * (0.5 * h / k - tanh2 / (k * k)));
  }
  return m;
}
// Mode n's moment per unit B_n'.
inline double modal_moment_factor(int n, const RolledTank& t) {
  const double k = wavenumber(n, t), h = t.depth;
  // 1 / cosh(k h) written so as not to overflow for high modes
  const double sech = 2.0 * std::exp(-k * h) / (1.0 + std::exp(-2.0 * k * h));
  return t.density * (projection(n, t) * 0.5 * t.length * sech +
                      2.0 * (t.axis_height * std::tanh(k * h) / k + (1.0 - sech) / (k * k)));
}

}  // namespace sloshing_roll_detail

// I_O of the same water frozen, its roll inertia about O per metre of tank width (kg m).
inline double rigid_water_roll_inertia(const RolledTank& t) {
  const double L = t.length, h = t.depth, zo = t.axis_height;
  return t.density * (L * L * L * h / 12.0 + L * (std::pow(-zo, 3) - std::pow(-h - zo, 3)) / 3.0);
}

// The moment M_rigid of the same water frozen, per metre of tank width (N m / m).
inline double rigid_water_roll_moment(const RolledTank& t, const TankMotion& m) {
  const double h = t.depth, mass = t.density * t.length * h;
  return mass * (-0.5 * h - t.axis_height) * (m.sway_acceleration + t.gravity * m.roll) -
         rigid_water_roll_inertia(t) * m.roll_acceleration;
}

// The steady state of sway eta_a sin(w t) and roll theta_a sin(w t) together (w off every
// mode): the amplitude of M's sin(w t) part, per metre of width (N m / m).
inline double steady_roll_moment(const RolledTank& t, double omega, double sway_amplitude,
                                 double roll_amplitude) {
  namespace d = sloshing_roll_detail;
  const double w2 = omega * omega;
  const TankMotion amp{-w2 * sway_amplitude, roll_amplitude, -w2 * roll_amplitude};
  double m =
      d::kinematic_moment(t, amp.sway_acceleration + t.gravity * amp.roll, amp.roll_acceleration);
  for (int n = 1; n <= t.modes; n += 2) {
    const double k = d::wavenumber(n, t);
    const double a = d::modal_forcing(n, t, amp) / (d::natural_frequency_squared(n, t) - w2);
    m += d::modal_moment_factor(n, t) * (-w2 * a) / (k * std::tanh(k * t.depth));
  }
  return m;
}

// The tank moved from rest by `motion` (its accelerations and roll as functions of time, zero
// rate at t = 0): the modal equations integrated by the classical Runge-Kutta method in steps
// of at most `step` (s; the default resolves mode 49 of Liu and Lin's tank, period 0.14 s, by
// 140 steps). Undamped: the free oscillation the start sets off never decays.
class ModalSloshing {
 public:
  ModalSloshing(const RolledTank& tank, std::function<TankMotion(double)> motion,
                double step = 1e-3)
      : tank_(tank),
        motion_(std::move(motion)),
        step_(step),
        a_((tank.modes + 1) / 2, 0.0),
        rate_((tank.modes + 1) / 2, 0.0) {}

  double time() const { return t_; }

  void advance_to(double t_end) {
    const int steps = static_cast<int>(std::ceil((t_end - t_) / step_ - 1e-9));
    if (steps <= 0) return;
    const double dt = (t_end - t_) / steps;
    const std::size_t n = a_.size();
    std::vector<double> k1a(n), k1v(n), k2a(n), k2v(n), k3a(n), k3v(n), k4a(n), k4v(n);
    for (int s = 0; s < steps; ++s) {
      const double t0 = t_;
      const TankMotion m0 = motion_(t0), mh = motion_(t0 + 0.5 * dt), m1 = motion_(t0 + dt);
      for (std::size_t i = 0; i < n; ++i) {
        const int mode = 2 * static_cast<int>(i) + 1;
        const double w2 = sloshing_roll_detail::natural_frequency_squared(mode, tank_);
        const double f0 = sloshing_roll_detail::modal_forcing(mode, tank_, m0);
        const double fh = sloshing_roll_detail::modal_forcing(mode, tank_, mh);
        const double f1 = sloshing_roll_detail::modal_forcing(mode, tank_, m1);
        const double a = a_[i], v = rate_[i];
        k1a[i] = v;
        k1v[i] = f0 - w2 * a;
        k2a[i] = v + 0.5 * dt * k1v[i];
        k2v[i] = fh - w2 * (a + 0.5 * dt * k1a[i]);
        k3a[i] = v + 0.5 * dt * k2v[i];
        k3v[i] = fh - w2 * (a + 0.5 * dt * k2a[i]);
        k4a[i] = v + dt * k3v[i];
        k4v[i] = f1 - w2 * (a + dt * k3a[i]);
        a_[i] = a + dt / 6.0 * (k1a[i] + 2.0 * k2a[i] + 2.0 * k3a[i] + k4a[i]);
        rate_[i] = v + dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
      }
      t_ = t0 + dt;
    }
  }

  // The free-surface elevation in the tank frame at y (from the centre line), m.
  double elevation(double y) const {
    double zeta = 0.0;
    for (std::size_t i = 0; i < a_.size(); ++i) {
      const int mode = 2 * static_cast<int>(i) + 1;
      zeta += a_[i] *
              std::cos(sloshing_roll_detail::wavenumber(mode, tank_) * (y + 0.5 * tank_.length));
    }
    return zeta;
  }

  // M about O at the current time, per metre of tank width (N m / m).
  double roll_moment() const {
    namespace d = sloshing_roll_detail;
    const TankMotion m = motion_(t_);
    double moment = d::kinematic_moment(tank_, m.sway_acceleration + tank_.gravity * m.roll,
                                        m.roll_acceleration);
    for (std::size_t i = 0; i < a_.size(); ++i) {
      const int mode = 2 * static_cast<int>(i) + 1;
      const double k = d::wavenumber(mode, tank_);
      const double a_acc =
          d::modal_forcing(mode, tank_, m) - d::natural_frequency_squared(mode, tank_) * a_[i];
      moment += d::modal_moment_factor(mode, tank_) * a_acc / (k * std::tanh(k * tank_.depth));
    }
    return moment;
  }

 private:
  RolledTank tank_;
  std::function<TankMotion(double)> motion_;
  double step_;
  double t_ = 0.0;
  std::vector<double> a_, rate_;  // A_n and A_n' of the odd modes
};

}  // namespace seaflood::test
