// Unit tests of the motion post-processing (motion_analysis.hpp) on synthetic signals with
// known answers: damped oscillators (linear, linear + quadratic, about a mean), harmonic fits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "coupling/motion_analysis.hpp"

namespace seaflood::coupling {
namespace {

constexpr double kPi = std::numbers::pi;

struct Series {
  std::vector<double> t, x;
};

// x = mean + A e^{-zeta wn t} cos(wd t), wd = wn sqrt(1 - zeta^2): the exact free decay of
// phi'' + 2 zeta wn phi' + wn^2 (phi - mean) = 0.
Series linear_decay(double amplitude, double zeta, double wn, double mean, double dt,
                    double duration) {
  Series s;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  for (int i = 0; i * dt <= duration; ++i) {
    const double t = i * dt;
    s.t.push_back(t);
    s.x.push_back(mean + amplitude * std::exp(-zeta * wn * t) * std::cos(wd * t));
  }
  return s;
}

// phi'' + 2 zeta wn phi' + q |phi'| phi' + wn^2 (phi - mean) = 0 from rest at mean + phi0,
// classical RK4 with a fixed step (error O(dt^4): at wn dt = 2 pi / 2000 far below 1e-8).
Series quadratic_decay(double phi0, double zeta, double q, double wn, double mean, double dt,
                       double duration) {
  auto f = [&](double p, double v) {
    return -2.0 * zeta * wn * v - q * std::abs(v) * v - wn * wn * (p - mean);
  };
  Series s;
  double p = mean + phi0, v = 0.0;
  const int steps = static_cast<int>(std::round(duration / dt));
  for (int i = 0; i <= steps; ++i) {
    s.t.push_back(i * dt);
    s.x.push_back(p);
    const double k1p = v, k1v = f(p, v);
    const double k2p = v + 0.5 * dt * k1v, k2v = f(p + 0.5 * dt * k1p, v + 0.5 * dt * k1v);
    const double k3p = v + 0.5 * dt * k2v, k3v = f(p + 0.5 * dt * k2p, v + 0.5 * dt * k2v);
    const double k4p = v + dt * k3v, k4v = f(p + dt * k3p, v + dt * k3v);
    p += dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
    v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  return s;
}

TEST(LevelCrossings, InterpolatesAndIgnoresNoiseWithHysteresis) {
  // A sampled line crosses zero between samples: linear interpolation is exact.
  std::vector<double> t{0.0, 1.0, 2.0, 3.0}, x{-1.0, -0.5, 0.5, 1.0};
  auto c = level_crossings(t, x, 0.0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].t, 1.5);
  EXPECT_TRUE(c[0].upward);
  // A wiggle about the level of size 0.01: three crossings plain, one with hysteresis 0.05.
  t = {0, 1, 2, 3, 4, 5};
  x = {-1.0, -0.01, 0.01, -0.01, 0.01, 1.0};
  EXPECT_EQ(level_crossings(t, x, 0.0).size(), 3u);
  c = level_crossings(t, x, 0.0, 0.05);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].t, 3.5);  // the last straddle before x passed +0.05
}

TEST(FindExtrema, ParabolicRefinementIsExactForAParabola) {
  std::vector<double> t, x;
  for (int i = 0; i <= 40; ++i) {
    t.push_back(0.1 * i + 0.013 * (i % 3));                            // uneven spacing
    x.push_back(2.0 - 3.0 * (t.back() - 1.234) * (t.back() - 1.234));  // max 2 at t = 1.234
  }
  const auto e = find_extrema(t, x, 0.0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].maximum);
  EXPECT_NEAR(e[0].t, 1.234, 1e-12);
  EXPECT_NEAR(e[0].value, 2.0, 1e-12);
}

TEST(RollDecay, LinearOscillatorExact) {
  const double wn = 0.483, zeta = 0.05, amplitude = 0.12;  // rad
  const double td = 2.0 * kPi / (wn * std::sqrt(1.0 - zeta * zeta));
  const Series s = linear_decay(amplitude, zeta, wn, 0.0, td / 1000.0, 12.0 * td);
  DecayOptions opt;
  opt.mean = DecayMean::given;
  const RollDecay r = analyse_roll_decay(s.t, s.x, opt);
  std::printf("linear: %d extrema, wn %.8f (exact %.8f), zeta %.8f, p1 %.8f, p2 %.2e\n",
              r.extrema_used, r.natural_frequency, wn, r.damping_ratio, r.p1, r.p2);
  EXPECT_GE(r.extrema_used, 22);
  EXPECT_NEAR(r.period_from_crossings / td, 1.0, 1e-6);
  EXPECT_NEAR(r.period_from_extrema / td, 1.0, 1e-6);
  EXPECT_NEAR(r.natural_frequency / wn, 1.0, 1e-4);
  EXPECT_NEAR(r.damping_ratio / zeta, 1.0, 1e-4);
  EXPECT_NEAR(r.linear_damping_ratio / zeta, 1.0, 1e-4);
  EXPECT_NEAR(r.p2, 0.0, 1e-4 * zeta / amplitude);  // no amplitude dependence
  EXPECT_NEAR(r.log_decrement, 2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta), 1e-4 * zeta);
  for (const auto& h : r.half_cycles) EXPECT_NEAR(h.damping_ratio / zeta, 1.0, 1e-4);
  // Dimensional form: B1 = 2 zeta I wn, C = I wn^2.
  const DimensionalRollDamping d = dimensional_roll_damping(r, 2.0e9);
  EXPECT_NEAR(d.b1 / (2.0 * zeta * 2.0e9 * wn), 1.0, 2e-4);
  EXPECT_NEAR(d.restoring / (2.0e9 * wn * wn), 1.0, 2e-4);
}

TEST(RollDecay, DampingSplitsOverTheMomentsComponents) {
  // A linear decay phi = mean + A e^{-zeta wn t} sin(wd t) and moments that are linear in phi
  // and phi' (a restoring one, a damping one with an offset, one with both and a negative
  // damping): each cycle's fit gives their B and K exactly. A quadratic damping -q |phi'| phi'
  // gives the equivalent linear one of equal work per cycle, (8 / (3 pi)) q wd A (Himeno 1981
  // Sec. 2), to the amplitude's change over the cycle (2 pi zeta, 6%; 2% allowed on the
  // cycle's mean amplitude).
  const double wn = 0.37, zeta = 0.01, wd = wn * std::sqrt(1.0 - zeta * zeta), mean = -0.05;
  const double b1 = 3.0e6, b2 = -1.0e6, k1 = 2.0e8, k2 = 5.0e7, q = 4.0e8;
  std::vector<double> t, phi, rate;
  std::vector<std::vector<double>> m(4);
  for (double tk = 0.0; tk <= 200.0; tk += 0.05) {
    const double e = 0.03 * std::exp(-zeta * wn * tk);
    const double x = e * std::sin(wd * tk);
    const double v = e * (wd * std::cos(wd * tk) - zeta * wn * std::sin(wd * tk));
    t.push_back(tk);
    phi.push_back(mean + x);
    rate.push_back(v);
    m[0].push_back(-k1 * x);
    m[1].push_back(-b1 * v + 1.0e5);
    m[2].push_back(-k2 * x - b2 * v);
    m[3].push_back(-q * std::abs(v) * v);
  }
  const auto cycles = roll_damping_by_component(t, phi, rate, m, mean);
  ASSERT_GE(cycles.size(), 10u);
  for (const auto& c : cycles) {
    EXPECT_NEAR(c.damping[0], 0.0, 1e-9 * k1);
    EXPECT_NEAR(c.restoring[0], k1, 1e-9 * k1);
    EXPECT_NEAR(c.damping[1], b1, 1e-9 * b1);
    EXPECT_NEAR(c.restoring[1], 0.0, 1e-9 * k1);
    EXPECT_NEAR(c.damping[2], b2, 1e-9 * b1);
    EXPECT_NEAR(c.restoring[2], k2, 1e-9 * k1);
    const double a_mid = 0.03 * std::exp(-zeta * wn * 0.5 * (c.t_start + c.t_end));
    EXPECT_NEAR(c.damping[3], 8.0 / (3.0 * kPi) * q * wd * a_mid,
                0.02 * 8.0 / (3.0 * kPi) * q * wd * a_mid);
    EXPECT_NEAR(c.amplitude, a_mid, 2.0 * kPi * zeta * a_mid);
    EXPECT_NEAR(c.t_end - c.t_start, 2.0 * kPi / wd, 0.051);
  }
  EXPECT_THROW(roll_damping_by_component(t, phi, {rate.begin(), rate.end() - 1}, m, mean),
               std::invalid_argument);
}

TEST(RollDecay, LinearPlusQuadraticDamping) {
  // zeta = 0.02, q = 0.4 / rad from 0.25 rad (14 deg): at the first half-cycle the
  // quadratic part is about (4 / 3 pi) q phi_a = 0.04, twice the linear part.
  const double wn = 0.483, zeta = 0.02, q = 0.4, phi0 = 0.25;
  const double tn = 2.0 * kPi / wn;
  const Series s = quadratic_decay(phi0, zeta, q, wn, 0.0, tn / 2000.0, 20.0 * tn);
  DecayOptions opt;
  opt.mean = DecayMean::given;
  const RollDecay r = analyse_roll_decay(s.t, s.x, opt);
  std::printf("quadratic: %d extrema, zeta %.5f (exact %.5f), q %.4f (exact %.4f), wn %.5f\n",
              r.extrema_used, r.linear_damping_ratio, zeta, r.quadratic_coefficient, q,
              r.natural_frequency);
  // The fit rests on equivalent linearisation: each half-cycle is treated as a sinusoid of
  // one amplitude (the arithmetic mean of its two extrema), while under quadratic damping the
  // amplitude falls faster at the start of the half-cycle and the motion carries harmonics.
  // The error grows with the decrement per half-cycle times the nonlinear share: measured
  // 0.05 % (zeta) and 0.2 % (q) here, and 2 % and 1.5 % for q = 2 from 0.4 rad (below), where
  // one half-cycle removes 40 % of the amplitude. Hence "a few per cent" for strong damping.
  EXPECT_NEAR(r.linear_damping_ratio / zeta, 1.0, 0.01);
  EXPECT_NEAR(r.quadratic_coefficient / q, 1.0, 0.01);
  EXPECT_NEAR(r.natural_frequency / wn, 1.0, 0.005);

  // Strong quadratic damping: q = 2 / rad from 0.4 rad with zeta = 0.01.
  const Series strong = quadratic_decay(0.4, 0.01, 2.0, wn, 0.0, tn / 2000.0, 20.0 * tn);
  opt.min_amplitude = 1e-4;
  const RollDecay rs = analyse_roll_decay(strong.t, strong.x, opt);
  std::printf("strong quadratic: zeta %.5f (exact 0.01), q %.4f (exact 2)\n",
              rs.linear_damping_ratio, rs.quadratic_coefficient);
  EXPECT_NEAR(rs.linear_damping_ratio / 0.01, 1.0, 0.04);
  EXPECT_NEAR(rs.quadratic_coefficient / 2.0, 1.0, 0.04);
}

TEST(RollDecay, AboutANonZeroMean) {
  // A damaged ship: equilibrium heel -3.2 deg, released 5 deg from it (at 1.8 deg).
  const double mean = -3.2, wn = 0.42, zeta = 0.06, amplitude = 5.0;  // deg
  const double td = 2.0 * kPi / (wn * std::sqrt(1.0 - zeta * zeta));
  const Series s = linear_decay(amplitude, zeta, wn, mean, td / 1000.0, 20.0 * td);
  DecayOptions opt;
  opt.min_amplitude = 0.01;  // deg; stop before the decay reaches rounding noise
  const RollDecay r = analyse_roll_decay(s.t, s.x, opt);  // mean from extrema triples
  std::printf("mean -3.2: estimated %.9f deg, wn %.7f, zeta %.7f, %d extrema used\n", r.mean,
              r.natural_frequency, r.damping_ratio, r.extrema_used);
  EXPECT_NEAR(r.mean, mean, 1e-6);
  EXPECT_NEAR(r.natural_frequency / wn, 1.0, 1e-4);
  EXPECT_NEAR(r.damping_ratio / zeta, 1.0, 1e-4);
  EXPECT_NEAR(r.p2, 0.0, 1e-4);

  // From the tail: the last quarter (5 periods) still holds an oscillation of at most
  // 5 e^{-zeta wn t} ~ 5e-3 deg, whose time average is far smaller.
  opt.mean = DecayMean::tail;
  const RollDecay rt = analyse_roll_decay(s.t, s.x, opt);
  EXPECT_NEAR(rt.mean, mean, 1e-3);
  EXPECT_NEAR(rt.natural_frequency / wn, 1.0, 1e-3);
  EXPECT_NEAR(rt.damping_ratio / zeta, 1.0, 2e-2);

  // Ignoring the mean (taking 0): x crosses 0 only while 5 e^{-zeta wn t} > 3.2 deg, so
  // few extrema are found and the amplitudes about 0 are wrong.
  opt.mean = DecayMean::given;
  opt.given_mean = 0.0;
  const RollDecay r0 = analyse_roll_decay(s.t, s.x, opt);
  std::printf("mean taken as 0: %d extrema, zeta %.4f\n", r0.extrema_used, r0.damping_ratio);
  EXPECT_LT(r0.extrema_used, 5);
  EXPECT_GT(std::abs(r0.damping_ratio / zeta - 1.0), 0.5);

  // Quadratic damping about the mean: the triple formula is then approximate.
  const Series sq =
      quadratic_decay(5.0 * kPi / 180.0, 0.02, 0.4, wn, mean * kPi / 180.0, td / 2000.0, 20.0 * td);
  DecayOptions oq;
  oq.min_amplitude = 1e-4;
  const RollDecay rq = analyse_roll_decay(sq.t, sq.x, oq);
  std::printf("mean -3.2 with quadratic damping: estimated %.6f deg, q %.4f, zeta %.5f\n",
              rq.mean * 180.0 / kPi, rq.quadratic_coefficient, rq.linear_damping_ratio);
  EXPECT_NEAR(rq.mean * 180.0 / kPi, mean, 0.005);
  EXPECT_NEAR(rq.quadratic_coefficient / 0.4, 1.0, 0.02);
  EXPECT_NEAR(rq.linear_damping_ratio / 0.02, 1.0, 0.02);
}

TEST(RollDecay, RejectsTooShortRecord) {
  const Series s = linear_decay(1.0, 0.05, 1.0, 0.0, 0.01, 3.0);  // half a period
  EXPECT_THROW(analyse_roll_decay(s.t, s.x), std::invalid_argument);
}

// A steady response mean + A cos(w t + phase) plus a decaying transient at the natural
// frequency, as a ship starting from rest in regular waves shows, plus optional noise.
struct HarmonicCase {
  double omega = 0.8, mean = 0.3, amplitude = 1.5, phase = 0.7;
  double wn = 0.48, zeta = 0.05, transient = 2.0;
  double noise = 0.0;
  double dt = 0.05, duration = 600.0;
};

// Standard normal deviates by Box-Muller from 53-bit uniforms: the same on every platform.
Series harmonic_signal(const HarmonicCase& c) {
  std::mt19937_64 rng(7);
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  Series s;
  const double wd = c.wn * std::sqrt(1.0 - c.zeta * c.zeta);
  for (int i = 0; i * c.dt <= c.duration; ++i) {
    const double t = i * c.dt;
    double x = c.mean + c.amplitude * std::cos(c.omega * t + c.phase) +
               c.transient * std::exp(-c.zeta * c.wn * t) * std::cos(wd * t + 0.3);
    if (c.noise > 0.0) {
      x += c.noise * std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * kPi * uniform());
    }
    s.t.push_back(t);
    s.x.push_back(x);
  }
  return s;
}

TEST(HarmonicFit, RecoversAmplitudeAndPhaseAfterTransient) {
  const HarmonicCase c;
  const Series s = harmonic_signal(c);
  const HarmonicFit f = fit_harmonic(s.t, s.x, c.omega);
  std::printf(
      "harmonic: A %.7f (exact %.1f), phase %.7f (exact %.1f), mean %.7f, %d periods from t = "
      "%.1f, spread %.4f, steady %d, %d windows\n",
      f.amplitude, c.amplitude, f.phase, c.phase, f.mean, f.periods_used, f.t_start,
      f.amplitude_spread, f.steady, f.windows_available);
  EXPECT_TRUE(f.steady);
  EXPECT_NEAR(f.amplitude / c.amplitude, 1.0, 1e-3);
  EXPECT_NEAR(f.phase, c.phase, 1e-3);
  EXPECT_NEAR(f.mean, c.mean, 1e-3 * c.amplitude);
  EXPECT_LE(f.amplitude_spread, 0.01);
  EXPECT_GE(f.periods_used, 3);
  // The window is whole periods ending at the last sample, and the transient still large at
  // its start would have broken the criterion: 2 e^{-0.024 t} must be under ~1 % of 1.5.
  EXPECT_NEAR((f.t_end - f.t_start) * c.omega / (2.0 * kPi), f.periods_used, 1e-9);
  EXPECT_GT(f.t_start, 150.0);

  // Phase relative to the wave elevation at the origin, eta = a cos(-w t + sigma): its
  // phase in this convention is -sigma, so the response leads the wave by phase + sigma.
  const double sigma = 2.5;
  std::vector<double> eta;
  for (double t : s.t) eta.push_back(0.6 * std::cos(-c.omega * t + sigma));
  const HarmonicFit fe = fit_harmonic_window(s.t, eta, c.omega, f.t_start, f.t_end);
  EXPECT_NEAR(fe.amplitude, 0.6, 1e-12);
  EXPECT_NEAR(fe.phase, -sigma, 1e-12);
  EXPECT_NEAR(relative_phase(f, fe), std::remainder(c.phase + sigma, 2.0 * kPi), 1e-3);
}

TEST(HarmonicFit, WithNoise) {
  HarmonicCase c;
  c.noise = 0.03;  // 2 % of the amplitude, per sample
  const Series s = harmonic_signal(c);
  const HarmonicFit f = fit_harmonic(s.t, s.x, c.omega);
  // Least squares with N samples of white noise sd s: sd(A) = s sqrt(2 / N), sd(phase) =
  // sd(A) / A. Allow 5 of these.
  const double n = (f.t_end - f.t_start) / c.dt;
  const double sd_a = c.noise * std::sqrt(2.0 / n);
  std::printf("noisy: A %.6f, phase %.6f, sd(A) %.2e, residual rms %.4f, %d periods\n", f.amplitude,
              f.phase, sd_a, f.residual_rms, f.periods_used);
  EXPECT_TRUE(f.steady);
  EXPECT_NEAR(f.amplitude, c.amplitude, 5.0 * sd_a + 1e-3 * c.amplitude);
  EXPECT_NEAR(f.phase, c.phase, 5.0 * sd_a / c.amplitude + 1e-3);
  EXPECT_NEAR(f.residual_rms / c.noise, 1.0, 0.05);
}

// A response at w / 2 (a parametric roll) beside the one at w: the joint fit over 4 periods
// of w finds each exactly; a pure response at w gives none at w / 2.
TEST(HarmonicFit, FindsTheResponseAtHalfTheFrequency) {
  const double w = 0.75;
  std::vector<double> t, x, pure;
  for (double tk = 0.0; tk <= 100.0; tk += 0.1) {
    t.push_back(tk);
    x.push_back(-3.2 + 0.7 * std::cos(w * tk + 0.4) + 2.5 * std::sin(0.5 * w * tk - 1.1));
    pure.push_back(-3.2 + 0.7 * std::cos(w * tk + 0.4));
  }
  const double end = t.back(), start = end - 4.0 * 2.0 * kPi / w;
  EXPECT_NEAR(half_frequency_amplitude(t, x, w, start, end), 2.5, 1e-9);
  EXPECT_NEAR(half_frequency_amplitude(t, pure, w, start, end), 0.0, 1e-9);
  // The fit at w alone over 3 periods takes part of the w / 2 response in.
  const double three = end - 3.0 * 2.0 * kPi / w;
  EXPECT_GT(std::abs(fit_harmonic_window(t, x, w, three, end).amplitude - 0.7), 0.05);
  EXPECT_THROW(half_frequency_amplitude(t, x, w, end - 0.2, end), std::invalid_argument);
  // Fitted jointly with w / 2, the same 3 periods give the response at w exactly.
  const HarmonicFit joint = fit_harmonic_window(t, x, w, three, end, true);
  EXPECT_TRUE(joint.with_half_frequency);
  EXPECT_NEAR(joint.amplitude, 0.7, 1e-9);
  EXPECT_NEAR(joint.phase, 0.4, 1e-9);
  EXPECT_NEAR(joint.mean, -3.2, 1e-9);
  EXPECT_NEAR(joint.half_amplitude, 2.5, 1e-9);
  // Under two periods the joint fit is not made (the pairs are nearly dependent there).
  EXPECT_FALSE(
      fit_harmonic_window(t, x, w, end - 1.9 * 2.0 * kPi / w, end, true).with_half_frequency);
  // fit_harmonic with the option: the windows' test still sees the w / 2 response (not
  // steady), and its final fit over min_windows periods is the joint one.
  HarmonicFitOptions options;
  options.with_half_frequency = true;
  const HarmonicFit f = fit_harmonic(t, x, w, options);
  EXPECT_FALSE(f.steady);
  EXPECT_EQ(f.periods_used, 3);
  EXPECT_NEAR(f.amplitude, 0.7, 1e-9);
  const HarmonicFit p = fit_harmonic(t, pure, w, options);
  EXPECT_TRUE(p.steady);
  EXPECT_NEAR(p.amplitude, 0.7, 1e-9);
  EXPECT_NEAR(p.half_amplitude, 0.0, 1e-9);
}

TEST(HarmonicFit, ReportsTooShortRecordHonestly) {
  HarmonicCase c;
  c.duration = 60.0;  // 7.6 periods: the transient (2 e^{-0.024 t} ~ 0.5 at the end) dominates
  Series s = harmonic_signal(c);
  HarmonicFit f = fit_harmonic(s.t, s.x, c.omega);
  std::printf("short: steady %d, %d windows available, %d periods used, spread %.3f\n", f.steady,
              f.windows_available, f.periods_used, f.amplitude_spread);
  EXPECT_FALSE(f.steady);
  EXPECT_EQ(f.windows_available, 7);
  EXPECT_EQ(f.periods_used, 3);  // min_windows
  EXPECT_GT(f.amplitude_spread, 0.01);

  // A clean steady signal, but only two whole periods: amplitudes agree, yet fewer windows
  // than min_windows (3), so the criterion is not met; the fit itself is exact.
  c.transient = 0.0;
  c.duration = 2.5 * 2.0 * kPi / c.omega;
  s = harmonic_signal(c);
  f = fit_harmonic(s.t, s.x, c.omega);
  EXPECT_FALSE(f.steady);
  EXPECT_EQ(f.windows_available, 2);
  EXPECT_EQ(f.periods_used, 2);
  EXPECT_NEAR(f.amplitude, c.amplitude, 1e-12);
  EXPECT_NEAR(f.phase, c.phase, 1e-12);

  // Shorter than one period: an error, not a guess.
  c.duration = 5.0;
  s = harmonic_signal(c);
  EXPECT_THROW(fit_harmonic(s.t, s.x, c.omega), std::invalid_argument);
}

}  // namespace
}  // namespace seaflood::coupling
