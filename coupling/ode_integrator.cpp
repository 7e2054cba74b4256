// CVODE adapter of the integrator interface (see ode_integrator.hpp).
#include "coupling/ode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace seaflood::coupling {

void check_cvode(int flag, const char* function, const std::string& detail) {
  if (flag >= 0) return;
  // Linear-solver interface functions have their own flag table.
  const bool linear = std::strcmp(function, "CVodeSetLinearSolver") == 0;
  const bool cvode = std::strncmp(function, "CVode", 5) == 0;
  std::string name = "SUNDIALS_ERROR";
  if (cvode) {
    char* s = linear ? CVodeGetLinReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
    if (s != nullptr) {
      name = s;
      std::free(s);  // allocated by SUNDIALS with malloc
    }
  }
  std::ostringstream msg;
  msg << function << " failed: " << name << " (" << flag << ")";
  if (!detail.empty()) msg << ": " << detail;
  throw std::runtime_error(msg.str());
}

namespace {

// RAII owners of the SUNDIALS objects; destroyed in reverse order of declaration in Impl.
struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;

// A created object that came back null is reported through the same check.
template <class P>
void check_created(const P& p, const char* function) {
  check_cvode(p ? 0 : CV_MEM_FAIL, function, "could not create the object");
}

Eigen::Map<Eigen::VectorXd> map(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

bool nonsingular(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const auto d = lu.matrixLU().diagonal();
  return d.allFinite() && (d.array() != 0.0).all();
}

// Direct solver of the Newton matrix M = I - gamma J (CVODE forms it in the dense matrix)
// by block elimination: r = the decoupled blocks (M_rr block diagonal), q = the others;
//   W = M_rr^-1 M_rq,  S = M_qq - M_qr W,  x_q = S^-1 (b_q - M_qr M_rr^-1 b_r),
//   x_r = M_rr^-1 b_r - W x_q.
// Falls back to a dense LU (Eigen's, partial pivoting as SUNDIALS' dense GETRF) when an
// entry between two blocks is not zero.
class BlockSolver {
 public:
  BlockSolver(Eigen::Index n, std::vector<std::pair<Eigen::Index, Eigen::Index>> blocks)
      : n_(n), blocks_(std::move(blocks)) {
    std::vector<bool> in_r(static_cast<std::size_t>(n), false);
    Eigen::Index last = 0;
    for (const auto& [first, size] : blocks_) {
      if (first < last || size <= 0 || first + size > n) {
        throw std::invalid_argument(
            "CvodeIntegrator: decoupled_blocks must be sorted, "
            "non-overlapping and inside the state");
      }
      for (Eigen::Index i = first; i < first + size; ++i) {
        in_r[static_cast<std::size_t>(i)] = true;
        r_.push_back(i);
      }
      last = first + size;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!in_r[static_cast<std::size_t>(i)]) q_.push_back(i);
    }
    block_lu_.resize(blocks_.size());
  }

  // Returns 0, or SUNLS_LUFACT_FAIL (recoverable) for a singular matrix.
  int setup(const Eigen::Map<Eigen::MatrixXd>& m) {
    dense_ = !structured(m);
    if (dense_) {
      dense_lu_.compute(m);
      return nonsingular(dense_lu_) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
    }
    const auto nq = static_cast<Eigen::Index>(q_.size());
    const auto nr = static_cast<Eigen::Index>(r_.size());
    mqr_.resize(nq, nr);
    w_.resize(nr, nq);
    Eigen::MatrixXd s(nq, nq);
    for (Eigen::Index i = 0; i < nq; ++i) {
      for (Eigen::Index k = 0; k < nq; ++k) s(i, k) = m(q_[i], q_[k]);
      for (Eigen::Index k = 0; k < nr; ++k) mqr_(i, k) = m(q_[i], r_[k]);
    }
    Eigen::Index offset = 0;  // position of the block in r_
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const auto [first, size] = blocks_[b];
      block_lu_[b].compute(m.block(first, first, size, size));
      if (!nonsingular(block_lu_[b])) return SUNLS_LUFACT_FAIL;
      Eigen::MatrixXd mrq(size, nq);
      for (Eigen::Index i = 0; i < size; ++i) {
        for (Eigen::Index k = 0; k < nq; ++k) mrq(i, k) = m(first + i, q_[k]);
      }
      w_.middleRows(offset, size) = block_lu_[b].solve(mrq);
      offset += size;
    }
    s.noalias() -= mqr_ * w_;
    schur_lu_.compute(s);
    return nonsingular(schur_lu_) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  }

  void solve(Eigen::Ref<const Eigen::VectorXd> b, Eigen::Ref<Eigen::VectorXd> x) const {
    if (dense_) {
      x = dense_lu_.solve(b);
      return;
    }
    const auto nq = static_cast<Eigen::Index>(q_.size());
    const auto nr = static_cast<Eigen::Index>(r_.size());
    Eigen::VectorXd yr(nr), bq(nq);
    Eigen::Index offset = 0;
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      const auto [first, size] = blocks_[k];
      yr.segment(offset, size) = block_lu_[k].solve(b.segment(first, size));
      offset += size;
    }
    for (Eigen::Index i = 0; i < nq; ++i) bq(i) = b(q_[i]);
    bq.noalias() -= mqr_ * yr;
    const Eigen::VectorXd xq = schur_lu_.solve(bq);
    yr.noalias() -= w_ * xq;
    for (Eigen::Index i = 0; i < nq; ++i) x(q_[i]) = xq(i);
    for (Eigen::Index i = 0; i < nr; ++i) x(r_[i]) = yr(i);
  }

 private:
  // Whether every entry of m between two different blocks is zero.
  bool structured(const Eigen::Map<Eigen::MatrixXd>& m) const {
    for (const auto& [fc, sc] : blocks_) {
      for (const auto& [fr, sr] : blocks_) {
        if (fr == fc) continue;
        if (!m.block(fr, fc, sr, sc).isZero(0.0)) return false;
      }
    }
    return true;
  }

  Eigen::Index n_;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> blocks_;
  std::vector<Eigen::Index> q_, r_;
  bool dense_ = true;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu_;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> block_lu_;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu_;
  Eigen::MatrixXd mqr_, w_;
};

// The SUNLinearSolver wrapper of a BlockSolver (a matrix-based direct solver for CVODE's
// linear-solver interface; SUNDIALS 6.4 sundials_linearsolver.h). The content is owned by
// CvodeIntegrator::Impl.
SUNLinearSolver_Type block_gettype(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID block_getid(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int block_setup(SUNLinearSolver ls, SUNMatrix a) {
  try {
    const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a));
    const Eigen::Map<Eigen::MatrixXd> m(SUNDenseMatrix_Data(a), n, n);
    return static_cast<BlockSolver*>(ls->content)->setup(m);
  } catch (...) {
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
}
int block_solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  try {
    static_cast<const BlockSolver*>(ls->content)->solve(map(b), map(x));
    return SUNLS_SUCCESS;
  } catch (...) {
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
}
int block_free(SUNLinearSolver ls) {
  ls->content = nullptr;  // owned elsewhere
  SUNLinSolFreeEmpty(ls);
  return SUNLS_SUCCESS;
}

}  // namespace

struct CvodeIntegrator::Impl {
  OdeRhs rhs;
  OdeJacobian jacobian;
  OdeOptions options;
  std::exception_ptr pending;  // thrown by rhs inside CVODE, rethrown after it returns
  std::string last_error;      // CVODE's own message for the last failure
  std::string rhs_problem;     // e.g. a non-finite derivative
  bool stop_time_set = false;
  // CVODE's counters up to the last restart at a switch (CVodeReInit zeroes them), and the
  // number of those restarts, since the caller's last (re)start.
  struct Counters {
    long steps = 0, rhs = 0, jacobians = 0, jacobian_rhs = 0, error_tests = 0, convergence = 0;
  };
  Counters carried;
  long switch_restarts = 0;
  // Declaration order = construction order; destruction runs backwards.
  ContextPtr ctx;
  VectorPtr y;
  VectorPtr abstol;
  VectorPtr weights;  // error weights, filled for the Jacobian's increments
  MatrixPtr matrix;
  std::unique_ptr<BlockSolver> block_solver;  // the content of linsol when blocks are given
  LinSolPtr linsol;
  CvodePtr mem;

  static int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      auto out = map(ydot);
      self->rhs(t, map(y), out);
      if (!out.allFinite()) {
        std::ostringstream s;
        s << "the right-hand side is not finite at t = " << t;
        self->rhs_problem = s.str();
        // Unrecoverable (CV_RHSFUNC_FAIL): as a recoverable error CVODE shrinks the step
        // until t + h rounds to t and ends in CV_TOO_MUCH_WORK, which hides the cause.
        return -1;
      }
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;  // unrecoverable
    }
  }

  static int switch_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      Eigen::Map<Eigen::VectorXd> out(g, static_cast<Eigen::Index>(self->options.switch_count));
      self->options.switches(t, map(y), out);
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }

  Counters current() const {
    void* m = mem.get();
    Counters c;
    check_cvode(CVodeGetNumSteps(m, &c.steps), "CVodeGetNumSteps");
    check_cvode(CVodeGetNumRhsEvals(m, &c.rhs), "CVodeGetNumRhsEvals");
    check_cvode(CVodeGetNumJacEvals(m, &c.jacobians), "CVodeGetNumJacEvals");
    check_cvode(CVodeGetNumLinRhsEvals(m, &c.jacobian_rhs), "CVodeGetNumLinRhsEvals");
    check_cvode(CVodeGetNumErrTestFails(m, &c.error_tests), "CVodeGetNumErrTestFails");
    check_cvode(CVodeGetNumNonlinSolvConvFails(m, &c.convergence),
                "CVodeGetNumNonlinSolvConvFails");
    return c;
  }
  Counters total() const {
    Counters c = current();
    c.steps += carried.steps;
    c.rhs += carried.rhs;
    c.jacobians += carried.jacobians;
    c.jacobian_rhs += carried.jacobian_rhs;
    c.error_tests += carried.error_tests;
    c.convergence += carried.convergence;
    return c;
  }

  // The user's Jacobian on CVODE's dense matrix (column-major, leading dimension n).
  static int jacobian_callback(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user,
                               N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
      // The increments of cvLsDenseDQJac (SUNDIALS 6.4.1, cvode_ls.c): srur = sqrt(uround),
      // minInc = MIN_INC_MULT |h| uround N ||fy||_wrms (MIN_INC_MULT = 1000; 1 if fy = 0).
      check_cvode(CVodeGetErrWeights(self->mem.get(), self->weights.get()), "CVodeGetErrWeights");
      sunrealtype h = 0.0;
      check_cvode(CVodeGetCurrentStep(self->mem.get(), &h), "CVodeGetCurrentStep");
      const auto w = map(self->weights.get());
      const auto f = map(fy);
      const auto yv = map(y);
      const double uround = std::numeric_limits<double>::epsilon();
      const double srur = std::sqrt(uround);
      const double fnorm = std::sqrt((f.array() * w.array()).square().mean());
      const double min_inc =
          fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * static_cast<double>(n) * fnorm : 1.0;
      Eigen::VectorXd inc(n);
      for (Eigen::Index j = 0; j < n; ++j) {
        inc(j) = std::max(srur * std::abs(yv(j)), min_inc / w(j));
      }
      Eigen::Map<Eigen::MatrixXd> out(SUNDenseMatrix_Data(jac), n, n);
      out.setZero();
      self->jacobian(t, yv, f, inc, out);
      if (!out.allFinite()) {
        std::ostringstream s;
        s << "the Jacobian is not finite at t = " << t;
        self->rhs_problem = s.str();
        return -1;
      }
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;  // unrecoverable
    }
  }

  static void error_handler(int, const char*, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_error = std::string(function) + ": " + msg;
  }

  void create(double t0, const Eigen::VectorXd& y0) {
    const auto n = static_cast<sunindextype>(y0.size());
    SUNContext raw_ctx = nullptr;
    check_cvode(SUNContext_Create(nullptr, &raw_ctx), "SUNContext_Create");
    ctx.reset(raw_ctx);
    y.reset(N_VNew_Serial(n, ctx.get()));
    check_created(y, "N_VNew_Serial");
    map(y.get()) = y0;
    mem.reset(CVodeCreate(options.method == OdeMethod::Bdf ? CV_BDF : CV_ADAMS, ctx.get()));
    check_created(mem, "CVodeCreate");
    check_cvode(CVodeSetErrHandlerFn(mem.get(), &Impl::error_handler, this),
                "CVodeSetErrHandlerFn");
    check_cvode(CVodeInit(mem.get(), &Impl::rhs_callback, t0, y.get()), "CVodeInit");
    check_cvode(CVodeSetUserData(mem.get(), this), "CVodeSetUserData");
    if (options.abs_tol_vector.size() > 0) {
      if (options.abs_tol_vector.size() != y0.size()) {
        throw std::invalid_argument("CvodeIntegrator: abs_tol_vector has the wrong size");
      }
      abstol.reset(N_VNew_Serial(n, ctx.get()));
      check_created(abstol, "N_VNew_Serial");
      map(abstol.get()) = options.abs_tol_vector;
      check_cvode(CVodeSVtolerances(mem.get(), options.rel_tol, abstol.get()), "CVodeSVtolerances");
    } else {
      check_cvode(CVodeSStolerances(mem.get(), options.rel_tol, options.abs_tol),
                  "CVodeSStolerances");
    }
    // Newton iteration with a dense direct solver for both methods (for Adams it keeps
    // mildly stiff radiation states from forcing tiny steps).
    matrix.reset(SUNDenseMatrix(n, n, ctx.get()));
    check_created(matrix, "SUNDenseMatrix");
    if (options.decoupled_blocks.empty()) {
      linsol.reset(SUNLinSol_Dense(y.get(), matrix.get(), ctx.get()));
      check_created(linsol, "SUNLinSol_Dense");
    } else {
      block_solver = std::make_unique<BlockSolver>(n, options.decoupled_blocks);
      linsol.reset(SUNLinSolNewEmpty(ctx.get()));
      check_created(linsol, "SUNLinSolNewEmpty");
      linsol->content = block_solver.get();
      linsol->ops->gettype = &block_gettype;
      linsol->ops->getid = &block_getid;
      linsol->ops->setup = &block_setup;
      linsol->ops->solve = &block_solve;
      linsol->ops->free = &block_free;
    }
    check_cvode(CVodeSetLinearSolver(mem.get(), linsol.get(), matrix.get()),
                "CVodeSetLinearSolver");
    if (jacobian) {
      weights.reset(N_VNew_Serial(n, ctx.get()));
      check_created(weights, "N_VNew_Serial");
      check_cvode(CVodeSetJacFn(mem.get(), &Impl::jacobian_callback), "CVodeSetJacFn");
    }
    if (options.switch_count > 0) {
      if (!options.switches)
        throw std::invalid_argument("CvodeIntegrator: switch_count without switches");
      check_cvode(
          CVodeRootInit(mem.get(), static_cast<int>(options.switch_count), &Impl::switch_callback),
          "CVodeRootInit");
      // A switch that starts at zero (a compartment exactly full at t0) is not a crossing.
      check_cvode(CVodeSetNoInactiveRootWarn(mem.get()), "CVodeSetNoInactiveRootWarn");
    }
    check_cvode(CVodeSetMaxNumSteps(mem.get(), options.max_steps), "CVodeSetMaxNumSteps");
    if (options.max_step > 0.0) {
      check_cvode(CVodeSetMaxStep(mem.get(), options.max_step), "CVodeSetMaxStep");
    }
    if (options.initial_step > 0.0) {
      check_cvode(CVodeSetInitStep(mem.get(), options.initial_step), "CVodeSetInitStep");
    }
  }

  std::string detail(double t) const {
    std::ostringstream s;
    s << "at t = " << t;
    if (!rhs_problem.empty()) s << "; " << rhs_problem;
    if (!last_error.empty()) s << "; " << last_error;
    return s.str();
  }
};

CvodeIntegrator::CvodeIntegrator(OdeRhs rhs, double t0, const Eigen::VectorXd& y0,
                                 OdeOptions options, OdeJacobian jacobian)
    : impl_(std::make_unique<Impl>()), t_(t0), y_(y0) {
  if (y0.size() == 0) throw std::invalid_argument("CvodeIntegrator: empty state");
  if (!rhs) throw std::invalid_argument("CvodeIntegrator: no right-hand side");
  impl_->rhs = std::move(rhs);
  impl_->jacobian = std::move(jacobian);
  impl_->options = std::move(options);
  impl_->create(t0, y0);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const Eigen::VectorXd& y0) {
  if (y0.size() != y_.size()) throw std::invalid_argument("CvodeIntegrator: state size changed");
  t_ = t0;
  y_ = y0;
  restart();
}

void CvodeIntegrator::restart() {
  impl_->carried = {};
  impl_->switch_restarts = 0;
  map(impl_->y.get()) = y_;
  impl_->last_error.clear();
  impl_->rhs_problem.clear();
  check_cvode(CVodeReInit(impl_->mem.get(), t_, impl_->y.get()), "CVodeReInit", impl_->detail(t_));
}

void CvodeIntegrator::restart(const Eigen::VectorXd& y) {
  if (y.size() != y_.size()) throw std::invalid_argument("CvodeIntegrator: state size changed");
  y_ = y;
  restart();
}

const Eigen::VectorXd& CvodeIntegrator::advance_to(double t_out) { return advance(t_out, false); }

const Eigen::VectorXd& CvodeIntegrator::advance_to_boundary(double t_stop) {
  return advance(t_stop, true);
}

const Eigen::VectorXd& CvodeIntegrator::advance(double t_out, bool stop_there) {
  if (!(t_out >= t_)) {
    std::ostringstream s;
    s << "CvodeIntegrator: output time " << t_out << " is before the current time " << t_;
    throw std::invalid_argument(s.str());
  }
  if (t_out == t_) return y_;
  void* mem = impl_->mem.get();
  if (stop_there) {
    sunrealtype t_internal = 0.0;
    check_cvode(CVodeGetCurrentTime(mem, &t_internal), "CVodeGetCurrentTime");
    // If earlier interpolated outputs already stepped past t_stop, the step over it was
    // taken with the right-hand side valid before t_stop: interpolating is then exact to
    // the method's order. Otherwise stop there (see below for clearing it).
    if (t_internal < t_out) {
      check_cvode(CVodeSetStopTime(mem, t_out), "CVodeSetStopTime", impl_->detail(t_));
      impl_->stop_time_set = true;
    }
  } else if (impl_->stop_time_set) {
    // CVODE 6.4 keeps a reached stop time active (CVodeClearStopTime came in 6.5), and
    // it would also survive a CVodeReInit: move it out of reach.
    check_cvode(CVodeSetStopTime(mem, 1e300), "CVodeSetStopTime", impl_->detail(t_));
    impl_->stop_time_set = false;
  }
  sunrealtype t_ret = t_;
  for (;;) {
    impl_->last_error.clear();
    impl_->rhs_problem.clear();
    const int flag = CVode(mem, t_out, impl_->y.get(), &t_ret, CV_NORMAL);
    if (impl_->pending) {
      auto e = impl_->pending;
      impl_->pending = nullptr;
      std::rethrow_exception(e);
    }
    check_cvode(flag, "CVode", impl_->detail(t_ret));
    if (flag != CV_ROOT_RETURN) break;
    // A switch at t_ret: the caller changes its modes, and the integrator restarts there
    // (also when no mode changed: CVODE refuses, with CV_ILL_INPUT, to go on from a root
    // near which the function stays within its tolerance of zero). The stop time, if any,
    // stays set.
    std::vector<int> found(impl_->options.switch_count, 0);
    check_cvode(CVodeGetRootInfo(mem, found.data()), "CVodeGetRootInfo");
    const Eigen::VectorXd y_switch = map(impl_->y.get());
    if (impl_->options.on_switch) impl_->options.on_switch(t_ret, y_switch, found);
    impl_->carried = impl_->total();
    ++impl_->switch_restarts;
    check_cvode(CVodeReInit(mem, t_ret, impl_->y.get()), "CVodeReInit", impl_->detail(t_ret));
    if (t_ret >= t_out) break;
  }
  // CV_NORMAL returns at t_out exactly (interpolated) and CV_TSTOP_RETURN at tstop.
  t_ = t_out;
  y_ = map(impl_->y.get());
  return y_;
}

long CvodeIntegrator::steps() const { return impl_->total().steps; }

long CvodeIntegrator::rhs_evaluations() const { return impl_->total().rhs; }

long CvodeIntegrator::jacobian_evaluations() const { return impl_->total().jacobians; }

long CvodeIntegrator::jacobian_rhs_evaluations() const { return impl_->total().jacobian_rhs; }

CvodeIntegrator::Diagnostics CvodeIntegrator::diagnostics() const {
  const Impl::Counters c = impl_->total();
  Diagnostics d;
  d.error_test_failures = c.error_tests;
  d.convergence_failures = c.convergence;
  return d;
}

long CvodeIntegrator::switch_restarts() const { return impl_->switch_restarts; }

}  // namespace seaflood::coupling
