// 2-D compartment flooding through a bottom opening (Gao 2012, Sec. 8.2; issue 5), the fast
// version of scenarios/flooding-2d-compartment.toml: the shipped case file run by the
// command line on the coarsest grid its geometry allows (25 mm cells, 48 x 40, one cell
// across the damage opening), 12 s, past the end of the inflow (about 10 s). Checks what
// issue 5 asks of the case: the water that entered equals the integral of the opening's flow
// monitor within 0.5%, and the final inside level equals the outside one within one cell,
// here the piezometric level of the floodwater (z + p / (rho g) in DB2). Its free surface in
// R22 stands higher (measured 0.606 m against 0.5 m): the jet churns air into R21 and R22
// and the single-fluid VOF model keeps the smeared mixture (alpha ~ 0.7) as a lighter
// fluid that never de-aerates (docs/validation/flooding-vof.md); that is printed, not
// asserted. The discharge coefficient is printed with a sanity band only: one cell across
// the slot barely resolves the jet's contraction; a second test checks it on the case's own
// grid, 3 cells across (flooding-vof.md has it on finer grids against the free-streamline
// pi / (pi + 2)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"

namespace {

constexpr double kLevelOut = 0.5, kSlot = 0.025, kGravity = 9.81;

// Runs the shipped case on nx x nz cells to `end` s with monitors every `every` s.
seaflood::test::CsvTable run_case(const std::string& cells, double end, double every) {
  const auto out = seaflood::test::scratch_dir();
  std::filesystem::remove_all(out);
  const std::string command = std::string(SEAFLOOD_CLI) + " run " + SEAFLOOD_SOURCE_DIR +
                              "/scenarios/flooding-2d-compartment.toml --out " + out.string() +
                              " --set domain.cells=" + cells +
                              " --set time.end=" + std::to_string(end) +
                              " --set output.every=" + std::to_string(every) +
                              " --set output.vtk_every=0 --set output.checkpoint_every=0 > " +
                              (out.string() + ".log") + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return seaflood::test::read_csv_table(out / "monitors.csv");
}

// The discharge coefficient while the jet is free (0.2-1.0 s: DB2's pool is still shallow,
// so the head across the opening is the outside level less the pool's surface): Cd = Q / (b
// sqrt(2 g dH)) averaged over the samples.
double free_jet_discharge_coefficient(const seaflood::test::CsvTable& m) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    const double t = m.at(r, "t");
    if (t < 0.2 || t > 1.0) continue;
    const double pool = 0.025 + m.at(r, "db2.volume") / 0.75;
    sum += m.at(r, "opening.qw") / (kSlot * std::sqrt(2.0 * kGravity * (kLevelOut - pool)));
    ++count;
  }
  return count > 0 ? sum / count : std::nan("");
}

TEST(Flooding2dCompartment, FillsToTheOutsideLevelWithTheVolumeThatFlowedIn) {
  // Monitors every 2 ms (= the case's max_step, so about every step) for the flow integral.
  const auto m = run_case("[48,40]", 12.0, 0.002);
  ASSERT_GT(m.rows.size(), 1000u);
  const std::size_t last = m.rows.size() - 1;
  const double cell = 0.025, level_out = kLevelOut, g = kGravity;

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

  // (c) The discharge coefficient of the free jet: a sanity band only on this grid, one cell
  // across the slot (measured 0.73).
  const double cd = free_jet_discharge_coefficient(m);
  std::printf(
      "coarse grid (25 mm): gained %.5f m^2, flow integral %.5f (%.3f%%), piezometric "
      "level %.4f m, free surface %.4f m, Cd %.3f (free-streamline pi/(pi+2) = 0.611)\n",
      gained, entered, 100.0 * (entered - gained) / gained, piezometric, level_in, cd);
  EXPECT_GT(cd, 0.5);
  EXPECT_LT(cd, 1.2);
}

// The jet contracts at the slot's sharp entry. The case's own grid (8.33 mm, 3 cells across
// the 25 mm slot in the 25 mm bottom plate, L/b = 1), 1 s. A sharp-edged entrance contracts a
// jet to 0.61 of its width (the free-streamline pi / (pi + 2)); in a slot as deep as it is
// wide the jet partly reattaches (short-tube coefficients 0.7-0.8), so 0.6-0.85. Measured
// 0.75. Before the corner fix of the momentum advection (ns/momentum.cpp: the fluid that
// passes a wall's convex corner carries the wall's velocity, 0, not the face's own), the
// flow turned the corner without separating and this case gave 0.92, and a slot 20 cells
// across in a 5 mm plate 0.94 (docs/validation/flooding-vof.md).
TEST(Flooding2dCompartment, TheJetContractsAtTheSlotsSharpEntry) {
  const auto m = run_case("[144,120]", 1.0, 0.005);
  const double cd = free_jet_discharge_coefficient(m);
  std::printf("case grid (8.33 mm, 3 cells across the slot): Cd %.3f over 0.2-1.0 s\n", cd);
  EXPECT_GT(cd, 0.6);
  EXPECT_LT(cd, 0.85);
}

}  // namespace
