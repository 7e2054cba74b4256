// CHOLMOD and preconditioned-CG pressure solvers (see pressure_solver.hpp).
#include "ns/pressure_solver.hpp"

#include "ns/aggregation_multigrid.hpp"

#include <cholmod.h>

#include <Eigen/IterativeLinearSolvers>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace seaflood::ns {

namespace {

// Supernodal Cholesky through CHOLMOD: cholmod_analyze on the first solve and whenever the
// pattern changes, cholmod_factorize (numerical factorisation only) on every solve, since
// the coefficients (1/rho_f) change with alpha each step.
class CholmodPressureSolver final : public PressureSolver {
 public:
  CholmodPressureSolver() {
    cholmod_start(&common_);
    // Simplicial LDL^T: on the 5- and 7-point pressure stencils it beats the supernodal
    // factorisation when BLAS is the reference one (Debian default) and avoids its OpenMP.
    common_.supernodal = CHOLMOD_SIMPLICIAL;
    // The analysis runs once per grid: let it try every ordering it has (AMD, METIS,
    // nested dissection, ...) and keep the one with the least fill.
    common_.nmethods = CHOLMOD_MAXMETHODS;
  }
  ~CholmodPressureSolver() override {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodPressureSolver(const CholmodPressureSolver&) = delete;
  CholmodPressureSolver& operator=(const CholmodPressureSolver&) = delete;

  void solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs,
             Eigen::VectorXd& solution) override {
    if (!matrix.isCompressed()) throw std::runtime_error("CHOLMOD: matrix must be compressed");
    cholmod_sparse view = sparse_view(matrix);
    if (factor_ == nullptr || !same_pattern(matrix)) {
      if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
      factor_ = cholmod_analyze(&view, &common_);
      if (factor_ == nullptr) throw std::runtime_error("CHOLMOD: symbolic analysis failed");
      outer_.assign(matrix.outerIndexPtr(), matrix.outerIndexPtr() + matrix.cols() + 1);
      inner_.assign(matrix.innerIndexPtr(), matrix.innerIndexPtr() + matrix.nonZeros());
      ++analyses_;
    }
    if (!cholmod_factorize(&view, factor_, &common_) || common_.status != CHOLMOD_OK) {
      throw std::runtime_error("CHOLMOD: numerical factorisation failed (status " +
                               std::to_string(common_.status) +
                               "); the pressure matrix is not positive definite");
    }
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(rhs.size());
    b.ncol = 1;
    b.nzmax = b.nrow;
    b.d = b.nrow;
    b.x = const_cast<double*>(rhs.data());
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
    if (x == nullptr) throw std::runtime_error("CHOLMOD: solve failed");
    solution = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x->x), rhs.size());
    cholmod_free_dense(&x, &common_);
  }

  std::string name() const override { return "cholmod"; }
  long statistic() const override { return analyses_; }

 private:
  // A CHOLMOD view of Eigen's compressed column storage; stype = 1: only the upper
  // triangle is read.
  static cholmod_sparse sparse_view(const Eigen::SparseMatrix<double>& matrix) {
    cholmod_sparse view{};
    view.nrow = static_cast<size_t>(matrix.rows());
    view.ncol = static_cast<size_t>(matrix.cols());
    view.nzmax = static_cast<size_t>(matrix.nonZeros());
    view.p = const_cast<int*>(matrix.outerIndexPtr());
    view.i = const_cast<int*>(matrix.innerIndexPtr());
    view.x = const_cast<double*>(matrix.valuePtr());
    view.stype = 1;
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;
    return view;
  }

  bool same_pattern(const Eigen::SparseMatrix<double>& matrix) const {
    if (outer_.size() != static_cast<size_t>(matrix.cols() + 1) ||
        inner_.size() != static_cast<size_t>(matrix.nonZeros()))
      return false;
    return std::equal(outer_.begin(), outer_.end(), matrix.outerIndexPtr()) &&
           std::equal(inner_.begin(), inner_.end(), matrix.innerIndexPtr());
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  std::vector<int> outer_, inner_;
  long analyses_ = 0;
};

class ConjugateGradientPressureSolver final : public PressureSolver {
 public:
  explicit ConjugateGradientPressureSolver(double tolerance) { solver_.setTolerance(tolerance); }

  void solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs,
             Eigen::VectorXd& solution) override {
    solver_.compute(matrix);
    if (solver_.info() != Eigen::Success) {
      throw std::runtime_error("conjugate gradient: incomplete Cholesky preconditioner failed");
    }
    if (solution.size() != rhs.size()) solution.setZero(rhs.size());
    solution = solver_.solveWithGuess(rhs, solution);
    iterations_ = static_cast<long>(solver_.iterations());
    if (solver_.info() != Eigen::Success) {
      throw std::runtime_error("conjugate gradient: no convergence in " +
                               std::to_string(iterations_) + " iterations (relative residual " +
                               std::to_string(solver_.error()) + ")");
    }
  }

  std::string name() const override { return "conjugate_gradient"; }
  long statistic() const override { return iterations_; }

 private:
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      solver_;
  long iterations_ = 0;
};

// Conjugate gradient (Hestenes-Stiefel, the preconditioned form of Saad 2003, Alg. 9.1)
// with one aggregation-multigrid V-cycle as the preconditioner. The hierarchy is rebuilt
// for every solve, because the coefficients 1/rho_f change with alpha each step; its cost
// is that of a few iterations. The iteration count of a V-cycle-preconditioned CG grows
// only slowly with the grid, where an incomplete Cholesky's grows like the grid's
// condition number's square root (about N^(1/3) in 3-D).
class MultigridConjugateGradientPressureSolver final : public PressureSolver {
 public:
  explicit MultigridConjugateGradientPressureSolver(double tolerance) : tolerance_(tolerance) {}

  void solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs,
             Eigen::VectorXd& solution) override {
    const Eigen::Index n = rhs.size();
    if (solution.size() != n) solution.setZero(n);
    const double rhs_norm = rhs.norm();
    iterations_ = 0;
    if (rhs_norm == 0.0) {
      solution.setZero();
      return;
    }
    preconditioner_.setup(matrix);
    residual_.noalias() = rhs - matrix * solution;
    const double target = tolerance_ * rhs_norm;
    double residual_norm = residual_.norm();
    if (residual_norm <= target) return;
    preconditioner_.apply(residual_, preconditioned_);
    direction_ = preconditioned_;
    double rz = residual_.dot(preconditioned_);
    // Far beyond what a convergent V-cycle needs (tens of iterations).
    const long max_iterations = std::max<long>(200, static_cast<long>(std::sqrt(n)));
    while (iterations_ < max_iterations) {
      ++iterations_;
      product_.noalias() = matrix * direction_;
      const double curvature = direction_.dot(product_);
      if (!(curvature > 0.0)) {
        throw std::runtime_error(
            "multigrid conjugate gradient: p^T A p <= 0; the pressure matrix is not positive "
            "definite");
      }
      const double step = rz / curvature;
      solution.noalias() += step * direction_;
      residual_.noalias() -= step * product_;
      residual_norm = residual_.norm();
      if (residual_norm <= target) return;
      preconditioner_.apply(residual_, preconditioned_);
      const double rz_next = residual_.dot(preconditioned_);
      direction_ = preconditioned_ + (rz_next / rz) * direction_;
      rz = rz_next;
    }
    throw std::runtime_error("multigrid conjugate gradient: no convergence in " +
                             std::to_string(iterations_) + " iterations (relative residual " +
                             std::to_string(residual_norm / rhs_norm) + ")");
  }

  std::string name() const override { return "cg_mg"; }
  long statistic() const override { return iterations_; }

 private:
  double tolerance_;
  AggregationMultigrid preconditioner_;
  Eigen::VectorXd residual_, preconditioned_, direction_, product_;
  long iterations_ = 0;
};

}  // namespace

std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverKind kind,
                                                     double relative_tolerance) {
  switch (kind) {
    case PressureSolverKind::kCholmod:
      return std::make_unique<CholmodPressureSolver>();
    case PressureSolverKind::kConjugateGradient:
      return std::make_unique<ConjugateGradientPressureSolver>(relative_tolerance);
    case PressureSolverKind::kMultigridConjugateGradient:
      return std::make_unique<MultigridConjugateGradientPressureSolver>(relative_tolerance);
  }
  throw std::invalid_argument("make_pressure_solver: unknown kind");
}

std::string pressure_solver_name(PressureSolverKind kind) {
  switch (kind) {
    case PressureSolverKind::kCholmod:
      return "cholmod";
    case PressureSolverKind::kConjugateGradient:
      return "cg";
    case PressureSolverKind::kMultigridConjugateGradient:
      return "cg_mg";
  }
  return "?";
}

}  // namespace seaflood::ns
