// Sloshing in the tank of Liu and Lin (2008), thesis Sec. 7.2 (fast versions): the
// non-resonant forced response against the linear potential solution (Faltinsen 1978;
// tests/ns/sloshing_reference.hpp), and the first natural frequency from a free decay.
// The full 10 s runs of scenarios/sloshing-liulin-*.toml are recorded in docs/validation/ns.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ns/monitors.hpp"
#include "ns/solver.hpp"
#include "tests/ns/sloshing_reference.hpp"

namespace seaflood::ns {
namespace {

NsCase liu_lin_tank(int nx, int nz) {
  NsCase c{RectilinearGrid::uniform({0, 0, 0}, {0.57, 1.0, 0.30}, {nx, 1, nz})};
  c.time_step.max_step = 2e-3;
  return c;
}

TEST(SloshingValidation, NonResonantResponseFollowsLinearTheory) {
  // w = 0.583 w1, x = -a sin(w t), a = 5 mm, fluid at rest in the tank at t = 0: in this
  // regime the response is small (k a ~ 0.03) and linear theory is the right reference.
  // Cells of 5 mm (30 over the depth, the grid of the shipped case). Criterion of the
  // issue: the elevation within 10% of its amplitude; here over the first 2 s (the suite's
  // budget), at 2.5 mm off a cell centre near each wall and at a quarter length. With 1 cm
  // cells the error is 15% after 3 s, with 5 mm 4.8%: the grid converges toward the
  // linear solution (docs/validation/ns.md has the 10 s runs).
  test::SloshingTank tank;
  tank.omega = 0.583 * test::natural_frequency(1, tank);
  // tools/validate-ns may refine the grid and the step cap for the 10 s record:
  // SEAFLOOD_SLOSHING_CELLS="228x120", SEAFLOOD_SLOSHING_MAX_STEP=1e-3 (s).
  int nx = 114, nz = 60;
  if (const char* cells = std::getenv("SEAFLOOD_SLOSHING_CELLS")) {
    ASSERT_EQ(std::sscanf(cells, "%dx%d", &nx, &nz), 2) << "SEAFLOOD_SLOSHING_CELLS=" << cells;
  }
  NsCase c = liu_lin_tank(nx, nz);
  if (const char* step = std::getenv("SEAFLOOD_SLOSHING_MAX_STEP")) {
    c.time_step.max_step = std::atof(step);
  }
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.15 ? 1.0 : 0.0; };
  c.frame_motion = horizontal_oscillation(-tank.amplitude, tank.omega, {0, 0, -tank.gravity});
  Solver solver(c);
  const double probes[3] = {0.0225, 0.1425, 0.5475};
  double worst[3] = {0, 0, 0}, amplitude[3] = {0, 0, 0};
  // tools/validate-ns sets SEAFLOOD_VALIDATION_FULL for the whole 10 s.
  const int samples = std::getenv("SEAFLOOD_VALIDATION_FULL") ? 200 : 40;
  for (int n = 1; n <= samples; ++n) {
    const double t = 0.05 * n;
    solver.advance_to(t);
    for (int p = 0; p < 3; ++p) {
      const double eta = water_height(solver.grid(), solver.fields().alpha, probes[p], 0.5) - 0.15;
      const double ref = test::sloshing_elevation(probes[p], t, tank, 201);
      worst[p] = std::max(worst[p], std::abs(eta - ref));
      amplitude[p] = std::max(amplitude[p], std::abs(ref));
    }
  }
  for (int p = 0; p < 3; ++p) {
    std::printf(
        "sloshing %dx%d, max_step %g s, %.2f s: probe %.4f m: max error %.3e m of "
        "amplitude %.3e m (%.1f%%)\n",
        nx, nz, c.time_step.max_step, 0.05 * samples, probes[p], worst[p], amplitude[p],
        100.0 * worst[p] / amplitude[p]);
    EXPECT_GT(amplitude[p], 5e-4) << "probe " << probes[p];  // a response worth comparing
    EXPECT_LT(worst[p], 0.10 * amplitude[p])
        << "probe " << probes[p] << ": max error " << worst[p] << " m, amplitude " << amplitude[p];
  }
}

// The resonant case w = w1 (thesis Sec. 7.2, scenarios/sloshing-liulin-1000.toml): linear
// theory has no bounded answer there (the forced response grows without limit) and the
// thesis shows the wave "crest becomes sharper and the trough becomes flatter". Checked at
// H1 (0.02 m from the left wall) over 6 s: the response grows (the swing over the last
// second at least twice that of the second second), and it is not linear: its crests rise
// further above the still level than its troughs fall below it (ratio above 1.2 over the
// last two periods; a linear response gives 1, and the measured ratio is printed). On
// 1 cm cells for the suite's time (5 mm, the shipped case's grid: swing 0.043 -> 0.166 m,
// crest/trough 2.57).
TEST(SloshingValidation, ResonantResponseGrowsWithSharpCrestsAndFlatTroughs) {
  test::SloshingTank tank;
  tank.omega = test::natural_frequency(1, tank);
  NsCase c = liu_lin_tank(57, 30);
  c.initial_water = [](const Eigen::Vector3d& p) { return p.z() < 0.15 ? 1.0 : 0.0; };
  c.frame_motion = horizontal_oscillation(-tank.amplitude, tank.omega, {0, 0, -tank.gravity});
  Solver solver(c);
  const double period = 2.0 * 3.14159265358979323846 / tank.omega;
  double early_max = -1.0, early_min = 1.0, late_max = -1.0, late_min = 1.0;
  double crest = 0.0, trough = 0.0;
  const double t_end = 6.0;
  for (int n = 1; n <= static_cast<int>(t_end / 0.01 + 0.5); ++n) {
    const double t = 0.01 * n;
    solver.advance_to(t);
    const double eta = water_height(solver.grid(), solver.fields().alpha, 0.02, 0.5) - 0.15;
    if (t > 1.0 && t <= 2.0) {
      early_max = std::max(early_max, eta);
      early_min = std::min(early_min, eta);
    }
    if (t > t_end - 1.0) {
      late_max = std::max(late_max, eta);
      late_min = std::min(late_min, eta);
    }
    if (t > t_end - 2.0 * period) {
      crest = std::max(crest, eta);
      trough = std::min(trough, eta);
    }
  }
  const double early = early_max - early_min, late = late_max - late_min;
  std::printf(
      "resonant sloshing at H1: swing %.4f m in 1-2 s, %.4f m in the last second; "
      "crest %.4f m, trough %.4f m (ratio %.2f)\n",
      early, late, crest, trough, crest / -trough);
  EXPECT_GT(late, 2.0 * early);
  EXPECT_GT(crest, 1.2 * -trough);
}

TEST(SloshingValidation, FreeDecayGivesTheFirstNaturalFrequency) {
  // The free surface tilted in the first mode, eta = A cos(pi x / L), A = 5 mm, released
  // from rest: it oscillates at w1 = sqrt(g k1 tanh(k1 h)), k1 = pi / L (6.058 rad/s).
  // Within 1% (the issue), from the mean spacing of upward zero crossings at the left wall.
  test::SloshingTank tank;
  NsCase c = liu_lin_tank(57, 30);
  const double L = tank.length;
  c.initial_water = [L](const Eigen::Vector3d& p) {
    return p.z() < 0.15 + 0.005 * std::cos(3.14159265358979323846 * p.x() / L) ? 1.0 : 0.0;
  };
  c.initial_subsamples = 8;
  Solver solver(c);
  std::vector<double> ups;
  double last = water_height(solver.grid(), solver.fields().alpha, 0.025, 0.5) - 0.15, t_last = 0;
  const double dt = 0.005;
  for (int n = 1; n <= 700; ++n) {
    solver.advance_to(n * dt);
    const double eta = water_height(solver.grid(), solver.fields().alpha, 0.025, 0.5) - 0.15;
    if (last < 0.0 && eta >= 0.0) ups.push_back(t_last + dt * (-last) / (eta - last));
    last = eta;
    t_last = n * dt;
  }
  ASSERT_GE(ups.size(), 3u);
  const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  const double w = 2.0 * 3.14159265358979323846 / period;
  EXPECT_NEAR(w / test::natural_frequency(1, tank), 1.0, 0.01) << "w = " << w << " rad/s";
}

}  // namespace
}  // namespace seaflood::ns
