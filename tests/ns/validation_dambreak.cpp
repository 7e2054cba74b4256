// Dam-break surge fronts (fast versions): the collapse of a 1 x 2 column against the data
// of Martin and Moyce (1952), and the Zhou et al. (1999) dam break of thesis Sec. 7.1.1
// against the shallow-water (Ritter) bound, with its water volume and probes, and the
// grid convergence of its front on coarse grids (tools/convergence-zhou is the full study).
#include "ns/monitors.hpp"
#include "ns/solver.hpp"
#include "tests/ns/ns_test_cases.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace seaflood::ns {
namespace {

constexpr double kGravity = 9.81;

// Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, Fig. 3, column n^2 = 2 (height twice
// the width a), a = 2.25 in: T = t sqrt(2 g / a), Z = x / a, as digitised in PySPH
// (pysph/examples/db_exp_data.py, mm_data_2); the points before the wall of our tank.
constexpr std::array<std::pair<double, double>, 5> kMartinMoyce{
    {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}}};

TEST(DamBreakValidation, TwoToOneColumnFrontFollowsMartinMoyce) {
  // Column a = 0.3 m wide, 0.6 m high, in a 1.6 m x 0.8 m closed tank, cells of 0.02 m
  // (15 across the column). Gravity-inertia scaling holds for water at this size.
  const double a = 0.3;
  NsCase column{RectilinearGrid::uniform({0, 0, 0}, {1.6, 1.0, 0.8}, {80, 1, 40})};
  column.initial_water = [a](const Eigen::Vector3d& p) {
    return p.x() < a && p.z() < 2 * a ? 1.0 : 0.0;
  };
  column.time_step.max_step = 2e-3;
  Solver solver(column);
  const double time_scale = std::sqrt(2 * kGravity / a);
  std::array<double, kMartinMoyce.size()> computed{};
  for (std::size_t n = 0; n < kMartinMoyce.size(); ++n) {
    const auto [T, Z_measured] = kMartinMoyce[n];
    solver.advance_to(T / time_scale);
    const double Z = surge_front(solver.grid(), solver.fields().alpha) / a;
    computed[n] = Z;
    // Ritter's shallow-water front, x - a = 2 sqrt(g h0) t with h0 = 2a: Z < 1 + 2 T.
    EXPECT_LT(Z, 1.0 + 2.0 * T);
    // The computed front leads the measured one by 11-18% (measured 15, 18, 16, 14, 11%;
    // with cells of 0.01 m, 15, 20, 15, 14, 12%): the lead that VOF and SPH computations
    // of this experiment commonly show, put down to the time the gate took to open (a
    // shift of T by 0.2-0.3 removes it). Allowed: -5% to +25%.
    EXPECT_GT(Z, 0.95 * Z_measured) << "T = " << T;
    EXPECT_LT(Z, 1.25 * Z_measured) << "T = " << T;
  }
  // The speed of the developed front, dZ/dT between T = 2.0 and 3.3, does not depend on
  // the release delay: within 10% of the measured one (measured +5%).
  const double measured_speed = (kMartinMoyce[4].second - kMartinMoyce[2].second) /
                                (kMartinMoyce[4].first - kMartinMoyce[2].first);
  const double computed_speed =
      (computed[4] - computed[2]) / (kMartinMoyce[4].first - kMartinMoyce[2].first);
  EXPECT_NEAR(computed_speed, measured_speed, 0.10 * measured_speed);
}

TEST(DamBreakValidation, ZhouFrontStaysBelowTheShallowWaterBoundAndHitsTheWall) {
  // Thesis Sec. 7.1.1 on a coarse grid (81 x 45, about 0.04 m), no-slip walls, Co 0.25.
  NsCase zhou = testing::zhou_dambreak_case(0.04);
  Solver solver(zhou);
  const auto& grid = solver.grid();
  const double h0 = 0.6, column = 1.2;
  const double volume0 = water_inventory(grid, solver.fields().alpha).volume;
  const double ritter_speed = 2.0 * std::sqrt(kGravity * h0);
  double previous_front = column;
  double arrival = -1.0, peak_p1 = 0.0;
  for (int n = 1; n <= 24; ++n) {
    const double t = 0.05 * n;
    solver.advance_to(t);
    const double front = surge_front(grid, solver.fields().alpha);
    // The front can only be slower than Ritter's inviscid shallow-water front.
    EXPECT_LT(front, column + ritter_speed * t) << "t = " << t;
    EXPECT_GE(front, previous_front - 1e-12) << "t = " << t;
    previous_front = front;
    if (arrival < 0.0 && front >= 3.22 - 1e-9) arrival = t;
    peak_p1 = std::max(peak_p1, pressure_at(grid, solver.fields().pressure, {3.22, 0.5, 0.16}));
  }
  // Arrival at the right wall: not before Ritter allows, and the flow does get there
  // (measured: 0.55-0.60 s with 0.04 m cells, 0.60-0.65 s with 0.02 m; t sqrt(g / h0) = 2.2-2.6).
  EXPECT_GT(arrival, (3.22 - column) / ritter_speed);
  EXPECT_GT(arrival, 0.0);
  EXPECT_LT(arrival, 0.8);
  // Impact on the right wall at P1 (z = 0.16 m): a run-up pressure of order rho g h0
  // (measured peak 0.47 rho g h0 on this coarse grid by t = 1.2 s).
  EXPECT_GT(peak_p1, 0.1 * 1000 * kGravity * h0);
  // H1 (x = 2.725 m) is wet once the surge has passed.
  EXPECT_GT(water_height(grid, solver.fields().alpha, 2.725, 0.5), 0.02);
  // Water volume: closed tank, flux-form transport: conserved to round-off.
  EXPECT_NEAR(water_inventory(grid, solver.fields().alpha).volume, volume0, 1e-10 * volume0);
  EXPECT_GE(solver.fields().alpha.minCoeff(), -1e-9);
  EXPECT_LE(solver.fields().alpha.maxCoeff(), 1.0 + 1e-9);
}

TEST(DamBreakValidation, ZhouFrontConvergesMonotonicallyWithTheGrid) {
  // The grid study of tools/convergence-zhou, cut down: the surge front of the Zhou case
  // at t = 0.2 s (before it reaches H2 or the wall) on three grids, cells of 0.08, 0.04
  // and 0.02 m (40 x 23, 81 x 45, 161 x 90), Co 0.25, with the step cap scaled with the
  // cell (max_step = 0.1 s/m * dz) so that the whole step family is refined together.
  // Verification after Stern et al. (2001), as in thesis Sec. 7.1.1: eps21 = S2 - S1,
  // eps32 = S3 - S2 (S1 the finest), R = eps21 / eps32, observed order
  // p = ln(1 / R) / ln r with r = sqrt of the cell-count ratio.
  constexpr double kTime = 0.2;
  constexpr std::array<double, 3> kCell{0.02, 0.04, 0.08};  // fine, medium, coarse
  std::array<double, 3> front{}, cells{};
  for (std::size_t n = 0; n < kCell.size(); ++n) {
    NsCase zhou = testing::zhou_dambreak_case(kCell[n]);
    zhou.time_step.max_step = 0.1 * (1.8 / zhou.grid.cells(2));
    cells[n] = static_cast<double>(zhou.grid.cells(0)) * zhou.grid.cells(2);
    Solver solver(zhou);
    solver.advance_to(kTime);
    front[n] = surge_front(solver.grid(), solver.fields().alpha);
  }
  const double eps21 = front[1] - front[0], eps32 = front[2] - front[1];
  const double R = eps21 / eps32;
  const double r21 = std::sqrt(cells[0] / cells[1]);
  const double p = std::log(1.0 / R) / std::log(r21);
  RecordProperty(
      "fronts_fine_medium_coarse",
      std::to_string(front[0]) + " " + std::to_string(front[1]) + " " + std::to_string(front[2]));
  RecordProperty("R", std::to_string(R));
  RecordProperty("p", std::to_string(p));
  // Measured: fronts 1.6041, 1.5937, 1.5497 m (fine to coarse), R = 0.24, p = 2.1, in 2 s.
  // The claim is monotonic convergence, 0 < R < 1, with an order of at least 1/2
  // (R < 0.71 at r = 2): well below what is measured, so that a change of scheme may move
  // p without failing, but a front that stops converging (p near 0) or oscillates fails.
  // Fair only on these coarse grids, where the error is the under-resolved column (8 cells
  // high on the coarsest): with 322 x 180 added, the full study (docs/validation/ns.md)
  // finds the fronts at 0.2 s of 161 x 90 and 322 x 180 0.002 m apart (a fifth of the fine
  // cell) and the sign of eps21 alternating, i.e. the front is converged to below a cell
  // there and no longer shows an order.
  EXPECT_GT(R, 0.0) << "fronts " << front[0] << ", " << front[1] << ", " << front[2];
  EXPECT_LT(R, 1.0) << "fronts " << front[0] << ", " << front[1] << ", " << front[2];
  EXPECT_GT(p, 0.5) << "R = " << R;
  // The finer the grid, the farther the front (numerical diffusion and the no-slip floor
  // slow the under-resolved tip).
  EXPECT_GT(front[0], front[1]);
}

}  // namespace
}  // namespace seaflood::ns
