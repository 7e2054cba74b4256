// Checks the swayed-and-rolled tank's linear reference (tests/ns/sloshing_roll_reference.hpp):
// against the sway-only solution, a finite-difference solution of the same problem, its
// quasi-static limit and the closed-form response of a roll started from rest.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <vector>

#include "tests/ns/sloshing_reference.hpp"
#include "tests/ns/sloshing_roll_reference.hpp"

using seaflood::test::ModalSloshing;
using seaflood::test::RolledTank;
using seaflood::test::TankMotion;

namespace {

constexpr double kPi = std::numbers::pi;

// The steady response's roll moment amplitude from a cell-centred finite-volume solution of
// the frequency-domain problem for Phi = phi(y, z) w cos(w t): Laplace, d phi / dn = V . n on
// the walls and the bottom with V = (eta_a - theta_a (z - z_o), theta_a y), and at the still
// surface phi_tt + g phi_z = 0, i.e. phi_z = (w^2 / g) phi (the terms in theta' y of the
// kinematic and dynamic conditions cancel). Then p' = rho (w^2 phi - g theta_a y) sin(w t).
// Second order in the cell size; nothing of the modal solution is used.
double finite_difference_roll_moment(const RolledTank& t, double omega, double eta_a,
                                     double theta_a, int nx, int nz) {
  const double L = t.length, h = t.depth, zo = t.axis_height, dx = L / nx, dz = h / nz;
  const double r = omega * omega / t.gravity;
  auto index = [nz](int i, int k) { return i * nz + k; };
  auto vy = [&](double z) { return eta_a - theta_a * (z - zo); };
  auto vz = [&](double y) { return theta_a * y; };
  std::vector<double> yc(nx), zc(nz);
  for (int i = 0; i < nx; ++i) yc[i] = -0.5 * L + (i + 0.5) * dx;
  for (int k = 0; k < nz; ++k) zc[k] = -h + (k + 0.5) * dz;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nx * nz);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      const int p = index(i, k);
      double diagonal = 0.0;
      auto link = [&](int q, double c) {
        entries.emplace_back(p, q, c);
        diagonal -= c;
      };
      if (i > 0) link(index(i - 1, k), dz / dx);
      if (i < nx - 1) link(index(i + 1, k), dz / dx);
      if (k > 0) link(index(i, k - 1), dx / dz);
      if (k < nz - 1) {
        link(index(i, k + 1), dx / dz);
      } else {  // the surface: outward flux r phi_face dx, phi_face = phi_c / (1 - r dz / 2)
        diagonal += r * dx / (1.0 - 0.5 * r * dz);
      }
      // Prescribed outward fluxes (d phi / dn times the face) go to the right-hand side.
      if (i == 0) rhs[p] += vy(zc[k]) * dz;  // left wall, n = -y: d phi / dn = -V_y
      if (i == nx - 1) rhs[p] -= vy(zc[k]) * dz;
      if (k == 0) rhs[p] += vz(yc[i]) * dx;  // bottom, n = -z
      entries.emplace_back(p, p, diagonal);
    }
  }
  Eigen::SparseMatrix<double> a(nx * nz, nx * nz);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
  const Eigen::VectorXd phi = lu.solve(rhs);
  auto pressure = [&](double value, double y) {
    return t.density * (omega * omega * value - t.gravity * theta_a * y);
  };
  double moment = 0.0;
  for (int i = 0; i < nx; ++i) {  // bottom: int -y p' dy, phi extrapolated with d phi / dz = V_z
    const double value = phi[index(i, 0)] - vz(yc[i]) * 0.5 * dz;
    moment += -yc[i] * pressure(value, yc[i]) * dx;
  }
  for (int k = 0; k < nz; ++k) {  // walls: int (z - z_o) [p'(-L/2) - p'(L/2)] dz
    const double left = phi[index(0, k)] - vy(zc[k]) * 0.5 * dx;
    const double right = phi[index(nx - 1, k)] + vy(zc[k]) * 0.5 * dx;
    moment += (zc[k] - zo) * (pressure(left, -0.5 * L) - pressure(right, 0.5 * L)) * dz;
  }
  return moment;
}

}  // namespace

// The modal solution and the finite-difference one of the same boundary-value problem, in roll,
// in sway and in both, below, between and above the first two forced modes of Liu and Lin's
// tank (w1 = 6.06, w3 = 11.1 rad/s) and with O above, at and below the still surface. The
// finite differences converge at second order (measured: within 1.15e-3 of the moment's scale,
// the larger of the moment and the rigid water's, on 120 x 30 cells, 2.9e-4 on 240 x 60); the
// limit, 1e-3 of the scale on 240 x 60, is 3.4 times that.
TEST(SloshingRollReference, SteadyMomentAgreesWithFiniteDifferences) {
  double worst = 0.0;
  for (const double zo : {0.25, 0.0, -0.05}) {
    RolledTank tank;
    tank.axis_height = zo;
    for (const double ratio : {0.3, 0.583, 1.4, 2.4}) {
      const double w = ratio * 6.0578;
      for (const auto& [eta, theta] : {std::pair{0.0, 0.02}, {0.003, 0.0}, {0.003, -0.03}}) {
        const double modal = seaflood::test::steady_roll_moment(tank, w, eta, theta);
        const double fd = finite_difference_roll_moment(tank, w, eta, theta, 240, 60);
        const TankMotion amp{-w * w * eta, theta, -w * w * theta};
        const double scale =
            std::max(std::abs(modal), std::abs(seaflood::test::rigid_water_roll_moment(tank, amp)));
        worst = std::max(worst, std::abs(fd - modal) / scale);
        EXPECT_NEAR(fd, modal, 1e-3 * scale)
            << "z_o " << zo << ", w / w1 " << ratio << ", eta " << eta << ", theta " << theta;
      }
    }
  }
  std::printf("rolled tank: finite differences within %.2e of the modal moment's scale\n", worst);
}

// At w -> 0 the water's moment beyond the frozen water's is the free-surface effect
// rho g (L^3 / 12) theta exactly, and a sway adds nothing to it.
TEST(SloshingRollReference, QuasiStaticRollGivesTheFreeSurfaceEffect) {
  RolledTank tank;
  const double theta = 0.02, w = 1e-4;
  const TankMotion amp{0.0, theta, -w * w * theta};
  const double fs = seaflood::test::steady_roll_moment(tank, w, 0.0, theta) -
                    seaflood::test::rigid_water_roll_moment(tank, amp);
  const double rho_g_i = tank.density * tank.gravity * std::pow(tank.length, 3) / 12.0 * theta;
  EXPECT_NEAR(fs / rho_g_i, 1.0, 1e-6);
}

// Sway alone from rest as x_T = -a sin(w t): the time-domain modal integration against the
// closed form of tests/ns/sloshing_reference.hpp (elevation and the free surface's moment),
// below the mode and at it, over 3 s.
TEST(SloshingRollReference, SwayFromRestIsTheClosedFormSolution) {
  for (const double ratio : {0.583, 1.0}) {
    seaflood::test::SloshingTank swayed;
    swayed.omega = ratio * seaflood::test::natural_frequency(1, swayed);
    RolledTank tank;
    tank.length = swayed.length;
    tank.depth = swayed.depth;
    tank.gravity = swayed.gravity;
    ModalSloshing modal(tank, [&](double t) {
      return TankMotion{seaflood::test::tank_acceleration(t, swayed), 0.0, 0.0};
    });
    const double scale = swayed.amplitude * swayed.omega * swayed.omega * swayed.length /
                         swayed.gravity;  // the quasi-static tilt's elevation
    double worst_eta = 0.0, worst_moment = 0.0, largest_moment = 0.0;
    for (int k = 1; k <= 60; ++k) {
      const double t = 0.05 * k;
      modal.advance_to(t);
      const TankMotion m{seaflood::test::tank_acceleration(t, swayed), 0.0, 0.0};
      const double fs = modal.roll_moment() - seaflood::test::rigid_water_roll_moment(tank, m);
      const double exact = seaflood::test::sloshing_free_surface_roll_moment(
          t, tank.axis_height, swayed, tank.density, tank.modes);
      for (const double y : {-0.265, 0.0, 0.2}) {
        const double closed =
            seaflood::test::sloshing_elevation(y + 0.5 * tank.length, t, swayed, tank.modes);
        worst_eta = std::max(worst_eta, std::abs(modal.elevation(y) - closed));
      }
      worst_moment = std::max(worst_moment, std::abs(fs - exact));
      largest_moment = std::max(largest_moment, std::abs(exact));
    }
    EXPECT_LT(worst_eta, 1e-6 * scale) << ratio;
    EXPECT_LT(worst_moment, 1e-6 * largest_moment) << ratio;
  }
}

// Roll alone from rest as theta = theta_a (1 - cos w t) (no rate at t = 0): each mode's
// amplitude against the closed form A_n = F0 / w_n^2 (1 - cos w_n t) + Fc (cos w t -
// cos w_n t) / (w_n^2 - w^2) of A_n'' + w_n^2 A_n = F0 + Fc cos(w t), read through the elevation
// at the walls and mid-tank; and the moment's time series, through the steady solution's
// pieces, at the end.
TEST(SloshingRollReference, RollFromRestIsTheClosedFormSolution) {
  RolledTank tank;
  const double w = 0.7 * 6.0578, theta_a = 0.01;
  auto motion = [&](double t) {
    return TankMotion{0.0, theta_a * (1.0 - std::cos(w * t)), theta_a * w * w * std::cos(w * t)};
  };
  ModalSloshing modal(tank, motion);
  auto closed_elevation = [&](double y, double t) {
    double zeta = 0.0;
    for (int n = 1; n <= tank.modes; n += 2) {
      const double k = n * kPi / tank.length, c = -4.0 * tank.length / (n * n * kPi * kPi);
      const double wn2 = tank.gravity * k * std::tanh(k * tank.depth), wn = std::sqrt(wn2);
      const double psi = 2.0 * c / k * std::tanh(0.5 * k * tank.depth) + tank.axis_height * c;
      const double f0 = -wn2 * c * theta_a;
      const double fc = -(wn2 / tank.gravity) * theta_a * (psi * w * w - c * tank.gravity);
      const double a = f0 / wn2 * (1.0 - std::cos(wn * t)) +
                       fc * (std::cos(w * t) - std::cos(wn * t)) / (wn2 - w * w);
      zeta += a * std::cos(k * (y + 0.5 * tank.length));
    }
    return zeta;
  };
  const double scale = theta_a * tank.length;  // the tilt's elevation at the walls
  double worst = 0.0;
  for (int k = 1; k <= 40; ++k) {
    const double t = 0.05 * k;
    modal.advance_to(t);
    for (const double y : {-0.285, 0.0, 0.285})
      worst = std::max(worst, std::abs(modal.elevation(y) - closed_elevation(y, t)));
  }
  EXPECT_LT(worst, 1e-6 * scale);
  EXPECT_GT(std::abs(closed_elevation(0.285, 2.0)), 0.05 * scale);  // it did slosh
}
