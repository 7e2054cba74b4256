// A small time-integrator interface for y' = f(t, y) on an Eigen state vector, and its
// SUNDIALS CVODE adapter used for the Cummins equation of motion (thesis Eq. D.26, C.5).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace seaflood::coupling {

// Right-hand side: writes f(t, y) into ydot (sized like y). It may throw; the exception
// is carried through the C library and rethrown from the integrator call that caused it.
using OdeRhs = std::function<void(double t, Eigen::Ref<const Eigen::VectorXd> y,
                                  Eigen::Ref<Eigen::VectorXd> ydot)>;

// Jacobian of the right-hand side: writes J = df/dy at (t, y) into jac (n x n, zero on entry),
// with fy = f(t, y) as CVODE last evaluated it. `increment` holds, per component, the
// difference increment CVODE's own difference-quotient Jacobian would use there
// (cvLsDenseDQJac of SUNDIALS 6.4: max(sqrt(eps) |y_j|, 1000 |h| eps n ||fy||_wrms / w_j),
// w the error weights), for the columns the caller forms by differences. It may throw, as
// the right-hand side.
using OdeJacobian = std::function<void(
    double t, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<const Eigen::VectorXd> fy,
    Eigen::Ref<const Eigen::VectorXd> increment, Eigen::Ref<Eigen::MatrixXd> jac)>;

// Switching functions of a right-hand side that is not smooth where one of them changes
// sign (e.g. a compartment's switch from free surface to full): writes g(t, y) into g.
using OdeSwitches = std::function<void(double t, Eigen::Ref<const Eigen::VectorXd> y,
                                       Eigen::Ref<Eigen::VectorXd> g)>;

enum class OdeMethod {
  // Variable-order (1-5) BDF with Newton iteration and a dense direct linear solver on a
  // difference-quotient Jacobian, or the caller's (OdeJacobian). The default: the Cummins system
  // with a state-space
  // radiation model has fast, well-damped radiation poles (mildly stiff) next to the
  // slow ship modes, and a quasi-static floodwater model adds stiff flow terms; BDF stays
  // stable there at the step size the slow motion needs, and with ~5-50 unknowns the
  // dense Jacobian is cheap.
  Bdf,
  // Variable-order (1-12) Adams-Moulton with fixed-point iteration: fewer RHS calls per
  // step on non-stiff problems (e.g. free decay without memory states).
  Adams,
};

struct OdeOptions {
  OdeMethod method = OdeMethod::Bdf;
  double rel_tol = 1e-6;
  double abs_tol = 1e-9;           // scalar, used when abs_tol_vector is empty
  Eigen::VectorXd abs_tol_vector;  // per component (e.g. rad vs m vs radiation states)
  double max_step = 0.0;           // s; 0 = no limit
  double initial_step = 0.0;       // s; 0 = CVODE's estimate
  long max_steps = 100000;         // internal steps allowed per advance call
  // Blocks (first index, size) of components whose mutual entries of df/dy are zero (e.g.
  // independent fitted radiation realisations): the Newton matrix is then solved by
  // eliminating each block (a small LU) and the Schur complement of the other components,
  // instead of a dense LU of the whole; the same linear system, solved to round-off. If a
  // Newton matrix does not have that structure it falls back to a dense LU. Sorted,
  // non-overlapping; empty: dense.
  std::vector<std::pair<Eigen::Index, Eigen::Index>> decoupled_blocks;
  // Switching functions (none when switch_count is 0). The integrator locates each sign
  // change (CVODE's root finding), calls on_switch with the state there and the direction
  // of each function's crossing (+1 rising, -1 falling, 0 none), and restarts at that
  // point, so that no step and no multistep history reaches across a change of the
  // right-hand side.
  std::size_t switch_count = 0;
  OdeSwitches switches;
  std::function<void(double t, const Eigen::VectorXd& y, const std::vector<int>& crossed)>
      on_switch;
};

// The interface the motion code uses. Output times are whatever the caller asks for,
// independent of the internal steps.
class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;
  // Starts (or restarts) at (t0, y0): history and step size are forgotten.
  virtual void reset(double t0, const Eigen::VectorXd& y0) = 0;
  // Solution at t_out (>= time()): internal steps may pass t_out and the result is
  // interpolated (CVODE's CV_NORMAL); time() is then exactly t_out.
  virtual const Eigen::VectorXd& advance_to(double t_out) = 0;
  // Integrates exactly up to t_stop without stepping past it (for a right-hand side that
  // is not smooth at t_stop, e.g. a coupling-step boundary). Follow it with restart() when
  // the right-hand side changes there.
  virtual const Eigen::VectorXd& advance_to_boundary(double t_stop) = 0;
  // Restarts at the current (time(), state()), optionally with a changed state: the
  // multistep history is discarded so nothing from before the boundary is extrapolated.
  virtual void restart() = 0;
  virtual void restart(const Eigen::VectorXd& y) = 0;
  virtual double time() const = 0;
  virtual const Eigen::VectorXd& state() const = 0;
  // CVODE counters since the last (re)start by the caller (the restarts at switches of
  // OdeOptions::switches are counted through).
  virtual long steps() const = 0;
  virtual long rhs_evaluations() const = 0;
};

// Throws std::runtime_error "<function> failed: <flag name> (<flag>)[: detail]" when flag
// is negative; the one place where every CVODE/SUNDIALS return code is checked.
void check_cvode(int flag, const char* function, const std::string& detail = {});

class CvodeIntegrator final : public OdeIntegrator {
 public:
  // jacobian: empty = CVODE's difference quotients (one right-hand side per column).
  CvodeIntegrator(OdeRhs rhs, double t0, const Eigen::VectorXd& y0, OdeOptions options = {},
                  OdeJacobian jacobian = {});
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t0, const Eigen::VectorXd& y0) override;
  const Eigen::VectorXd& advance_to(double t_out) override;
  const Eigen::VectorXd& advance_to_boundary(double t_stop) override;
  void restart() override;
  void restart(const Eigen::VectorXd& y) override;
  double time() const override { return t_; }
  const Eigen::VectorXd& state() const override { return y_; }
  long steps() const override;
  long rhs_evaluations() const override;
  // Jacobian evaluations (either kind) and the right-hand sides CVODE spent on its own
  // difference-quotient ones, since the last (re)start.
  long jacobian_evaluations() const;
  long jacobian_rhs_evaluations() const;
  // Why the steps are the size they are: CVODE's counters of failed error tests and of
  // nonlinear convergence failures since the last (re)start.
  struct Diagnostics {
    long error_test_failures = 0;
    long convergence_failures = 0;
  };
  Diagnostics diagnostics() const;
  // Restarts at switches (OdeOptions::switches) since the last (re)start by the caller.
  long switch_restarts() const;

 private:
  struct Impl;
  const Eigen::VectorXd& advance(double t_out, bool stop_there);
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  Eigen::VectorXd y_;
};

}  // namespace seaflood::coupling
