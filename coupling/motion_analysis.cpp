#include "coupling/motion_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace seaflood::coupling {

namespace {

constexpr double kPi = std::numbers::pi;

void check_series(const std::vector<double>& t, const std::vector<double>& x, std::size_t min_size,
                  const char* who) {
  if (t.size() != x.size()) {
    throw std::invalid_argument(std::string(who) + ": t and x differ in length (" +
                                std::to_string(t.size()) + " and " + std::to_string(x.size()) +
                                ")");
  }
  if (t.size() < min_size) {
    throw std::invalid_argument(std::string(who) + ": need at least " + std::to_string(min_size) +
                                " samples, got " + std::to_string(t.size()));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(x[i])) {
      throw std::invalid_argument(std::string(who) + ": sample " + std::to_string(i) +
                                  " is not finite");
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw std::invalid_argument(std::string(who) + ": t must increase strictly (sample " +
                                  std::to_string(i) + ")");
    }
  }
}

// Vertex of the parabola through (t[i-1..i+1], x[i-1..i+1]); the sample itself where the
// parabola is degenerate or its vertex falls outside the bracket.
Extremum refine(const std::vector<double>& t, const std::vector<double>& x, std::size_t i,
                bool maximum) {
  Extremum e{t[i], x[i], maximum};
  if (i == 0 || i + 1 >= t.size()) return e;
  const double d0 = t[i - 1] - t[i], d2 = t[i + 1] - t[i];
  const double g0 = (x[i - 1] - x[i]) / d0, g2 = (x[i + 1] - x[i]) / d2;
  const double c = (g2 - g0) / (d2 - d0);  // x ~ x_i + b s + c s^2, s = t - t_i
  const double b = g2 - c * d2;
  if (c == 0.0 || (maximum ? c > 0.0 : c < 0.0)) return e;
  const double s = -b / (2.0 * c);
  if (s < d0 || s > d2) return e;
  e.t = t[i] + s;
  e.value = x[i] - b * b / (4.0 * c);
  return e;
}

// Least-squares slope of y against its index 0, 1, 2, ...
double slope_against_index(const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double mean_k = 0.5 * (n - 1.0), mean_y = 0.0;
  for (double v : y) mean_y += v / n;
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    num += (k - mean_k) * (y[k] - mean_y);
    den += (k - mean_k) * (k - mean_k);
  }
  return num / den;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean_from_extrema(const std::vector<Extremum>& e) {
  std::vector<double> m;
  for (std::size_t k = 0; k + 2 < e.size(); ++k) {
    const double x0 = e[k].value, x1 = e[k + 1].value, x2 = e[k + 2].value;
    const double den = x0 + x2 - 2.0 * x1;
    if (den != 0.0) m.push_back((x0 * x2 - x1 * x1) / den);
  }
  if (m.empty()) {
    throw std::invalid_argument(
        "analyse_roll_decay: fewer than three extrema, cannot estimate the mean from them");
  }
  return median(m);
}

double tail_mean(const std::vector<double>& t, const std::vector<double>& x, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    throw std::invalid_argument("analyse_roll_decay: tail_fraction must be in (0, 1], got " +
                                std::to_string(fraction));
  }
  const double t0 = t.back() - fraction * (t.back() - t.front());
  double integral = 0.0, span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] <= t0) continue;
    const double a = std::max(t[i - 1], t0);
    // Linear interpolation of x at a when the interval is cut.
    const double xa = x[i - 1] + (x[i] - x[i - 1]) * (a - t[i - 1]) / (t[i] - t[i - 1]);
    integral += 0.5 * (xa + x[i]) * (t[i] - a);
    span += t[i] - a;
  }
  return integral / span;
}

double wrap_phase(double p) {
  p = std::remainder(p, 2.0 * kPi);  // in [-pi, pi]
  return p <= -kPi ? p + 2.0 * kPi : p;
}

}  // namespace

std::vector<Crossing> level_crossings(const std::vector<double>& t, const std::vector<double>& x,
                                      double level, double hysteresis) {
  check_series(t, x, 2, "level_crossings");
  if (!(hysteresis >= 0.0)) {
    throw std::invalid_argument("level_crossings: hysteresis must be >= 0");
  }
  std::vector<Crossing> out;
  int state = 0;                          // +1 above (beyond level + h), -1 below, 0 not yet known
  double last_up = 0.0, last_down = 0.0;  // latest straddle times of each direction
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - level;
    if (i > 0) {
      const double dp = x[i - 1] - level;
      if ((dp < 0.0) != (d < 0.0)) {
        const double tc = t[i - 1] + (t[i] - t[i - 1]) * dp / (dp - d);
        (d >= 0.0 ? last_up : last_down) = tc;
      }
    }
    if (state == 0) {
      if (d > hysteresis) state = 1;
      if (d < -hysteresis) state = -1;
      if (hysteresis == 0.0 && d == 0.0) state = 0;
    } else if (state == 1 && d < -hysteresis) {
      out.push_back({last_down, false});
      state = -1;
    } else if (state == -1 && (hysteresis == 0.0 ? d >= 0.0 : d > hysteresis)) {
      out.push_back({last_up, true});
      state = 1;
    }
  }
  return out;
}

std::vector<Extremum> find_extrema(const std::vector<double>& t, const std::vector<double>& x,
                                   double level, double hysteresis) {
  const std::vector<Crossing> c = level_crossings(t, x, level, hysteresis);
  std::vector<Extremum> out;
  if (c.empty()) return out;
  const std::size_t n = t.size();
  // Extreme sample of x over the samples with t in (ta, tb).
  auto extreme = [&](double ta, double tb, bool maximum, bool open_start, bool open_end) {
    std::size_t lo = std::upper_bound(t.begin(), t.end(), ta) - t.begin();
    std::size_t hi = std::lower_bound(t.begin(), t.end(), tb) - t.begin();  // exclusive
    if (open_start) lo = 0;
    if (open_end) hi = n;
    if (lo >= hi) return;
    std::size_t best = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (maximum ? x[i] > x[best] : x[i] < x[best]) best = i;
    }
    if ((open_start && best == 0) || (open_end && best == n - 1)) return;  // not a turning point
    out.push_back(refine(t, x, best, maximum));
  };
  extreme(t.front(), c.front().t, !c.front().upward, true, false);
  for (std::size_t k = 0; k + 1 < c.size(); ++k)
    extreme(c[k].t, c[k + 1].t, c[k].upward, false, false);
  extreme(c.back().t, t.back(), c.back().upward, false, true);
  return out;
}

RollDecay analyse_roll_decay(const std::vector<double>& t, const std::vector<double>& x,
                             const DecayOptions& options) {
  check_series(t, x, 5, "analyse_roll_decay");
  if (options.skip_extrema < 0) {
    throw std::invalid_argument("analyse_roll_decay: skip_extrema must be >= 0");
  }
  RollDecay r;
  switch (options.mean) {
    case DecayMean::given:
      r.mean = options.given_mean;
      break;
    case DecayMean::tail:
      r.mean = tail_mean(t, x, options.tail_fraction);
      break;
    case DecayMean::extrema: {
      double level = median(x);
      for (int pass = 0; pass < 2; ++pass) {
        level = mean_from_extrema(find_extrema(t, x, level, options.hysteresis));
      }
      r.mean = level;
      break;
    }
  }
  r.extrema = find_extrema(t, x, r.mean, options.hysteresis);
  r.crossings = level_crossings(t, x, r.mean, options.hysteresis);

  // The extrema used: from skip_extrema up to the first one below min_amplitude.
  const int n_ext = static_cast<int>(r.extrema.size());
  r.first_extremum = std::min(options.skip_extrema, n_ext);
  int end = r.first_extremum;
  while (end < n_ext && std::abs(r.extrema[end].value - r.mean) >= options.min_amplitude &&
         std::abs(r.extrema[end].value - r.mean) > 0.0) {
    ++end;
  }
  r.extrema_used = end - r.first_extremum;
  if (r.extrema_used < 3) {
    throw std::invalid_argument("analyse_roll_decay: " + std::to_string(r.extrema_used) +
                                " usable extrema (of " + std::to_string(n_ext) +
                                "), need at least 3 (two half-cycles)");
  }
  const auto first = r.extrema.begin() + r.first_extremum;
  const std::vector<Extremum> used(first, first + r.extrema_used);

  // Periods: events half a period apart, slope of their times against the index.
  std::vector<double> te;
  for (const auto& e : used) te.push_back(e.t);
  r.period_from_extrema = 2.0 * slope_against_index(te);
  std::vector<double> tc;
  for (const auto& c : r.crossings) {
    if (c.t > used.front().t && c.t < used.back().t) tc.push_back(c.t);
  }
  r.period_from_crossings = tc.size() >= 2 ? 2.0 * slope_against_index(tc) : r.period_from_extrema;
  r.damped_frequency = 2.0 * kPi / r.period_from_crossings;

  // Half-cycles and the least-squares line zeta_n = p1 + p2 phi_m.
  double sum_delta = 0.0, sum_zeta = 0.0;
  for (std::size_t k = 0; k + 1 < used.size(); ++k) {
    DecayHalfCycle h;
    h.t_start = used[k].t;
    h.t_end = used[k + 1].t;
    h.amplitude_start = std::abs(used[k].value - r.mean);
    h.amplitude_end = std::abs(used[k + 1].value - r.mean);
    h.mean_amplitude = 0.5 * (h.amplitude_start + h.amplitude_end);
    h.log_decrement = std::log(h.amplitude_start / h.amplitude_end);
    h.damping_ratio = h.log_decrement / std::sqrt(kPi * kPi + h.log_decrement * h.log_decrement);
    sum_delta += h.log_decrement;
    sum_zeta += h.damping_ratio;
    r.half_cycles.push_back(h);
  }
  const double nh = static_cast<double>(r.half_cycles.size());
  r.log_decrement = 2.0 * sum_delta / nh;
  r.damping_ratio = sum_zeta / nh;
  Eigen::MatrixXd a(r.half_cycles.size(), 2);
  Eigen::VectorXd b(r.half_cycles.size());
  for (std::size_t k = 0; k < r.half_cycles.size(); ++k) {
    a(k, 0) = 1.0;
    a(k, 1) = r.half_cycles[k].mean_amplitude;
    b(k) = r.half_cycles[k].damping_ratio;
  }
  const Eigen::Vector2d p = a.colPivHouseholderQr().solve(b);
  r.p1 = p(0);
  r.p2 = p(1);
  const double zeta = std::clamp(r.damping_ratio, 0.0, 0.999);
  r.natural_frequency = r.damped_frequency / std::sqrt(1.0 - zeta * zeta);
  r.linear_damping_ratio = r.p1;
  r.quadratic_coefficient = 0.75 * kPi * r.p2 * r.natural_frequency / r.damped_frequency;
  return r;
}

DimensionalRollDamping dimensional_roll_damping(const RollDecay& decay, double roll_inertia) {
  if (!(roll_inertia > 0.0)) {
    throw std::invalid_argument("dimensional_roll_damping: roll inertia must be positive");
  }
  DimensionalRollDamping d;
  const double wn = decay.natural_frequency;
  d.restoring = roll_inertia * wn * wn;
  d.b1 = 2.0 * decay.linear_damping_ratio * roll_inertia * wn;
  d.b2 = decay.quadratic_coefficient * roll_inertia;
  return d;
}

namespace {

// Least squares of x on 1, cos(w t), sin(w t) for each w of `omegas`, over the samples with
// t_start < t <= t_end: the coefficients in that order, and the rms residual.
struct HarmonicLeastSquares {
  Eigen::VectorXd c;
  double residual_rms = 0.0;
};

HarmonicLeastSquares harmonic_least_squares(const std::vector<double>& t,
                                            const std::vector<double>& x,
                                            const std::vector<double>& omegas, double t_start,
                                            double t_end, const std::string& who) {
  const std::size_t unknowns = 1 + 2 * omegas.size();
  check_series(t, x, unknowns, who.c_str());
  if (!(omegas.front() > 0.0) || !std::isfinite(omegas.front())) {
    throw std::invalid_argument(who + ": omega must be positive, got " +
                                std::to_string(omegas.front()));
  }
  const std::size_t lo = std::upper_bound(t.begin(), t.end(), t_start) - t.begin();
  const std::size_t hi = std::upper_bound(t.begin(), t.end(), t_end) - t.begin();
  if (hi < lo + unknowns) {
    throw std::invalid_argument(who + ": fewer than " + std::to_string(unknowns) +
                                " samples in the window (" + std::to_string(t_start) + ", " +
                                std::to_string(t_end) + "]");
  }
  const Eigen::Index m = static_cast<Eigen::Index>(hi - lo);
  Eigen::MatrixXd a(m, static_cast<Eigen::Index>(unknowns));
  Eigen::VectorXd b(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double tk = t[lo + k];
    a(k, 0) = 1.0;
    for (std::size_t j = 0; j < omegas.size(); ++j) {
      const auto col = static_cast<Eigen::Index>(1 + 2 * j);
      a(k, col) = std::cos(omegas[j] * tk);
      a(k, col + 1) = std::sin(omegas[j] * tk);
    }
    b(k) = x[lo + k];
  }
  HarmonicLeastSquares r;
  r.c = a.colPivHouseholderQr().solve(b);
  r.residual_rms = std::sqrt((a * r.c - b).squaredNorm() / static_cast<double>(m));
  return r;
}

}  // namespace

std::vector<RollCycleDamping> roll_damping_by_component(
    const std::vector<double>& t, const std::vector<double>& roll,
    const std::vector<double>& roll_rate, const std::vector<std::vector<double>>& moments,
    double mean, int min_samples) {
  check_series(t, roll, 4, "roll_damping_by_component");
  check_series(t, roll_rate, 4, "roll_damping_by_component");
  for (const auto& m : moments) check_series(t, m, 4, "roll_damping_by_component");
  // The samples of each cycle: from the first sample at or above the mean after one upward
  // crossing to the last before the next (a whole number of samples per cycle: the fit
  // needs no interpolation).
  std::vector<std::size_t> starts;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (roll[i - 1] < mean && roll[i] >= mean) starts.push_back(i);
  }
  std::vector<RollCycleDamping> cycles;
  for (std::size_t c = 0; c + 1 < starts.size(); ++c) {
    const std::size_t lo = starts[c], hi = starts[c + 1];  // samples [lo, hi)
    const auto n = static_cast<Eigen::Index>(hi - lo);
    if (n < std::max(min_samples, 4)) continue;
    Eigen::MatrixXd a(n, 3);
    double top = -std::numeric_limits<double>::infinity(), bottom = -top;
    for (Eigen::Index k = 0; k < n; ++k) {
      a(k, 0) = 1.0;
      a(k, 1) = roll[lo + k] - mean;
      a(k, 2) = roll_rate[lo + k];
      top = std::max(top, roll[lo + k]);
      bottom = std::min(bottom, roll[lo + k]);
    }
    const auto qr = a.colPivHouseholderQr();
    RollCycleDamping cycle;
    cycle.t_start = t[lo];
    cycle.t_end = t[hi];
    cycle.amplitude = 0.5 * (top - bottom);
    for (const auto& m : moments) {
      Eigen::VectorXd b(n);
      for (Eigen::Index k = 0; k < n; ++k) b(k) = m[lo + k];
      const Eigen::VectorXd coef = qr.solve(b);
      cycle.restoring.push_back(-coef(1));
      cycle.damping.push_back(-coef(2));
    }
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

HarmonicFit fit_harmonic_window(const std::vector<double>& t, const std::vector<double>& x,
                                double omega, double t_start, double t_end,
                                bool with_half_frequency) {
  // Two periods less a sample's rounding: a window of exactly two periods qualifies.
  const bool joint =
      with_half_frequency && (t_end - t_start) * omega >= 2.0 * (2.0 * kPi) * (1.0 - 1e-9);
  const auto ls =
      joint ? harmonic_least_squares(t, x, {omega, 0.5 * omega}, t_start, t_end, "fit_harmonic")
            : harmonic_least_squares(t, x, {omega}, t_start, t_end, "fit_harmonic");
  const Eigen::VectorXd& c = ls.c;
  HarmonicFit f;
  f.with_half_frequency = joint;
  if (joint) f.half_amplitude = std::hypot(c(3), c(4));
  f.omega = omega;
  f.mean = c(0);
  f.cos_coefficient = c(1);
  f.sin_coefficient = c(2);
  f.amplitude = std::hypot(c(1), c(2));
  f.phase = wrap_phase(std::atan2(-c(2), c(1)));
  f.t_start = t_start;
  f.t_end = t_end;
  f.periods_used = static_cast<int>(std::lround((t_end - t_start) * omega / (2.0 * kPi)));
  f.residual_rms = ls.residual_rms;
  return f;
}

double half_frequency_amplitude(const std::vector<double>& t, const std::vector<double>& x,
                                double omega, double t_start, double t_end) {
  const auto ls = harmonic_least_squares(t, x, {omega, 0.5 * omega}, t_start, t_end,
                                         "half_frequency_amplitude");
  return std::hypot(ls.c(3), ls.c(4));
}

HarmonicFit fit_harmonic(const std::vector<double>& t, const std::vector<double>& x, double omega,
                         const HarmonicFitOptions& options) {
  check_series(t, x, 3, "fit_harmonic");
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw std::invalid_argument("fit_harmonic: omega must be positive, got " +
                                std::to_string(omega));
  }
  if (options.window_periods < 1 || options.min_windows < 1 || !(options.tolerance > 0.0)) {
    throw std::invalid_argument(
        "fit_harmonic: window_periods and min_windows must be >= 1 and tolerance > 0");
  }
  const double window = options.window_periods * 2.0 * kPi / omega;
  const double span = t.back() - t.front();
  // Whole windows that fit; the 1e-9 allows a record of exactly k windows.
  const int available = static_cast<int>(std::floor(span / window * (1.0 + 1e-9)));
  if (available < 1) {
    throw std::invalid_argument(
        "fit_harmonic: the record (" + std::to_string(span) + " s) is shorter than one window of " +
        std::to_string(options.window_periods) + " period(s), " + std::to_string(window) + " s");
  }
  const double t_end = t.back();
  std::vector<double> amplitudes;
  for (int j = 0; j < available; ++j) {
    amplitudes.push_back(
        fit_harmonic_window(t, x, omega, t_end - (j + 1) * window, t_end - j * window).amplitude);
  }
  const double a_last = amplitudes.front();
  const double scale = std::max(a_last, 1e-300);
  int run = 0;
  double spread = 0.0;
  for (int j = 0; j < available; ++j) {
    const double dev = std::abs(amplitudes[j] - a_last) / scale;
    if (dev > options.tolerance) break;
    spread = std::max(spread, dev);
    ++run;
  }
  const bool steady = run >= options.min_windows;
  int windows = run;
  if (!steady) {
    windows = std::min(options.min_windows, available);
    spread = 0.0;
    for (int j = 0; j < windows; ++j) {
      spread = std::max(spread, std::abs(amplitudes[j] - a_last) / scale);
    }
  }
  HarmonicFit f = fit_harmonic_window(t, x, omega, t_end - windows * window, t_end,
                                      options.with_half_frequency);
  f.periods_used = windows * options.window_periods;
  f.steady = steady;
  f.amplitude_spread = spread;
  f.windows_available = available;
  f.window_amplitudes = std::move(amplitudes);
  return f;
}

double relative_phase(const HarmonicFit& response, const HarmonicFit& reference) {
  return wrap_phase(response.phase - reference.phase);
}

}  // namespace seaflood::coupling
