// Unit tests of the floodwater's drive (floodwater_drive.hpp) on synthetic records with known
// answers: the apparent heel of a given roll, sway and heave, the frozen water taken out.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "coupling/floodwater_drive.hpp"

namespace seaflood::coupling {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// Re(X e^{i w t}) + a half-frequency part h cos(w t / 2 + 0.3) + a mean.
double signal(Complex x, double w, double t, double half = 0.0, double mean = 0.0) {
  return std::real(x * std::exp(Complex(0.0, w * t))) + half * std::cos(0.5 * w * t + 0.3) + mean;
}

// A record at w of a wave of amplitude 0.6 m, a roll, sway and heave of given complex
// amplitudes per metre, and a floodwater moment made of the frozen water's (weight turned
// with the roll, rigid inertia) plus `free_surface` (N m/m); optional half-frequency parts.
FloodwaterDriveRecord record(double w, Complex roll, Complex sway, Complex heave,
                             const FrozenWater& frozen, Complex free_surface, double half) {
  const Complex wave = 0.6 * std::exp(Complex(0.0, 0.4));
  const double w2 = w * w;
  const Complex moment =
      kG * frozen.first_z * roll +
      w2 * (frozen.second * roll - frozen.first_z * sway + frozen.first_y * heave) + free_surface;
  FloodwaterDriveRecord r;
  r.frozen = frozen;
  r.centroid_height = -2.5;
  for (int i = 0; i <= 4000; ++i) {
    const double t = 0.05 * i;
    r.t.push_back(t);
    r.wave.push_back(signal(wave, w, t));
    r.roll.push_back(signal(roll * wave, w, t, half * 0.02, -0.05));
    r.sway.push_back(signal(sway * wave, w, t));
    r.heave.push_back(signal(heave * wave, w, t, 0.0, -0.7));
    r.moment.push_back(signal(moment * wave, w, t, half * 3e6, -2.5e7));
  }
  return r;
}

// The water of a closed tank in the quasi-static limit answers the apparent heel with the
// free-surface effect rho g i phi_a: the drive must return rho g i, in phase, whatever the
// roll, sway and heave and their phases, with the frozen water's moment (here several times
// the surface's) taken out exactly; the apparent heel is phi + (-w^2 (y - h phi)) / g.
TEST(FloodwaterDrive, ATankInTheQuasiStaticLimitAnswersTheApparentHeelWithItsFreeSurface) {
  const double w = 0.75, rho_g_i = 2.4e8, h = -2.5;
  const Complex roll = 0.01 * std::exp(Complex(0.0, 2.2));
  const Complex sway = 0.7 * std::exp(Complex(0.0, 1.6));
  const Complex heave = 1.05 * std::exp(Complex(0.0, -0.1));
  const FrozenWater frozen{2.9e6, 2.9e6 * 1.7, 2.9e6 * h, 2.9e6 * (1.7 * 1.7 + h * h) + 4e7};
  const Complex apparent = roll - w * w * (sway - h * roll) / kG;
  for (const double half : {0.0, 1.0}) {
    const auto r = record(w, roll, sway, heave, frozen, rho_g_i * apparent, half);
    // A window of 10 whole periods, as the RAO's fit takes (a parametric roll at w / 2 in the
    // second pass).
    const double end = r.t.back(), start = end - 10.0 * 2.0 * kPi / w;
    const auto d = floodwater_drive(r, w, start, end, kG);
    EXPECT_NEAR(d.roll, std::abs(roll), 1e-9);
    EXPECT_NEAR(d.sway_heel, w * w * std::abs(sway - h * roll) / kG, 1e-9);
    EXPECT_NEAR(d.apparent_heel, std::abs(apparent), 1e-9);
    EXPECT_NEAR(d.free_surface_per_heel / rho_g_i, 1.0, 1e-7) << half;
    EXPECT_NEAR(d.free_surface_phase, 0.0, 1e-7) << half;
    EXPECT_NEAR(d.free_surface_moment / (rho_g_i * std::abs(apparent)), 1.0, 1e-7);
    // (the frozen water's part is no small correction: left in, it moves the answer by 47% of
    // the free-surface moment here)
    auto left_in = r;
    left_in.frozen = {};
    const auto l = floodwater_drive(left_in, w, start, end, kG);
    EXPECT_GT(std::abs(std::polar(l.free_surface_per_heel, l.free_surface_phase) - rho_g_i),
              0.3 * rho_g_i);
  }
}

// A surface that lags the apparent heel by 60 deg (a tank near its first mode) comes back as
// such, driven by the sway alone. A roll that keeps the apparent gravity upright in the ship
// (phi = w^2 y / (g + h w^2)) leaves the water nothing to answer: refused, as is a record
// whose series differ in length.
TEST(FloodwaterDrive, ALaggingSurfaceComesBackWithItsPhaseAndNoHeelIsRefused) {
  const double w = 0.9, h = -2.5;
  const Complex sway = 0.5 * std::exp(Complex(0.0, 0.7));
  const FrozenWater frozen{1e6, 0.0, 1e6 * h, 1e6 * h * h};
  const Complex apparent = -w * w * sway / kG;
  const Complex response = 5e8 * std::exp(Complex(0.0, -kPi / 3.0)) * apparent;
  auto r = record(w, 0.0, sway, 0.0, frozen, response, 0.0);
  const double end = r.t.back(), start = end - 8.0 * 2.0 * kPi / w;
  const auto d = floodwater_drive(r, w, start, end, kG);
  EXPECT_NEAR(d.free_surface_per_heel / 5e8, 1.0, 1e-7);
  EXPECT_NEAR(d.free_surface_phase, -kPi / 3.0, 1e-7);
  EXPECT_NEAR(d.apparent_heel, d.sway_heel, 1e-12);
  // phi + (-w^2 (y - h phi)) / g = 0 for phi = w^2 y / (g + h w^2): the apparent gravity
  // stays upright in the ship.
  const Complex roll = w * w * sway / (kG + h * w * w);
  r = record(w, roll, sway, 0.0, frozen, 0.0, 0.0);
  EXPECT_THROW(floodwater_drive(r, w, start, end, kG), std::invalid_argument);
  r.moment.pop_back();
  EXPECT_THROW(floodwater_drive(r, w, start, end, kG), std::invalid_argument);
}

// The frozen water of a box compartment (4 x 6 x 3 m, its floor 1 m above the baseline, O at
// 5 m) holding 1.5 m of water upright: the point mass m r^2 about O plus, with the compartment
// given, the water's own roll inertia m (B^2 + h^2) / 12; without a density it is refused.
TEST(FloodwaterDrive, FrozenWaterCarriesEachCompartmentsOwnRollInertia) {
  Compartment box;
  box.name = "B";
  box.shape = make_box({-2.0, 1.0, 1.0}, {2.0, 7.0, 4.0});
  box.floodable_volume = volume(box.shape);
  const double rho = 1025.0, depth = 1.5, mass = rho * 4.0 * 6.0 * depth;
  const std::vector<double> t{0.0, 1.0, 2.0}, roll(3, 0.0);
  CompartmentWaterSeries c{{mass, mass, mass}, {4.0, 4.0, 4.0}, {1.75, 1.75, 1.75}};
  const double ry = 4.0, rz = 1.75 - 5.0;
  const FrozenWater points = frozen_water(t, roll, {c}, -1.0, 5.0);
  EXPECT_NEAR(points.second / (mass * (ry * ry + rz * rz)), 1.0, 1e-12);
  c.compartment = &box;
  c.density = rho;
  const FrozenWater rigid = frozen_water(t, roll, {c}, -1.0, 5.0);
  EXPECT_NEAR(rigid.second / (mass * (ry * ry + rz * rz + (36.0 + depth * depth) / 12.0)), 1.0,
              1e-12);
  EXPECT_NEAR(rigid.first_z, points.first_z, 1e-9);
  c.density = 0.0;
  EXPECT_THROW(frozen_water(t, roll, {c}, -1.0, 5.0), std::invalid_argument);
}

}  // namespace
}  // namespace seaflood::coupling
