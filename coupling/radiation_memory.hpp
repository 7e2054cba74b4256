// Radiation memory of the Cummins equation (thesis Eqs. 6.12-6.13, C.5-C.14): retardation
// functions K(t) from B(w), direct convolution, and a fitted stable state-space model.
#pragma once

#include <complex>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "seakeeping/dof.hpp"
#include "seakeeping/hydro_database.hpp"

namespace seaflood::coupling {

using seakeeping::Matrix5cd;
using seakeeping::Matrix5d;
using seakeeping::Vector5d;

// A(w), B(w) and A(inf) of one (draft, heel) condition of the database.
struct RadiationData {
  std::vector<double> omegas;  // rad/s, increasing, > 0
  std::vector<Matrix5d> added_mass;
  std::vector<Matrix5d> damping;
  Matrix5d added_mass_inf = Matrix5d::Zero();
};
RadiationData radiation_data(const seakeeping::HydroDatabase& db, std::size_t draft_index,
                             std::size_t heel_index);

// Frequency response of the memory kernel, int_0^inf K(t) e^{-iwt} dt
// = B(w) + i w (A(w) - A(inf)) (Eqs. C.10-C.11), at database frequency index w.
Matrix5cd memory_frequency_response(const RadiationData& data, std::size_t w);

struct RetardationOptions {
  double dt = 0.01;     // s, sampling of K(t)
  double t_max = 40.0;  // s, K is taken as zero beyond (the memory length)
  // Tail beyond the last database frequency w_N: B(w) = B(w_N) (w_N / w)^p, p =
  // tail_exponent, out to tail_extent * w_N on a geometric grid of tail_points (the rest
  // of the tail, a fraction tail_extent^(1-p) of its integral, is dropped).
  double tail_exponent = 3.0;
  double tail_extent = 30.0;
  int tail_points = 200;
};

// K_jk(t) = (2/pi) int_0^inf B_jk(w) cos(w t) dw (Eq. 6.13 / C.14), sampled at k dt.
// B is piecewise linear between the database frequencies, goes linearly to B(0) = 0
// below the first one (no wave is radiated at zero frequency), has the power-law tail
// above, and the cosine transform of that piecewise-linear B is integrated exactly
// (Filon-type), so K carries no quadrature error at large t.
struct RetardationFunctions {
  double dt = 0.0;
  std::vector<Matrix5d> values;  // K(k dt), k = 0 .. values.size() - 1
  double t_max() const { return dt * static_cast<double>(values.size() - 1); }
  // Linear interpolation between samples; zero beyond t_max.
  Matrix5d at(double t) const;
};
RetardationFunctions retardation_functions(const RadiationData& data,
                                           const RetardationOptions& options = {});

// Ogilvie's relation (Eq. C.10): A(w) = A(inf) - (1/w) int_0^inf K(t) sin(w t) dt, the
// integral by Simpson's rule over the samples (the independent check of K).
Matrix5d added_mass_from_retardation(const RetardationFunctions& k, const Matrix5d& added_mass_inf,
                                     double omega);

// mu(t) = int_0^t K(t - s) x'(s) ds (Eq. 6.12) by the trapezoidal rule over a velocity
// history on the uniform grid t_n = n dt of K (the reference model). force(t, v) for
// t_n <= t <= t_n + dt uses the history up to t_n and the current velocity v at t for
// the last partial panel, K linearly interpolated: it is continuous in t, so an ODE solver
// can use it between pushes (restart it at each t_n, where it has a kink).
class DirectConvolution {
 public:
  explicit DirectConvolution(RetardationFunctions k);
  void reset();
  // Appends x'(t_n), n = number of velocities pushed so far (first at t = 0).
  void push(const Vector5d& velocity);
  double last_time() const;  // t_n of the last pushed velocity
  // mu at the last pushed time.
  Vector5d force() const { return h0_; }
  // mu at t in [t_n, t_n + dt] with velocity v at t.
  Vector5d force(double t, const Vector5d& velocity) const;
  const RetardationFunctions& kernel() const { return k_; }

 private:
  RetardationFunctions k_;
  std::vector<Vector5d> history_;
  Vector5d h0_ = Vector5d::Zero();  // dt sum c_m K(t_n - t_m) v_m, trapezoid weights c_m
  Vector5d h1_ = Vector5d::Zero();  // the same with K(t_{n+1} - t_m), weights as at t_n
};

struct StateSpaceOptions {
  double target_error = 0.02;  // relative L2 fit error over the frequency grid
  int max_order = 10;          // even orders 2, 4, ... up to this
  // A coupling (j != k) is fitted when max|K_jk(iw)| exceeds this fraction of
  // sqrt(max|K_jj| max|K_kk|); below, it is neglected (listed in the result).
  double coupling_threshold = 0.02;
  int max_evaluations = 3000;  // NLopt evaluations per start
  // Every fitted pole pair has a damping ratio of at least this, and a natural frequency of
  // at most max_pole_frequency times the highest database frequency. Unbounded, the fit
  // placed nearly undamped pairs where the data do not reach (prr1-like intact: K04 had
  // a pair at 25 rad/s with zeta = 2e-4, K20 one at 3.0 rad/s with zeta = 1e-5); a kernel
  // K(t) that rings on for minutes is not a ship's, and its ringing held CVODE to 20 ms
  // steps. The retardation functions of a ship decay within tens of seconds (Cummins 1962;
  // see retardation_functions() of the same data).
  double min_damping_ratio = 0.05;
  double max_pole_frequency = 2.0;
  // Entries are fitted independently on this many threads (0: the hardware's); the result
  // does not depend on it.
  int threads = 0;
  // Fit the kernel about the point P above O on the centreline where the sway-roll
  // coupling is smallest (least squares of K24 over the grid), then carry the model back
  // to O exactly. About O, the damping of the coupled sway-roll mode is a small difference
  // of large entries (K44 + 2 r K24 + r^2 K22 with r the sway per roll of the mode: for
  // prr1-like 4.8e7 - 8.7e7 + 4.1e7 N m s at 0.45 rad/s), so fit errors of 1-3% in the
  // entries become tens of percent in that damping and in the roll resonance; about P the
  // same mode is nearly pure roll and the entry fitted is the damping itself.
  bool fit_about_roll_centre = true;
};

// One fitted entry K_jk(s) ~ P(s) / Q(s): Q of degree n, the product of n/2 quadratic
// factors s^2 + a_m s + b_m with a_m, b_m > 0 (each Hurwitz: stability by construction);
// P of degree n - 1 with P(0) = 0 (K(iw) -> 0 as w -> 0), realised in companion form.
struct PairFit {
  int row = 0;  // j: force DOF
  int col = 0;  // k: velocity DOF
  int order = 0;
  double relative_error = 0.0;  // ||fit - data|| / ||data|| over the frequency grid
  bool target_met = false;
  double max_pole_real = 0.0;               // rad/s, < 0
  double min_real_over_max = 0.0;           // min Re K_fit(iw) / max |K|, diagonal: >= 0 is passive
  std::vector<std::complex<double>> poles;  // rad/s
  Eigen::MatrixXd a;                        // order x order
  Eigen::VectorXd b;                        // order
  Eigen::RowVectorXd c;
};

// x_r' = a x_r + b x', mu = c x_r (block-diagonal over the fitted pairs).
struct RadiationStateSpace {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;  // states x 5
  Eigen::MatrixXd c;  // 5 x states
  std::vector<PairFit> fits;
  std::vector<std::pair<int, int>> neglected;  // couplings below the threshold
  // Passivity of the whole 5x5 model: min over the grid of the smallest eigenvalue of
  // the Hermitian part of K_fit(iw) restricted to the fitted DOFs, over the largest.
  double passivity_margin = 0.0;
  // The fits (PairFit) are of K_P = T^-T K T^-1 about P, the point fit_point_height above O
  // (T = I except T(sway, roll) = -fit_point_height, v_P = T v_O); a, b, c and response()
  // are about O: b = b_P T, c = T' c_P.
  double fit_point_height = 0.0;  // m
  int states() const { return static_cast<int>(a.rows()); }
  Matrix5cd response(double omega) const;  // c (iw - a)^-1 b, about O
};

RadiationStateSpace fit_radiation_state_space(const RadiationData& data,
                                              const StateSpaceOptions& options = {});

}  // namespace seaflood::coupling
