// Tank case files: every scenario in scenarios/ of kind "tank" reads; resolved.toml reads
// back to the same case; bad input names the file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "coupling/tank_scenario.hpp"
#include "tests/scratch_dir.hpp"

namespace fs = std::filesystem;
using seaflood::core::InputError;
using namespace seaflood::coupling;

namespace {

fs::path write_case(const std::string& name, const std::string& text) {
  const auto dir = seaflood::test::scratch_dir();
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kMinimal =
    "kind = \"tank\"\n"
    "[domain]\n"
    "x = [0.0, 1.0]\n"
    "z = [0.0, 0.5]\n"
    "cells = [10, 5]\n"
    "[[water]]\n"
    "x = [0.0, 0.4]\n"
    "z = [0.0, 0.2]\n"
    "[time]\n"
    "end = 0.1\n"
    "[[monitor]]\n"
    "name = \"H\"\n"
    "kind = \"height\"\n"
    "x = 0.3\n";

void expect_error(const std::string& text, int line, const std::string& key) {
  const auto path = write_case("bad.toml", text);
  try {
    read_tank_scenario(path);
    FAIL() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TankScenario, AllShippedTankCasesRead) {
  int tanks = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".toml" || scenario_kind(entry.path()) != "tank") continue;
    const auto s = read_tank_scenario(entry.path());
    EXPECT_GT(s.end_time, 0.0) << entry.path();
    EXPECT_FALSE(s.monitors.empty()) << entry.path();
    ++tanks;
  }
  EXPECT_GE(tanks, 4);
}

TEST(TankScenario, ResolvedTomlReadsBackTheSame) {
  const auto s =
      read_tank_scenario(fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/sloshing-liulin-0583.toml");
  const auto path = write_case("resolved.toml", resolved_toml(s));
  const auto r = read_tank_scenario(path);
  EXPECT_EQ(r.cells, s.cells);
  EXPECT_EQ(r.lower, s.lower);
  EXPECT_EQ(r.upper, s.upper);
  EXPECT_EQ(r.motion.type, "horizontal_oscillation");
  EXPECT_DOUBLE_EQ(r.motion.omega, s.motion.omega);
  EXPECT_DOUBLE_EQ(r.time_step.courant_limit, s.time_step.courant_limit);
  EXPECT_DOUBLE_EQ(r.output_every, s.output_every);
  ASSERT_EQ(r.monitors.size(), s.monitors.size());
  EXPECT_DOUBLE_EQ(r.monitors[2].point.x(), 0.55);
  // The same document but for the comment naming the file it was read from.
  auto body = [](const std::string& text) { return text.substr(text.find("kind = ")); };
  EXPECT_EQ(body(resolved_toml(r)), body(resolved_toml(s)));
}

// A case with stream sides (scenarios/flooding-cho-compartment-stream.toml) writes its
// stream back, and the written document reads back to itself.
TEST(TankScenario, StreamSidesReadBackTheSame) {
  const auto s = read_tank_scenario(fs::path(SEAFLOOD_SOURCE_DIR) /
                                    "scenarios/flooding-cho-compartment-stream.toml");
  EXPECT_TRUE(s.boundaries.stream[0]);
  EXPECT_TRUE(s.boundaries.stream[1]);
  EXPECT_FALSE(s.boundaries.stream[2]);
  EXPECT_EQ(s.boundaries.kind[0], seaflood::ns::BoundaryKind::kHydrostatic);
  EXPECT_DOUBLE_EQ(s.boundaries.stream_velocity[0], -0.5);
  EXPECT_DOUBLE_EQ(s.boundaries.stream_ramp, 0.5);
  const auto r = read_tank_scenario(write_case("stream.toml", resolved_toml(s)));
  EXPECT_EQ(r.boundaries.stream, s.boundaries.stream);
  EXPECT_EQ(r.boundaries.stream_velocity, s.boundaries.stream_velocity);
  auto body = [](const std::string& text) { return text.substr(text.find("kind = ")); };
  EXPECT_EQ(body(resolved_toml(r)), body(resolved_toml(s)));
}

TEST(TankScenario, OverridesApply) {
  const auto path = write_case("ok.toml", kMinimal);
  const auto s = read_tank_scenario(path, {"time.end=0.5", "numerics.courant=0.1"});
  EXPECT_DOUBLE_EQ(s.end_time, 0.5);
  EXPECT_DOUBLE_EQ(s.time_step.courant_limit, 0.1);
  EXPECT_EQ(s.cells[1], 1);  // 2-D
}

// The bubbles' drift (ns/bubble_drift.hpp): off unless asked, then in the NS case and in
// resolved.toml.
TEST(TankScenario, BubbleRiseReachesTheSolverAndResolvedToml) {
  const auto path = write_case("ok.toml", kMinimal);
  EXPECT_EQ(read_tank_scenario(path).bubble_drift.slip_speed, 0.0);
  const auto s = read_tank_scenario(path, {"numerics.bubble_rise_m_s=0.25"});
  EXPECT_EQ(s.bubble_drift.slip_speed, 0.25);
  EXPECT_EQ(s.ns_case().bubble_drift.slip_speed, 0.25);
  EXPECT_NE(resolved_toml(s).find("bubble_rise_m_s = 0.25"), std::string::npos);
}

TEST(TankScenario, BadInputNamesFileLineKey) {
  const std::string base = kMinimal;
  expect_error(base + "colour = 3\n", 15, "monitor.colour");
  std::string probe = base;
  probe.replace(probe.find("x = 0.3"), 7, "x = 1.3");
  expect_error(probe, 14, "monitor.x");
  expect_error(base + "[numerics]\ncourant = 0.0\n", 16, "numerics.courant");
  expect_error(base + "[numerics]\nair_courant = 1.5\n", 16, "numerics.air_courant");
  expect_error(base + "[numerics]\nbubble_rise_m_s = -0.1\n", 16, "numerics.bubble_rise_m_s");
  expect_error(base + "[numerics]\npressure_solver = \"gauss\"\n", 16, "numerics.pressure_solver");
  expect_error(base + "[boundaries]\nz_max = \"open\"\n", 16, "boundaries.z_max");
  std::string order = base;
  order.replace(order.find("x = [0.0, 1.0]"), 14, "x = [1.0, 0.0]");
  expect_error(order, 3, "domain.x");
}

namespace {

// kMinimal with an open side, a VOF scheme and the load, water and flow monitors.
const char* kOpenSide =
    "kind = \"tank\"\n"
    "[domain]\n"
    "x = [0.0, 1.0]\n"
    "z = [0.0, 1.0]\n"
    "cells = [20, 20]\n"
    "[boundaries]\n"
    "x_max = \"hydrostatic\"\n"
    "x_max_level = 0.5\n"
    "z_max = \"atmosphere\"\n"
    "[[water]]\n"
    "x = [0.0, 1.0]\n"
    "z = [0.0, 0.5]\n"
    "[[solid]]\n"
    "x = [0.0, 0.1]\n"
    "z = [0.0, 0.1]\n"
    "[numerics]\n"
    "vof_scheme = \"hric\"\n"
    "[time]\n"
    "end = 0.1\n"
    "[[monitor]]\n"
    "name = \"left\"\n"
    "kind = \"wall_load\"\n"
    "side = \"x_min\"\n"
    "about = [0.0, 0.0]\n"
    "[[monitor]]\n"
    "name = \"w\"\n"
    "kind = \"water\"\n"
    "[[monitor]]\n"
    "name = \"sea\"\n"
    "kind = \"flow\"\n"
    "side = \"x_max\"\n"
    "z = [0.0, 0.5]\n";

}  // namespace

TEST(TankScenario, OpenSideSchemeAndLoadMonitorsReadAndEvaluate) {
  const auto s = read_tank_scenario(write_case("open.toml", kOpenSide));
  EXPECT_EQ(s.boundaries.kind[1], seaflood::ns::BoundaryKind::kHydrostatic);
  EXPECT_DOUBLE_EQ(s.boundaries.level[1], 0.5);
  EXPECT_EQ(s.vof_scheme, seaflood::ns::CicsamAdvection::FaceScheme::kHric);
  EXPECT_EQ(s.vof_time, seaflood::ns::CicsamAdvection::TimeScheme::kExplicit);  // the default
  EXPECT_EQ(s.boundaries.inflow, seaflood::ns::OpenInflow::kTotalPressure);     // the default
  {
    std::string st = kOpenSide;
    st.replace(st.find("x_max_level = 0.5"), 17, "x_max_level = 0.5\nopen_inflow = \"static\"");
    const auto c = read_tank_scenario(write_case("static.toml", st));
    EXPECT_EQ(c.ns_case().boundaries.inflow, seaflood::ns::OpenInflow::kStatic);
    const auto r = read_tank_scenario(write_case("static-resolved.toml", resolved_toml(c)));
    EXPECT_EQ(r.boundaries.inflow, seaflood::ns::OpenInflow::kStatic);
  }
  {
    std::string cn = kOpenSide;
    cn.replace(cn.find("vof_scheme = \"hric\""), 19, "vof_time = \"crank_nicolson\"");
    const auto c = read_tank_scenario(write_case("cn.toml", cn));
    EXPECT_EQ(c.vof_time, seaflood::ns::CicsamAdvection::TimeScheme::kCrankNicolson);
    EXPECT_EQ(c.ns_case().vof_time, seaflood::ns::CicsamAdvection::TimeScheme::kCrankNicolson);
    const auto r = read_tank_scenario(write_case("cn-resolved.toml", resolved_toml(c)));
    EXPECT_EQ(r.vof_time, seaflood::ns::CicsamAdvection::TimeScheme::kCrankNicolson);
  }
  EXPECT_EQ(s.forcing_time, seaflood::ns::ForcingTime::kStepStart);  // the default
  {
    std::string end = kOpenSide;
    end.replace(end.find("vof_scheme = \"hric\""), 19, "forcing = \"step_end\"");
    const auto c = read_tank_scenario(write_case("end.toml", end));
    EXPECT_EQ(c.ns_case().forcing_time, seaflood::ns::ForcingTime::kStepEnd);
    const auto r = read_tank_scenario(write_case("end-resolved.toml", resolved_toml(c)));
    EXPECT_EQ(r.forcing_time, seaflood::ns::ForcingTime::kStepEnd);
  }
  ASSERT_EQ(s.solids.size(), 1u);
  const std::vector<std::string> columns{"left.fx", "left.fz", "left.my", "w.volume", "w.xc",
                                         "w.zc",    "sea.q",   "sea.qw",  "sea.vw"};
  EXPECT_EQ(monitor_columns(s), columns);
  // Read back from resolved.toml: the same document.
  const auto r = read_tank_scenario(write_case("open-resolved.toml", resolved_toml(s)));
  auto body = [](const std::string& text) { return text.substr(text.find("kind = ")); };
  EXPECT_EQ(body(resolved_toml(r)), body(resolved_toml(s)));

  // At t = 0 the tank is at rest at the outside level: the left wall (0.1 m to 1 m, above
  // the solid corner block) carries the hydrostatic load, computed from the t = 0 pressure.
  seaflood::ns::Solver solver(s.ns_case());
  const auto v = evaluate_monitors(s, solver);
  ASSERT_EQ(v.size(), columns.size());
  const double rg = 1000.0 * 9.81, air = 1.0 * 9.81 * 0.5;  // air column above the water
  const double force = rg * 0.4 * 0.4 / 2 + air * 0.4 + 9.81 * 0.5 * 0.5 / 2;
  EXPECT_NEAR(v[0], -force, 1e-6 * force);
  EXPECT_NEAR(v[1], 0.0, 1e-9);
  // Water: 1 x 0.5 less the 0.1 x 0.1 block; centroid from the moments.
  const double volume = 0.5 - 0.01;
  EXPECT_NEAR(v[3], volume, 1e-10);
  EXPECT_NEAR(v[4], (0.5 * 0.5 - 0.01 * 0.05) / volume, 1e-10);
  EXPECT_NEAR(v[5], (0.5 * 0.25 - 0.01 * 0.05) / volume, 1e-10);
  EXPECT_NEAR(v[6], 0.0, 1e-12);
  EXPECT_NEAR(v[7], 0.0, 1e-12);
  EXPECT_EQ(v[8], 0.0);  // nothing passed yet
}

TEST(TankScenario, OpenSideBadInputNamesFileLineKey) {
  const std::string base = kOpenSide;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  expect_error(with("vof_scheme = \"hric\"", "vof_scheme = \"plic\""), 17, "numerics.vof_scheme");
  expect_error(with("vof_scheme = \"hric\"", "vof_scheme = \"hric\"\nvof_time = \"rk4\""), 18,
               "numerics.vof_time");
  expect_error(with("vof_scheme = \"hric\"", "vof_scheme = \"hric\"\nforcing = \"late\""), 18,
               "numerics.forcing");
  expect_error(with("x_max_level = 0.5\n", ""), 7, "boundaries.x_max");
  expect_error(with("x_max = \"hydrostatic\"", "x_max = \"no_slip\""), 8, "boundaries.x_max_level");
  expect_error(with("x_max_level = 0.5", "x_max_level = 1.5"), 8, "boundaries.x_max_level");
  expect_error(with("z_max = \"atmosphere\"", "z_max = \"hydrostatic\""), 9, "boundaries.z_max");
  expect_error(with("x_max_level = 0.5", "x_max_level = 0.5\nopen_inflow = \"dynamic\""), 9,
               "boundaries.open_inflow");
  expect_error(with("side = \"x_max\"", "side = \"z_min\""), 31, "monitor.side");
  expect_error(with("about = [0.0, 0.0]", "about = [0.0, 0.0, 0.0]"), 24, "monitor.about");
  expect_error(with("kind = \"water\"", "kind = \"waters\""), 27, "monitor.kind");
  // Stream sides (the uniform stream of a ship at speed): the stream's velocity is required
  // with one, refused without one, and is [u, v].
  const std::string stream = with("x_max = \"hydrostatic\"", "x_max = \"stream\"");
  expect_error(stream, 6, "boundaries.stream_velocity_m_s");
  expect_error(with("x_max_level = 0.5", "x_max_level = 0.5\nstream_velocity_m_s = [-1.0, 0.0]"), 9,
               "boundaries.stream_velocity_m_s");
  const std::string one = "x_max_level = 0.5\nstream_velocity_m_s = [-1.0]";
  expect_error(std::string(stream).replace(stream.find("x_max_level = 0.5"), 17, one), 9,
               "boundaries.stream_velocity_m_s");
  const std::string ramp =
      "x_max_level = 0.5\nstream_velocity_m_s = [-1.0, 0.0]\nstream_ramp_s = -1";
  expect_error(std::string(stream).replace(stream.find("x_max_level = 0.5"), 17, ramp), 10,
               "boundaries.stream_ramp_s");
}

// The compartment monitors of issue 5: water in a box and the flow through an opening in a
// plate (section_flow), read, written back and evaluated on a known state.
TEST(TankScenario, CompartmentWaterAndSectionFlowMonitors) {
  const std::string text =
      "kind = \"tank\"\n"
      "[domain]\n"
      "x = [0.0, 1.0]\n"
      "z = [0.0, 1.0]\n"
      "cells = [10, 10]\n"
      "[[water]]\n"
      "x = [0.0, 1.0]\n"
      "z = [0.0, 0.35]\n"
      "[[solid]]\n"  // a plate at z = 0.5-0.6 with an opening at x = 0.3-0.5
      "x = [0.0, 0.3]\n"
      "z = [0.5, 0.6]\n"
      "[[solid]]\n"
      "x = [0.5, 1.0]\n"
      "z = [0.5, 0.6]\n"
      "[time]\n"
      "end = 0.1\n"
      "[[monitor]]\n"
      "name = \"low\"\n"
      "kind = \"water\"\n"
      "x = [0.0, 0.5]\n"
      "z = [0.0, 0.2]\n"
      "[[monitor]]\n"
      "name = \"hole\"\n"
      "kind = \"section_flow\"\n"
      "normal = \"z\"\n"
      "at = 0.61\n"  // snaps to the node plane z = 0.6, the plate's upper face
      "x = [0.2, 0.9]\n";
  const auto s = read_tank_scenario(write_case("compartment.toml", text));
  const std::vector<std::string> columns{"low.volume", "low.xc",  "low.zc",
                                         "hole.q",     "hole.qw", "hole.vw"};
  EXPECT_EQ(monitor_columns(s), columns);
  const auto r = read_tank_scenario(write_case("compartment-resolved.toml", resolved_toml(s)));
  auto body = [](const std::string& t) { return t.substr(t.find("kind = ")); };
  EXPECT_EQ(body(resolved_toml(r)), body(resolved_toml(s)));

  seaflood::ns::Solver solver(s.ns_case());
  // Water in the box: cell centres x < 0.5, z < 0.2 (rows 0.05, 0.15): 0.5 x 0.2, centroid
  // (0.25, 0.1).
  auto v = evaluate_monitors(s, solver);
  ASSERT_EQ(v.size(), columns.size());
  EXPECT_NEAR(v[0], 0.1, 1e-12);
  EXPECT_NEAR(v[1], 0.25, 1e-12);
  EXPECT_NEAR(v[2], 0.1, 1e-12);
  EXPECT_NEAR(v[3], 0.0, 1e-12);  // at rest
  // A uniform upward face velocity of 2 m/s: through z = 0.6 only the opening's two
  // interior faces (x = 0.3-0.5; the plate's faces are walls) within the box: 2 x 0.2 m^2/s;
  // its donor cells (row 0.55) are dry, so the water flow is 0; made wet, all of it.
  auto& fields = solver.fields();
  fields.velocity[2].setConstant(2.0);
  v = evaluate_monitors(s, solver);
  EXPECT_NEAR(v[3], 0.4, 1e-12);
  EXPECT_NEAR(v[4], 0.0, 1e-12);
  fields.alpha.setOnes();
  v = evaluate_monitors(s, solver);
  EXPECT_NEAR(v[4], 0.4, 1e-12);
  fields.velocity[2].setConstant(-1.0);  // downwards: donor the upper cells, negative sign
  v = evaluate_monitors(s, solver);
  EXPECT_NEAR(v[3], -0.2, 1e-12);
  EXPECT_NEAR(v[4], -0.2, 1e-12);

  // Bad input: no normal, a 2-D y normal, a plane outside the domain.
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  expect_error(with("normal = \"z\"\n", ""), 22, "monitor.normal");  // the table's line
  expect_error(with("normal = \"z\"", "normal = \"y\""), 25, "monitor.normal");
  expect_error(with("at = 0.61", "at = 1.0"), 26, "monitor.at");
}

// Graded axes from node coordinates: the grid has exactly those nodes, resolved.toml
// carries them (to 12 digits), and the reader refuses nodes that do not increase, that
// disagree with the extent, or whose count disagrees with `cells`, naming the key.
TEST(TankScenario, NodeListsGiveAGradedGrid) {
  std::string graded = kMinimal;
  graded.replace(graded.find("x = [0.0, 1.0]\n"), 15,
                 "x_nodes = \"0:0.4:0.05,0.5,0.65,0.85,1.0\"\n");
  graded.replace(graded.find("cells = [10, 5]"), 15, "cells = [12, 5]");
  const auto s = read_tank_scenario(write_case("graded.toml", graded));
  const auto grid = s.grid();
  ASSERT_EQ(grid.cells(0), 12);
  const double expected[] = {0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.65, 0.85, 1.0};
  for (int i = 0; i <= 12; ++i) EXPECT_NEAR(grid.nodes(0)(i), expected[i], 1e-12) << i;
  EXPECT_NEAR(grid.nodes(2)(5), 0.5, 1e-15);  // z stays uniform
  EXPECT_DOUBLE_EQ(s.lower.x(), 0.0);
  EXPECT_DOUBLE_EQ(s.upper.x(), 1.0);
  const auto r = read_tank_scenario(write_case("graded-resolved.toml", resolved_toml(s)));
  for (int i = 0; i <= 12; ++i) EXPECT_NEAR(r.grid().nodes(0)(i), expected[i], 1e-12) << i;
  seaflood::ns::Solver solver(s.ns_case());  // the solver takes it
  EXPECT_EQ(solver.grid().cells(0), 12);

  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = graded;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::string nodes = "x_nodes = \"0:0.4:0.05,0.5,0.65,0.85,1.0\"";
  expect_error(with(nodes, "x_nodes = [0.0, 0.5, 0.4, 1.0]"), 3, "domain.x_nodes");
  expect_error(with(nodes, nodes + "\nx = [0.0, 2.0]"), 3, "domain.x_nodes");
  expect_error(with("cells = [12, 5]", "cells = [10, 5]"), 5, "domain.cells");
}

namespace {

// kMinimal with the trapped-air keys (issue 5): an [air] table and a [[vent]].
std::string with_air(const std::string& air, const std::string& vent) {
  return std::string(kMinimal) + "[air]\n" + air + "[[vent]]\n" + vent;
}
const char* kAirOk = "model = \"adiabatic\"\natmospheric_pressure_pa = 95000.0\ngamma = 1.3\n";
const char* kVentOk = "name = \"pipe\"\nat = [0.5, 0.45]\narea_m2 = 0.001\n";

}  // namespace

TEST(TankScenario, TrappedAirKeysReadAndWriteBack) {
  const auto s = read_tank_scenario(write_case("air.toml", with_air(kAirOk, kVentOk)));
  EXPECT_EQ(s.air.model, seaflood::ns::AirModel::kAdiabatic);
  EXPECT_DOUBLE_EQ(s.air.atmospheric_pressure, 95000.0);
  EXPECT_DOUBLE_EQ(s.air.gamma, 1.3);
  ASSERT_EQ(s.air.vents.size(), 1u);
  EXPECT_EQ(s.air.vents[0].name, "pipe");
  EXPECT_DOUBLE_EQ(s.air.vents[0].at.x(), 0.5);
  EXPECT_DOUBLE_EQ(s.air.vents[0].at.y(), 0.5);  // mid-slab in 2-D
  EXPECT_DOUBLE_EQ(s.air.vents[0].at.z(), 0.45);
  EXPECT_DOUBLE_EQ(s.air.vents[0].area, 0.001);
  EXPECT_DOUBLE_EQ(s.air.vents[0].discharge_coefficient, 0.6);  // the default
  // Into the NS case as plain data, and the solver finds the vent's cell.
  const auto c = s.ns_case();
  EXPECT_EQ(c.air.vents.size(), 1u);
  EXPECT_DOUBLE_EQ(c.air.polytropic_index(), 1.3);
  // resolved.toml reads back to the same document.
  const auto r = read_tank_scenario(write_case("air-resolved.toml", resolved_toml(s)));
  auto body = [](const std::string& text) { return text.substr(text.find("kind = ")); };
  EXPECT_EQ(body(resolved_toml(r)), body(resolved_toml(s)));
  EXPECT_NE(resolved_toml(s).find("model = \"adiabatic\""), std::string::npos);
  // A vent monitor: its outflow is a monitors.csv column, zero before the first step.
  const auto m = read_tank_scenario(write_case(
      "air-monitor.toml",
      with_air(kAirOk, std::string(kVentOk) + "[[monitor]]\nname = \"q\"\nkind = \"vent\"\n"
                                              "vent = \"pipe\"\n")));
  ASSERT_EQ(m.monitors.size(), 2u);
  EXPECT_EQ(m.monitors[1].vent, "pipe");
  EXPECT_EQ(monitor_columns(m).back(), "q");
  const seaflood::ns::Solver solver(m.ns_case());
  EXPECT_EQ(evaluate_monitors(m, solver).back(), 0.0);
  EXPECT_EQ(body(resolved_toml(
                read_tank_scenario(write_case("air-monitor-resolved.toml", resolved_toml(m))))),
            body(resolved_toml(m)));
  // Without [air]: incompressible, today's behaviour, written as such.
  const auto plain = read_tank_scenario(write_case("plain.toml", kMinimal));
  EXPECT_EQ(plain.air.model, seaflood::ns::AirModel::kIncompressible);
  EXPECT_TRUE(plain.air.vents.empty());
  EXPECT_NE(resolved_toml(plain).find("model = \"incompressible\""), std::string::npos);
}

TEST(TankScenario, TrappedAirBadInputNamesFileLineKey) {
  // kMinimal has 14 lines; "[air]" is line 15, its keys from 16, then "[[vent]]".
  expect_error(with_air("model = \"polytropic\"\n", kVentOk), 16, "air.model");
  expect_error(with_air("model = \"isothermal\"\ngamma = 1.4\n", kVentOk), 17, "air.gamma");
  expect_error(with_air("atmospheric_pressure_pa = -1.0\n", kVentOk), 16,
               "air.atmospheric_pressure_pa");
  expect_error(with_air("colour = 1\n", kVentOk), 16, "air.colour");
  const std::string air = "model = \"isothermal\"\n";  // line 16; [[vent]] 17; name 18
  expect_error(with_air(air, "name = \"v\"\nat = [1.5, 0.45]\narea_m2 = 0.001\n"), 19, "vent.at");
  expect_error(with_air(air, "name = \"v\"\nat = [0.5, 0.45]\narea_m2 = 0.0\n"), 20,
               "vent.area_m2");
  expect_error(with_air(air,
                        "name = \"v\"\nat = [0.5, 0.45]\narea_m2 = 0.001\n"
                        "discharge_coefficient = 1.5\n"),
               21, "vent.discharge_coefficient");
  expect_error(with_air(air, "name = \"v\"\nat = [0.5, 0.45]\narea_m2 = 0.001\nlength = 2\n"), 21,
               "vent.length");
  // A vent monitor naming no vent (kMinimal's monitor is lines 11-14; this one 21-24).
  expect_error(with_air(air, std::string(kVentOk) +
                                 "[[monitor]]\nname = \"q\"\nkind = \"vent\"\nvent = \"pip\"\n"),
               24, "monitor.vent");
  // In a solid cell.
  const std::string solid = std::string(kMinimal) +
                            "[[solid]]\nx = [0.4, 0.6]\nz = [0.3, 0.5]\n"  // lines 15-17
                            "[[vent]]\nname = \"v\"\nat = [0.5, 0.45]\narea_m2 = 0.001\n";
  expect_error(solid, 20, "vent.at");
}

// [[plate]]: a zero-thickness wall on the node plane nearest `at`, over the faces whose
// centres lie in its extent; written back into resolved.toml; a bad normal names the key.
TEST(TankScenario, PlatesBlockTheFacesOfTheirPlane) {
  std::string text = kMinimal;
  text += "[[plate]]\nnormal = \"x\"\nat = 0.51\nz = [0.0, 0.3]\n";  // x = 0.5, 3 of 5 rows
  const auto s = read_tank_scenario(write_case("plate.toml", text));
  ASSERT_EQ(s.plates.size(), 1u);
  const auto c = s.ns_case();
  EXPECT_EQ(c.grid.blocked_face_count(), 3);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.grid.is_blocked_face(0, c.grid.face_index(0, 5, 0, k)), k < 3) << k;
  }
  const auto r = read_tank_scenario(write_case("plate-resolved.toml", resolved_toml(s)));
  EXPECT_EQ(r.ns_case().grid.blocked_face_count(), 3);
  expect_error(kMinimal + std::string("[[plate]]\nnormal = \"w\"\nat = 0.5\n"), 16, "plate.normal");
}

// [waves] (issue 5's incident-wave side): the sea beyond the hydrostatic side rises and falls
// as the regular deep-water wave, calm level + (H/2) cos(K x - w t) after the ramp, and below
// the calm level the wave's pressure decays as e^{K Z} (Eq. 6.20), of which the column to
// the elevation carries rho g eta: the side adds rho g eta (e^{K Z} - 1). Echoed, it reads
// back; bad values are named by key.
TEST(TankScenario, WavesDriveTheHydrostaticSidesSea) {
  const std::string waves = "[waves]\nheight_m = 0.1\nomega_rad_s = 4.0\nramp_s = 1.0\n";
  const auto s = read_tank_scenario(write_case("waves.toml", std::string(kOpenSide) + waves));
  EXPECT_DOUBLE_EQ(s.waves.calm_level, 0.5);
  const auto c = s.ns_case();
  ASSERT_TRUE(static_cast<bool>(c.sea));
  ASSERT_TRUE(static_cast<bool>(c.sea_wave_pressure));
  const double g = 9.81, k = 16.0 / g, t = 2.3, x = 0.7;
  const double eta = 0.05 * std::cos(k * x - 4.0 * t);
  EXPECT_NEAR(c.sea(x, 0.5, t), 0.5 + eta, 1e-12);
  EXPECT_NEAR(c.sea(x, 0.5, 0.0), 0.5, 1e-12);  // ramped from calm
  const double z = 0.5 - 1.0 / k;               // one decay length under the calm level
  EXPECT_NEAR(c.sea_wave_pressure({x, 0.5, z}, t), 1000.0 * g * eta * (std::exp(-1.0) - 1.0), 1e-9);
  EXPECT_EQ(c.sea_wave_pressure({x, 0.5, 0.55}, t), 0.0);  // above the calm level: the column
  const auto r = read_tank_scenario(write_case("waves-resolved.toml", resolved_toml(s)));
  EXPECT_DOUBLE_EQ(r.waves.height, 0.1);
  EXPECT_DOUBLE_EQ(r.waves.omega, 4.0);
  EXPECT_DOUBLE_EQ(r.waves.ramp, 1.0);

  const std::string base = kOpenSide;
  const int at = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 2;
  expect_error(base + "[waves]\nheight_m = 0.1\nomega_rad_s = 4.0\nheading_deg = 90\n", at + 2,
               "waves.heading_deg");
  expect_error(base + "[waves]\nheight_m = -0.1\nomega_rad_s = 4.0\n", at, "waves.height_m");
  std::string closed = base;
  closed.replace(closed.find("x_max = \"hydrostatic\"\nx_max_level = 0.5\n"), 39, "");
  const int at_closed = static_cast<int>(std::count(closed.begin(), closed.end(), '\n')) + 2;
  expect_error(closed + "[waves]\nheight_m = 0.1\nomega_rad_s = 4.0\n", at_closed,
               "waves.height_m");
}
