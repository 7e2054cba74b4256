// compartments.toml: a valid file reads with its defaults; each kind of bad input is one
// InputError naming the file, line and key; the box barge's file matches the thesis numbers
// it was built from (Gao 2012, Tables 8.2 and 8.4).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/input_error.hpp"
#include "coupling/compartments.hpp"

namespace fs = std::filesystem;
using seaflood::core::InputError;
using namespace seaflood::coupling;

namespace {

fs::path data(const std::string& name) {
  return fs::path(SEAFLOOD_TEST_DATA) / "compartments" / name;
}

}  // namespace

TEST(Compartments, ValidFileReadsWithDefaults) {
  const auto c = read_compartments(data("good.toml"));
  ASSERT_EQ(c.compartments.size(), 2u);
  ASSERT_EQ(c.openings.size(), 2u);
  EXPECT_EQ(c.index_of("A"), 0);
  EXPECT_EQ(c.index_of("B"), 1);
  EXPECT_EQ(c.index_of("sea"), -1);
  EXPECT_EQ(c.index_of("nothing"), -1);
  const auto& a = c.compartments[0];
  EXPECT_EQ(a.permeability, 1.0);
  EXPECT_NEAR(a.floodable_volume, 0.5, 1e-15);
  const auto& b = c.compartments[1];
  EXPECT_EQ(b.permeability, 0.9);
  EXPECT_NEAR(b.floodable_volume, 0.45, 1e-15);

  const auto& door = c.openings[0];
  EXPECT_EQ(door.connects[0], "B");
  EXPECT_EQ(door.compartment[0], 1);
  EXPECT_EQ(door.compartment[1], 0);
  EXPECT_EQ(door.kind, OpeningKind::kVertical);
  EXPECT_EQ(door.normal_axis, 0);
  EXPECT_FALSE(door.circular);
  EXPECT_NEAR(door.area, 0.02, 1e-15);
  EXPECT_EQ(door.discharge_coefficient, 0.6);
  EXPECT_TRUE(door.open);
  EXPECT_FALSE(door.to_sea());

  const auto& damage = c.openings[1];
  EXPECT_EQ(damage.compartment[1], -1);
  EXPECT_TRUE(damage.to_sea());
  EXPECT_EQ(damage.kind, OpeningKind::kHorizontal);
  EXPECT_EQ(damage.normal_axis, 2);
  EXPECT_TRUE(damage.circular);
  EXPECT_NEAR(damage.area, 0.25 * std::numbers::pi * 0.05 * 0.05, 1e-15);
  EXPECT_EQ(damage.discharge_coefficient, 0.7);
  EXPECT_FALSE(damage.open);

  ASSERT_EQ(c.vents.size(), 1u);
  EXPECT_EQ(c.vents[0].name, "air_pipe_A");
  EXPECT_EQ(c.vents[0].compartment_index, 0);
  EXPECT_EQ(c.vents[0].area, 0.001);
  EXPECT_EQ(c.vents[0].discharge_coefficient, 0.6);
}

TEST(Compartments, PermeabilityScalesVolumeAndSurfaceNotCentroids) {
  const auto c = read_compartments(data("good.toml"));
  const auto& b = c.compartments[1];
  const Eigen::Vector3d up(0.0, 0.1, 1.0);
  const Eigen::Vector3d n = up.normalized();
  const auto bare = water_below(b.shape, n, 0.2);
  const auto wet = floodwater_below(b, n, 0.2);
  EXPECT_NEAR(wet.volume, 0.9 * bare.volume, 1e-15);
  EXPECT_NEAR(wet.surface_area, 0.9 * bare.surface_area, 1e-15);
  EXPECT_EQ(wet.centroid, bare.centroid);
  EXPECT_NEAR(level_for_floodwater(b, n, wet.volume), 0.2, 1e-12);
}

struct BadCase {
  const char* file;
  const char* key;       // the full key the error must name
  const char* fragment;  // part of the message
};

class BadCompartments : public testing::TestWithParam<BadCase> {};

TEST_P(BadCompartments, NameTheFileLineAndKey) {
  const auto& bad = GetParam();
  const auto path = data(bad.file);
  ASSERT_TRUE(fs::exists(path)) << path;
  try {
    read_compartments(path);
    FAIL() << bad.file << " was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path.string()) << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_GT(e.line(), 0) << what;
    EXPECT_EQ(e.key(), bad.key) << what;
    EXPECT_NE(what.find(std::string("'") + bad.key + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(bad.fragment), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadCompartments,
    testing::Values(
        BadCase{"unknown_key.toml", "compartment.colour", "unknown key"},
        BadCase{"unknown_root_key.toml", "ship", "unknown key"},
        BadCase{"duplicate_compartment.toml", "compartment.name", "used twice"},
        BadCase{"duplicate_opening.toml", "opening.name", "used twice"},
        BadCase{"prism_empty.toml", "compartment.section_yz_m", "at least 3 points"},
        BadCase{"prism_nonconvex.toml", "compartment.section_yz_m", "not convex"},
        BadCase{"prism_star.toml", "compartment.section_yz_m", "crosses itself"},
        BadCase{"prism_degenerate.toml", "compartment.section_yz_m", "degenerate"},
        BadCase{"box_min_ge_max.toml", "compartment.max_m", "must exceed its min_m"},
        BadCase{"permeability_zero.toml", "compartment.permeability", "(0, 1]"},
        BadCase{"permeability_above_one.toml", "compartment.permeability", "(0, 1]"},
        BadCase{"opening_unknown_name.toml", "opening.connects", "unknown compartment 'C'"},
        BadCase{"opening_self.toml", "opening.connects", "'A' to itself"},
        BadCase{"opening_sea_sea.toml", "opening.connects", "the sea to the sea"},
        BadCase{"opening_sea_not_damage.toml", "opening.name", "beginning with \"damage\""},
        BadCase{"opening_outside.toml", "opening.centre_m", "an opening outside its compartment"},
        BadCase{"overlap_boxes.toml", "compartment.name", "'C' overlaps compartment 'A'"},
        BadCase{"overlap_prisms.toml", "compartment.name", "'B' overlaps compartment 'A'"},
        BadCase{"width_zero.toml", "opening.width_m", "must be positive"},
        BadCase{"diameter_negative.toml", "opening.diameter_m", "must be positive"},
        BadCase{"cd_out_of_range.toml", "opening.discharge_coefficient", "(0, 1]"},
        BadCase{"horizontal_with_normal.toml", "opening.normal", "only a vertical opening"},
        BadCase{"vent_outside.toml", "vent.at_m", "lies outside 'A'"},
        BadCase{"vent_unknown_compartment.toml", "vent.compartment", "no compartment 'C'"}),
    [](const testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

TEST(Compartments, MissingFileIsAnInputError) {
  EXPECT_THROW(read_compartments(data("no-such-file.toml")), InputError);
}

// hulls/box-barge/compartments.toml against the numbers it was built from.
TEST(Compartments, BoxBargeMatchesTheThesis) {
  const auto c =
      read_compartments(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/compartments.toml");
  // Eight floodable compartments (Gao 2012, Fig. 8.1) and the ten openings of Table 8.2.
  ASSERT_EQ(c.compartments.size(), 8u);
  ASSERT_EQ(c.openings.size(), 10u);
  for (const char* name : {"DB1", "DB2", "R11", "R12", "R21", "R21P", "R21S", "R22"}) {
    EXPECT_GE(c.index_of(name), 0) << name;
  }
  double total = 0.0;
  for (const auto& k : c.compartments) total += k.floodable_volume;
  EXPECT_NEAR(total, 0.384, 1e-12);  // the reconstruction in the file's header

  // Volumes against Table 8.4's element counts at 0.01 m cells (count x 1e-6 m^3).
  auto vol = [&](const char* name) { return c.compartments[c.index_of(name)].floodable_volume; };
  EXPECT_NEAR(vol("R11"), 77420e-6, 0.025 * 77420e-6);
  EXPECT_NEAR(vol("DB2"), 36607e-6, 0.025 * 36607e-6);
  EXPECT_NEAR(vol("R21"), 47200e-6, 0.025 * 47200e-6);
  EXPECT_NEAR(vol("R21P"), 15300e-6, 0.025 * 15300e-6);
  EXPECT_NEAR(vol("R21S"), 15300e-6, 0.025 * 15300e-6);
  // Inside the hull of Table 8.1: 4.0 x 0.8 x 0.8 m.
  for (const auto& k : c.compartments) {
    for (const auto& v : k.shape.vertices) {
      EXPECT_LE(std::abs(v.x()), 2.0);
      EXPECT_LE(std::abs(v.y()), 0.4 + 1e-12);
      EXPECT_GE(v.z(), 0.0);
      EXPECT_LE(v.z(), 0.8 + 1e-12);
    }
  }

  auto opening = [&](const std::string& name) -> const Opening& {
    for (const auto& o : c.openings) {
      if (o.name == name) return o;
    }
    ADD_FAILURE() << "no opening " << name;
    return c.openings.front();
  };
  // Case 01: the 25 mm x 25 mm bottom damage of DB2 (Table 8.2; Sec. 8.3), the only open
  // opening to the sea.
  const auto& bottom = opening("damage_case01_db2_bottom");
  EXPECT_EQ(bottom.compartment[0], c.index_of("DB2"));
  EXPECT_EQ(bottom.compartment[1], -1);
  EXPECT_EQ(bottom.kind, OpeningKind::kHorizontal);
  EXPECT_NEAR(bottom.area, 0.025 * 0.025, 1e-15);
  EXPECT_NEAR(bottom.centre.z(), 0.0, 1e-15);
  EXPECT_TRUE(bottom.open);
  int open_to_sea = 0;
  for (const auto& o : c.openings) open_to_sea += o.to_sea() && o.open;
  EXPECT_EQ(open_to_sea, 1);
  // Case 06: the 60 mm x 40 mm side damage of R21S (Sec. 8.4), closed here.
  const auto& side = opening("damage_case06_r21s_side");
  EXPECT_EQ(side.compartment[0], c.index_of("R21S"));
  EXPECT_NEAR(side.area, 0.060 * 0.040, 1e-15);
  EXPECT_NEAR(side.centre.y(), -0.4, 1e-15);
  EXPECT_FALSE(side.open);
  // Internal openings, Table 8.2.
  EXPECT_NEAR(opening("db1_db2").area, 0.25 * std::numbers::pi * 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(opening("db2_r21").area, 0.060 * 0.040, 1e-15);
  EXPECT_NEAR(opening("r21_r21p").area, 0.020 * 0.200, 1e-15);
  EXPECT_NEAR(opening("r21_r21s").area, 0.020 * 0.200, 1e-15);
  EXPECT_NEAR(opening("r21_r11").area, 0.25 * std::numbers::pi * 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(opening("r21_r22").area, 0.1 * 0.1, 1e-15);
  EXPECT_NEAR(opening("r11_r12").area, 0.1 * 0.1, 1e-15);
  EXPECT_NEAR(opening("r12_r22").area, 0.080 * 0.200, 1e-15);
  EXPECT_FALSE(opening("r12_r22").open);  // closed in both cases
  // The lower deck lies below the 0.5 m draft (so R12 and R22 flood in case 01).
  EXPECT_LT(opening("r21_r22").centre.z(), 0.5);
}
