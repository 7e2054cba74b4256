// Linear solvers for the pressure equation of the projection, behind one interface: a
// SuiteSparse CHOLMOD direct solve that keeps its symbolic analysis while the matrix
// pattern (grid and solid mask) is unchanged, and two preconditioned conjugate gradients
// for grids too large to factorise: Eigen's, with its incomplete Cholesky, and one with an
// aggregation-multigrid V-cycle (aggregation_multigrid.hpp), the one for large 3-D grids.
#pragma once

#include <Eigen/Sparse>

#include <memory>
#include <string>

namespace seaflood::ns {

// kConjugateGradient: Eigen's ConjugateGradient with Eigen::IncompleteCholesky (case-file
// name "cg"); kMultigridConjugateGradient: CG preconditioned by one aggregation-multigrid
// V-cycle ("cg_mg"). Both start from the solution vector passed in, which the projection
// fills with the previous step's pressure (a warm start).
enum class PressureSolverKind { kCholmod, kConjugateGradient, kMultigridConjugateGradient };

// The case-file name of a kind ("cholmod", "cg", "cg_mg").
std::string pressure_solver_name(PressureSolverKind kind);

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // Solves matrix * solution = rhs for a symmetric positive definite matrix (both triangles
  // stored, compressed). `solution` holds the initial guess on entry (iterative solvers use
  // it). Throws std::runtime_error when the matrix is not positive definite or the
  // iteration does not converge.
  virtual void solve(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& rhs,
                     Eigen::VectorXd& solution) = 0;
  virtual std::string name() const = 0;
  // Number of symbolic analyses done so far (the direct solver), or of iterations in the
  // last solve (the iterative one): for tests and diagnostics.
  virtual long statistic() const = 0;
};

// relative_tolerance applies to the iterative solvers only: the relative residual
// |b - A x| / |b| at which they stop.
std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverKind kind,
                                                     double relative_tolerance = 1e-10);

}  // namespace seaflood::ns
