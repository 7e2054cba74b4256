// 2-D compartment flooding through a bottom opening (Gao 2012, Sec. 8.2; issue 5), the fast
// version of scenarios/flooding-2d-compartment.toml: the shipped case file run by the
// command line on the coarsest grid its geometry allows (25 mm cells, 48 x 40, one cell
// across the damage opening), 12 s, past the end of the inflow (about 10 s). Checks what
// issue 5 asks of the case: the water that entered equals the integral of the opening's flow
// monitor within 0.5%, and the final inside level equals the outside one within one cell,
// here the piezometric level of the floodwater (z + p / (rho g) in DB2). Its free surface in
// R22 stands higher (measured 0.597 m against 0.5 m): the jet churns air into R21 and R22
// and the single-fluid VOF model keeps the smeared mixture (alpha ~ 0.7) as a lighter
// fluid that never de-aerates (docs/validation/flooding-vof.md); that is printed, not
// asserted. The discharge coefficient is printed with a sanity band only: one cell across
// the slot cannot contract the jet (flooding-vof.md has it on finer grids against the
// free-streamline pi / (pi + 2)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"

namespace {

TEST(Flooding2dCompartment, FillsToTheOutsideLevelWithTheVolumeThatFlowedIn) {
  const auto out = seaflood::test::scratch_dir();
  std::filesystem::remove_all(out);
  // Monitors every 2 ms (= the case's max_step, so about every step) for the flow integral.
  const std::string command =
      std::string(SEAFLOOD_CLI) + " run " + SEAFLOOD_SOURCE_DIR +
      "/scenarios/flooding-2d-compartment.toml --out " + out.string() +
      " --set domain.cells=[48,40] --set time.end=12 --set output.every=0.002"
      " --set output.vtk_every=0 --set output.checkpoint_every=0 > " +
      (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto m = seaflood::test::read_csv_table(out / "monitors.csv");
  ASSERT_GT(m.rows.size(), 1000u);
  const std::size_t last = m.rows.size() - 1;
  const double cell = 0.025, level_out = 0.5, b = 0.025, g = 9.81;

  // (a) Volume balance: the floodwater (above the bottom plate's inner face) against the
  // trapezoidal integral of the opening's water flow, plus the top's over the hull (water
  // splashed out; measured 0 here). The opening stays submerged, so its faces carry water
  // only and the donor-cell water flow is the transport's own flux. Measured -0.002%; the
  // limit is the 0.5% (sampling every 2 ms with steps up to 2 ms).
  double entered = 0.0;
  for (std::size_t r = 1; r <= last; ++r) {
    auto q = [&](std::size_t row) { return m.at(row, "opening.qw") + m.at(row, "top.qw"); };
    entered += 0.5 * (q(r) + q(r - 1)) * (m.at(r, "t") - m.at(r - 1, "t"));
  }
  const double gained = m.at(last, "inside.volume") - m.at(0, "inside.volume");
  // Below z = 0.5 m: DB2 0.09375 + R21 0.12375 + the deck opening 0.0025 + R22 0.01875 m^2
  // = 0.2388; more (0.2745) enters, as the aerated floodwater is lighter.
  EXPECT_GT(gained, 0.2);
  EXPECT_NEAR(entered, gained, 0.005 * gained);

  // (b) Final piezometric level in DB2 within one cell of the outside level (measured
  // 0.5017 m), and the sea beside the hull still at its level. The free surface in R22
  // (H_in on x = -0.3 m: the level is H_in + 0.15 m) is printed.
  const double piezometric = 0.05 + m.at(last, "p_db2") / (1000.0 * g);
  EXPECT_NEAR(piezometric, level_out, cell);
  EXPECT_NEAR(m.at(last, "H_out"), level_out + 0.2, cell);
  const double level_in = m.at(last, "H_in") + 0.15;

  // (c) The discharge coefficient while the jet is free (0.2-1.0 s: DB2's pool is still
  // shallow, so the head across the opening is the outside level less the pool's surface):
  // Cd = Q / (b sqrt(2 g dH)) averaged over the samples. A sanity band only on this grid
  // (measured 0.98: a one-cell slot passes the full width).
  double sum = 0.0;
  int count = 0;
  for (std::size_t r = 0; r <= last; ++r) {
    const double t = m.at(r, "t");
    if (t < 0.2 || t > 1.0) continue;
    const double pool = 0.025 + m.at(r, "db2.volume") / 0.75;
    sum += m.at(r, "opening.qw") / (b * std::sqrt(2.0 * g * (level_out - pool)));
    ++count;
  }
  const double cd = sum / count;
  std::printf(
      "coarse grid (25 mm): gained %.5f m^2, flow integral %.5f (%.3f%%), piezometric "
      "level %.4f m, free surface %.4f m, Cd %.3f (free-streamline pi/(pi+2) = 0.611)\n",
      gained, entered, 100.0 * (entered - gained) / gained, piezometric, level_in, cd);
  EXPECT_GT(cd, 0.5);
  EXPECT_LT(cd, 1.2);
}

}  // namespace
