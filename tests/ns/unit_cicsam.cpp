// CICSAM volume-fraction transport (thesis App. B.7): the NVD face value, and a square of
// water carried by a uniform translation and by a solid-body rotation stays in [0, 1],
// keeps its volume and stays sharp.
#include "ns/cicsam.hpp"
#include "ns/monitors.hpp"
#include "ns/solver.hpp"
#include "ns/time_step.hpp"

#include <gtest/gtest.h>

#include "ns_test_cases.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace seaflood::ns {
namespace {

TEST(CicsamFaceValue, FollowsHyperCAndUltimateQuickest) {
  // Eq. (B.26): HYPER-C min(1, a/Co); Eq. (B.27): min(HYPER-C, (8 Co a + (1 - Co)(6 a + 3))/8).
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(0.5, 0.25, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(0.1, 0.25, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(0.5, 0.25, 0.0), (1.0 + 0.75 * 6.0) / 8.0);
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(0.5, 0.25, 0.5), 0.5 * 1.0 + 0.5 * 0.6875);
  // Outside [0, 1] the scheme is upwind: the face value equals the donor's.
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(-0.2, 0.3, 0.7), -0.2);
  EXPECT_DOUBLE_EQ(cicsam_normalised_face_value(1.3, 0.3, 0.7), 1.3);
}

struct Transport {
  RectilinearGrid grid;
  FaceTopology faces;
  std::array<Eigen::VectorXd, 3> velocity;
  Eigen::VectorXd alpha;
};

double l1_difference(const RectilinearGrid& grid, const Eigen::VectorXd& a,
                     const Eigen::VectorXd& b) {
  double sum = 0.0;
  for (int c = 0; c < grid.cell_count(); ++c) {
    const auto [i, j, k] = grid.cell_ijk(c);
    sum += std::abs(a[c] - b[c]) * grid.cell_volume(i, j, k);
  }
  return sum;
}

// Runs to end_time with the Courant limit; checks bounds after every step.
void run(Transport& t, double end_time, double courant, double& lowest, double& highest,
         CicsamAdvection::FaceScheme scheme = CicsamAdvection::FaceScheme::kCicsam,
         CicsamAdvection::TimeScheme time_scheme = CicsamAdvection::TimeScheme::kExplicit) {
  CicsamAdvection cicsam(t.grid, t.faces, scheme, time_scheme);
  const double rate = max_courant_rate(t.grid, t.faces, t.velocity);
  const int steps = static_cast<int>(std::ceil(end_time * rate / courant));
  const double dt = end_time / steps;
  lowest = 1.0;
  highest = 0.0;
  for (int n = 0; n < steps; ++n) {
    cicsam.advance(t.velocity, dt, t.alpha);
    lowest = std::min(lowest, t.alpha.minCoeff());
    highest = std::max(highest, t.alpha.maxCoeff());
  }
}

Eigen::VectorXd square(const RectilinearGrid& grid, double x0, double z0, double side) {
  return initial_volume_fraction(
      grid,
      [=](const Eigen::Vector3d& p) {
        return std::abs(p.x() - x0) < 0.5 * side && std::abs(p.z() - z0) < 0.5 * side ? 1.0 : 0.0;
      },
      4);
}

TEST(CicsamTransport, TranslatedSquareStaysBoundedConservedAndSharp) {
  // Open sides, uniform velocity (1, 0.5) m/s: divergence-free; 0.4 s moves the square by
  // (0.4, 0.2) m, well inside the unit box.
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {64, 1, 64});
  Transport t{grid, FaceTopology(grid, open), {}, square(grid, 0.3, 0.3, 0.2)};
  t.velocity[0] = Eigen::VectorXd::Constant(grid.face_count(0), 1.0);
  t.velocity[1] = Eigen::VectorXd::Zero(grid.face_count(1));
  t.velocity[2] = Eigen::VectorXd::Constant(grid.face_count(2), 0.5);
  const double volume0 = water_inventory(grid, t.alpha).volume;
  double lowest, highest;
  run(t, 0.4, 0.25, lowest, highest);
  // Bounds: the FCT limiter keeps alpha in [0, 1] to round-off.
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
  // Volume: flux form, nothing reaches the open sides.
  const WaterInventory after = water_inventory(grid, t.alpha);
  EXPECT_NEAR(after.volume, volume0, 1e-12 * volume0);
  // Centroid: moved by (0.4, 0.2) m to within an eighth of a cell (the limiter's small
  // lag; measured 0.0012 m, dx = 0.0156 m).
  EXPECT_NEAR(after.centroid.x(), 0.7, 0.125 / 64);
  EXPECT_NEAR(after.centroid.z(), 0.5, 0.125 / 64);
  // Sharpness: L1 distance from the exactly translated square, relative to its area
  // (measured 0.077 after 26 cells of travel; a smeared interface a few cells wide
  // would exceed 0.15).
  const double error = l1_difference(grid, t.alpha, square(grid, 0.7, 0.5, 0.2)) / volume0;
  EXPECT_LT(error, 0.15);
}

// CICSAM with the donor-cell Courant number stays within [0, 1] by itself in the two
// tests above (checked with the limiter switched off). The flux-corrected transport is the
// guarantee: with downwind face values, unbounded at once without it, alpha still stays
// within [0, 1] and the volume is kept.
TEST(CicsamTransport, LimiterBoundsEvenDownwindFluxes) {
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {32, 1, 32});
  Transport t{grid, FaceTopology(grid, open), {}, square(grid, 0.3, 0.3, 0.2)};
  t.alpha = 0.5 * t.alpha + Eigen::VectorXd::Constant(grid.cell_count(), 0.25);  // 0.25..0.75
  t.velocity[0] = Eigen::VectorXd::Constant(grid.face_count(0), 1.0);
  t.velocity[1] = Eigen::VectorXd::Zero(grid.face_count(1));
  t.velocity[2] = Eigen::VectorXd::Constant(grid.face_count(2), 0.5);
  double lowest, highest;
  run(t, 0.2, 0.5, lowest, highest, CicsamAdvection::FaceScheme::kDownwind);
  // Nothing above the initial maximum 0.75 can appear (local bounds of Zalesak's
  // limiter, to round-off); below, air (alpha = 0) enters through the open inflow sides.
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 0.75 + 1e-12);
}

TEST(CicsamTransport, RotatedSquareStaysBoundedConservedAndSharp) {
  // Closed box; stream function psi = -omega r^2 / 2 for r < 0.45, constant outside, sampled
  // at the nodes: u = dpsi/dz, w = -dpsi/dx on the faces is discretely divergence-free and
  // zero on the walls. One revolution (omega = 2 pi rad/s, 1 s).
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {64, 1, 64});
  const double omega = 2.0 * std::numbers::pi;
  auto psi = [&](double x, double z) {
    const double r2 = std::min((x - 0.5) * (x - 0.5) + (z - 0.5) * (z - 0.5), 0.45 * 0.45);
    return -0.5 * omega * r2;
  };
  Transport t{grid, FaceTopology(grid, DomainBoundaries{}), {}, square(grid, 0.5, 0.75, 0.2)};
  for (int axis = 0; axis < 3; ++axis) t.velocity[axis].setZero(grid.face_count(axis));
  const auto& xn = grid.nodes(0);
  const auto& zn = grid.nodes(2);
  for (int k = 0; k < 64; ++k)
    for (int i = 0; i <= 64; ++i)
      t.velocity[0][grid.face_index(0, i, 0, k)] =
          (psi(xn[i], zn[k + 1]) - psi(xn[i], zn[k])) / grid.widths(2)[k];
  for (int k = 0; k <= 64; ++k)
    for (int i = 0; i < 64; ++i)
      t.velocity[2][grid.face_index(2, i, 0, k)] =
          -(psi(xn[i + 1], zn[k]) - psi(xn[i], zn[k])) / grid.widths(0)[i];
  const Eigen::VectorXd initial = t.alpha;
  const double volume0 = water_inventory(grid, t.alpha).volume;
  double lowest, highest;
  run(t, 1.0, 0.25, lowest, highest);
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
  EXPECT_NEAR(water_inventory(grid, t.alpha).volume, volume0, 1e-12 * volume0);
  // After one revolution the square is back: L1 error relative to its area (measured
  // 0.12; the corners round off at 13 cells per side).
  EXPECT_LT(l1_difference(grid, t.alpha, initial) / volume0, 0.25);
}

}  // namespace
}  // namespace seaflood::ns

namespace seaflood::ns {
namespace {

TEST(HricFaceValue, FollowsTheBoundedDownwindSchemeWithItsCorrections) {
  // Bounded downwind: 2 a below 1/2, 1 above; upwind outside [0, 1].
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.2, 0.1, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.7, 0.1, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(-0.2, 0.1, 1.0), -0.2);
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(1.3, 0.1, 1.0), 1.3);
  // Interface parallel to the flow (cos theta = 0): upwind; at cos theta = 1/4 the weight
  // sqrt(cos theta) = 1/2.
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.2, 0.1, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.2, 0.1, 0.25), 0.3);
  // Courant correction: unchanged below 0.3, upwind above 0.7, linear between.
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.2, 0.8, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(hric_normalised_face_value(0.2, 0.5, 1.0), 0.2 + 0.2 * 0.5);
}

// The translated square of CicsamTransport above, with each scheme: bounded, volume kept,
// and the shape error (L1 distance from the exactly translated square over its area)
// compared. Measured at Co = 0.25 after 26 cells of travel: CICSAM 0.077, HRIC 0.099
// (HRIC's bounded-downwind value does not reach the HYPER-C bound a / Co that CICSAM uses
// where the interface is normal to the flow; both keep it within about two cells, a
// smeared interface would exceed 0.15).
double translated_square_error(
    CicsamAdvection::FaceScheme scheme,
    CicsamAdvection::TimeScheme time_scheme = CicsamAdvection::TimeScheme::kExplicit) {
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {64, 1, 64});
  Transport t{grid, FaceTopology(grid, open), {}, square(grid, 0.3, 0.3, 0.2)};
  t.velocity[0] = Eigen::VectorXd::Constant(grid.face_count(0), 1.0);
  t.velocity[1] = Eigen::VectorXd::Zero(grid.face_count(1));
  t.velocity[2] = Eigen::VectorXd::Constant(grid.face_count(2), 0.5);
  const double volume0 = water_inventory(grid, t.alpha).volume;
  double lowest, highest;
  run(t, 0.4, 0.25, lowest, highest, scheme, time_scheme);
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
  EXPECT_NEAR(water_inventory(grid, t.alpha).volume, volume0, 1e-10 * volume0);
  return l1_difference(grid, t.alpha, square(grid, 0.7, 0.5, 0.2)) / volume0;
}

TEST(HricTransport, TranslatedSquareAgainstCicsam) {
  const double cicsam = translated_square_error(CicsamAdvection::FaceScheme::kCicsam);
  const double hric = translated_square_error(CicsamAdvection::FaceScheme::kHric);
  EXPECT_LT(cicsam, 0.15);
  EXPECT_LT(hric, 0.15);
  // Both are compressive schemes of the same family: within a factor 1.5 of each other
  // (measured 1.28).
  EXPECT_LT(hric, 1.5 * cicsam);
  EXPECT_LT(cicsam, 1.5 * hric);
}

}  // namespace
}  // namespace seaflood::ns

// Crank-Nicolson in time (thesis Eq. 5.13) against the explicit scheme: the same face values
// (CICSAM, or upwind for the order test), the same limiter, the same Courant number.
namespace seaflood::ns {
namespace {

using TimeScheme = CicsamAdvection::TimeScheme;
using FaceScheme = CicsamAdvection::FaceScheme;

// The rotated square of CicsamTransport above: one revolution in the closed box at the
// given Courant number; checks bounds and volume, returns the L1 shape error over the area.
double rotated_square_error(TimeScheme time_scheme, double courant,
                            FaceScheme scheme = FaceScheme::kCicsam) {
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {64, 1, 64});
  const double omega = 2.0 * std::numbers::pi;
  auto psi = [&](double x, double z) {
    const double r2 = std::min((x - 0.5) * (x - 0.5) + (z - 0.5) * (z - 0.5), 0.45 * 0.45);
    return -0.5 * omega * r2;
  };
  Transport t{grid, FaceTopology(grid, DomainBoundaries{}), {}, square(grid, 0.5, 0.75, 0.2)};
  for (int axis = 0; axis < 3; ++axis) t.velocity[axis].setZero(grid.face_count(axis));
  const auto& xn = grid.nodes(0);
  const auto& zn = grid.nodes(2);
  for (int k = 0; k < 64; ++k)
    for (int i = 0; i <= 64; ++i)
      t.velocity[0][grid.face_index(0, i, 0, k)] =
          (psi(xn[i], zn[k + 1]) - psi(xn[i], zn[k])) / grid.widths(2)[k];
  for (int k = 0; k <= 64; ++k)
    for (int i = 0; i < 64; ++i)
      t.velocity[2][grid.face_index(2, i, 0, k)] =
          -(psi(xn[i + 1], zn[k]) - psi(xn[i], zn[k])) / grid.widths(0)[i];
  const Eigen::VectorXd initial = t.alpha;
  const double volume0 = water_inventory(grid, t.alpha).volume;
  double lowest, highest;
  run(t, 1.0, courant, lowest, highest, scheme, time_scheme);
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
  EXPECT_NEAR(water_inventory(grid, t.alpha).volume, volume0, 1e-10 * volume0);
  return l1_difference(grid, t.alpha, initial) / volume0;
}

TEST(CrankNicolsonTransport, TranslatedSquareAgainstExplicit) {
  // Co 0.25, 26 cells of travel; bounds (1e-12) and volume (1e-10) are checked inside.
  const double euler = translated_square_error(FaceScheme::kCicsam, TimeScheme::kExplicit);
  const double cn = translated_square_error(FaceScheme::kCicsam, TimeScheme::kCrankNicolson);
  std::printf("translated square, Co 0.25, L1 shape error: explicit %.4f, Crank-Nicolson %.4f\n",
              euler, cn);
  // Measured: explicit 0.077, Crank-Nicolson 0.044. The explicit step's first-order
  // temporal error is a numerical diffusion (Ubbink 1997, the reason for Eq. 5.13), which
  // the limiter then has to undo.
  EXPECT_LT(cn, 0.15);
  EXPECT_LT(cn, euler);
}

TEST(CrankNicolsonTransport, RotatedSquareAgainstExplicit) {
  const double euler = rotated_square_error(TimeScheme::kExplicit, 0.25);
  const double cn = rotated_square_error(TimeScheme::kCrankNicolson, 0.25);
  std::printf("rotated square, Co 0.25, L1 shape error: explicit %.4f, Crank-Nicolson %.4f\n",
              euler, cn);
  // Measured: explicit 0.124, Crank-Nicolson 0.074 (one revolution, 64 x 64).
  EXPECT_LT(cn, 0.25);
  EXPECT_LT(cn, euler);
}

TEST(CrankNicolsonTransport, LimiterBoundsEvenDownwindFluxes) {
  // As CicsamTransport.LimiterBoundsEvenDownwindFluxes: the implicit downwind face value is
  // unbounded, the limiter keeps alpha within the initial 0.25..0.75 and [0, 1].
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {32, 1, 32});
  Transport t{grid, FaceTopology(grid, open), {}, square(grid, 0.3, 0.3, 0.2)};
  t.alpha = 0.5 * t.alpha + Eigen::VectorXd::Constant(grid.cell_count(), 0.25);
  t.velocity[0] = Eigen::VectorXd::Constant(grid.face_count(0), 1.0);
  t.velocity[1] = Eigen::VectorXd::Zero(grid.face_count(1));
  t.velocity[2] = Eigen::VectorXd::Constant(grid.face_count(2), 0.5);
  double lowest, highest;
  run(t, 0.2, 0.5, lowest, highest, FaceScheme::kDownwind, TimeScheme::kCrankNicolson);
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 0.75 + 1e-12);
}

// A smooth bump 0.2 + 0.6 exp(-((x - 0.3) / 0.08)^2) on 200 cells, carried 0.2 m at 1 m/s
// through open ends in `steps` equal steps; the largest last-sweep change is returned too.
Eigen::VectorXd smooth_bump_after(int steps, FaceScheme scheme, TimeScheme time_scheme,
                                  double* sweep_change = nullptr) {
  DomainBoundaries open;
  open.kind.fill(BoundaryKind::kAtmosphere);
  const auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {200, 1, 1});
  const FaceTopology faces(grid, open);
  std::array<Eigen::VectorXd, 3> velocity{Eigen::VectorXd::Constant(grid.face_count(0), 1.0),
                                          Eigen::VectorXd::Zero(grid.face_count(1)),
                                          Eigen::VectorXd::Zero(grid.face_count(2))};
  Eigen::VectorXd alpha(grid.cell_count());
  for (int i = 0; i < 200; ++i) {
    const double s = (grid.centres(0)[i] - 0.3) / 0.08;
    alpha[i] = 0.2 + 0.6 * std::exp(-s * s);
  }
  CicsamAdvection advection(grid, faces, scheme, time_scheme);
  double change = 0.0;
  for (int n = 0; n < steps; ++n) {
    advection.advance(velocity, 0.2 / steps, alpha);
    change = std::max(change, advection.last_sweep_change());
  }
  if (sweep_change != nullptr) *sweep_change = change;
  return alpha;
}

// Temporal order at a fixed grid: with dt halved twice, |a(dt) - a(dt/2)| / |a(dt/2) -
// a(dt/4)| tends to 2^p for a scheme of order p in time, i.e. 2 for the explicit step and 4
// for Crank-Nicolson. It is measured with the upwind face value, which keeps the spatial
// operator linear and independent of dt: CICSAM's face value depends on the Courant number
// (Eqs. B.26-B.27), so halving dt changes its spatial scheme too, and its NVD switches make
// it non-smooth (no clean ratio: printed below, not checked). A Crank-Nicolson that lost
// its implicit half (or solved it wrongly) gives 2 here, not 4.
TEST(CrankNicolsonTransport, IsSecondOrderInTimeOnASmoothProfile) {
  for (FaceScheme scheme : {FaceScheme::kUpwind, FaceScheme::kCicsam}) {
    for (TimeScheme time_scheme : {TimeScheme::kExplicit, TimeScheme::kCrankNicolson}) {
      double change = 0.0;
      const Eigen::VectorXd coarse = smooth_bump_after(160, scheme, time_scheme, &change);
      const Eigen::VectorXd medium = smooth_bump_after(320, scheme, time_scheme);
      const Eigen::VectorXd fine = smooth_bump_after(640, scheme, time_scheme);
      const double d1 = (coarse - medium).lpNorm<1>() / 200;
      const double d2 = (medium - fine).lpNorm<1>() / 200;
      const bool cn = time_scheme == TimeScheme::kCrankNicolson;
      std::printf("%s %s, Co 0.25 -> 0.125 -> 0.0625: differences %.3e, %.3e, ratio %.3f\n",
                  scheme == FaceScheme::kUpwind ? "upwind" : "CICSAM",
                  cn ? "Crank-Nicolson" : "explicit", d1, d2, d1 / d2);
      if (scheme != FaceScheme::kUpwind) continue;
      // Measured: explicit 2.03, Crank-Nicolson 4.00.
      EXPECT_NEAR(d1 / d2, cn ? 4.0 : 2.0, cn ? 0.4 : 0.2);
      if (cn) {
        EXPECT_LE(change, CicsamAdvection::kSweepTolerance);
      }
    }
  }
}

// The dam break of Zhou et al. (1999) as the scenario file has it (open top).
NsCase zhou_case(double cell, TimeScheme time_scheme) {
  NsCase c = testing::zhou_dambreak_case(cell);
  c.boundaries[Side::kZMax] = BoundaryKind::kAtmosphere;
  c.vof_time = time_scheme;
  return c;
}

struct FrontRun {
  std::vector<double> front;  // at each of the times asked for
  double lowest = 1.0, highest = 0.0, volume_change = 0.0, wall = 0.0;
  long steps = 0;
};

// Steps to each multiple of `every` (as `seaflood run` lands on its output times) up to the
// last of `times`, recording the front at `times`, the alpha range after every step and the
// relative volume change.
FrontRun run_front(Solver& solver, const std::vector<double>& times, double every) {
  FrontRun r;
  const double volume0 = water_inventory(solver.grid(), solver.fields().alpha).volume;
  const auto wall0 = std::chrono::steady_clock::now();
  std::size_t next = 0;
  for (int m = 1; next < times.size(); ++m) {
    const double target = m * every;
    while (solver.time() < target - 1e-12) {
      solver.step(target - solver.time());
      r.lowest = std::min(r.lowest, solver.fields().alpha.minCoeff());
      r.highest = std::max(r.highest, solver.fields().alpha.maxCoeff());
    }
    if (std::abs(solver.time() - times[next]) < 1e-9) {
      r.front.push_back(surge_front(solver.grid(), solver.fields().alpha));
      ++next;
    }
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.steps = solver.step_count();
  r.volume_change = water_inventory(solver.grid(), solver.fields().alpha).volume / volume0 - 1.0;
  return r;
}

TEST(CrankNicolsonSolver, CoarseDamBreakStaysBoundedAndKeepsItsVolume) {
  // 0.04 m cells, to 0.3 s (before the front reaches the wall; nothing leaves the top).
  const std::vector<double> times{0.1, 0.2, 0.3};
  Solver euler(zhou_case(0.04, TimeScheme::kExplicit));
  Solver cn(zhou_case(0.04, TimeScheme::kCrankNicolson));
  const FrontRun e = run_front(euler, times, 0.005);
  const FrontRun c = run_front(cn, times, 0.005);
  EXPECT_GE(c.lowest, -1e-12);
  EXPECT_LE(c.highest, 1.0 + 1e-12);
  EXPECT_NEAR(c.volume_change, 0.0, 1e-10);
  // The two time schemes follow the same flow: fronts within one cell (measured 0.003 m).
  for (std::size_t n = 0; n < times.size(); ++n) {
    std::printf("t = %.1f s: front explicit %.3f m, Crank-Nicolson %.3f m\n", times[n], e.front[n],
                c.front[n]);
    EXPECT_NEAR(c.front[n], e.front[n], 0.04);
  }
}

// The comparison of docs/validation/ns-vof-time.md on the scenario's grid (161 x 90, Co 0.25,
// to 0.6 s, explicit then Crank-Nicolson). About a minute; run it with
//   test_ns_unit --gtest_also_run_disabled_tests --gtest_filter='*ZhouDamBreakFront*'
TEST(CrankNicolsonSolver, DISABLED_ZhouDamBreakFrontAgainstExplicit) {
  const std::vector<double> times{0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6};
  for (TimeScheme time_scheme : {TimeScheme::kExplicit, TimeScheme::kCrankNicolson}) {
    Solver solver(zhou_case(0.02, time_scheme));
    const FrontRun r = run_front(solver, times, 0.005);
    std::printf("%s: %ld steps, %.1f s wall, alpha %.2e .. 1 + %.2e, volume change %.2e\n  front:",
                time_scheme == TimeScheme::kExplicit ? "explicit" : "Crank-Nicolson", r.steps,
                r.wall, r.lowest, r.highest - 1.0, r.volume_change);
    for (std::size_t n = 0; n < times.size(); ++n) std::printf(" %.2f:%.3f", times[n], r.front[n]);
    std::printf("\n");
    EXPECT_GE(r.lowest, -1e-12);
    EXPECT_LE(r.highest, 1.0 + 1e-12);
    // The alpha step alone on the flow at 0.6 s with the last step's dt: sweeps and cost.
    CicsamAdvection advection(solver.grid(), solver.face_topology(), FaceScheme::kCicsam,
                              time_scheme);
    const auto wall0 = std::chrono::steady_clock::now();
    const int repeats = 50;
    for (int n = 0; n < repeats; ++n) {
      Eigen::VectorXd alpha = solver.fields().alpha;
      advection.advance(solver.fields().velocity, solver.last_step(), alpha);
    }
    const double each =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() / repeats;
    std::printf("  alpha step at 0.6 s: %.2f ms (%.0f%% of the mean step), %d sweeps\n", 1e3 * each,
                100.0 * each * r.steps / r.wall, advection.last_sweeps());
  }
}

// The shape errors of the translated and rotated squares over a range of Courant numbers,
// CICSAM and HRIC, explicit and Crank-Nicolson (docs/validation/ns-vof-time.md). About a
// minute; run it with --gtest_also_run_disabled_tests --gtest_filter='*CourantSweep*'.
TEST(CrankNicolsonTransport, DISABLED_CourantSweepOfShapeErrors) {
  for (double courant : {0.1, 0.25, 0.5, 0.75}) {
    for (FaceScheme scheme : {FaceScheme::kCicsam, FaceScheme::kHric}) {
      for (TimeScheme time_scheme : {TimeScheme::kExplicit, TimeScheme::kCrankNicolson}) {
        DomainBoundaries open;
        open.kind.fill(BoundaryKind::kAtmosphere);
        auto grid = RectilinearGrid::uniform({0, 0, 0}, {1, 1, 1}, {64, 1, 64});
        Transport t{grid, FaceTopology(grid, open), {}, square(grid, 0.3, 0.3, 0.2)};
        t.velocity[0] = Eigen::VectorXd::Constant(grid.face_count(0), 1.0);
        t.velocity[1] = Eigen::VectorXd::Zero(grid.face_count(1));
        t.velocity[2] = Eigen::VectorXd::Constant(grid.face_count(2), 0.5);
        const double volume0 = water_inventory(grid, t.alpha).volume;
        double lowest, highest;
        const auto wall0 = std::chrono::steady_clock::now();
        run(t, 0.4, courant, lowest, highest, scheme, time_scheme);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const double error = l1_difference(grid, t.alpha, square(grid, 0.7, 0.5, 0.2)) / volume0;
        const double volume = water_inventory(grid, t.alpha).volume / volume0 - 1.0;
        std::printf("Co %.2f %s %s: translated %.4f (alpha %.1e .. 1 + %.1e, volume %+.1e, %.2f s)",
                    courant, scheme == FaceScheme::kCicsam ? "CICSAM" : "HRIC",
                    time_scheme == TimeScheme::kExplicit ? "explicit" : "Crank-Nicolson", error,
                    lowest, highest - 1.0, volume, wall);
        std::printf(", rotated %.4f\n", rotated_square_error(time_scheme, courant, scheme));
      }
    }
  }
}

}  // namespace
}  // namespace seaflood::ns
