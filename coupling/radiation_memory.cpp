// Retardation functions, direct convolution and the state-space fit of the radiation
// memory (see radiation_memory.hpp; thesis Eqs. 6.12-6.13, C.10-C.14).
#include "coupling/radiation_memory.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>
#include <thread>
#include <utility>

namespace seaflood::coupling {

namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

}  // namespace

RadiationData radiation_data(const seakeeping::HydroDatabase& db, std::size_t d, std::size_t h) {
  if (d >= db.drafts.size() || h >= db.heels_rad.size()) {
    throw std::out_of_range("radiation_data: no such draft/heel condition in the database");
  }
  RadiationData r;
  r.omegas = db.omegas;
  for (std::size_t w = 0; w < db.omegas.size(); ++w) {
    r.added_mass.push_back(db.added_mass[db.radiation_index(d, h, w)]);
    r.damping.push_back(db.damping[db.radiation_index(d, h, w)]);
  }
  r.added_mass_inf = db.added_mass_inf[db.condition_index(d, h)];
  return r;
}

Matrix5cd memory_frequency_response(const RadiationData& data, std::size_t w) {
  const double omega = data.omegas.at(w);
  return data.damping[w].cast<cd>() +
         cd(0.0, omega) * (data.added_mass[w] - data.added_mass_inf).cast<cd>();
}

Matrix5d RetardationFunctions::at(double t) const {
  const double x = t / dt;
  const auto n = static_cast<double>(values.size() - 1);
  if (x < 0.0 || x > n) return Matrix5d::Zero();
  const auto i = std::min(static_cast<std::size_t>(x), values.size() - 2);
  const double th = x - static_cast<double>(i);
  return (1.0 - th) * values[i] + th * values[i + 1];
}

RetardationFunctions retardation_functions(const RadiationData& data, const RetardationOptions& o) {
  const std::size_t nw = data.omegas.size();
  if (nw < 2) throw std::invalid_argument("retardation_functions: need two frequencies");
  if (!(o.dt > 0.0) || !(o.t_max > o.dt)) {
    throw std::invalid_argument("retardation_functions: bad time grid");
  }
  // Nodes of the piecewise-linear B(w): 0, database frequencies, geometric tail. The tail
  // nodes carry B(w_N) times a factor.
  std::vector<double> w{0.0};
  std::vector<Matrix5d> b{Matrix5d::Zero()};
  for (std::size_t i = 0; i < nw; ++i) {
    w.push_back(data.omegas[i]);
    b.push_back(data.damping[i]);
  }
  const double wn = data.omegas.back();
  const double ratio = std::pow(o.tail_extent, 1.0 / o.tail_points);
  for (int k = 1; k <= o.tail_points; ++k) {
    const double wk = wn * std::pow(ratio, k);
    w.push_back(wk);
    b.push_back(data.damping.back() * std::pow(wn / wk, o.tail_exponent));
  }
  const std::size_t nodes = w.size();
  const auto nt = static_cast<std::size_t>(std::llround(o.t_max / o.dt)) + 1;
  RetardationFunctions k;
  k.dt = o.dt;
  k.values.assign(nt, Matrix5d::Zero());
  std::vector<double> weight(nodes);
  for (std::size_t n = 0; n < nt; ++n) {
    const double t = o.dt * static_cast<double>(n);
    std::fill(weight.begin(), weight.end(), 0.0);
    // Exact int_a^b of the hat functions times cos(w t) on each segment [a, b].
    for (std::size_t s = 0; s + 1 < nodes; ++s) {
      const double a = w[s], bb = w[s + 1];
      const double c = 0.5 * (a + bb), h = 0.5 * (bb - a);
      const double whole = 2.0 * h * std::cos(c * t) * sinc(h * t);
      const double upper = bb * sinc(bb * t) - c * sinc(c * t) * sinc(h * t);
      weight[s] += whole - upper;
      weight[s + 1] += upper;
    }
    Matrix5d sum = Matrix5d::Zero();
    for (std::size_t i = 1; i < nodes; ++i) sum += weight[i] * b[i];
    k.values[n] = (2.0 / kPi) * sum;
  }
  return k;
}

Matrix5d added_mass_from_retardation(const RetardationFunctions& k, const Matrix5d& a_inf,
                                     double omega) {
  std::size_t n = k.values.size() - 1;
  if (n % 2 == 1) --n;  // Simpson over an even number of intervals
  Matrix5d s = Matrix5d::Zero();
  for (std::size_t i = 0; i <= n; ++i) {
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    s += wgt * std::sin(omega * k.dt * static_cast<double>(i)) * k.values[i];
  }
  s *= k.dt / 3.0;
  return a_inf - s / omega;
}

// ---------------------------------------------------------------- direct convolution

DirectConvolution::DirectConvolution(RetardationFunctions k) : k_(std::move(k)) {
  if (k_.values.size() < 2 || !(k_.dt > 0.0)) {
    throw std::invalid_argument("DirectConvolution: empty retardation functions");
  }
}

void DirectConvolution::reset() {
  history_.clear();
  h0_.setZero();
  h1_.setZero();
}

double DirectConvolution::last_time() const {
  return history_.empty() ? 0.0 : k_.dt * static_cast<double>(history_.size() - 1);
}

void DirectConvolution::push(const Vector5d& v) {
  history_.push_back(v);
  const std::size_t n = history_.size() - 1;
  const std::size_t nk = k_.values.size();
  h0_.setZero();
  h1_.setZero();
  if (n == 0) return;
  // Trapezoid over m = 0..n, K(t_n - t_m) = values[n - m]; zero beyond the memory length.
  const std::size_t m0 = n + 1 > nk + 1 ? n + 1 - (nk + 1) : 0;
  for (std::size_t m = m0; m <= n; ++m) {
    const double c = (m == 0 || m == n) ? 0.5 : 1.0;
    const std::size_t lag = n - m;
    if (lag < nk) h0_ += c * (k_.values[lag] * history_[m]);
    if (lag + 1 < nk) h1_ += c * (k_.values[lag + 1] * history_[m]);
  }
  h0_ *= k_.dt;
  h1_ *= k_.dt;
}

Vector5d DirectConvolution::force(double t, const Vector5d& v) const {
  if (history_.empty()) return Vector5d::Zero();
  const double tn = last_time();
  const double th = std::clamp((t - tn) / k_.dt, 0.0, 1.0);
  const Matrix5d k_lag = (1.0 - th) * k_.values[0] + th * k_.values[1];
  // History part with K(t - t_m) interpolated between the two grid sums, then the last
  // panel [t_n, t] by the trapezoid.
  return (1.0 - th) * h0_ + th * h1_ +
         0.5 * th * k_.dt * (k_lag * history_.back() + k_.values[0] * v);
}

// ---------------------------------------------------------------- state-space fit

namespace {

struct FitProblem {
  std::vector<cd> s;     // i w / w_ref
  std::vector<cd> data;  // K / scale
  double data_norm2 = 0.0;
  int order = 2;
};

// s^j, j = 1 .. order - 1, of every frequency (the numerator's basis before 1/Q).
std::vector<cd> numerator_powers(const FitProblem& p) {
  const int np = p.order - 1;
  std::vector<cd> pw(p.s.size() * static_cast<std::size_t>(std::max(np, 0)));
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    cd sp = p.s[i];
    for (int j = 0; j < np; ++j) {
      pw[i * static_cast<std::size_t>(np) + static_cast<std::size_t>(j)] = sp;
      sp *= p.s[i];
    }
  }
  return pw;
}

// The quadratic factor s^2 + a s + b of pole pair m from its parameters (log zeta,
// log wn^2): a = 2 zeta wn, b = wn^2. Parametrised by the damping ratio so that its
// lower bound keeps every pole pair damped (see StateSpaceOptions::min_damping_ratio).
std::pair<double, double> pair_factor(const std::vector<double>& x, std::size_t m) {
  const double b = std::exp(x[m + 1]);
  return {2.0 * std::exp(x[m]) * std::sqrt(b), b};
}

// Q(s) coefficients (ascending, monic) from the quadratic factors (a_m, b_m).
std::vector<double> denominator(const std::vector<double>& x) {
  std::vector<double> q{1.0};
  for (std::size_t m = 0; m + 1 < x.size(); m += 2) {
    const auto [a, b] = pair_factor(x, m);
    std::vector<double> r(q.size() + 2, 0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
      r[i] += b * q[i];
      r[i + 1] += a * q[i];
      r[i + 2] += q[i];
    }
    q = std::move(r);
  }
  return q;
}

cd poly(const std::vector<double>& c, cd s) {
  cd v = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) v = v * s + c[i];
  return v;
}

// For a given denominator the numerator is linear: least squares. Returns the squared
// relative error and the numerator (ascending, c[0] = 0).
double solve_numerator(const FitProblem& p, const std::vector<cd>& powers,
                       const std::vector<double>& x, std::vector<double>* num) {
  const auto q = denominator(x);
  const int np = p.order - 1;  // s^1 .. s^{n-1}
  const auto nf = static_cast<Eigen::Index>(p.s.size());
  Eigen::MatrixXd m(2 * nf, np);
  Eigen::VectorXd rhs(2 * nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    const cd qi = poly(q, p.s[i]);
    // 1/Q once per frequency, by hand: std::complex division goes through the slow
    // C99 Annex G routine (__divdc3), which took a fifth of the fit. Q has no zero on
    // the imaginary axis (Hurwitz by construction).
    const cd inv = std::conj(qi) / std::norm(qi);
    for (int j = 0; j < np; ++j) {
      const cd phi = powers[static_cast<std::size_t>(i * np + j)] * inv;
      m(i, j) = phi.real();
      m(nf + i, j) = phi.imag();
    }
    rhs(i) = p.data[i].real();
    rhs(nf + i) = p.data[i].imag();
  }
  const Eigen::VectorXd c = m.colPivHouseholderQr().solve(rhs);
  const double r2 = (m * c - rhs).squaredNorm();
  if (num != nullptr) {
    num->assign(p.order, 0.0);
    for (int j = 0; j < np; ++j) (*num)[j + 1] = c(j);
  }
  return std::isfinite(r2) ? r2 / p.data_norm2 : 1e30;
}

struct Objective {
  const FitProblem* p;
  std::vector<cd> powers;
};

double objective(unsigned, const double* x, double*, void* data) {
  const auto* o = static_cast<const Objective*>(data);
  const std::vector<double> xs(x, x + o->p->order);
  return solve_numerator(*o->p, o->powers, xs, nullptr);
}

// A start: pole pairs with damping ratio zeta at the given (scaled) natural frequencies.
void add_pair(std::vector<double>& x, double wn, double zeta) {
  x.push_back(std::log(zeta));
  x.push_back(std::log(wn * wn));
}

struct Fitted {
  std::vector<double> x;
  double err2 = 1e30;
};

Fitted fit_order(const FitProblem& p, const std::vector<double>& previous, double w_lo, double w_hi,
                 const StateSpaceOptions& o) {
  std::vector<std::vector<double>> starts;
  const int pairs = p.order / 2;
  for (int i = 0; i < 5; ++i) {
    const double wn = w_lo * std::pow(w_hi / w_lo, (i + 0.5) / 5.0);
    if (!previous.empty()) {
      auto x = previous;
      add_pair(x, wn, 0.5);
      starts.push_back(x);
    }
  }
  for (double zeta : {0.3, 0.7}) {
    std::vector<double> x;
    for (int m = 0; m < pairs; ++m) {
      add_pair(x, w_lo * std::pow(w_hi / w_lo, (m + 0.5) / pairs), zeta);
    }
    starts.push_back(x);
  }
  std::vector<double> lb(p.order), ub(p.order);
  for (int m = 0; m < pairs; ++m) {
    lb[2 * m] = std::log(o.min_damping_ratio);
    ub[2 * m] = std::log(20.0);  // real poles up to a ratio of ~1600
    lb[2 * m + 1] = 2.0 * std::log(0.1 * w_lo);
    ub[2 * m + 1] = 2.0 * std::log(o.max_pole_frequency * w_hi);
  }
  Fitted best;
  Objective obj{&p, numerator_powers(p)};
  for (auto& x : starts) {
    for (int i = 0; i < p.order; ++i) x[i] = std::clamp(x[i], lb[i], ub[i]);
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(p.order));
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_min_objective(&objective, &obj);
    opt.set_xtol_rel(1e-7);
    opt.set_ftol_rel(1e-10);
    opt.set_maxeval(o.max_evaluations);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      f = objective(0, x.data(), nullptr, &obj);  // keep the last point
    }
    if (f < best.err2) best = {x, f};
  }
  return best;
}

PairFit realise(const FitProblem& p, const Fitted& f, int row, int col, double w_ref,
                double scale) {
  PairFit r;
  r.row = row;
  r.col = col;
  r.order = p.order;
  r.relative_error = std::sqrt(f.err2);
  std::vector<double> num;
  solve_numerator(p, numerator_powers(p), f.x, &num);
  const auto q = denominator(f.x);
  const int n = p.order;
  // Companion form in scaled time w_ref t; scaled back: a = w_ref A_c, b = w_ref e_n.
  r.a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) r.a(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) r.a(n - 1, j) = -q[j];
  r.a *= w_ref;
  r.b = Eigen::VectorXd::Zero(n);
  r.b(n - 1) = w_ref;
  r.c = Eigen::RowVectorXd(n);
  for (int j = 0; j < n; ++j) r.c(j) = scale * num[j];
  r.max_pole_real = -std::numeric_limits<double>::infinity();
  for (int m = 0; m < n / 2; ++m) {
    const auto [a, b] = pair_factor(f.x, 2 * static_cast<std::size_t>(m));
    const cd disc = std::sqrt(cd(a * a - 4.0 * b, 0.0));
    for (const cd root : {0.5 * (-a + disc), 0.5 * (-a - disc)}) {
      r.poles.push_back(w_ref * root);
      r.max_pole_real = std::max(r.max_pole_real, w_ref * root.real());
    }
  }
  return r;
}

cd pair_response(const PairFit& f, double omega) {
  const Eigen::MatrixXcd m =
      cd(0.0, omega) * Eigen::MatrixXcd::Identity(f.order, f.order) - f.a.cast<cd>();
  return (f.c.cast<cd>() * m.partialPivLu().solve(f.b.cast<cd>()))(0, 0);
}

}  // namespace

namespace {
// T of RadiationStateSpace::fit_point_height (v_P = T v_O) for a point h above O.
Matrix5d transfer_to(double h) {
  Matrix5d t = Matrix5d::Identity();
  t(seakeeping::Sway, seakeeping::Roll) = -h;
  return t;
}
}  // namespace

Matrix5cd RadiationStateSpace::response(double omega) const {
  Matrix5cd k = Matrix5cd::Zero();
  for (const auto& f : fits) k(f.row, f.col) += pair_response(f, omega);
  const Matrix5cd t = transfer_to(fit_point_height).cast<cd>();
  return t.transpose() * k * t;
}

namespace {

// One entry's fit, of increasing order until the target is met.
PairFit fit_entry(const RadiationData& data, const std::vector<Matrix5cd>& resp, int j, int k,
                  double peak, const StateSpaceOptions& o) {
  const std::size_t nw = data.omegas.size();
  // Scales: frequency of the peak |K| and the peak itself.
  std::size_t ipk = 0;
  for (std::size_t w = 0; w < nw; ++w) {
    if (std::abs(resp[w](j, k)) > std::abs(resp[ipk](j, k))) ipk = w;
  }
  const double w_ref = data.omegas[ipk];
  FitProblem p;
  for (std::size_t w = 0; w < nw; ++w) {
    p.s.emplace_back(0.0, data.omegas[w] / w_ref);
    p.data.push_back(resp[w](j, k) / peak);
    p.data_norm2 += std::norm(p.data.back());
  }
  const double w_lo = data.omegas.front() / w_ref, w_hi = data.omegas.back() / w_ref;
  Fitted best, previous;
  int best_order = 0;
  for (int n = 2; n <= o.max_order; n += 2) {
    p.order = n;
    const Fitted f = fit_order(p, previous.x, w_lo, w_hi, o);
    previous = f;
    if (f.err2 < best.err2) {
      best = f;
      best_order = n;
    }
    if (std::sqrt(f.err2) <= o.target_error) break;
  }
  p.order = best_order;
  PairFit fit = realise(p, best, j, k, w_ref, peak);
  fit.target_met = fit.relative_error <= o.target_error;
  double min_re = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w < nw; ++w) {
    min_re = std::min(min_re, pair_response(fit, data.omegas[w]).real());
  }
  fit.min_real_over_max = min_re / peak;
  return fit;
}

// Runs task(i) for i < n on up to `threads` threads (0: the hardware's); each task
// writes only its own result, so the outcome does not depend on the thread count.
void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& task) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads)
                                    : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, n);
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(workers);
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      try {
        for (std::size_t i; (i = next.fetch_add(1)) < n;) task(i);
      } catch (...) {
        errors[w] = std::current_exception();
        next = n;
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

// The fit of every entry about the point h above O, carried back to O. Entries that the
// move to P leaves unchanged (neither index roll: K_P = T^-T K T^-1 with T^-1 differing
// from I only in the roll column) are taken from `about_o` when given.
RadiationStateSpace fit_about(const RadiationData& data, const StateSpaceOptions& o, double h,
                              const RadiationStateSpace* about_o = nullptr) {
  const std::size_t nw = data.omegas.size();
  constexpr int kN = seakeeping::kDofs;
  std::vector<Matrix5cd> resp(nw);
  for (std::size_t w = 0; w < nw; ++w) resp[w] = memory_frequency_response(data, w);
  RadiationStateSpace ss;
  ss.fit_point_height = h;
  if (h != 0.0) {
    const Matrix5cd ti = transfer_to(-h).cast<cd>();  // T^-1
    for (auto& k : resp) k = ti.transpose() * k * ti;
  }
  // Peak |K_jk(iw)| of every entry.
  Matrix5d peak = Matrix5d::Zero();
  for (std::size_t w = 0; w < nw; ++w) peak = peak.cwiseMax(resp[w].cwiseAbs());
  std::vector<int> fitted_dofs;
  for (int j = 0; j < kN; ++j) {
    if (peak(j, j) > 0.0) fitted_dofs.push_back(j);
  }
  const auto unchanged = [&](int j, int k) {
    return about_o != nullptr && j != seakeeping::Roll && k != seakeeping::Roll;
  };
  // Entries to fit, in row-major order (the order of the realisation's blocks).
  std::vector<std::pair<int, int>> entries;
  for (int j = 0; j < kN; ++j) {
    for (int k = 0; k < kN; ++k) {
      if (unchanged(j, k)) {
        const auto& n = about_o->neglected;
        if (std::find(n.begin(), n.end(), std::make_pair(j, k)) != n.end()) {
          ss.neglected.emplace_back(j, k);
        } else if (peak(j, k) > 0.0) {
          entries.emplace_back(j, k);
        }
        continue;
      }
      if (peak(j, k) == 0.0) continue;
      if (j != k && peak(j, k) <= o.coupling_threshold * std::sqrt(peak(j, j) * peak(k, k))) {
        ss.neglected.emplace_back(j, k);
        continue;
      }
      entries.emplace_back(j, k);
    }
  }
  ss.fits.resize(entries.size());
  run_parallel(entries.size(), o.threads, [&](std::size_t i) {
    const auto [j, k] = entries[i];
    if (unchanged(j, k)) {
      for (const auto& f : about_o->fits) {
        if (f.row == j && f.col == k) {
          ss.fits[i] = f;
          return;
        }
      }
    }
    ss.fits[i] = fit_entry(data, resp, j, k, peak(j, k), o);
  });
  // Assemble the block-diagonal realisation.
  int states = 0;
  for (const auto& f : ss.fits) states += f.order;
  ss.a = Eigen::MatrixXd::Zero(states, states);
  ss.b = Eigen::MatrixXd::Zero(states, kN);
  ss.c = Eigen::MatrixXd::Zero(kN, states);
  int at = 0;
  for (const auto& f : ss.fits) {
    ss.a.block(at, at, f.order, f.order) = f.a;
    ss.b.block(at, f.col, f.order, 1) = f.b;
    ss.c.block(f.row, at, 1, f.order) = f.c;
    at += f.order;
  }
  {  // back to O: x_r' = a x_r + b_P T v_O, mu_O = T' c_P x_r
    const Matrix5d t = transfer_to(ss.fit_point_height);
    ss.b = Eigen::MatrixXd(ss.b * t);
    ss.c = Eigen::MatrixXd(t.transpose() * ss.c);
  }
  // Passivity of the assembled model on the grid (fitted DOFs only).
  ss.passivity_margin = std::numeric_limits<double>::infinity();
  const auto nd = static_cast<Eigen::Index>(fitted_dofs.size());
  for (std::size_t w = 0; w < nw && nd > 0; ++w) {
    const Matrix5cd k = ss.response(data.omegas[w]);
    Eigen::MatrixXcd sub(nd, nd);
    for (Eigen::Index i = 0; i < nd; ++i) {
      for (Eigen::Index l = 0; l < nd; ++l) sub(i, l) = k(fitted_dofs[i], fitted_dofs[l]);
    }
    const Eigen::MatrixXcd herm = 0.5 * (sub + sub.adjoint());
    // Different DOFs have different units: scale by the diagonal (a congruence, so the
    // sign of the eigenvalues is unchanged).
    Eigen::VectorXd d(nd);
    for (Eigen::Index i = 0; i < nd; ++i)
      d(i) = 1.0 / std::sqrt(peak(fitted_dofs[i], fitted_dofs[i]));
    const Eigen::MatrixXcd scaled = d.asDiagonal() * herm * d.asDiagonal();
    const Eigen::VectorXd evs =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(scaled).eigenvalues();
    ss.passivity_margin = std::min(ss.passivity_margin, evs.minCoeff() / evs.maxCoeff());
  }
  return ss;
}

}  // namespace

RadiationStateSpace fit_radiation_state_space(const RadiationData& data,
                                              const StateSpaceOptions& o) {
  if (data.omegas.size() < 4) {
    throw std::invalid_argument("fit_radiation_state_space: too few frequencies");
  }
  RadiationStateSpace about_o = fit_about(data, o, 0.0);
  if (!o.fit_about_roll_centre) return about_o;
  // h minimising sum_w |K_P24|^2, K_P24 = (K24 + K42) / 2 + h K22 (sway index 0, roll 2).
  double num = 0.0, den = 0.0;
  for (std::size_t w = 0; w < data.omegas.size(); ++w) {
    const Matrix5cd k = memory_frequency_response(data, w);
    const cd k24 =
        0.5 * (k(seakeeping::Sway, seakeeping::Roll) + k(seakeeping::Roll, seakeeping::Sway));
    const cd k22 = k(seakeeping::Sway, seakeeping::Sway);
    num += (std::conj(k22) * k24).real();
    den += std::norm(k22);
  }
  if (!(den > 0.0) || num == 0.0) return about_o;
  RadiationStateSpace about_p = fit_about(data, o, -num / den, &about_o);
  // About the roll centre is the better-conditioned fit of the roll damping (the reason
  // it is made), so it is kept unless it is clearly less passive than the fit about O (a
  // model that can put energy into the motion is not a physical one). With the damped,
  // in-band poles of StateSpaceOptions both are nearly passive: prr1-like intact -0.014
  // about P against -0.007 about O, and about P the small-amplitude roll resonance is
  // within 1% of the frequency domain where about O it is 4.5% high (the coupled mode's
  // damping is a small difference of large entries there). Clearly: a margin below
  // kNearlyPassive, as the earlier unbounded fits gave (about P -7.9 for the box barge).
  constexpr double kNearlyPassive = -0.05;
  const double mo = about_o.passivity_margin, mp = about_p.passivity_margin;
  if (mp >= kNearlyPassive || mp > mo) return about_p;
  return about_o;
}

}  // namespace seaflood::coupling
