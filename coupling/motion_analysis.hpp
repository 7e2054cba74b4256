// Post-processing of ship-motion time series: roll decay (natural frequency, logarithmic
// decrement, linear + quadratic damping) and harmonic fits for RAOs after the transient.
#pragma once

#include <vector>

namespace seaflood::coupling {

// Time series are plain (t, x) vectors of equal length with t strictly increasing (any
// spacing); every function throws std::invalid_argument on a series it cannot analyse.

// ---------------------------------------------------------------------------------------
// Level crossings and extrema
// ---------------------------------------------------------------------------------------

struct Crossing {
  double t = 0.0;       // by linear interpolation between the two samples that bracket it
  bool upward = false;  // x goes from below to above the level
};

// Crossings of `level`, alternating in direction. With hysteresis h > 0 a crossing counts
// only once x has gone beyond level -+ h on the other side (a Schmitt trigger, so noise
// near the level gives no spurious crossings); its time is still that of the last sample
// pair that straddles the level itself.
std::vector<Crossing> level_crossings(const std::vector<double>& t, const std::vector<double>& x,
                                      double level, double hysteresis = 0.0);

struct Extremum {
  double t = 0.0;
  double value = 0.0;
  bool maximum = false;
};

// One extremum per half-cycle: the largest (or smallest) sample between two successive
// crossings of `level`, refined by the parabola through it and its two neighbours (vertex
// of the interpolating parabola, any spacing). The open segments before the first and
// after the last crossing give an extremum only where the extreme sample is not the first
// or last sample (it is then a true turning point). Maxima and minima alternate.
std::vector<Extremum> find_extrema(const std::vector<double>& t, const std::vector<double>& x,
                                   double level, double hysteresis = 0.0);

// ---------------------------------------------------------------------------------------
// Roll decay
// ---------------------------------------------------------------------------------------
//
// Model (Himeno 1981, Sec. 3; ITTC Recommended Procedure 7.5-02-07-04.5, "Numerical
// estimation of roll damping", 2011, and the roll-decay test it refers to):
//   phi'' + 2 zeta wn phi' + q |phi'| phi' + wn^2 (phi - phi_mean) = 0.
// Over one half-cycle of amplitude phi_a the quadratic term dissipates the energy of an
// equivalent linear damping (equal work per cycle, phi' ~ w phi_a): 2 zeta_eq wn =
// 2 zeta wn + (8 / (3 pi)) w phi_a q, i.e.
//   zeta_eq(phi_a) = p1 + p2 phi_a,   p1 = zeta,   p2 = (4 / (3 pi)) (w / wn) q.
// Each half-cycle between successive extrema n, n+1 (amplitudes a_n = |x_n - mean|) gives
//   log decrement delta_n = ln(a_n / a_{n+1}) (half-cycle), zeta_n = delta_n / sqrt(pi^2 +
//   delta_n^2)
// (exact for linear damping, where delta = pi zeta / sqrt(1 - zeta^2)), at the mean amplitude
// phi_m = (a_n + a_{n+1}) / 2; p1, p2 are the least-squares line zeta_n = p1 + p2 phi_m.
// Accuracy (tests/coupling/unit_motion_analysis.cpp): exact for linear damping (zeta to
// 1e-8 at 1000 samples per period); with quadratic damping the equivalent linearisation
// errs by about the half-cycle decrement times the nonlinear share: zeta and q to 0.2 % for
// zeta = 0.02, q = 0.4 from 0.25 rad, to 2 % for q = 2 from 0.4 rad.
// (Froude's extinction form Delta phi / phi_m = a + b phi_m, Delta phi = a_n - a_{n+1}, is
// the same line to first order in delta: a = pi p1, b = pi p2.)
// The dimensional moment M = -B1 phi' - B2 |phi'| phi' follows with the roll inertia I
// (rigid body + added) and restoring C = I wn^2: B1 = 2 p1 I wn, B2 = q I; see
// dimensional_roll_damping().
//
// Mean (a damaged ship rolls about its heel angle): given, or
//   extrema (default): every three successive extrema x0, x1, x2 of a linearly damped
//     decay satisfy (x1 - m)^2 = (x0 - m)(x2 - m), so m = (x0 x2 - x1^2) / (x0 + x2 - 2 x1),
//     exact for linear damping and nearly so for weakly nonlinear damping; the median over
//     all triples is used. Found in two passes: extrema about the median of x, the mean from
//     them, then extrema and mean again about that mean.
//   tail: the time average of x over the last tail_fraction of the record (biased by the
//     oscillation still left there, which must have died out).
enum class DecayMean { extrema, tail, given };

struct DecayOptions {
  DecayMean mean = DecayMean::extrema;
  double given_mean = 0.0;      // used with DecayMean::given
  double tail_fraction = 0.25;  // used with DecayMean::tail
  double hysteresis = 0.0;      // for the crossings that delimit half-cycles (noise)
  int skip_extrema = 0;         // leading extrema left out (release transient)
  double min_amplitude = 0.0;   // the analysis stops at the first extremum below this
};

struct DecayHalfCycle {
  double t_start = 0.0, t_end = 0.0;                  // times of the two extrema
  double amplitude_start = 0.0, amplitude_end = 0.0;  // |x - mean|
  double mean_amplitude = 0.0;                        // (start + end) / 2
  double log_decrement = 0.0;                         // ln(start / end), per half-cycle
  double damping_ratio = 0.0;                         // equivalent linear zeta of this half-cycle
};

struct RollDecay {
  double mean = 0.0;
  std::vector<Extremum> extrema;    // all, about the mean
  std::vector<Crossing> crossings;  // of the mean, all
  int first_extremum = 0;           // the extrema used: [first_extremum, first + used)
  int extrema_used = 0;
  std::vector<DecayHalfCycle> half_cycles;

  // Damped period Td by least squares of the event times against their index (events half
  // a period apart), over the span of the extrema used.
  double period_from_crossings = 0.0;  // s
  double period_from_extrema = 0.0;    // s
  double damped_frequency = 0.0;       // rad/s, 2 pi / period_from_crossings
  double natural_frequency = 0.0;      // rad/s, undamped: damped / sqrt(1 - damping_ratio^2)

  double log_decrement = 0.0;  // per full cycle: twice the mean half-cycle decrement
  double damping_ratio = 0.0;  // mean of the half-cycle zeta_n
  double p1 = 0.0;             // zeta_eq = p1 + p2 phi_a (phi_a in the unit of x)
  double p2 = 0.0;
  double linear_damping_ratio = 0.0;   // zeta = p1
  double quadratic_coefficient = 0.0;  // q = 3 pi p2 / 4 * natural / damped (1 / unit of x)
};

RollDecay analyse_roll_decay(const std::vector<double>& t, const std::vector<double>& x,
                             const DecayOptions& options = {});

struct DimensionalRollDamping {
  double b1 = 0.0;         // N m s / rad
  double b2 = 0.0;         // N m s^2 / rad^2
  double restoring = 0.0;  // N m / rad, I wn^2
};

// From a decay analysed in radians and the roll inertia I (kg m^2, rigid body + added).
DimensionalRollDamping dimensional_roll_damping(const RollDecay& decay, double roll_inertia);

// Roll damping by load component (the energy method: the work per cycle, as Himeno 1981
// Sec. 2 linearises a damping and as a forced-roll test measures a tank's; e.g. Faltinsen
// and Timokha, "Sloshing", 2009, Sec. 1.4). Over each whole roll cycle, from one upward
// crossing of the mean to the next, each roll moment component M_c (N m) is fitted by least
// squares as
//   M_c = a_c - K_c (phi - mean) - B_c phi'.
// Over a cycle of a sine 1, phi and phi' are orthogonal, so B_c = -int M_c phi' dt /
// int phi'^2 dt: the energy the component takes out of the roll per cycle (positive:
// dissipative) with its conservative part (K_c: restoring, less the inertia in phase with
// phi) left out. The components of a ship run (loads.csv) sum to the rigid-body inertia's moment,
// so the B_c sum to the whole damping, and B_c / sum B times the decay's damping ratio is each
// component's share of it. Cycles shorter than `min_samples` samples are skipped.
struct RollCycleDamping {
  double t_start = 0.0, t_end = 0.0;  // s, the upward crossings that bound the cycle
  double amplitude = 0.0;             // half the cycle's range of phi, in the unit of phi
  std::vector<double> damping;        // B_c, N m s per unit of phi
  std::vector<double> restoring;      // K_c, N m per unit of phi (positive: restoring)
};

std::vector<RollCycleDamping> roll_damping_by_component(
    const std::vector<double>& t, const std::vector<double>& roll,
    const std::vector<double>& roll_rate, const std::vector<std::vector<double>>& moments,
    double mean, int min_samples = 8);

// ---------------------------------------------------------------------------------------
// Harmonic fit (RAO)
// ---------------------------------------------------------------------------------------
//
// x(t) ~ c0 + c1 cos(w t) + s1 sin(w t) = mean + amplitude cos(w t + phase) by least
// squares (phase = atan2(-s1, c1), the convention of Re(X e^{i w t}) in
// seakeeping/frequency_response.hpp; the wave elevation eta = a cos(-w t + sigma) of
// wave_field.hpp at the origin has phase -sigma).
//
// Transient criterion: the record is cut, backwards from its last sample, into windows of
// window_periods whole periods 2 pi / w; each window is fitted alone. The steady part is the
// longest run of windows ending at the last one whose amplitudes all lie within
// tolerance * A_last of the last window's amplitude A_last (a band, so a slow drift cannot
// creep through as it could with successive differences). The criterion is met when that
// run has at least min_windows windows; the final fit uses the whole run. When it is not
// met, the fit uses the last min(min_windows, available) windows and says so.
//
// with_half_frequency: the final fit (not the windows' test) is made jointly with a response
// at omega / 2 when it spans at least two periods of omega (fit_harmonic_window's flag). A
// parametric roll at omega / 2 then no longer leaks into the response at omega: over 3
// periods the fit at omega alone took 2.37 deg/m where the joint one gives 1.29
// (docs/validation/cfd-coupling.md, the intact ship with water at 0.75 rad/s).
struct HarmonicFitOptions {
  double tolerance = 0.01;
  int window_periods = 1;
  int min_windows = 3;
  bool with_half_frequency = false;
};

struct HarmonicFit {
  double omega = 0.0;
  double mean = 0.0;
  double cos_coefficient = 0.0;  // c1
  double sin_coefficient = 0.0;  // s1
  double amplitude = 0.0;
  double phase = 0.0;                 // rad, in (-pi, pi]
  double t_start = 0.0, t_end = 0.0;  // the fitted window (t_start, t_end]
  int periods_used = 0;
  bool steady = false;                    // criterion met
  double amplitude_spread = 0.0;          // max |A_j - A_last| / A_last over the windows used
  int windows_available = 0;              // whole windows in the record
  std::vector<double> window_amplitudes;  // A_j, j = 0 the last window, going back in time
  double residual_rms = 0.0;              // of x - fit over the fitted window
  bool with_half_frequency = false;       // the fit at omega was joint with one at omega / 2
  double half_amplitude = 0.0;            // that response's amplitude (0 when not fitted)
};

HarmonicFit fit_harmonic(const std::vector<double>& t, const std::vector<double>& x, double omega,
                         const HarmonicFitOptions& options = {});

// The plain least-squares fit on the samples with t_start < t <= t_end (for a reference
// signal on the window chosen for the response); steady is false, the criterion unused.
// with_half_frequency: fitted jointly with c2 cos(w t / 2) + s2 sin(w t / 2) (see
// half_frequency_amplitude) when the window spans at least two periods of w (below that the
// two pairs are too nearly dependent); the mean, amplitude and phase are those at w.
HarmonicFit fit_harmonic_window(const std::vector<double>& t, const std::vector<double>& x,
                                double omega, double t_start, double t_end,
                                bool with_half_frequency = false);

// The response at half the forcing frequency, omega / 2, beside the one at omega: the
// least-squares fit of c0 + c1 cos(w t) + s1 sin(w t) + c2 cos(w t / 2) + s2 sin(w t / 2)
// on the samples with t_start < t <= t_end (a window of an even number of periods of w
// makes the two pairs orthogonal), returning hypot(c2, s2). A roll at w / 2 that grows in
// regular waves of w is the principal parametric resonance (w twice the natural roll
// frequency; Mathieu's equation, e.g. ITTC Recommended Procedure 7.5-02-07-04.3, 2017); the
// fit at w alone, over an odd number of periods, takes part of it in.
double half_frequency_amplitude(const std::vector<double>& t, const std::vector<double>& x,
                                double omega, double t_start, double t_end);

// Phase of `response` relative to `reference`, wrapped to (-pi, pi].
double relative_phase(const HarmonicFit& response, const HarmonicFit& reference);

}  // namespace seaflood::coupling
