// Aggregation multigrid V-cycle (see aggregation_multigrid.hpp).
#include "ns/aggregation_multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seaflood::ns {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

Eigen::VectorXd inverse_diagonal(const SparseMatrix& a) {
  Eigen::VectorXd d = a.diagonal();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!(d[i] > 0.0)) {
      throw std::runtime_error("multigrid: non-positive diagonal in row " + std::to_string(i) +
                               "; the pressure matrix is not positive definite");
    }
    d[i] = 1.0 / d[i];
  }
  return d;
}

// Plain aggregation, Vanek, Mandel and Brezina (1996), Sec. 3: j is strongly coupled to i
// when a_ij < 0 and |a_ij| >= threshold sqrt(a_ii a_jj) (a symmetric measure). Pass 1 makes
// an aggregate of every unknown whose strong neighbours are all free, with those
// neighbours; pass 2 joins each left-over unknown to the aggregate of its strongest
// aggregated neighbour; pass 3 groups what remains with its free strong neighbours.
// Returns the number of aggregates; `aggregate` maps unknowns to them.
int plain_aggregation(const SparseMatrix& a, double threshold, std::vector<int>& aggregate) {
  const int n = static_cast<int>(a.rows());
  const Eigen::VectorXd diagonal = a.diagonal();
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  auto strong = [&](int i, int p) {
    const int j = inner[p];
    return j != i && value[p] < 0.0 &&
           value[p] * value[p] >= threshold * threshold * diagonal[i] * diagonal[j];
  };
  aggregate.assign(static_cast<std::size_t>(n), -1);
  int count = 0;
  // Pass 1 (the matrix is symmetric: column i holds row i's couplings).
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    bool free = true;
    for (int p = outer[i]; p < outer[i + 1] && free; ++p)
      if (strong(i, p) && aggregate[inner[p]] >= 0) free = false;
    if (!free) continue;
    aggregate[i] = count;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (strong(i, p)) aggregate[inner[p]] = count;
    ++count;
  }
  // Pass 2: join the strongest neighbour's aggregate of pass 1.
  std::vector<int> first_pass = aggregate;
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    double best = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      if (strong(i, p) && first_pass[inner[p]] >= 0 && -value[p] > best) {
        best = -value[p];
        aggregate[i] = first_pass[inner[p]];
      }
    }
  }
  // Pass 3: the rest (no strong neighbour aggregated in pass 1) form new aggregates.
  for (int i = 0; i < n; ++i) {
    if (aggregate[i] >= 0) continue;
    aggregate[i] = count;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (strong(i, p) && aggregate[inner[p]] < 0) aggregate[inner[p]] = count;
    ++count;
  }
  return count;
}

// A_c = P_0^T A P_0 for the piecewise-constant P_0 of `aggregate`: the sum of a_ij over
// i in I, j in J, built column by column with a sparse accumulator (no triplet list, so
// the set-up's transient memory stays at the size of the coarse operator).
SparseMatrix galerkin_piecewise_constant(const SparseMatrix& a, const std::vector<int>& aggregate,
                                         int coarse_count) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> start(static_cast<std::size_t>(coarse_count) + 1, 0), members(n);
  for (int i = 0; i < n; ++i) ++start[aggregate[i] + 1];
  for (int c = 0; c < coarse_count; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) members[fill[aggregate[i]]++] = i;
  }
  SparseMatrix coarse(coarse_count, coarse_count);
  coarse.reserve(a.nonZeros() / std::max(1, n / coarse_count) + coarse_count);
  std::vector<int> marker(static_cast<std::size_t>(coarse_count), -1), touched;
  std::vector<double> sum(static_cast<std::size_t>(coarse_count), 0.0);
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  for (int column = 0; column < coarse_count; ++column) {
    touched.clear();
    for (int m = start[column]; m < start[column + 1]; ++m) {
      const int i = members[m];
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int row = aggregate[inner[p]];
        if (marker[row] != column) {
          marker[row] = column;
          sum[row] = 0.0;
          touched.push_back(row);
        }
        sum[row] += value[p];
      }
    }
    std::sort(touched.begin(), touched.end());
    coarse.startVec(column);
    for (int row : touched) coarse.insertBack(row, column) = sum[row];
  }
  coarse.finalize();
  coarse.makeCompressed();
  return coarse;
}

void gauss_seidel(const SparseMatrix& a, const Eigen::VectorXd& inverse_diagonal,
                  const Eigen::VectorXd& b, Eigen::VectorXd& x, bool forward) {
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  auto relax = [&](int i) {
    double s = b[i];
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (inner[p] != i) s -= value[p] * x[inner[p]];
    x[i] = s * inverse_diagonal[i];
  };
  if (forward) {
    for (int i = 0; i < n; ++i) relax(i);
  } else {
    for (int i = n - 1; i >= 0; --i) relax(i);
  }
}

std::size_t sparse_bytes(const SparseMatrix& a) {
  return static_cast<std::size_t>(a.nonZeros()) * (sizeof(double) + sizeof(int)) +
         static_cast<std::size_t>(a.outerSize() + 1) * sizeof(int);
}

}  // namespace

AggregationMultigrid::AggregationMultigrid(MultigridOptions options) : options_(options) {
  if (!(options_.strength_threshold >= 0.0 && options_.strength_threshold < 1.0))
    throw std::invalid_argument("multigrid: the strength threshold must lie in [0, 1)");
  if (options_.pre_sweeps < 0 || options_.post_sweeps < 0 || options_.coarsest_size < 1 ||
      options_.max_levels < 1)
    throw std::invalid_argument("multigrid: sweeps >= 0, coarsest size and levels >= 1");
}

void AggregationMultigrid::setup(const SparseMatrix& matrix) {
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    throw std::runtime_error("multigrid: the matrix must be square and compressed");
  fine_ = &matrix;
  levels_.clear();
  operators_.clear();
  const SparseMatrix* current = &matrix;
  while (current->rows() > options_.coarsest_size &&
         static_cast<int>(levels_.size()) + 1 < options_.max_levels) {
    std::vector<int> aggregate;
    const int coarse_count = plain_aggregation(*current, options_.strength_threshold, aggregate);
    // Stop when aggregation no longer reduces the problem (e.g. no strong couplings left).
    if (coarse_count > 0.8 * static_cast<double>(current->rows())) break;
    Level& level = levels_.emplace_back();
    level.matrix = current;
    level.inverse_diagonal = inverse_diagonal(*current);
    level.x.setZero(current->rows());
    level.b.setZero(current->rows());
    level.r.setZero(current->rows());
    if (options_.smoothed_prolongation) {
      // P = (I - omega D^-1 A) P_0, omega = 4 / (3 rho(D^-1 A)), rho bounded by
      // Gershgorin's max_i sum_j |a_ij| / a_ii (Vanek et al. 1996, Sec. 4).
      std::vector<Eigen::Triplet<double>> entries;
      entries.reserve(aggregate.size());
      for (std::size_t i = 0; i < aggregate.size(); ++i)
        entries.emplace_back(static_cast<int>(i), aggregate[i], 1.0);
      SparseMatrix p0(current->rows(), coarse_count);
      p0.setFromTriplets(entries.begin(), entries.end());
      double rho = 0.0;
      for (int i = 0; i < current->outerSize(); ++i) {
        double row = 0.0;
        for (SparseMatrix::InnerIterator it(*current, i); it; ++it) row += std::abs(it.value());
        rho = std::max(rho, row * level.inverse_diagonal[i]);
      }
      const double omega = 4.0 / (3.0 * rho);
      const SparseMatrix ap0 = *current * p0;
      level.prolongation = p0 - SparseMatrix((omega * level.inverse_diagonal).asDiagonal() * ap0);
      level.prolongation.prune(0.0);
      level.restriction = level.prolongation.transpose();
      SparseMatrix coarse = level.restriction * SparseMatrix(*current * level.prolongation);
      coarse.prune(0.0);
      coarse.makeCompressed();
      operators_.push_back(std::move(coarse));
    } else {
      operators_.push_back(galerkin_piecewise_constant(*current, aggregate, coarse_count));
    }
    level.aggregate = std::move(aggregate);
    current = &operators_.back();
  }
  coarsest_ = current;
  coarse_solver_.compute(*current);
  if (coarse_solver_.info() != Eigen::Success)
    throw std::runtime_error("multigrid: the coarsest-level factorisation failed");
  coarse_x_.setZero(current->rows());
  coarse_b_.setZero(current->rows());
}

void AggregationMultigrid::cycle(std::size_t l) {
  Level& level = levels_[l];
  const SparseMatrix& a = *level.matrix;
  level.x.setZero();
  for (int s = 0; s < options_.pre_sweeps; ++s)
    gauss_seidel(a, level.inverse_diagonal, level.b, level.x, true);
  level.r.noalias() = level.b - a * level.x;
  const bool last = l + 1 == levels_.size();
  Eigen::VectorXd& coarse_b = last ? coarse_b_ : levels_[l + 1].b;
  if (options_.smoothed_prolongation) {
    coarse_b.noalias() = level.restriction * level.r;
  } else {
    coarse_b.setZero();
    for (std::size_t i = 0; i < level.aggregate.size(); ++i)
      coarse_b[level.aggregate[i]] += level.r[static_cast<Eigen::Index>(i)];
  }
  if (last) {
    coarse_x_ = coarse_solver_.solve(coarse_b_);
  } else {
    cycle(l + 1);
  }
  const Eigen::VectorXd& coarse_x = last ? coarse_x_ : levels_[l + 1].x;
  if (options_.smoothed_prolongation) {
    level.x.noalias() += level.prolongation * coarse_x;
  } else {
    for (std::size_t i = 0; i < level.aggregate.size(); ++i)
      level.x[static_cast<Eigen::Index>(i)] += coarse_x[level.aggregate[i]];
  }
  for (int s = 0; s < options_.post_sweeps; ++s)
    gauss_seidel(a, level.inverse_diagonal, level.b, level.x, false);
}

void AggregationMultigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  if (coarsest_ == nullptr) throw std::logic_error("multigrid: apply() before setup()");
  if (levels_.empty()) {
    z = coarse_solver_.solve(r);
    return;
  }
  levels_[0].b = r;
  cycle(0);
  z = levels_[0].x;
}

std::vector<long> AggregationMultigrid::level_sizes() const {
  std::vector<long> sizes;
  for (const Level& level : levels_) sizes.push_back(static_cast<long>(level.matrix->rows()));
  if (coarsest_ != nullptr) sizes.push_back(static_cast<long>(coarsest_->rows()));
  return sizes;
}

double AggregationMultigrid::operator_complexity() const {
  if (fine_ == nullptr) return 0.0;
  double total = static_cast<double>(fine_->nonZeros());
  for (const SparseMatrix& a : operators_) total += static_cast<double>(a.nonZeros());
  return total / static_cast<double>(fine_->nonZeros());
}

std::size_t AggregationMultigrid::memory_bytes() const {
  std::size_t bytes = 0;
  for (const SparseMatrix& a : operators_) bytes += sparse_bytes(a);
  for (const Level& level : levels_) {
    bytes += level.aggregate.size() * sizeof(int) +
             static_cast<std::size_t>(level.x.size() * 4) * sizeof(double) +
             sparse_bytes(level.prolongation) + sparse_bytes(level.restriction);
  }
  if (coarsest_ != nullptr) {
    // The LDL^T factor: about the non-zeros of L, estimated as those of the coarsest
    // operator times its fill (not exposed by Eigen); a bound from the dense size.
    const auto n = static_cast<std::size_t>(coarsest_->rows());
    bytes += std::min(n * n / 2, static_cast<std::size_t>(coarsest_->nonZeros()) * 20) *
             (sizeof(double) + sizeof(int));
  }
  return bytes;
}

}  // namespace seaflood::ns
