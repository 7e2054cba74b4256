// The pressure solvers (CHOLMOD; CG with incomplete Cholesky; CG with an aggregation-multigrid
// V-cycle) must give the same projection, and the projected velocity must be discretely
// divergence-free (thesis Eq. 5.12).
#include "ns/aggregation_multigrid.hpp"
#include "ns/face_topology.hpp"
#include "ns/mixture.hpp"
#include "ns/projection.hpp"
#include "ns/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

namespace seaflood::ns {
namespace {

struct ProjectionSetup {
  RectilinearGrid grid;
  DomainBoundaries boundaries;
  FaceTopology faces;
  MixtureProperties mixture;
  std::array<Eigen::VectorXd, 3> velocity;

  ProjectionSetup(RectilinearGrid g, DomainBoundaries b)
      : grid(std::move(g)), boundaries(b), faces(grid, boundaries) {
    // A dam-break column (density ratio 1000) and a smooth, not divergence-free u*.
    const Eigen::VectorXd alpha = initial_volume_fraction(
        grid, [](const Eigen::Vector3d& p) { return p.x() < 0.4 && p.z() < 0.5 ? 1.0 : 0.0; }, 3);
    mixture.update(grid, faces, FluidProperties{}, alpha);
    for (int axis = 0; axis < 3; ++axis) {
      velocity[axis].setZero(grid.face_count(axis));
      for (int f = 0; f < grid.face_count(axis); ++f)
        if (faces.kind(axis, f) != FaceKind::kWall) velocity[axis][f] = std::sin(0.37 * f + axis);
    }
  }
};

double max_divergence(const ProjectionSetup& s) {
  double worst = 0.0;
  for (int c = 0; c < s.grid.cell_count(); ++c) {
    if (s.grid.is_solid(c)) continue;
    const auto ijk = s.grid.cell_ijk(c);
    double divergence = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      auto up = ijk;
      ++up[axis];
      const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
      const double area = s.grid.widths(b1)[ijk[b1]] * s.grid.widths(b2)[ijk[b2]];
      divergence += area * (s.velocity[axis][s.grid.face_index(axis, up[0], up[1], up[2])] -
                            s.velocity[axis][s.grid.face_index(axis, ijk[0], ijk[1], ijk[2])]);
    }
    worst = std::max(worst, std::abs(divergence));
  }
  return worst;
}

// Closed 2-D tank with an obstacle; 3-D tank with an open top: CHOLMOD and each iterative
// solver, same answer.
class SolversAgree : public ::testing::TestWithParam<std::tuple<bool, PressureSolverKind>> {};

TEST_P(SolversAgree, OnTheSameProjection) {
  const auto [three_d, iterative_kind] = GetParam();
  auto grid = three_d ? RectilinearGrid::uniform({0, 0, 0}, {1, 0.6, 1}, {14, 9, 12})
                      : RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {40, 1, 30});
  grid.set_solid(20, 0, 3);
  grid.set_solid(5, 0, 4);
  DomainBoundaries boundaries;
  if (three_d) boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  if (three_d) boundaries[Side::kYMin] = BoundaryKind::kNoSlipWall;
  ProjectionSetup direct(grid, boundaries), iterative(grid, boundaries);
  const double dt = 1e-3;
  PressureProjection cholmod(direct.grid, direct.faces,
                             make_pressure_solver(PressureSolverKind::kCholmod));
  PressureProjection cg(iterative.grid, iterative.faces,
                        make_pressure_solver(iterative_kind, 1e-14));
  Eigen::VectorXd p_direct = Eigen::VectorXd::Zero(grid.cell_count());
  Eigen::VectorXd p_iterative = p_direct;
  cholmod.project(direct.mixture, dt, direct.velocity, p_direct);
  cg.project(iterative.mixture, dt, iterative.velocity, p_iterative);

  // Agreement to 1e-8 of the pressure scale (the figure): CG stops at a relative
  // residual of 1e-14; with a condition number of ~1e5-1e6 (density ratio 1000 times the
  // grid Laplacian's) that bounds the relative error near 1e-8.
  const double scale = p_direct.lpNorm<Eigen::Infinity>();
  EXPECT_GT(scale, 0.0);
  EXPECT_LT((p_direct - p_iterative).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
  // Projected velocity divergence-free to round-off of the unit-order u* fluxes.
  EXPECT_LT(max_divergence(direct), 1e-10);
  EXPECT_LT(max_divergence(iterative), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(
    TwoAndThreeD, SolversAgree,
    ::testing::Combine(::testing::Values(false, true),
                       ::testing::Values(PressureSolverKind::kConjugateGradient,
                                         PressureSolverKind::kMultigridConjugateGradient)));

// A 3-D dam-break system big enough for a real hierarchy (32 x 16 x 16 with a box on the
// floor, density ratio 1000, open top): the multigrid CG meets CHOLMOD at the tolerance the
// solver runs at (1e-10 relative residual), in few iterations, and a warm start from the
// answer costs none.
TEST(MultigridConjugateGradient, MatchesCholmodOnA3DDamBreakWithABox) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {2, 1, 1}, {32, 16, 16});
  for (int i = 20; i < 23; ++i)
    for (int j = 6; j < 10; ++j)
      for (int k = 0; k < 3; ++k) grid.set_solid(i, j, k);
  DomainBoundaries boundaries;
  boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  ProjectionSetup direct(grid, boundaries), iterative(grid, boundaries);
  PressureProjection cholmod(direct.grid, direct.faces,
                             make_pressure_solver(PressureSolverKind::kCholmod));
  auto mg_solver = make_pressure_solver(PressureSolverKind::kMultigridConjugateGradient, 1e-10);
  PressureProjection mg(iterative.grid, iterative.faces, std::move(mg_solver));
  Eigen::VectorXd p_direct = Eigen::VectorXd::Zero(grid.cell_count());
  Eigen::VectorXd p_iterative = p_direct;
  cholmod.project(direct.mixture, 1e-3, direct.velocity, p_direct);
  mg.project(iterative.mixture, 1e-3, iterative.velocity, p_iterative);
  // A relative residual of 1e-10 and a condition number of ~1e6 bound the error at about
  // 1e-4 of the pressure scale; measured 8e-12, so 1e-6 is required.
  const double scale = p_direct.lpNorm<Eigen::Infinity>();
  EXPECT_LT((p_direct - p_iterative).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
  // Measured: 20 iterations from a zero guess; the incomplete-Cholesky CG needs 94 at the
  // same tolerance. The bound of 30 fails if the V-cycle stops acting as a multigrid
  // preconditioner.
  EXPECT_LE(mg.solver().statistic(), 30);
  // Warm start: the same system from its solution needs no iteration.
  const Eigen::VectorXd velocity_before = iterative.velocity[0];
  ProjectionSetup again(grid, boundaries);
  mg.project(again.mixture, 1e-3, again.velocity, p_iterative);
  EXPECT_EQ(mg.solver().statistic(), 0);
  EXPECT_LT(max_divergence(again), 1e-7);
}

// The hierarchy coarsens: several levels, each at most 0.8 of the one above, and an
// operator complexity (all levels' non-zeros over the fine matrix's) below 2, so that a
// V-cycle costs a few fine-grid sweeps.
TEST(AggregationMultigrid, BuildsACoarseningHierarchy) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {32, 32, 32});
  DomainBoundaries boundaries;
  boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  ProjectionSetup s(grid, boundaries);
  PressureProjection projection(s.grid, s.faces,
                                make_pressure_solver(PressureSolverKind::kCholmod));
  projection.assemble(s.mixture, 1e-3, s.velocity);
  AggregationMultigrid mg;
  mg.setup(projection.matrix());
  const auto sizes = mg.level_sizes();
  ASSERT_GE(sizes.size(), 3u);
  EXPECT_EQ(sizes.front(), 32 * 32 * 32);
  for (std::size_t l = 1; l < sizes.size(); ++l) EXPECT_LE(sizes[l], 0.8 * sizes[l - 1]);
  EXPECT_LT(mg.operator_complexity(), 2.0);
  // The V-cycle is symmetric (CG needs it): u^T M^-1 v = v^T M^-1 u to round-off.
  const Eigen::Index n = projection.matrix().rows();
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0).array().sin();
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(n, 0.0, 7.0).array().cos();
  Eigen::VectorXd mu, mv;
  mg.apply(u, mu);
  mg.apply(v, mv);
  EXPECT_NEAR(u.dot(mv), v.dot(mu), 1e-10 * std::abs(u.dot(mv)));
  EXPECT_GT(u.dot(mu), 0.0);
}

TEST(CholmodSolver, KeepsTheSymbolicAnalysisWhileThePatternHolds) {
  ProjectionSetup s(RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {10, 1, 10}),
                    DomainBoundaries{});
  PressureProjection projection(s.grid, s.faces,
                                make_pressure_solver(PressureSolverKind::kCholmod));
  Eigen::VectorXd p = Eigen::VectorXd::Zero(s.grid.cell_count());
  projection.project(s.mixture, 1e-3, s.velocity, p);
  // New densities (other coefficients, same pattern): a new numerical factorisation only.
  s.mixture.update(s.grid, s.faces, FluidProperties{}, Eigen::VectorXd::Constant(100, 0.3));
  projection.project(s.mixture, 1e-3, s.velocity, p);
  EXPECT_EQ(projection.solver().statistic(), 1);
  // And the second solve is right: the velocity it projected is divergence-free.
  EXPECT_LT(max_divergence(s), 1e-10);
}

TEST(CholmodSolver, SolvesASmallSystemExactly) {
  Eigen::SparseMatrix<double> a(3, 3);
  a.insert(0, 0) = 4;
  a.insert(0, 1) = -1;
  a.insert(1, 0) = -1;
  a.insert(1, 1) = 4;
  a.insert(1, 2) = -1;
  a.insert(2, 1) = -1;
  a.insert(2, 2) = 4;
  a.makeCompressed();
  const Eigen::Vector3d x_exact(1.0, -2.0, 0.5);
  const Eigen::VectorXd b = a * x_exact;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  for (auto kind : {PressureSolverKind::kCholmod, PressureSolverKind::kConjugateGradient,
                    PressureSolverKind::kMultigridConjugateGradient}) {
    make_pressure_solver(kind, 1e-14)->solve(a, b, x);
    EXPECT_LT((x - x_exact).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace seaflood::ns
