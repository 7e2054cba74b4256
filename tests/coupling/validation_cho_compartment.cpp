// Cho et al. (2005) simplified compartment flooded through a side damage, fixed (thesis Sec.
// 7.3, Table 7.7; issue 5): the fast version of scenarios/flooding-cho-compartment.toml, run
// by the command line on a coarse grid (4 cells across the damage, 3,120 cells, 6 s), against
// the thesis's statement and against the quasi-static model of the same opening.
// - The thesis: "the compartment is almost filled after 4 s" (its Fig. 7.41, the vertical
//   force, is not in the text).
// - The quasi-static model (coupling/opening_flow.hpp, the flooding model of the ship runs):
//   Bernoulli through the same 0.17 m x 0.186 m opening, Cd 0.6 (a sharp-edged opening in a
//   thin wall, the default of the compartment files), a flat surface inside.
// The full grid (29,106 cells) is recorded in docs/validation/flooding-vof.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "coupling/opening_flow.hpp"
#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"

namespace {

constexpr double kArea = 0.55 * 0.515;  // compartment's floor, m^2
constexpr double kDraft = 0.132;        // the sea above the floor, m
constexpr double kGravity = 9.81;

// The quasi-static fill: dV/dt = Q(V / A) through the vertical opening 0.17 m wide over the
// compartment's height (centre 0.093 m), from the sea at the draft; RK4 with 1 ms steps.
double quasi_static_volume(double t_end) {
  seaflood::coupling::OpeningShape opening;
  opening.width = 0.17;
  opening.height = 0.186;
  auto flow = [&](double volume) {
    return seaflood::coupling::opening_flow(opening, 0.6, 0.093, volume / kArea, kDraft, kGravity);
  };
  double v = 0.0;
  const double h = 1e-3;
  for (double t = 0.0; t < t_end - 0.5 * h; t += h) {
    const double k1 = flow(v), k2 = flow(v + 0.5 * h * k1), k3 = flow(v + 0.5 * h * k2),
                 k4 = flow(v + h * k3);
    v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return v;
}

// Runs scenarios/<scenario> on the coarse grid for 6 s into `out`: the damage x 0.19-0.36 m
// and the compartment's walls stay on nodes; monitors every 5 ms (steps of 2-5 ms) for the
// flow integral.
void run_coarse(const std::string& scenario, const std::filesystem::path& out) {
  std::filesystem::remove_all(out);
  const std::string command =
      std::string(SEAFLOOD_CLI) + " run " + SEAFLOOD_SOURCE_DIR + "/scenarios/" + scenario +
      " --out " + out.string() +
      " --set 'domain.x_nodes=\"-0.3,-0.2,-0.1,-0.04,0:0.19:0.0475,0.2325,0.275,0.3175,"
      "0.36:0.55:0.0475,0.59,0.65,0.75,0.85\"'"
      " --set 'domain.y_nodes=\"-0.35,-0.25,-0.15,-0.08,-0.03,0,0.03,0.08,0.14,0.2,0.27,0.34,"
      "0.42,0.515\"'"
      " --set 'domain.z_nodes=\"-0.186,-0.12,-0.06,-0.025,0:0.186:0.031,0.22,0.25\"'"
      " --set domain.cells=[20,13,12] --set time.end=6 --set output.every=0.005"
      " --set output.vtk_every=0 --set output.checkpoint_every=0 > " +
      (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// The floodwater's volume against the trapezoidal integral of the damage's water flow.
double flow_integral(const seaflood::test::CsvTable& m) {
  double entered = 0.0;
  for (std::size_t r = 1; r < m.rows.size(); ++r) {
    entered +=
        0.5 * (m.at(r, "damage.qw") + m.at(r - 1, "damage.qw")) * (m.at(r, "t") - m.at(r - 1, "t"));
  }
  return entered;
}

// The floodwater's volume at the first row at or after t.
double volume_at(const seaflood::test::CsvTable& m, double t) {
  std::size_t r = 0;
  while (r + 1 < m.rows.size() && m.at(r, "t") < t - 1e-9) ++r;
  return m.at(r, "flood.volume");
}

}  // namespace

TEST(ChoCompartment, SimplifiedModelFillsInAboutFourSecondsAsTheQuasiStaticModel) {
  const auto out = seaflood::test::scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_coarse("flooding-cho-compartment.toml", out));
  const auto m = seaflood::test::read_csv_table(out / "monitors.csv");
  ASSERT_GT(m.rows.size(), 1000u);
  const std::size_t last = m.rows.size() - 1;
  const double full = kArea * kDraft;  // 0.03739 m^3 at the outside level
  const double cell = 0.031;           // the coarse grid's cell height in the compartment

  // (a) The floodwater against the trapezoidal integral of the damage's water flow. The
  // monitor weights each face's flux with its donor cell's alpha, which is the transport's
  // own flux only where the faces carry one fluid; here the free surface crosses the damage,
  // and with 6 rows of cells over its height the interface row's share is large: measured
  // +2.3% on this grid, +0.47% on the case's grid (17 cells across the damage, 10 up: the
  // issue's 0.5%). 3% here: a flux or a volume off by a fraction of a cell row fails it.
  const double entered = flow_integral(m);
  const double gained = m.at(last, "flood.volume");
  EXPECT_NEAR(entered, gained, 0.03 * gained);
  // ... and against the water the transport itself passed through the damage (damage.vw,
  // Solver::passed_water): the compartment has no other opening, so they are the same
  // water to round-off at every row.
  for (std::size_t r = 0; r <= last; r += 100) {
    EXPECT_NEAR(m.at(r, "damage.vw"), m.at(r, "flood.volume"), 1e-12) << "t = " << m.at(r, "t");
  }
  EXPECT_NEAR(m.at(last, "damage.vw"), gained, 1e-12);

  // (b) The thesis: almost full after 4 s (95% here; measured 97.3%), and at the end the
  // inside level is the outside one within a cell.
  EXPECT_GT(volume_at(m, 4.0), 0.95 * full);
  EXPECT_NEAR(gained / kArea, kDraft, cell);

  // (c) The fill curve against the quasi-static one, every 0.5 s: within 10% of the full
  // volume (measured: at most 6.4%, at 3 s). The two models differ in the transient (the jet
  // crosses the compartment and piles up at the far wall before the surface settles), which the
  // band allows; a solver passing 1.5 times the orifice's flow (Cd 0.93, the solid-walled slot of
  // flooding-vof.md) would stand 19% above at 1 s.
  double largest = 0.0;
  for (double t = 0.5; t <= 6.0 + 1e-9; t += 0.5) {
    const double qs = quasi_static_volume(t), vof = volume_at(m, t);
    std::printf("t %.1f s: VOF %.5f m^3 (%.1f%%), quasi-static %.5f m^3 (%.1f%%)\n", t, vof,
                100.0 * vof / full, qs, 100.0 * qs / full);
    largest = std::max(largest, std::abs(vof - qs) / full);
    EXPECT_NEAR(vof, qs, 0.10 * full) << "t = " << t << " s";
  }
  std::printf(
      "gained %.5f m^3, flow integral %.5f (%.3f%%), final level %.4f m (outside %.3f), "
      "largest difference from quasi-static %.1f%% of full\n",
      gained, entered, 100.0 * (entered - gained) / gained, gained / kArea, kDraft,
      100.0 * largest);
}

// scenarios/flooding-cho-compartment-stream.toml on the same coarse grid: the compartment in
// a hull advancing at 0.5 m/s, the stream along its damaged side (stream sides fore and aft).
// A uniform stream's static pressure is the hydrostatic one, so the compartment still fills
// to the outside level, within a cell as at zero speed; the water balance holds as there
// (3%, the monitor's donor-alpha estimate). How fast it fills is a result (printed against
// the zero-speed fill): the shear layer over the damage and the stream's momentum change it,
// and no measurement of this case exists; the bound is only that it is still filling
// (above half full at 4 s) and has not stalled.
TEST(ChoCompartment, SimplifiedModelInAStreamStillFillsToTheOutsideLevel) {
  const auto out = seaflood::test::scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_coarse("flooding-cho-compartment-stream.toml", out));
  const auto m = seaflood::test::read_csv_table(out / "monitors.csv");
  ASSERT_GT(m.rows.size(), 1000u);
  const double full = kArea * kDraft;
  const double cell = 0.031;
  const double gained = m.at(m.rows.size() - 1, "flood.volume");
  const double entered = flow_integral(m);
  for (double t = 1.0; t <= 6.0 + 1e-9; t += 1.0) {
    std::printf(
        "stream 0.5 m/s, t %.1f s: VOF %.5f m^3 (%.1f%%), quasi-static (no stream) %.1f%%\n", t,
        volume_at(m, t), 100.0 * volume_at(m, t) / full, 100.0 * quasi_static_volume(t) / full);
  }
  std::printf("stream: gained %.5f m^3, flow integral %.5f (%.3f%%), final level %.4f m\n", gained,
              entered, 100.0 * (entered - gained) / gained, gained / kArea);
  EXPECT_NEAR(entered, gained, 0.03 * gained);
  EXPECT_NEAR(m.at(m.rows.size() - 1, "damage.vw"), gained, 1e-12);  // exact, as above
  EXPECT_GT(volume_at(m, 4.0), 0.5 * full);
  EXPECT_NEAR(gained / kArea, kDraft, cell);
}
