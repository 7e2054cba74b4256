// The box barge of Ruponen (2006) flooding with the CFD floodwater (thesis Ch. 8; issues 5
// and 6): the fast versions of scenarios/flooding-box-barge-fixed.toml (case 01, bottom
// damage, the sea as a layer under the hull) and flooding-box-barge-free.toml (case 06, side
// damage, floating free), run by the command line on coarse graded grids for their first
// seconds. What they check is what the first seconds decide:
// - the inflow against Bernoulli's law through the opening's grid faces, with the discharge
//   coefficient of a sharp-edged orifice (0.61, free-streamline theory) as resolved by the
//   VOF on two to three cells across (0.73-0.77 on the 2-D slots of flooding-vof.md): a
//   band of 0.55-0.9. A sea box at the wrong pressure, or a closed opening, fails it;
// - the water balance: the compartments gain what the damage passed. The CFD model takes
//   an opening's flow from the VOF transport's own face fluxes, so this holds to round-off
//   but for the water the compressed-air clip removes (ns::Solver::clipped_water_volume);
//   0.1%: wrong faces or signs in an opening's list, or a volume counted in the wrong
//   compartment, fail it;
// - for the free barge, the sinkage against the added weight of the water taken in
//   (-V / A_wp, the barge's 3.2 m^2 waterplane): a load of the floodwater not passed to the
//   Cummins equation, or passed twice, fails it; and the first stage's asymmetry (R21S fills
//   before R21P, the barge heels to starboard, thesis Sec. 8.4);
// - with the bubble drift, the mixture the jet leaves in DB2 clears (ns/bubble_drift.hpp).
// The long runs are recorded in docs/validation/cfd-coupling.md and flooding-vof.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"

namespace {

constexpr double kGravity = 9.81;  // hulls/box-barge/hull.toml
constexpr double kDraft = 0.5;     // m

// Runs `case_file` with `sets` into a fresh scratch folder (the test's, or `name` within it
// for a test of two runs); returns the folder and leaves the log beside it.
std::filesystem::path run_case(const std::string& case_file, const std::string& sets,
                               const std::string& name = "") {
  auto out = seaflood::test::scratch_dir(name);
  std::filesystem::remove_all(out);
  const std::string command = std::string(SEAFLOOD_CLI) + " run " + SEAFLOOD_SOURCE_DIR +
                              "/scenarios/" + case_file + " --out " + out.string() + " " + sets +
                              " > " + out.string() + ".log 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

// The grid faces' area of an opening, as the run's log reports it ("NAME N faces, A m^2").
double faces_area(const std::filesystem::path& out, const std::string& opening) {
  std::ifstream in(out.string() + ".log");
  std::stringstream s;
  s << in.rdbuf();
  const std::string log = s.str();
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(opening + " [0-9]+ faces, ([0-9.e+-]+) m\\^2"))) {
    ADD_FAILURE() << "no face area of " << opening << " in the log";
    return 0.0;
  }
  return std::stod(m[1].str());
}

// The first row at or after `time`.
std::size_t row_at(const seaflood::test::CsvTable& t, double time) {
  std::size_t r = 0;
  while (r + 1 < t.rows.size() && t.at(r, "t") < time - 1e-9) ++r;
  return r;
}

double sum_volumes(const seaflood::test::CsvTable& t, std::size_t r,
                   std::initializer_list<const char*> compartments) {
  double v = 0.0;
  for (const char* c : compartments) v += t.at(r, std::string(c) + ".volume_m3");
  return v;
}

// Case 01, fixed: 25 mm x 25 mm in DB2's bottom, 0.5 m under the sea's surface; 1.5 s on
// 25 mm cells at the openings graded to 75 mm (23,460 cells). Measured: Cd 0.753 (the mean
// over the coupling step at 1 s), balance within 1e-6.
TEST(BoxBarge, FixedBargeTakesInItsBottomDamagesBernoulliFlowFromTheSeaLayer) {
  const auto out = run_case("flooding-box-barge-fixed.toml",
                            "--set time.end=1.5 --set floodwater.cfd.opening_cell_m=0.025 "
                            "--set floodwater.cfd.cell_m=0.075 --set time.vtk_every=0");
  const auto f = seaflood::test::read_csv_table(out / "flooding.csv");
  ASSERT_GE(f.rows.size(), 4u);
  const std::size_t last = f.rows.size() - 1;
  const double area = faces_area(out, "damage_case01_db2_bottom");
  // The head: the sea's surface over the bottom; DB2's water stays below a tenth of it.
  const double bernoulli = area * std::sqrt(2.0 * kGravity * kDraft);
  const std::size_t r1 = row_at(f, 1.0);
  const double cd = f.at(r1, "damage_case01_db2_bottom.flow_m3s") / bernoulli;
  std::printf("faces %.6f m^2, Cd %.3f at 1 s\n", area, cd);
  EXPECT_GT(cd, 0.55);
  EXPECT_LT(cd, 0.9);
  const double gained =
      sum_volumes(f, last, {"DB1", "DB2", "R11", "R12", "R21", "R21P", "R21S", "R22"});
  const double entered = f.at(last, "damage_case01_db2_bottom.volume_m3");
  std::printf("gained %.9f m^3, the damage passed %.9f m^3\n", gained, entered);
  EXPECT_NEAR(gained, entered, 1e-3 * gained);
}

// Case 06, floating free: 60 mm x 40 mm in R21S's side, its centre 0.25 m under the sea's
// surface; 2 s on 30 mm cells at the openings graded to 75 mm (16,368 cells). Measured:
// Cd 0.73, heave -2.41 mm against -V / A_wp = -2.43 mm at 2 s, R21S 1.73 L and R21P 0.12 L
// at 1 s.
TEST(BoxBarge, FreeBargeSinksUnderTheWaterItTakesInAndHeelsToTheDamage) {
  const auto out = run_case("flooding-box-barge-free.toml",
                            "--set time.end=2 --set floodwater.cfd.opening_cell_m=0.03 "
                            "--set floodwater.cfd.cell_m=0.075 --set time.vtk_every=0");
  const auto f = seaflood::test::read_csv_table(out / "flooding.csv");
  const auto m = seaflood::test::read_csv_table(out / "motions.csv");
  ASSERT_GE(f.rows.size(), 10u);
  const std::size_t last = f.rows.size() - 1, r1 = row_at(f, 1.0);
  const auto rooms = {"R11", "R12", "R21", "R21P", "R21S", "R22"};

  // The inflow over the first second (the sinkage is a millimetre: the head stays 0.25 m).
  const double area = faces_area(out, "damage_case06_r21s_side");
  const double cd = sum_volumes(f, r1, rooms) /
                    (f.at(r1, "t") * area * std::sqrt(2.0 * kGravity * (kDraft - 0.25)));
  std::printf("faces %.6f m^2, mean Cd %.3f over the first second\n", area, cd);
  EXPECT_GT(cd, 0.55);
  EXPECT_LT(cd, 0.9);
  const double gained = sum_volumes(f, last, rooms);
  const double entered = f.at(last, "damage_case06_r21s_side.volume_m3");
  EXPECT_NEAR(gained, entered, 1e-3 * gained);

  // The sinkage: the added weight's static one, -V / A_wp. The water comes in at a steady
  // rate; a ramp load on the heave oscillator (about 3.6 rad/s) overshoots its static
  // response by at most rate / omega, 0.33 mm or 14% at 2 s: a 20% band.
  const double waterplane = 4.0 * 0.8;
  const double static_sinkage = -gained / waterplane;
  const double heave = m.at(m.rows.size() - 1, "heave");
  std::printf("heave %.5f m against -V/A_wp %.5f m at %.1f s\n", heave, static_sinkage,
              m.at(m.rows.size() - 1, "t"));
  EXPECT_NEAR(heave, static_sinkage, 0.2 * std::abs(static_sinkage));

  // The first stage is asymmetric: the jet fills R21S first, and the barge heels towards
  // the damage (starboard down: positive roll in ship axes, x forward, y to port).
  EXPECT_GT(f.at(r1, "R21S.volume_m3"), 3.0 * f.at(r1, "R21P.volume_m3"));
  EXPECT_GT(m.at(m.rows.size() - 1, "roll_deg"), 0.1);
}

}  // namespace

// The water/air mixture the damage's jet leaves in DB2, without and with the bubble drift
// (docs/validation/flooding-vof.md, "Bubble drift"), 2 s on the grid of the first test,
// counted by tools/mixture_report.py from the runs' snapshots (cells of 0.02 < alpha < 0.98).
// Without the drift the one-fluid model keeps the air the jet carries down: nearly all of
// DB2 is mixed (measured 2,284 of its 2,520 cells), as all of it is from 3 s on. With it the
// air rises out of all but the jet's column and the rows at the surface (807). Half is a
// wide margin between the two; a drift that did not reach the solver, or moved no water,
// fails it. The inflow is set by the head, not by the mixing: within 2% (measured 0.17%).
TEST(BoxBarge, BubbleDriftClearsTheMixtureTheJetLeavesInDB2) {
  const std::string sets =
      "--set time.end=2 --set floodwater.cfd.opening_cell_m=0.025 "
      "--set floodwater.cfd.cell_m=0.075 --set time.vtk_every=2 ";
  const auto off = run_case("flooding-box-barge-fixed.toml", sets, "off");
  const auto on = run_case("flooding-box-barge-fixed.toml",
                           sets + "--set floodwater.cfd.bubble_rise_m_s=0.25", "on");
  auto mixed_in_db2 = [](const std::filesystem::path& out) {
    const std::string table = out.string() + "-mixture.csv";
    const std::string command = std::string(SEAFLOOD_SOURCE_DIR) + "/tools/mixture_report.py " +
                                (out / "vtk" / "fields_000001.vtr").string() + " --compartments " +
                                SEAFLOOD_SOURCE_DIR + "/hulls/box-barge/compartments.toml --out " +
                                table;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(table);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> cells;
      std::istringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      if (cells.size() == 7 && cells[2] == "DB2") return std::stoi(cells[4]);
    }
    ADD_FAILURE() << "no DB2 row in " << table;
    return -1;
  };
  const int without = mixed_in_db2(off), with = mixed_in_db2(on);
  std::printf("DB2's mixed cells at 2 s: %d without the drift, %d with it\n", without, with);
  EXPECT_GT(without, 2000);  // of 2,520: the emulsion
  EXPECT_LT(with, without / 2);
  const auto f_off = seaflood::test::read_csv_table(off / "flooding.csv");
  const auto f_on = seaflood::test::read_csv_table(on / "flooding.csv");
  const double in_off = f_off.at(f_off.rows.size() - 1, "damage_case01_db2_bottom.volume_m3");
  const double in_on = f_on.at(f_on.rows.size() - 1, "damage_case01_db2_bottom.volume_m3");
  EXPECT_NEAR(in_on, in_off, 0.02 * in_off);
}
