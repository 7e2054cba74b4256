// The ship case reader: defaults, the wave types switched from the command line, and the
// errors that name the file and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "core/input_error.hpp"
#include "coupling/ship_scenario.hpp"
#include "coupling/tank_scenario.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;

namespace {
const fs::path kRao = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-intact-rao.toml";

std::string error_of(const std::vector<std::string>& sets) {
  try {
    read_ship_scenario(kRao, sets);
  } catch (const seaflood::core::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ShipScenario, ReadsTheShippedRaoCase) {
  const auto s = read_ship_scenario(kRao);
  EXPECT_EQ(s.waves.type, "regular");
  EXPECT_DOUBLE_EQ(s.waves.height, 1.2);
  EXPECT_DOUBLE_EQ(s.waves.heading_deg, 90.0);
  EXPECT_EQ(s.floodwater, "none");
  EXPECT_EQ(s.panels, 60);
  EXPECT_DOUBLE_EQ(s.station_keeping_period, 200.0);
  EXPECT_TRUE(std::isnan(s.initial_x(2)));  // roll from the equilibrium
  EXPECT_NEAR(s.omegas.front(), 0.05, 1e-12);
  EXPECT_NEAR(s.omegas.back(), 2.5, 1e-12);
}

TEST(ShipScenario, WaveTypeSwitchesFromTheCommandLine) {
  const auto s = read_ship_scenario(
      kRao, {"waves.type=\"jonswap\"", "waves.hs_m=3.0", "waves.tp_s=11.0", "waves.seed=7"});
  EXPECT_EQ(s.waves.type, "jonswap");
  EXPECT_DOUBLE_EQ(s.waves.height, 3.0);
  EXPECT_DOUBLE_EQ(s.waves.peak_period, 11.0);
  EXPECT_EQ(s.waves.seed, 7);
  // The regular wave's keys may stay in the file; the irregular ones are then required.
  const auto e = error_of({"waves.type=\"jonswap\"", "waves.hs_m=3.0"});
  EXPECT_NE(e.find("waves.tp_s"), std::string::npos) << e;
  EXPECT_NE(e.find("prr1-like-intact-rao.toml"), std::string::npos) << e;
}

TEST(ShipScenario, BadEntriesNameTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"waves.heading_deg=360", "waves.heading_deg"},
      {"waves.type=\"tsunami\"", "waves.type"},
      {"waves.height_m=-1", "waves.height_m"},
      {"database.panels=2", "database.panels"},
      {"database.memory_max_order=5", "database.memory_max_order"},
      {"database.omegas=\"1.0,0.5\"", "database.omegas"},
      {"damping.viscous_roll=\"magic\"", "damping.viscous_roll"},
      {"motion.station_keeping_period_s=-3", "motion.station_keeping_period_s"},
      {"initial.roll_deg=60", "initial.roll_deg"},
      {"time.output_every=1000", "time.output_every"},
      {"time.typo=1", "time.typo"},
  };
  for (const auto& [set, key] : cases) {
    const auto e = error_of({set});
    EXPECT_NE(e.find(key), std::string::npos) << set << ": " << e;
  }
  // Forward speed: >= 0, with held coefficients only, and every wave met at a positive
  // encounter frequency: in following seas at 5 m/s a wave above g / U = 1.96 rad/s is
  // overtaken (regular), or the band's upper end is (irregular).
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"motion.speed_m_s=-1"},
        std::vector<std::string>{"motion.speed_m_s=5", "waves.heading_deg=0",
                                 "waves.omega_rad_s=2.2"},
        std::vector<std::string>{"motion.speed_m_s=5", "waves.heading_deg=0",
                                 "waves.type=\"jonswap\"", "waves.hs_m=3.0", "waves.tp_s=11.0"},
        std::vector<std::string>{"motion.speed_m_s=5",
                                 "database.coefficients=\"instantaneous\""}}) {
    const auto e = error_of(sets);
    EXPECT_NE(e.find("motion.speed_m_s"), std::string::npos) << sets.back() << ": " << e;
  }
  // Other headings met at a positive encounter frequency read (head, bow-quartering, and
  // following seas slower than the wave).
  for (const char* heading :
       {"waves.heading_deg=180", "waves.heading_deg=135", "waves.heading_deg=0"}) {
    EXPECT_EQ(error_of({"motion.speed_m_s=5", heading}), "") << heading;
  }
}

// Every ship case of scenarios/ reads; each CFD case is its quasi-static twin but for the
// floodwater model and its numerics (the pairs compare the floodwater models alone).
TEST(ShipScenario, AllShippedShipCasesReadAndTheCfdTwinsMatch) {
  const fs::path dir = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios";
  int ships = 0, twins = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml" || scenario_kind(entry.path()) != "ship") continue;
    const auto s = read_ship_scenario(entry.path());
    EXPECT_GT(s.end_time, 0.0) << entry.path();
    ++ships;
    const std::string name = entry.path().stem().string();
    const auto at = name.rfind("-cfd");
    if (at == std::string::npos || at + 4 != name.size()) continue;
    const fs::path twin = dir / (name.substr(0, at) + "-quasistatic.toml");
    ASSERT_TRUE(fs::exists(twin)) << twin;
    const auto q = read_ship_scenario(twin);
    EXPECT_EQ(s.floodwater, "cfd") << name;
    EXPECT_EQ(q.floodwater, "quasi_static") << twin;
    EXPECT_EQ(s.end_time, q.end_time) << name;
    EXPECT_EQ(s.waves.type, q.waves.type) << name;
    EXPECT_EQ(s.waves.height, q.waves.height) << name;
    EXPECT_EQ(s.free, q.free) << name;
    EXPECT_EQ(s.compartments, q.compartments) << name;
    EXPECT_EQ(s.closed_openings, q.closed_openings) << name;
    ++twins;
  }
  EXPECT_GE(ships, 8);
  EXPECT_GE(twins, 3);
}

// The CFD's open-side inflow condition: total pressure unless set, "static" read, anything
// else refused by key.
TEST(ShipScenario, CfdOpenInflowReadsAndRefusesByKey) {
  const fs::path cfd = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-damaged-decay-cfd.toml";
  EXPECT_EQ(read_ship_scenario(cfd).cfd.open_inflow, "total_pressure");
  EXPECT_EQ(read_ship_scenario(cfd, {"floodwater.cfd.open_inflow=\"static\""}).cfd.open_inflow,
            "static");
  try {
    read_ship_scenario(cfd, {"floodwater.cfd.open_inflow=\"dynamic\""});
    ADD_FAILURE() << "an unknown open_inflow was accepted";
  } catch (const seaflood::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floodwater.cfd.open_inflow"), std::string::npos)
        << e.what();
  }
}

// When within each NS step the CFD feels the ship's motion: as the case file says (the shipped
// cases do not say: step_start), read back from resolved.toml, anything else refused by key.
TEST(ShipScenario, CfdForcingTimeReadsAndRefusesByKey) {
  const fs::path cfd = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-damaged-decay-cfd.toml";
  EXPECT_EQ(read_ship_scenario(cfd).cfd.forcing, "step_start");
  for (const std::string f : {"step_start", "step_middle", "step_end"}) {
    const auto s = read_ship_scenario(cfd, {"floodwater.cfd.forcing=" + f});
    EXPECT_EQ(s.cfd.forcing, f);
    EXPECT_NE(resolved_toml(s).find("forcing = \"" + f + "\""), std::string::npos) << f;
  }
  try {
    read_ship_scenario(cfd, {"floodwater.cfd.forcing=step_after"});
    ADD_FAILURE() << "an unknown forcing was accepted";
  } catch (const seaflood::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floodwater.cfd.forcing"), std::string::npos) << e.what();
  }
}

// How the faces an opening's edge cuts are opened: partly (the default) or whole, written
// to resolved.toml; anything else refused by key.
TEST(ShipScenario, CfdOpeningFacesReadsAndRefusesByKey) {
  const fs::path cfd = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-damaged-decay-cfd.toml";
  EXPECT_EQ(read_ship_scenario(cfd).cfd.opening_faces, "partly_open");
  for (const std::string f : {"partly_open", "whole"}) {
    const auto s = read_ship_scenario(cfd, {"floodwater.cfd.opening_faces=" + f});
    EXPECT_EQ(s.cfd.opening_faces, f);
    EXPECT_NE(resolved_toml(s).find("opening_faces = \"" + f + "\""), std::string::npos) << f;
  }
  try {
    read_ship_scenario(cfd, {"floodwater.cfd.opening_faces=half"});
    ADD_FAILURE() << "an unknown opening_faces was accepted";
  } catch (const seaflood::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floodwater.cfd.opening_faces"), std::string::npos)
        << e.what();
  }
}

// The bubbles' rise through the floodwater (ns/bubble_drift.hpp): off unless set, written to
// resolved.toml, a negative speed refused by key.
TEST(ShipScenario, CfdBubbleRiseReadsAndRefusesByKey) {
  const fs::path cfd = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-damaged-decay-cfd.toml";
  EXPECT_EQ(read_ship_scenario(cfd).cfd.bubble_rise_m_s, 0.0);
  const auto s = read_ship_scenario(cfd, {"floodwater.cfd.bubble_rise_m_s=0.25"});
  EXPECT_EQ(s.cfd.bubble_rise_m_s, 0.25);
  EXPECT_NE(resolved_toml(s).find("bubble_rise_m_s = 0.25"), std::string::npos);
  try {
    read_ship_scenario(cfd, {"floodwater.cfd.bubble_rise_m_s=-1"});
    ADD_FAILURE() << "a negative bubble rise speed was accepted";
  } catch (const seaflood::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floodwater.cfd.bubble_rise_m_s"), std::string::npos)
        << e.what();
  }
}

// The CFD grid's local refinement: off unless set; opening_cell_m above cell_m and an
// expansion ratio outside (1, 2] refused by key.
TEST(ShipScenario, CfdRefinementReadsAndRefusesByKey) {
  const fs::path cfd = fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-damaged-decay-cfd.toml";
  EXPECT_EQ(read_ship_scenario(cfd).cfd.opening_cell_m, 0.0);
  const auto s = read_ship_scenario(
      cfd, {"floodwater.cfd.opening_cell_m=0.1", "floodwater.cfd.expansion=1.15"});
  EXPECT_EQ(s.cfd.opening_cell_m, 0.1);
  EXPECT_EQ(s.cfd.expansion, 1.15);
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"floodwater.cfd.opening_cell_m=0.8", "floodwater.cfd.opening_cell_m"},
           {"floodwater.cfd.opening_cell_m=-0.1", "floodwater.cfd.opening_cell_m"},
           {"floodwater.cfd.expansion=1.0", "floodwater.cfd.expansion"},
           {"floodwater.cfd.expansion=3.0", "floodwater.cfd.expansion"}}) {
    try {
      read_ship_scenario(cfd, {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const seaflood::core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}
