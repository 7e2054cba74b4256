#include "coupling/compartments.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/input_error.hpp"
#include "core/toml_reader.hpp"

namespace seaflood::coupling {

namespace {

const char* kSea = "sea";
constexpr double kOnSurfaceTolerance = 1e-3;  // m: an opening centre this far out still counts
constexpr double kOverlapTolerance = 1e-9;    // m: walls that touch within this do not overlap

[[noreturn]] void fail_missing(const core::TomlTable& t, const std::string& key) {
  throw core::InputError(t.file(), t.line_of(key), t.full_key(key), "required key is missing");
}

// A name is a non-empty word: it names output columns and other entries refer to it.
void check_name(const core::TomlTable& t, const std::string& name) {
  if (name.empty() || name.find_first_of(", \"\t\n") != std::string::npos)
    t.fail("name", "a name is a non-empty word without spaces, commas or quotes");
}

double raw_number(const core::TomlTable& t, const std::string& key, const toml::value& v,
                  const std::string& expected) {
  double x = 0.0;
  if (v.is_floating()) {
    x = v.as_floating();
  } else if (v.is_integer()) {
    x = static_cast<double>(v.as_integer());
  } else {
    t.fail(key, "expected " + expected);
  }
  if (!std::isfinite(x)) t.fail(key, "must be finite");
  return x;
}

// section_yz_m = [[y, z], [y, z], ...]: an array of arrays, which TomlTable has no getter
// for, so it is read from the raw table (has() marks the key as read).
std::vector<Eigen::Vector2d> read_section(const core::TomlTable& t, const toml::value& raw,
                                          const std::string& key) {
  if (!t.has(key)) fail_missing(t, key);
  const auto& v = raw.as_table().at(key);
  const std::string expected = "[[y, z], [y, z], ...] (m)";
  if (!v.is_array()) t.fail(key, "expected " + expected);
  std::vector<Eigen::Vector2d> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_array() || e.as_array().size() != 2) t.fail(key, "expected " + expected);
    out.emplace_back(raw_number(t, key, e.as_array()[0], expected),
                     raw_number(t, key, e.as_array()[1], expected));
  }
  return out;
}

// At least three distinct points, non-zero area, every turn the same way and strictly
// (no collinear points), and one turn in all (not a star).
void check_section(const core::TomlTable& t, const std::string& key,
                   const std::vector<Eigen::Vector2d>& s) {
  const int n = static_cast<int>(s.size());
  if (n < 3) t.fail(key, "a prism section needs at least 3 points (got " + std::to_string(n) + ")");
  double scale = 0.0;
  double two_area = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& a = s[i];
    const auto& b = s[(i + 1) % n];
    scale = std::max(scale, (b - a).norm());
    two_area += a.x() * b.y() - b.x() * a.y();
  }
  if (!(std::abs(two_area) > 1e-12 * scale * scale))
    t.fail(key, "degenerate prism section (zero area)");
  const double sign = two_area > 0.0 ? 1.0 : -1.0;
  double turning = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d d0 = s[i] - s[(i + n - 1) % n];
    const Eigen::Vector2d d1 = s[(i + 1) % n] - s[i];
    if (d0.norm() <= 1e-9 * scale || d1.norm() <= 1e-9 * scale)
      t.fail(key, "degenerate prism section (point " + std::to_string(i + 1) + " is repeated)");
    const double cross = sign * (d0.x() * d1.y() - d0.y() * d1.x());
    if (std::abs(cross) <= 1e-12 * d0.norm() * d1.norm())
      t.fail(key, "degenerate prism section (point " + std::to_string(i + 1) +
                      " is collinear with its neighbours)");
    if (cross < 0.0)
      t.fail(key, "the prism section is not convex (it turns the other way at point " +
                      std::to_string(i + 1) + ")");
    turning += std::atan2(cross, d0.dot(d1));
  }
  if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-6)
    t.fail(key, "the prism section is not convex (it crosses itself)");
}

Eigen::Vector3d read_point(const core::TomlTable& t, const std::string& key) {
  const auto v = t.numbers(key);
  if (v.size() != 3) t.fail(key, "expected [x, y, z] (m)");
  return {v[0], v[1], v[2]};
}

// Separating-axis test for two convex polyhedra: face normals of both and cross products
// of their edges (Gottschalk et al. 1996, OBBTree, for the axis set). Projections that
// overlap by no more than the tolerance count as separated, so touching walls are fine.
bool interiors_overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  auto separated_on = [&](Eigen::Vector3d axis) {
    const double len = axis.norm();
    if (len < 1e-12) return false;
    axis /= len;
    double amin = std::numeric_limits<double>::infinity(), amax = -amin;
    double bmin = amin, bmax = -amin;
    for (const auto& v : a.vertices) {
      amin = std::min(amin, axis.dot(v));
      amax = std::max(amax, axis.dot(v));
    }
    for (const auto& v : b.vertices) {
      bmin = std::min(bmin, axis.dot(v));
      bmax = std::max(bmax, axis.dot(v));
    }
    return amax <= bmin + kOverlapTolerance || bmax <= amin + kOverlapTolerance;
  };
  auto edges = [](const ConvexPolyhedron& p) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& face : p.faces) {
      const int m = static_cast<int>(face.size());
      for (int k = 0; k < m; ++k) {
        out.push_back((p.vertices[face[(k + 1) % m]] - p.vertices[face[k]]).normalized());
      }
    }
    return out;
  };
  for (const auto& face : a.faces) {
    if (separated_on(face_normal(a, face))) return false;
  }
  for (const auto& face : b.faces) {
    if (separated_on(face_normal(b, face))) return false;
  }
  const auto ea = edges(a), eb = edges(b);
  for (const auto& u : ea) {
    for (const auto& v : eb) {
      if (separated_on(u.cross(v))) return false;
    }
  }
  return true;
}

struct Aabb {
  Eigen::Vector3d min, max;
};

bool boxes_overlap(const Aabb& a, const Aabb& b) {
  for (int k = 0; k < 3; ++k) {
    if (std::min(a.max[k], b.max[k]) - std::max(a.min[k], b.min[k]) <= kOverlapTolerance)
      return false;
  }
  return true;
}

}  // namespace

WaterBody floodwater_below(const Compartment& c, const Eigen::Vector3d& up, double level,
                           bool inertia) {
  auto w = water_below(c.shape, up, level, inertia);
  w.volume *= c.permeability;
  w.surface_area *= c.permeability;
  w.surface_inertia *= c.permeability;
  w.volume_inertia *= c.permeability;
  return w;
}

double level_for_floodwater(const Compartment& c, const Eigen::Vector3d& up, double volume) {
  return level_for_volume(c.shape, up, volume / c.permeability);
}

int Compartments::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < compartments.size(); ++i) {
    if (compartments[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Compartments read_compartments(const std::filesystem::path& file) {
  const auto root_value = core::parse_toml_file(file);
  const core::TomlTable root(root_value, file.string());
  Compartments out;
  out.file = file;

  // Every name, compartment or opening, with the table that defined it.
  std::vector<std::pair<std::string, int>> names;  // name, line
  auto claim_name = [&](const core::TomlTable& t, const std::string& name) {
    check_name(t, name);
    if (name == kSea) t.fail("name", "\"sea\" is reserved for the water outside the ship");
    for (const auto& [other, line] : names) {
      if (other == name)
        t.fail("name", "the name '" + name + "' is used twice (first at line " +
                           std::to_string(line) + ")");
    }
    names.emplace_back(name, t.line_of("name"));
  };

  // Compartments.
  const auto tables = root.array_of_tables("compartment");
  if (tables.empty()) root.fail("compartment", "no compartments ([[compartment]])");
  const auto& raw_tables = root_value.as_table().at("compartment").as_array();
  std::vector<std::optional<Aabb>> boxes;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const auto& t = tables[i];
    Compartment c;
    c.name = t.string("name");
    claim_name(t, c.name);
    const auto shape = t.string("shape");
    if (shape == "box") {
      const auto lo = read_point(t, "min_m");
      const auto hi = read_point(t, "max_m");
      if (!(hi.array() > lo.array()).all())
        t.fail("max_m", "a box's max_m must exceed its min_m on every axis");
      c.shape = make_box(lo, hi);
      boxes.push_back(Aabb{lo, hi});
    } else if (shape == "prism") {
      const double x_aft = t.number("x_aft_m");
      const double x_fore = t.number("x_fore_m");
      if (!(x_fore > x_aft)) t.fail("x_fore_m", "x_fore_m must exceed x_aft_m");
      const auto section = read_section(t, raw_tables[i], "section_yz_m");
      check_section(t, "section_yz_m", section);
      c.shape = make_prism(x_aft, x_fore, section);
      boxes.push_back(std::nullopt);
    } else {
      t.fail("shape", "unknown shape '" + shape + "' (box | prism)");
    }
    c.permeability = t.number_or("permeability", 1.0);
    if (!(c.permeability > 0.0 && c.permeability <= 1.0))
      t.fail("permeability", "must lie in (0, 1] (the floodable fraction of the volume)");
    t.reject_unknown_keys();
    c.floodable_volume = volume(c.shape) * c.permeability;
    for (std::size_t j = 0; j < out.compartments.size(); ++j) {
      const bool overlap = boxes[i] && boxes[j]
                               ? boxes_overlap(*boxes[i], *boxes[j])
                               : interiors_overlap(c.shape, out.compartments[j].shape);
      if (overlap)
        t.fail("name", "compartment '" + c.name + "' overlaps compartment '" +
                           out.compartments[j].name + "' (line " +
                           std::to_string(tables[j].line_of("name")) + ")");
    }
    out.compartments.push_back(std::move(c));
  }

  // Openings.
  if (root.has("opening")) {
    const auto otables = root.array_of_tables("opening");
    const auto& raw_openings = root_value.as_table().at("opening").as_array();
    for (std::size_t i = 0; i < otables.size(); ++i) {
      const auto& t = otables[i];
      Opening o;
      o.name = t.string("name");
      claim_name(t, o.name);

      if (!t.has("connects")) fail_missing(t, "connects");
      const auto& cv = raw_openings[i].as_table().at("connects");
      if (!cv.is_array() || cv.as_array().size() != 2 || !cv.as_array()[0].is_string() ||
          !cv.as_array()[1].is_string())
        t.fail("connects", "expected two names: [\"A\", \"B\"] (compartments or \"sea\")");
      for (int k = 0; k < 2; ++k) {
        o.connects[k] = cv.as_array()[k].as_string().str;
        o.compartment[k] = out.index_of(o.connects[k]);
        if (o.compartment[k] < 0 && o.connects[k] != kSea)
          t.fail("connects", "unknown compartment '" + o.connects[k] + "'");
      }
      if (o.connects[0] == o.connects[1]) {
        t.fail("connects", o.connects[0] == kSea
                               ? "an opening cannot connect the sea to the sea"
                               : "an opening cannot connect '" + o.connects[0] + "' to itself");
      }
      if (o.to_sea() && o.name.rfind("damage", 0) != 0)
        t.fail("name", "an opening to the sea must have a name beginning with \"damage\"");

      const auto kind = t.string("kind");
      if (kind == "vertical") {
        o.kind = OpeningKind::kVertical;
        const auto normal = t.string("normal");
        if (normal == "x") {
          o.normal_axis = 0;
        } else if (normal == "y") {
          o.normal_axis = 1;
        } else {
          t.fail("normal", "a vertical opening's normal is \"x\" or \"y\" (got '" + normal + "')");
        }
      } else if (kind == "horizontal") {
        o.kind = OpeningKind::kHorizontal;
        o.normal_axis = 2;
        if (t.has("normal"))
          t.fail("normal", "only a vertical opening takes a normal (a horizontal one's is z)");
      } else {
        t.fail("kind", "unknown kind '" + kind + "' (vertical | horizontal)");
      }
      o.centre = read_point(t, "centre_m");
      const auto shape = t.string_or("shape", "rectangle");
      if (shape == "rectangle") {
        o.width = t.positive("width_m");
        o.height = t.positive("height_m");
        o.area = o.width * o.height;
      } else if (shape == "circle") {
        o.circular = true;
        o.width = o.height = t.positive("diameter_m");
        o.area = 0.25 * std::numbers::pi * o.width * o.width;
      } else {
        t.fail("shape", "unknown shape '" + shape + "' (rectangle | circle)");
      }
      o.discharge_coefficient = t.number_or("discharge_coefficient", 0.6);
      if (!(o.discharge_coefficient > 0.0 && o.discharge_coefficient <= 1.0))
        t.fail("discharge_coefficient", "must lie in (0, 1]");
      o.open = t.boolean_or("open", true);
      t.reject_unknown_keys();

      for (int k = 0; k < 2; ++k) {
        if (o.compartment[k] < 0) continue;
        const auto& c = out.compartments[o.compartment[k]];
        const double d = outside_distance(c.shape, o.centre);
        if (d > kOnSurfaceTolerance)
          t.fail("centre_m", "an opening outside its compartment: the centre lies " +
                                 std::to_string(d) + " m outside '" + c.name +
                                 "' (at most 0.001 m is allowed)");
      }
      out.openings.push_back(std::move(o));
    }
  }
  if (root.has("vent")) {
    for (const auto& t : root.array_of_tables("vent")) {
      Vent v;
      v.name = t.string("name");
      claim_name(t, v.name);
      v.compartment = t.string("compartment");
      v.compartment_index = out.index_of(v.compartment);
      if (v.compartment_index < 0) {
        t.fail("compartment", "no compartment '" + v.compartment + "' to vent");
      }
      v.at = read_point(t, "at_m");
      v.area = t.positive("area_m2");
      v.discharge_coefficient = t.number_or("discharge_coefficient", 0.6);
      if (!(v.discharge_coefficient > 0.0 && v.discharge_coefficient <= 1.0))
        t.fail("discharge_coefficient", "must lie in (0, 1]");
      t.reject_unknown_keys();
      const auto& c = out.compartments[static_cast<std::size_t>(v.compartment_index)];
      if (outside_distance(c.shape, v.at) > 0.0) {
        t.fail("at_m", "the vent's inner end lies outside '" + c.name +
                           "' (it must be inside, e.g. just below its top)");
      }
      out.vents.push_back(std::move(v));
    }
  }
  root.reject_unknown_keys();
  return out;
}

}  // namespace seaflood::coupling
