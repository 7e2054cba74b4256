// Aggregation multigrid V-cycle: the preconditioner of the conjugate-gradient pressure solve
// on large 3-D grids, for the variable-coefficient Poisson matrix -div((1/rho_f) grad).
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cstddef>
#include <deque>
#include <vector>

namespace seaflood::ns {

// Plain (Vanek, Mandel and Brezina 1996) aggregation of strongly coupled unknowns,
// piecewise-constant or smoothed prolongation P, Galerkin coarse operators A_c = P^T A P,
// symmetric Gauss-Seidel smoothing (forward before, backward after the coarse correction)
// and a sparse Cholesky solve on the coarsest level. One V-cycle from a zero guess is a
// symmetric positive definite operator, as the conjugate gradient requires of a
// preconditioner. The aggregation only looks at the matrix, so solid cells, open faces and
// density jumps need no geometry: a 1000:1 density ratio makes the air-side couplings
// 1000 times the water-side ones, and the Galerkin products carry that to every level.
struct MultigridOptions {
  // j is a strong neighbour of i when -a_ij >= threshold * max_k(-a_ik), k != i.
  double strength_threshold = 0.08;
  // Smoothed aggregation (P = (I - omega D^-1 A) P_0) converges in fewer cycles, at
  // denser coarse operators; the plain piecewise-constant P_0 is the default.
  bool smoothed_prolongation = false;
  int coarsest_size = 2000;  // unknowns at which the hierarchy stops (direct solve below)
  int max_levels = 25;
  int pre_sweeps = 1;   // forward Gauss-Seidel sweeps before the coarse correction
  int post_sweeps = 1;  // backward sweeps after it (same count keeps the cycle symmetric)
};

class AggregationMultigrid {
 public:
  explicit AggregationMultigrid(MultigridOptions options = {});

  // Builds the hierarchy for `matrix`: symmetric positive definite, both triangles stored,
  // compressed. It keeps a pointer to the matrix, which must outlive the apply() calls.
  // Throws std::runtime_error when the coarsest factorisation fails (not positive definite).
  void setup(const Eigen::SparseMatrix<double>& matrix);
  // z = M^-1 r: one V-cycle applied to r from a zero initial guess.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);

  int level_count() const { return static_cast<int>(levels_.size()) + 1; }
  // Unknowns per level, finest first (the last is the directly solved one).
  std::vector<long> level_sizes() const;
  // Stored non-zeros of all levels' operators over the fine matrix's (operator complexity).
  double operator_complexity() const;
  // Bytes held by the hierarchy (operators, transfers, work vectors, coarsest factor,
  // the latter estimated from its non-zeros).
  std::size_t memory_bytes() const;

 private:
  struct Level {
    // This level's operator: the caller's matrix or one of operators_.
    const Eigen::SparseMatrix<double>* matrix = nullptr;
    Eigen::VectorXd inverse_diagonal;
    std::vector<int> aggregate;                // fine unknown -> coarse unknown
    Eigen::SparseMatrix<double> prolongation;  // smoothed P only
    Eigen::SparseMatrix<double> restriction;   // P^T, smoothed only
    Eigen::VectorXd x, b, r;                   // work vectors of the cycle
  };

  void cycle(std::size_t level);

  MultigridOptions options_;
  const Eigen::SparseMatrix<double>* fine_ = nullptr;
  std::vector<Level> levels_;  // every level that smooths and restricts, finest first
  // The Galerkin operators of levels 1, 2, ...; a deque, so that growing it leaves the
  // levels' pointers valid.
  std::deque<Eigen::SparseMatrix<double>> operators_;
  const Eigen::SparseMatrix<double>* coarsest_ = nullptr;  // the directly solved level
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_solver_;
  Eigen::VectorXd coarse_x_, coarse_b_;
};

}  // namespace seaflood::ns
