// A linear progressive wave carried into a box of sea by its open sides: with the wave's
// pressure on the hydrostatic sides (NsCase::sea_wave_pressure), the velocity inside is the
// wave's (Airy theory, the potential of thesis Eq. 6.20); with the column to the local
// elevation alone (the long-wave limit) it is not: it does not decay with depth.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "ns/solver.hpp"

namespace seaflood::ns {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81, kRho = 1000.0;
// A 2-D box 5 m long of sea 15 m deep under 3 m of air (z = 0 the calm surface), cells
// 0.25 m. The wave: amplitude 0.1 m, omega 1.5 rad/s (27 m long, steepness ka = 0.023:
// linear), its crest and trough within the cell rows next to z = 0; the box is 0.18 of a
// wavelength. (A 0.3 m wave, below, checks the sides when the trough leaves those rows.)
constexpr double kLength = 5.0, kDepth = 15.0, kAir = 3.0, kCell = 0.25;
constexpr double kAmplitude = 0.1, kOmega = 1.5;
constexpr double kSteepAmplitude = 0.3;  // m: its trough falls below the row under z = 0
constexpr double kPeriod = 2.0 * kPi / kOmega;
constexpr double kRamp = 5.0 * kPeriod;  // s: the wave grows over five periods

// The finite-depth dispersion relation omega^2 = g k tanh(k h), by Newton from deep water.
double wavenumber() {
  double k = kOmega * kOmega / kG;
  for (int it = 0; it < 50; ++it) {
    const double f = kG * k * std::tanh(k * kDepth) - kOmega * kOmega;
    const double df =
        kG * std::tanh(k * kDepth) + kG * k * kDepth / std::pow(std::cosh(k * kDepth), 2);
    k -= f / df;
  }
  return k;
}

double ramp(double t) { return t >= kRamp ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / kRamp)); }

struct Airy {
  double amplitude = kAmplitude;
  double k = wavenumber();
  double eta(double x, double t) const {
    return ramp(t) * amplitude * std::cos(k * x - kOmega * t);
  }
  // Horizontal and vertical velocity (m/s) at (x, z), z below the calm surface.
  double u(double x, double z, double t) const {
    return ramp(t) * amplitude * kOmega * std::cosh(k * (z + kDepth)) / std::sinh(k * kDepth) *
           std::cos(k * x - kOmega * t);
  }
  double w(double x, double z, double t) const {
    return ramp(t) * amplitude * kOmega * std::sinh(k * (z + kDepth)) / std::sinh(k * kDepth) *
           std::sin(k * x - kOmega * t);
  }
  // The dynamic pressure less the column to the local elevation, rho g eta (cosh / cosh - 1)
  // below the calm surface; above it the column to the elevation is the linear pressure.
  double pressure_beyond_column(double x, double z, double t) const {
    if (z >= 0.0) return 0.0;
    return kRho * kG * eta(x, t) * (std::cosh(k * (z + kDepth)) / std::cosh(k * kDepth) - 1.0);
  }
};

NsCase wave_box(bool wave_pressure, double amplitude = kAmplitude) {
  NsCase c{RectilinearGrid::uniform(
      {0.0, 0.0, -kDepth}, {kLength, 1.0, kAir},
      {static_cast<int>(kLength / kCell), 1, static_cast<int>((kDepth + kAir) / kCell)})};
  c.boundaries.kind.fill(BoundaryKind::kFreeSlipWall);
  c.boundaries.kind[static_cast<int>(Side::kXMin)] = BoundaryKind::kHydrostatic;
  c.boundaries.kind[static_cast<int>(Side::kXMax)] = BoundaryKind::kHydrostatic;
  c.boundaries.kind[static_cast<int>(Side::kZMax)] = BoundaryKind::kAtmosphere;
  c.gravity = {0.0, 0.0, -kG};
  c.fluids.water_density = kRho;
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.0 ? 1.0 : 0.0; };
  Airy airy;
  airy.amplitude = amplitude;
  c.sea = [airy](double x, double, double t) { return airy.eta(x, t); };
  if (wave_pressure) {
    c.sea_wave_pressure = [airy](const Eigen::Vector3d& x, double t) {
      return airy.pressure_beyond_column(x.x(), x.z(), t);
    };
  }
  c.time_step.courant_limit = 0.5;
  c.time_step.max_step = kPeriod / 100.0;
  return c;
}

// The first harmonic (complex amplitude at omega, m/s) of the x-face velocity nearest
// (x, z) and of the z-face velocity likewise, from the numerical run and from Airy, over four
// periods after the ramp and one more period, sampled 40 times a period. The box's own
// free-surface modes (the sides hold the pressure: phi = 0 there, the first at 2.5 rad/s
// for this box) are excited by the start and not radiated away; the harmonic at the wave's
// frequency leaves them out.
struct Harmonics {
  std::complex<double> u, w, u_airy, w_airy;
};

// Runs `solver` over `periods` periods of omega (from t_begin, 40 samples a period) and
// accumulates those harmonics mid-box at each depth, with the reference velocities u_ref and
// w_ref (callables of x, z, t).
template <class U, class W>
std::vector<Harmonics> mid_box_harmonics(Solver& solver, const std::vector<double>& depths,
                                         double omega, double t_begin, int periods, U u_ref,
                                         W w_ref) {
  const RectilinearGrid& g = solver.grid();
  const double x = 0.5 * kLength, period = 2.0 * kPi / omega;
  const int i_face = static_cast<int>(std::lround(x / kCell));
  const int i_cell = static_cast<int>(x / kCell);
  std::vector<Harmonics> h(depths.size());
  constexpr int kSamples = 40;
  for (int n = 1; n <= kSamples * periods; ++n) {
    const double t = t_begin + n * period / kSamples;
    solver.advance_to(t);
    const std::complex<double> weight = std::polar(2.0 / (kSamples * periods), omega * t);
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const int k_cell = static_cast<int>((depths[d] + kDepth) / kCell);
      const int k_face = static_cast<int>(std::lround((depths[d] + kDepth) / kCell));
      const double xu = g.nodes(0)[i_face], zu = g.centres(2)[k_cell];
      const double xw = g.centres(0)[i_cell], zw = g.nodes(2)[k_face];
      h[d].u += weight * solver.fields().velocity[0][g.face_index(0, i_face, 0, k_cell)];
      h[d].w += weight * solver.fields().velocity[2][g.face_index(2, i_cell, 0, k_face)];
      h[d].u_airy += weight * u_ref(xu, zu, t);
      h[d].w_airy += weight * w_ref(xw, zw, t);
    }
  }
  return h;
}

std::vector<Harmonics> run(bool wave_pressure, const std::vector<double>& depths) {
  Solver solver(wave_box(wave_pressure));
  const Airy airy;
  return mid_box_harmonics(
      solver, depths, kOmega, kRamp + kPeriod, 4,
      [&airy](double x, double z, double t) { return airy.u(x, z, t); },
      [&airy](double x, double z, double t) { return airy.w(x, z, t); });
}

// Mid-box at 2 m (Airy's decay cosh k(z + h) / sinh k h: 0.64 of the surface's) and 6 m
// (0.25) below the calm surface. Measured: errors of 5-7% of the harmonic's amplitude in u
// and w at both depths; the column alone 27-260%. The limit, 10%: the wave's amplitude is
// 0.4 of a cell, so the surface's position (which the sides' inflow fraction and the
// pressure's rows follow) is resolved to a fraction of its amplitude only, and the spurious
// air currents over the surface (up to 0.9 m/s) leave their mark on the top water row. The
// column alone misses the decay: its velocity is nearly uniform in depth.
TEST(WaveInflow, OpenSidesCarryTheAiryVelocityWithTheWavePressure) {
  const std::vector<double> depths = {-2.0, -6.0};
  const auto with = run(true, depths);
  const auto without = run(false, depths);
  for (std::size_t d = 0; d < depths.size(); ++d) {
    const double u_ref = std::abs(with[d].u_airy), w_ref = std::abs(with[d].w_airy);
    const double eu = std::abs(with[d].u - with[d].u_airy) / u_ref;
    const double ew = std::abs(with[d].w - with[d].w_airy) / w_ref;
    const double eu0 = std::abs(without[d].u - without[d].u_airy) / u_ref;
    const double ew0 = std::abs(without[d].w - without[d].w_airy) / w_ref;
    std::printf(
        "z = %.1f m: Airy |u| %.4f |w| %.4f m/s; error with the wave pressure u %.3f "
        "w %.3f, with the column alone u %.3f w %.3f\n",
        depths[d], u_ref, w_ref, eu, ew, eu0, ew0);
    EXPECT_LT(eu, 0.1) << depths[d];
    EXPECT_LT(ew, 0.1) << depths[d];
  }
  EXPECT_GT(std::abs(without[1].u - without[1].u_airy) / std::abs(without[1].u_airy), 0.3);
}

// A wave three times higher, whose trough falls below the cell row under the calm surface
// at the sides: those rows' faces are in air outside, and the wave's pressure (the water's)
// must not reach them. It did once: 80 Pa of water pressure on air faces blew air in at
// 50 m/s within a period. The air over a wave moves faster than the water (VOF's spurious
// air currents, 1.6 m/s measured, the water's orbital speed at the surface 0.45 m/s); the
// limit, 3 m/s, is what the column alone gives (3.1 m/s measured).
TEST(WaveInflow, ATroughBelowACellRowStartsNoAirJet) {
  Solver solver(wave_box(true, kSteepAmplitude));
  double fastest = 0.0;
  for (int n = 1; n <= 40; ++n) {
    solver.advance_to(n * (kRamp + 2.0 * kPeriod) / 40.0);
    for (const auto& component : solver.fields().velocity)
      fastest = std::max(fastest, component.lpNorm<Eigen::Infinity>());
  }
  std::printf("largest speed over %.1f s: %.3f m/s (orbital speed at the surface %.3f m/s)\n",
              kRamp + 2.0 * kPeriod, fastest, kSteepAmplitude * kOmega);
  EXPECT_LT(fastest, 3.0);
}

// The same sea seen from a frame advancing at U = 1 m/s into the waves (a ship at forward
// speed in head seas, thesis Sec. 6.1.6): the box's fore and aft sides are stream sides
// carrying the uniform stream (-U, 0, 0) plus the wave's own velocity
// (NsCase::sea_wave_velocity); a hydrostatic side along the stream (y = 0, the wave's
// pressure on it: the sea box's outer side in a ship case) and the atmospheric top fix the
// pressure and the level. The frame meets the wave at omega_e = omega + k U = 1.729 rad/s.
// The first harmonic at omega_e of u and w mid-box, over eight encounter periods after the
// ramp, against Airy's at the advanced position x + U t. Measured: u within 3.9% (2 m deep)
// and 5.1% (6 m), w within 13.6% and 15.5%; with the uniform stream alone on those sides u
// is off by 26-28% (the side along the stream brings some of the wave in) and w by 4%.
// Limits: u 10% as at zero speed, and at least 0.2 without the wave's velocity; w 20%.
// w is the weak point: it carries a pattern along the box (-13% near both ends, +7 to +13%
// mid-box, phases off by up to 10 deg) that is the same on 0.125 m cells, without the side
// along the stream, with HRIC, and with steps of a 200th and a 400th of the period (u's
// error is first order in the step: 3.9, 2.0, 0.8% at 2 m; w's stays 12-14%), grows with U
// (-5% at 0.5 m/s, 2% at rest, where u and w agree to 3%), flips with the stream's
// direction, and whose source was not found. With the stream alone w is better (4% here,
// 2% in a 10 m box where u is then within 5-7%), which is why the coupling leaves the
// wave's velocity off (coupling/cfd_floodwater.cpp; docs/validation/cfd-coupling.md).
std::vector<Harmonics> run_stream(bool wave_velocity, const std::vector<double>& depths,
                                  double steps_per_period) {
  constexpr double kU = 1.0, kWidth = 0.5;
  NsCase c{
      RectilinearGrid::uniform({0.0, 0.0, -kDepth}, {kLength, kWidth, kAir},
                               {static_cast<int>(kLength / kCell), static_cast<int>(kWidth / kCell),
                                static_cast<int>((kDepth + kAir) / kCell)})};
  c.boundaries.kind.fill(BoundaryKind::kFreeSlipWall);
  c.boundaries.set_stream(Side::kXMin, 0.0);
  c.boundaries.set_stream(Side::kXMax, 0.0);
  c.boundaries.set_hydrostatic(Side::kYMin, 0.0);
  c.boundaries.kind[static_cast<int>(Side::kZMax)] = BoundaryKind::kAtmosphere;
  c.boundaries.stream_velocity = {-kU, 0.0, 0.0};
  c.boundaries.stream_ramp = kRamp;
  c.gravity = {0.0, 0.0, -kG};
  c.fluids.water_density = kRho;
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.0 ? 1.0 : 0.0; };
  // Airy's wave travelling toward -x, eta = a cos(k X + omega t), at earth X = x + U t.
  const double k = Airy{}.k;
  auto theta = [k](double x, double t) { return k * (x + kU * t) + kOmega * t; };
  auto eta = [theta](double x, double t) { return ramp(t) * kAmplitude * std::cos(theta(x, t)); };
  auto u = [k, theta](double x, double z, double t) {
    return -ramp(t) * kAmplitude * kOmega * std::cosh(k * (z + kDepth)) / std::sinh(k * kDepth) *
           std::cos(theta(x, t));
  };
  auto w = [k, theta](double x, double z, double t) {
    return -ramp(t) * kAmplitude * kOmega * std::sinh(k * (z + kDepth)) / std::sinh(k * kDepth) *
           std::sin(theta(x, t));
  };
  c.sea = [eta](double x, double, double t) { return eta(x, t); };
  c.sea_wave_pressure = [k, eta](const Eigen::Vector3d& p, double t) {
    if (p.z() >= 0.0) return 0.0;
    return kRho * kG * eta(p.x(), t) *
           (std::cosh(k * (p.z() + kDepth)) / std::cosh(k * kDepth) - 1.0);
  };
  if (wave_velocity) {
    c.sea_wave_velocity = [u, w](const Eigen::Vector3d& p, double t) {
      const double z = std::min(p.z(), 0.0);
      return Eigen::Vector3d(u(p.x(), z, t), 0.0, w(p.x(), z, t));
    };
  }
  c.time_step.courant_limit = 0.5;
  c.time_step.max_step = kPeriod / steps_per_period;
  Solver solver(std::move(c));
  const double we = kOmega + k * kU;
  return mid_box_harmonics(solver, depths, we, kRamp + 2.0 * kPi / we, 8, u, w);
}

TEST(WaveInflow, StreamSidesCarryTheWaveAtItsEncounterFrequency) {
  const std::vector<double> depths = {-2.0, -6.0};
  const auto withs = run_stream(true, depths, 100.0);
  const auto withouts = run_stream(false, depths, 100.0);
  for (std::size_t d = 0; d < depths.size(); ++d) {
    const double depth = depths[d];
    const auto& with = withs[d];
    const auto& without = withouts[d];
    const double u_ref = std::abs(with.u_airy), w_ref = std::abs(with.w_airy);
    const double eu = std::abs(with.u - with.u_airy) / u_ref;
    const double ew = std::abs(with.w - with.w_airy) / w_ref;
    const double eu0 = std::abs(without.u - without.u_airy) / u_ref;
    const double ew0 = std::abs(without.w - without.w_airy) / w_ref;
    std::printf(
        "stream 1 m/s, z = %.1f m: Airy |u| %.4f |w| %.4f m/s at omega_e; error with the wave's "
        "velocity u %.3f w %.3f, with the stream alone u %.3f w %.3f\n",
        depth, u_ref, w_ref, eu, ew, eu0, ew0);
    EXPECT_LT(eu, 0.1) << depth;
    EXPECT_LT(ew, 0.2) << depth;
    EXPECT_GT(eu0, 0.2) << depth;
  }
}

}  // namespace
}  // namespace seaflood::ns
