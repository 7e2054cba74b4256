// `seaflood run` on a tank case: a restarted run ends bit-identical to an uninterrupted
// one; an existing run folder is not overwritten; bad input exits 2 naming file and key;
// tools/mixture_report.py reads the snapshots a run writes.
#include <gtest/gtest.h>

#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"
#include "tests/tools/cli_runner.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Run = seaflood::test::CliRun;
Run run(const std::string& args) { return seaflood::test::run_cli(args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kCase = std::string(SEAFLOOD_SOURCE_DIR) + "/scenarios/tank-at-rest.toml";
// A small, short version of the shipped case.
const std::string kSmall = " --set domain.cells=[16,16] --set output.vtk_every=0.1";

}  // namespace

TEST(CliRun, RestartEqualsUninterruptedRun) {
  const auto base = seaflood::test::scratch_dir();
  fs::remove_all(base);
  const auto a = base / "a", b = base / "b";
  ASSERT_EQ(run("run " + kCase + " --out " + a.string() + kSmall + " --set time.end=0.3").status,
            0);
  ASSERT_EQ(run("run " + kCase + " --out " + b.string() + kSmall + " --set time.end=0.1").status,
            0);
  const auto r =
      run("run " + kCase + " --out " + b.string() + kSmall + " --set time.end=0.3 --restart");
  ASSERT_EQ(r.status, 0) << r.output;
  // Bitwise: the checkpoint holds the raw doubles of every field.
  EXPECT_EQ(slurp(a / "checkpoint.bin"), slurp(b / "checkpoint.bin"));
  EXPECT_EQ(slurp(a / "monitors.csv"), slurp(b / "monitors.csv"));
  EXPECT_EQ(slurp(a / "fields.pvd"), slurp(b / "fields.pvd"));
  EXPECT_TRUE(fs::exists(a / "resolved.toml"));
  EXPECT_TRUE(fs::exists(a / "vtk/fields_000003.vtr"));
  // A second run into the same folder is refused: nothing computed is overwritten.
  const auto again = run("run " + kCase + " --out " + a.string() + kSmall + " --set time.end=0.3");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.output.find("--restart"), std::string::npos) << again.output;
}

TEST(CliRun, BadCaseNamesFileAndKey) {
  const auto dir = seaflood::test::scratch_dir("out");
  fs::remove_all(dir);
  auto r = run("run " + kCase + " --out " + dir.string() + " --set numerics.courant=-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("numerics.courant"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "monitors.csv"));
  r = run("run " + kCase + " --out " + dir.string() + " --set numerics.scheme=hric");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("numerics.scheme"), std::string::npos) << r.output;
  EXPECT_EQ(run("run --help").status, 0);
}

// tools/mixture_report.py on a small dam break's snapshots: the water it sums from the
// snapshots is the run's own volume monitor (the same alpha and cell volumes, so to the
// printed digits), the still column at t = 0 has no mixed cell and the breaking flow has
// some; a malformed box is refused.
TEST(CliRun, MixtureReportSumsTheSnapshotsWater) {
  const auto dir = seaflood::test::scratch_dir("mixture");
  fs::remove_all(dir);
  const std::string dam = std::string(SEAFLOOD_SOURCE_DIR) + "/scenarios/dambreak-zhou-2d.toml";
  ASSERT_EQ(run("run " + dam + " --out " + dir.string() +
                " --set domain.cells=[40,24] --set output.vtk_every=0.25 --set time.end=0.5")
                .status,
            0);
  const std::string script = std::string(SEAFLOOD_SOURCE_DIR) + "/tools/mixture_report.py";
  const fs::path table = dir / "mixture.csv";
  ASSERT_EQ(std::system((script + " " + dir.string() + " --out " + table.string()).c_str()), 0);
  const auto monitors = seaflood::test::read_csv_table(dir / "monitors.csv");
  const double volume = monitors.at(monitors.rows.size() - 1, "volume");
  std::ifstream in(table);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "file,t_s,box,cells,mixed_cells,water_m3,water_in_mixed_m3");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 3u);  // t = 0, 0.25, 0.5
  EXPECT_EQ(rows[0][4], "0");
  EXPECT_GT(std::stoi(rows[2][4]), 0);
  for (const auto& r : rows) EXPECT_NEAR(std::stod(r[5]), volume, 1e-6 * volume) << r[1];
  EXPECT_NE(std::system((script + " " + dir.string() + " --box x=0,1 >/dev/null 2>&1").c_str()), 0);
}
