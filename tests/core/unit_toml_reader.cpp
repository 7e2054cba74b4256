// The strict TOML reader names file, line and key; unknown keys and wrong types fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.hpp"
#include "core/toml_reader.hpp"
#include "tests/scratch_dir.hpp"

namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = seaflood::test::scratch_dir();
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

using seaflood::core::InputError;
using seaflood::core::parse_toml_file;
using seaflood::core::TomlTable;

TEST(TomlReader, ReadsTypedValues) {
  const auto path = write_temp("ok.toml", "a = 1\nb = 2.5\nname = \"x\"\n[t]\nv = [1, 2.0]\n");
  const auto root_value = parse_toml_file(path);
  const TomlTable root(root_value, path.string());
  EXPECT_EQ(root.number("a"), 1.0);
  EXPECT_EQ(root.positive("b"), 2.5);
  EXPECT_EQ(root.string("name"), "x");
  EXPECT_EQ(root.number_or("missing", 7.0), 7.0);
  const auto t = root.table("t");
  EXPECT_EQ(t.numbers("v").size(), 2u);
  EXPECT_NO_THROW(t.reject_unknown_keys());
  EXPECT_NO_THROW(root.reject_unknown_keys());
}

TEST(TomlReader, UnknownKeyNamesFileLineAndKey) {
  const auto path = write_temp("unknown.toml", "a = 1\n[t]\nv = 1\ntypo = 3\n");
  const auto root_value = parse_toml_file(path);
  const TomlTable root(root_value, path.string());
  root.number("a");
  const auto t = root.table("t");
  t.number("v");
  try {
    t.reject_unknown_keys();
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "t.typo");
    EXPECT_NE(std::string(e.what()).find("unknown.toml:4"), std::string::npos) << e.what();
  }
}

TEST(TomlReader, WrongTypeAndNegativeAreErrors) {
  const auto path = write_temp("types.toml", "a = \"text\"\nb = -1.0\n");
  const auto root_value = parse_toml_file(path);
  const TomlTable root(root_value, path.string());
  EXPECT_THROW(root.number("a"), InputError);
  try {
    root.positive("b");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "b");
  }
  EXPECT_THROW(root.number("missing"), InputError);
}

TEST(TomlReader, SyntaxErrorIsInputError) {
  const auto path = write_temp("syntax.toml", "a = 1\nb = = 2\n");
  try {
    parse_toml_file(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(parse_toml_file("/nonexistent/seaflood.toml"), InputError);
}

#include "core/toml_override.hpp"

TEST(TomlOverride, SetsNumbersStringsAndNewTables) {
  const auto path = write_temp("override.toml", "[time]\nend = 10.0\n");
  auto root_value = parse_toml_file(path);
  seaflood::core::apply_override(root_value, "time.end=2.5");
  seaflood::core::apply_override(root_value, "numerics.pressure_solver=cg");
  seaflood::core::apply_override(root_value, "output.vtk=false");
  const TomlTable root(root_value, path.string());
  EXPECT_EQ(root.table("time").number("end"), 2.5);
  EXPECT_EQ(root.table("numerics").string("pressure_solver"), "cg");
  EXPECT_FALSE(root.table("output").boolean_or("vtk", true));
  EXPECT_THROW(seaflood::core::apply_override(root_value, "noequals"), InputError);
  EXPECT_THROW(seaflood::core::apply_override(root_value, "time.end.x=1"), InputError);
}

TEST(TomlOverride, AnUnknownKeyFromSetNamesTheOptionNotALineOfTheFile) {
  const auto path = write_temp("override_unknown.toml", "[time]\nend = 10.0\n");
  // (assignment, the unknown key it makes): a typo in a known table, a new table, a new
  // bare-string value at the root.
  const std::vector<std::pair<std::string, std::string>> cases{{"time.endd=5", "time.endd"},
                                                               {"grid.cells=[54, 17, 17]", "grid"},
                                                               {"colour=red", "colour"},
                                                               {"a.b.c=say \"hi\" \\o/", "a"}};
  for (const auto& [assignment, key] : cases) {
    auto root_value = parse_toml_file(path);
    seaflood::core::apply_override(root_value, assignment);
    const TomlTable root(root_value, path.string());
    const auto time = root.table("time");
    time.number("end");
    try {
      time.reject_unknown_keys();
      root.reject_unknown_keys();
      FAIL() << assignment << ": unknown key accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--set") << e.what();
      EXPECT_EQ(e.line(), 0) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find("override_unknown.toml"), std::string::npos) << e.what();
    }
  }
  // A bare string keeps its text as given, quotes and backslashes included.
  auto root_value = parse_toml_file(path);
  seaflood::core::apply_override(root_value, "a.b.c=say \"hi\" \\o/");
  EXPECT_EQ(toml::find<std::string>(root_value, "a", "b", "c"), "say \"hi\" \\o/");
}
