#include "coupling/tank_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_list.hpp"
#include "core/toml_override.hpp"
#include "core/toml_reader.hpp"
#include "coupling/quasi_static_flooding.hpp"
#include "ns/monitors.hpp"
#include "seakeeping/wave_field.hpp"

namespace seaflood::coupling {

namespace {

const char* kSideKeys[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

ns::BoundaryKind boundary_kind(const core::TomlTable& t, const std::string& key) {
  const auto name = t.string(key);
  if (name == "no_slip") return ns::BoundaryKind::kNoSlipWall;
  if (name == "free_slip") return ns::BoundaryKind::kFreeSlipWall;
  if (name == "atmosphere") return ns::BoundaryKind::kAtmosphere;
  if (name == "hydrostatic") return ns::BoundaryKind::kHydrostatic;
  t.fail(key, "unknown boundary '" + name +
                  "' (no_slip | free_slip | atmosphere | hydrostatic | stream)");
}

const char* boundary_name(ns::BoundaryKind k) {
  switch (k) {
    case ns::BoundaryKind::kNoSlipWall:
      return "no_slip";
    case ns::BoundaryKind::kFreeSlipWall:
      return "free_slip";
    case ns::BoundaryKind::kAtmosphere:
      return "atmosphere";
    case ns::BoundaryKind::kHydrostatic:
      return "hydrostatic";
  }
  return "?";
}

// An extent [from, to] in metres.
std::pair<double, double> extent(const core::TomlTable& t, const std::string& key) {
  const auto v = t.numbers(key);
  if (v.size() != 2 || !(v[1] > v[0])) t.fail(key, "expected [from, to] with to > from (m)");
  return {v[0], v[1]};
}

const char* monitor_kind_name(MonitorSpec::Kind k) {
  switch (k) {
    case MonitorSpec::Kind::kHeight:
      return "height";
    case MonitorSpec::Kind::kPressure:
      return "pressure";
    case MonitorSpec::Kind::kVolume:
      return "volume";
    case MonitorSpec::Kind::kFront:
      return "front";
    case MonitorSpec::Kind::kForce:
      return "force";
    case MonitorSpec::Kind::kWallLoad:
      return "wall_load";
    case MonitorSpec::Kind::kWater:
      return "water";
    case MonitorSpec::Kind::kFlow:
      return "flow";
    case MonitorSpec::Kind::kSectionFlow:
      return "section_flow";
    case MonitorSpec::Kind::kVent:
      return "vent";
  }
  return "?";
}

}  // namespace

std::string scenario_kind(const std::filesystem::path& file) {
  const auto root_value = core::parse_toml_file(file);
  const core::TomlTable root(root_value, file.string());
  const auto kind = root.string("kind");
  if (kind != "tank" && kind != "ship")
    root.fail("kind", "unknown kind '" + kind + "' (tank | ship)");
  return kind;
}

TankScenario read_tank_scenario(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  auto root_value = core::parse_toml_file(file);
  for (const auto& o : overrides) core::apply_override(root_value, o);
  const core::TomlTable root(root_value, file.string());
  TankScenario s;
  s.source = file;
  if (root.string("kind") != "tank") root.fail("kind", "this reader takes kind = \"tank\"");
  s.title = root.string_or("title", file.stem().string());

  // Domain: x and z extents, y only in 3-D; cells [nx, nz] or [nx, ny, nz]. An axis may
  // instead be given by its node coordinates, "<axis>_nodes" (a list or a number-list
  // string such as "0:0.3:0.01,0.32:1.0:0.02", strictly increasing), for grading away from
  // an opening; its extent may then be left out, and its cell count must match.
  const auto d = root.table("domain");
  const bool three_d = d.has("y") || d.has("y_nodes");
  auto axis_nodes = [&](const std::string& axis) -> std::vector<double> {
    const std::string key = axis + "_nodes";
    if (!d.has(key)) return {};
    std::vector<double> v;
    try {
      v = core::parse_number_list(d.string(key));
    } catch (const core::InputError&) {
      v = d.numbers(key);
    } catch (const std::invalid_argument& e) {
      d.fail(key, e.what());
    }
    // A range that ends where the next begins repeats that node: keep one.
    std::vector<double> u;
    for (double x : v) {
      if (!u.empty() && std::abs(x - u.back()) <= 1e-12 * (1.0 + std::abs(x))) continue;
      u.push_back(x);
    }
    if (u.size() < 2) d.fail(key, "at least two node coordinates (m)");
    for (std::size_t i = 1; i < u.size(); ++i) {
      if (!(u[i] > u[i - 1]) || !std::isfinite(u[i])) {
        std::ostringstream m;
        m << "node coordinates must be finite and strictly increasing (m): " << u[i] << " follows "
          << u[i - 1];
        d.fail(key, m.str());
      }
    }
    if (d.has(axis)) {
      const auto [a, b] = extent(d, axis);
      const double tol = 1e-9 * (b - a);
      if (std::abs(a - u.front()) > tol || std::abs(b - u.back()) > tol) {
        d.fail(key, "the nodes run from " + std::to_string(u.front()) + " to " +
                        std::to_string(u.back()) + " m, not over " + axis + " = [" +
                        std::to_string(a) + ", " + std::to_string(b) + "]");
      }
    }
    return u;
  };
  s.nodes = {axis_nodes("x"), three_d ? axis_nodes("y") : std::vector<double>{}, axis_nodes("z")};
  auto axis_extent = [&](const std::string& axis, int k) -> std::pair<double, double> {
    if (!s.nodes[k].empty()) return {s.nodes[k].front(), s.nodes[k].back()};
    return extent(d, axis);
  };
  const auto [x0, x1] = axis_extent("x", 0);
  const auto [z0, z1] = axis_extent("z", 2);
  double y0 = 0.0, y1 = 1.0;  // 2-D: a slab 1 m deep, so volumes and forces are per metre
  if (three_d) std::tie(y0, y1) = axis_extent("y", 1);
  const auto cells = d.numbers("cells");
  if (cells.size() != (three_d ? 3u : 2u)) {
    d.fail("cells", three_d ? "expected [nx, ny, nz]" : "expected [nx, nz] (2-D; give y for 3-D)");
  }
  for (double c : cells) {
    if (!(c >= 1.0) || c != std::floor(c) || c > 1e5)
      d.fail("cells", "cell counts are positive integers");
  }
  s.cells = three_d ? std::array<int, 3>{static_cast<int>(cells[0]), static_cast<int>(cells[1]),
                                         static_cast<int>(cells[2])}
                    : std::array<int, 3>{static_cast<int>(cells[0]), 1, static_cast<int>(cells[1])};
  s.lower = {x0, y0, z0};
  s.upper = {x1, y1, z1};
  for (int k = 0; k < 3; ++k) {
    if (s.nodes[k].empty()) continue;
    const int n = static_cast<int>(s.nodes[k].size()) - 1;
    if (s.cells[k] != n) {
      d.fail("cells", std::string("the ") + "xyz"[k] + " entry is " + std::to_string(s.cells[k]) +
                          " but " + "xyz"[k] + "_nodes gives " + std::to_string(n) + " cells");
    }
  }
  d.reject_unknown_keys();

  if (const auto f = root.optional_table("fluids")) {
    s.fluids.water_density = f->positive_or("water_density", s.fluids.water_density);
    s.fluids.water_viscosity = f->positive_or("water_viscosity", s.fluids.water_viscosity);
    s.fluids.air_density = f->positive_or("air_density", s.fluids.air_density);
    s.fluids.air_viscosity = f->positive_or("air_viscosity", s.fluids.air_viscosity);
    s.gravity.z() = -f->positive_or("gravity", -s.gravity.z());
    f->reject_unknown_keys();
  }
  if (const auto b = root.optional_table("boundaries")) {
    for (int k = 0; k < 6; ++k) {
      if (b->has(kSideKeys[k])) {
        // "stream": a hydrostatic side whose normal velocity is the uniform stream's
        // (stream_velocity_m_s; ns/boundary_conditions.hpp).
        if (b->string(kSideKeys[k]) == "stream") {
          s.boundaries.kind[k] = ns::BoundaryKind::kHydrostatic;
          s.boundaries.stream[static_cast<std::size_t>(k)] = true;
        } else {
          s.boundaries.kind[k] = boundary_kind(*b, kSideKeys[k]);
        }
      }
      // A hydrostatic side takes its still-water level from "<side>_level" (z, m).
      const std::string level_key = std::string(kSideKeys[k]) + "_level";
      const bool hydrostatic = s.boundaries.kind[k] == ns::BoundaryKind::kHydrostatic;
      if (hydrostatic && k >= 4) {
        b->fail(kSideKeys[k],
                "a hydrostatic or stream side is an x or y side (the top is "
                "\"atmosphere\")");
      }
      if (hydrostatic && !b->has(level_key)) {
        b->fail(kSideKeys[k],
                "a hydrostatic side needs its still-water level " + level_key + " (z, m)");
      }
      if (b->has(level_key)) {
        if (!hydrostatic) b->fail(level_key, "only a \"hydrostatic\" side has a level");
        const double level = b->number(level_key);
        if (level < z0 || level > z1) {
          b->fail(level_key, "the level lies outside the domain's z extent (" + std::to_string(z0) +
                                 " to " + std::to_string(z1) + " m)");
        }
        s.boundaries.level[k] = level;
      }
    }
    if (s.boundaries.has_stream()) {
      if (!b->has("stream_velocity_m_s")) {
        b->fail("stream_velocity_m_s", "a stream side needs the stream's velocity [u, v] (m/s)");
      }
      const auto u = b->numbers("stream_velocity_m_s");
      if (u.size() != 2 || !std::isfinite(u[0]) || !std::isfinite(u[1])) {
        b->fail("stream_velocity_m_s", "expected [u, v]: the stream's velocity along x and y, m/s");
      }
      s.boundaries.stream_velocity = {u[0], u[1], 0.0};
      s.boundaries.stream_ramp = b->number_or("stream_ramp_s", 0.0);
      if (!(s.boundaries.stream_ramp >= 0.0)) b->fail("stream_ramp_s", "a ramp time >= 0 s");
    } else if (b->has("stream_velocity_m_s") || b->has("stream_ramp_s")) {
      b->fail(b->has("stream_velocity_m_s") ? "stream_velocity_m_s" : "stream_ramp_s",
              "only a case with a \"stream\" side has a stream");
    }
    // The pressure that inflow through an open side meets (ns/boundary_conditions.hpp).
    const auto inflow = b->string_or("open_inflow", "total_pressure");
    if (inflow == "total_pressure") {
      s.boundaries.inflow = ns::OpenInflow::kTotalPressure;
    } else if (inflow == "static") {
      s.boundaries.inflow = ns::OpenInflow::kStatic;
    } else {
      b->fail("open_inflow", "unknown '" + inflow + "' (total_pressure | static)");
    }
    b->reject_unknown_keys();
  }
  if (!three_d && (ns::is_open(s.boundaries.kind[2]) || ns::is_open(s.boundaries.kind[3]))) {
    throw core::InputError(file.string(), root.line_of("boundaries"), "boundaries.y_min",
                           "a 2-D case has no open y sides");
  }

  for (const auto& w : root.array_of_tables("water")) {
    const auto [wx0, wx1] = extent(w, "x");
    const auto [wz0, wz1] = extent(w, "z");
    double wy0 = -1e300, wy1 = 1e300;
    if (w.has("y")) std::tie(wy0, wy1) = extent(w, "y");
    s.water.push_back({{wx0, wy0, wz0}, {wx1, wy1, wz1}});
    w.reject_unknown_keys();
  }

  if (root.has("solid")) {
    for (const auto& b : root.array_of_tables("solid")) {
      const auto [bx0, bx1] = extent(b, "x");
      const auto [bz0, bz1] = extent(b, "z");
      double by0 = -1e300, by1 = 1e300;
      if (b.has("y")) std::tie(by0, by1) = extent(b, "y");
      s.solids.push_back({{bx0, by0, bz0}, {bx1, by1, bz1}});
      b.reject_unknown_keys();
    }
  }

  if (root.has("plate")) {
    for (const auto& b : root.array_of_tables("plate")) {
      PlateSpec plate;
      const std::string axis = b.string_or("normal", "z");
      if (axis != "x" && axis != "y" && axis != "z")
        b.fail("normal", "a plate's normal is x, y or z");
      plate.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      plate.at = b.number("at");
      plate.lower = Eigen::Vector3d::Constant(-1e300);
      plate.upper = Eigen::Vector3d::Constant(1e300);
      for (int a = 0; a < 3; ++a) {
        if (a == plate.axis) continue;
        const std::string key = a == 0 ? "x" : a == 1 ? "y" : "z";
        if (a == 1 && !b.has("y")) continue;
        std::tie(plate.lower[a], plate.upper[a]) = extent(b, key);
      }
      s.plates.push_back(plate);
      b.reject_unknown_keys();
    }
  }

  if (const auto m = root.optional_table("motion")) {
    s.motion.type = m->string("type");
    if (s.motion.type == "horizontal_oscillation") {
      s.motion.amplitude = m->number("amplitude");
      s.motion.omega = m->positive("omega");
    } else if (s.motion.type != "none") {
      m->fail("type", "unknown motion '" + s.motion.type + "' (none | horizontal_oscillation)");
    }
    m->reject_unknown_keys();
  }

  if (const auto w = root.optional_table("waves")) {
    s.waves.height = w->number("height_m");
    if (!(s.waves.height >= 0.0)) w->fail("height_m", "a wave height is >= 0 (m)");
    s.waves.omega = w->positive("omega_rad_s");
    const double heading = w->number_or("heading_deg", 0.0);
    if (heading != 0.0 && heading != 180.0) {
      w->fail("heading_deg", "0 (towards +x) or 180 (towards -x)");
    }
    s.waves.heading = heading * std::numbers::pi / 180.0;
    s.waves.ramp = w->number_or("ramp_s", 2.0 * 2.0 * std::numbers::pi / s.waves.omega);
    if (!(s.waves.ramp >= 0.0)) w->fail("ramp_s", "a ramp time is >= 0 (s)");
    // The calm level: the hydrostatic sides', which must agree.
    std::optional<double> calm;
    for (int k = 0; k < 4; ++k) {
      if (s.boundaries.kind[k] != ns::BoundaryKind::kHydrostatic) continue;
      if (calm && std::abs(*calm - s.boundaries.level[k]) > 1e-12) {
        w->fail("height_m", "the hydrostatic sides' levels differ: a wave needs one calm level");
      }
      calm = s.boundaries.level[k];
    }
    if (!calm) w->fail("height_m", "a wave enters through hydrostatic sides: the case has none");
    s.waves.calm_level = *calm;
    w->reject_unknown_keys();
  }

  if (const auto n = root.optional_table("numerics")) {
    s.time_step.courant_limit = n->positive_or("courant", s.time_step.courant_limit);
    s.time_step.air_courant_limit = n->number_or("air_courant", 0.0);
    if (!(s.time_step.air_courant_limit >= 0.0 && s.time_step.air_courant_limit <= 1.0)) {
      n->fail("air_courant", "a Courant limit in [0, 1] for the cells deep in air (0 = off)");
    }
    s.time_step.max_step = n->positive_or("max_step", s.time_step.max_step);
    s.time_step.min_step = n->positive_or("min_step", s.time_step.min_step);
    s.time_step.fixed_step = n->number_or("fixed_step", 0.0);
    if (s.time_step.fixed_step < 0.0)
      n->fail("fixed_step", "must not be negative (0 = Courant-limited)");
    if (!(s.time_step.min_step <= s.time_step.max_step))
      n->fail("min_step", "must not exceed max_step");
    const auto solver = n->string_or("pressure_solver", "cholmod");
    if (solver == "cholmod") {
      s.pressure_solver = ns::PressureSolverKind::kCholmod;
    } else if (solver == "cg") {
      s.pressure_solver = ns::PressureSolverKind::kConjugateGradient;
    } else if (solver == "cg_mg") {
      // CG with an aggregation-multigrid V-cycle (ns/aggregation_multigrid.hpp): large 3-D.
      s.pressure_solver = ns::PressureSolverKind::kMultigridConjugateGradient;
    } else {
      n->fail("pressure_solver", "unknown solver '" + solver + "' (cholmod | cg | cg_mg)");
    }
    const auto vof = n->string_or("vof_scheme", "cicsam");
    if (vof == "cicsam") {
      s.vof_scheme = ns::CicsamAdvection::FaceScheme::kCicsam;
    } else if (vof == "hric") {
      s.vof_scheme = ns::CicsamAdvection::FaceScheme::kHric;
    } else {
      n->fail("vof_scheme", "unknown scheme '" + vof + "' (cicsam | hric)");
    }
    // Time integration of the volume fraction: explicit, or the Crank-Nicolson of Eq. 5.13
    // (ns/cicsam.hpp; docs/validation/ns.md compares them).
    const auto vof_time = n->string_or("vof_time", "explicit");
    if (vof_time == "explicit") {
      s.vof_time = ns::CicsamAdvection::TimeScheme::kExplicit;
    } else if (vof_time == "crank_nicolson") {
      s.vof_time = ns::CicsamAdvection::TimeScheme::kCrankNicolson;
    } else {
      n->fail("vof_time", "unknown time scheme '" + vof_time + "' (explicit | crank_nicolson)");
    }
    // The faces' weight (ns/mixture.hpp): the face density, or the level segment's density
    // that keeps still water at rest under gravity oblique to the grid.
    const auto weight = n->string_or("face_weight", "level");
    if (weight == "arithmetic") {
      s.face_weight = ns::FaceWeight::kArithmetic;
    } else if (weight == "level") {
      s.face_weight = ns::FaceWeight::kLevel;
    } else {
      n->fail("face_weight", "unknown '" + weight + "' (arithmetic | level)");
    }
    // When in a step the frame's motion is felt (ns::ForcingTime): at its start or middle.
    const auto forcing = n->string_or("forcing", "step_start");
    if (forcing == "step_start") {
      s.forcing_time = ns::ForcingTime::kStepStart;
    } else if (forcing == "step_middle") {
      s.forcing_time = ns::ForcingTime::kStepMiddle;
    } else if (forcing == "step_end") {
      s.forcing_time = ns::ForcingTime::kStepEnd;
    } else {
      n->fail("forcing", "unknown '" + forcing + "' (step_start | step_middle | step_end)");
    }
    // The rise of entrained air through the water in mixed cells (ns/bubble_drift.hpp).
    s.bubble_drift.slip_speed = n->number_or("bubble_rise_m_s", 0.0);
    if (!(s.bubble_drift.slip_speed >= 0.0 && s.bubble_drift.slip_speed <= 1.0)) {
      n->fail("bubble_rise_m_s",
              "a bubble rise speed in [0, 1] m/s (0 = off; bubbles of a few "
              "mm: about 0.25)");
    }
    n->reject_unknown_keys();
  }

  // Trapped air: the air model, and vents (sub-grid openings to the atmosphere).
  if (const auto a = root.optional_table("air")) {
    const auto model = a->string_or("model", "incompressible");
    if (model == "incompressible") {
      s.air.model = ns::AirModel::kIncompressible;
    } else if (model == "isothermal") {
      s.air.model = ns::AirModel::kIsothermal;
    } else if (model == "adiabatic") {
      s.air.model = ns::AirModel::kAdiabatic;
    } else {
      a->fail("model",
              "unknown air model '" + model + "' (incompressible | isothermal | adiabatic)");
    }
    s.air.atmospheric_pressure =
        a->positive_or("atmospheric_pressure_pa", s.air.atmospheric_pressure);
    if (a->has("gamma")) {
      if (s.air.model != ns::AirModel::kAdiabatic)
        a->fail("gamma", "only the \"adiabatic\" air model has gamma");
      s.air.gamma = a->number("gamma");
      if (!(s.air.gamma >= 1.0 && s.air.gamma <= 5.0 / 3.0))
        a->fail("gamma", "the ratio of specific heats lies in [1, 5/3]");
    }
    a->reject_unknown_keys();
  }
  if (root.has("vent")) {
    const auto grid = s.grid();
    for (const auto& v : root.array_of_tables("vent")) {
      ns::Vent vent;
      vent.name = v.string("name");
      if (vent.name.empty() || vent.name.find_first_of(", \"\n") != std::string::npos)
        v.fail("name", "a vent name is a non-empty word");
      for (const auto& other : s.air.vents) {
        if (other.name == vent.name) v.fail("name", "vent '" + vent.name + "' is defined twice");
      }
      // A point in a fluid cell: [x, z] in 2-D (y mid-slab), or [x, y, z].
      const auto at = v.numbers("at");
      if (at.size() == 3) {
        vent.at = {at[0], at[1], at[2]};
      } else if (at.size() == 2 && !three_d) {
        vent.at = {at[0], 0.5 * (s.lower.y() + s.upper.y()), at[1]};
      } else {
        v.fail("at", three_d ? "expected [x, y, z] (m)" : "expected [x, z] or [x, y, z] (m)");
      }
      std::array<int, 3> ijk{};
      for (int axis = 0; axis < 3; ++axis) {
        if (!(vent.at[axis] >= s.lower[axis] && vent.at[axis] <= s.upper[axis])) {
          v.fail("at", "the vent lies outside the grid (" + std::string(1, "xyz"[axis]) + " from " +
                           std::to_string(s.lower[axis]) + " to " + std::to_string(s.upper[axis]) +
                           " m)");
        }
        const Eigen::VectorXd& nodes = grid.nodes(axis);
        const auto upper =
            std::upper_bound(nodes.data(), nodes.data() + nodes.size(), vent.at[axis]);
        ijk[axis] = std::clamp(static_cast<int>(upper - nodes.data()) - 1, 0, s.cells[axis] - 1);
      }
      // The same rule as ns_case(): a cell is solid when its centre lies in a solid box.
      const Eigen::Vector3d centre = grid.cell_centre(ijk[0], ijk[1], ijk[2]);
      for (const auto& b : s.solids) {
        if ((centre.array() >= b.lower.array()).all() && (centre.array() <= b.upper.array()).all())
          v.fail("at", "the vent lies in a solid cell (a [[solid]] box)");
      }
      vent.area = v.positive("area_m2");
      vent.discharge_coefficient =
          v.positive_or("discharge_coefficient", vent.discharge_coefficient);
      if (vent.discharge_coefficient > 1.0)
        v.fail("discharge_coefficient", "expected a value in (0, 1]");
      v.reject_unknown_keys();
      s.air.vents.push_back(vent);
    }
  }

  const auto t = root.table("time");
  s.end_time = t.positive("end");
  t.reject_unknown_keys();
  if (const auto o = root.optional_table("output")) {
    s.output_every = o->positive_or("every", s.output_every);
    s.vtk_every = o->number_or("vtk_every", 0.0);
    if (s.vtk_every < 0.0) o->fail("vtk_every", "must not be negative (0 = no VTK output)");
    s.checkpoint_every = o->number_or("checkpoint_every", 0.0);
    if (s.checkpoint_every < 0.0)
      o->fail("checkpoint_every", "must not be negative (0 = at the end only)");
    o->reject_unknown_keys();
  }

  if (root.has("monitor")) {
    for (const auto& m : root.array_of_tables("monitor")) {
      MonitorSpec spec;
      spec.name = m.string("name");
      if (spec.name.empty() || spec.name.find_first_of(", \"\n") != std::string::npos) {
        m.fail("name", "a monitor name is a non-empty word (it becomes a CSV column)");
      }
      for (const auto& other : s.monitors) {
        if (other.name == spec.name) m.fail("name", "monitor '" + spec.name + "' is defined twice");
      }
      const auto kind = m.string("kind");
      auto coordinate = [&](const char* key, int axis, double fallback) {
        const double v = m.number_or(key, fallback);
        if (v < s.lower[axis] || v > s.upper[axis]) {
          m.fail(key, "probe lies outside the domain (" + std::to_string(s.lower[axis]) + " to " +
                          std::to_string(s.upper[axis]) + " m)");
        }
        return v;
      };
      const double ymid = 0.5 * (s.lower.y() + s.upper.y());
      if (kind == "height") {
        spec.kind = MonitorSpec::Kind::kHeight;
        spec.point = {coordinate("x", 0, 0.0), coordinate("y", 1, ymid), s.lower.z()};
      } else if (kind == "pressure") {
        spec.kind = MonitorSpec::Kind::kPressure;
        spec.point = {coordinate("x", 0, 0.0), coordinate("y", 1, ymid), coordinate("z", 2, 0.0)};
      } else if (kind == "volume") {
        spec.kind = MonitorSpec::Kind::kVolume;
      } else if (kind == "front") {
        spec.kind = MonitorSpec::Kind::kFront;
      } else if (kind == "water") {
        spec.kind = MonitorSpec::Kind::kWater;
        // An optional box of cell centres (a compartment): any of x, y, z as [from, to].
        const char* axes[3] = {"x", "y", "z"};
        for (int axis = 0; axis < 3; ++axis) {
          if (!m.has(axes[axis])) continue;
          const auto [a, b] = extent(m, axes[axis]);
          spec.lower[axis] = a;
          spec.upper[axis] = b;
        }
      } else if (kind == "section_flow") {
        spec.kind = MonitorSpec::Kind::kSectionFlow;
        const auto normal = m.string("normal");
        spec.axis = normal == "x" ? 0 : normal == "y" ? 1 : normal == "z" ? 2 : -1;
        if (spec.axis < 0 || (spec.axis == 1 && !three_d))
          m.fail("normal",
                 three_d ? "expected \"x\", \"y\" or \"z\"" : "expected \"x\" or \"z\" (2-D)");
        spec.at = m.number("at");
        if (!(spec.at > s.lower[spec.axis] && spec.at < s.upper[spec.axis])) {
          m.fail("at", "the plane must lie inside the domain (" +
                           std::to_string(s.lower[spec.axis]) + " to " +
                           std::to_string(s.upper[spec.axis]) + " m); a side is kind \"flow\"");
        }
        const char* axes[3] = {"x", "y", "z"};
        for (int axis = 0; axis < 3; ++axis) {
          if (axis == spec.axis || !m.has(axes[axis])) continue;
          const auto [a, b] = extent(m, axes[axis]);
          spec.lower[axis] = a;
          spec.upper[axis] = b;
        }
      } else if (kind == "force" || kind == "wall_load" || kind == "flow") {
        spec.kind = kind == "force"       ? MonitorSpec::Kind::kForce
                    : kind == "wall_load" ? MonitorSpec::Kind::kWallLoad
                                          : MonitorSpec::Kind::kFlow;
        // The side (optional for wall_load: all wall faces in the box, solid cells' too).
        spec.has_side = m.has("side") || spec.kind != MonitorSpec::Kind::kWallLoad;
        if (spec.has_side) {
          const auto side = m.string("side");
          int k = 0;
          while (k < 6 && side != kSideKeys[k]) ++k;
          if (k == 6) m.fail("side", "unknown side '" + side + "' (x_min | x_max | ... | z_max)");
          spec.side = static_cast<ns::Side>(k);
          if (spec.kind == MonitorSpec::Kind::kFlow && !ns::is_open(s.boundaries.kind[k])) {
            m.fail("side", "side '" + side + "' is a wall: a flow monitor needs an open side");
          }
        }
        // The box of face centres: any of x, y, z as [from, to] (force: z only).
        const char* axes[3] = {"x", "y", "z"};
        for (int axis = 0; axis < 3; ++axis) {
          if (spec.kind == MonitorSpec::Kind::kForce && axis != 2) continue;
          if (!m.has(axes[axis])) continue;
          const auto [a, b] = extent(m, axes[axis]);
          spec.lower[axis] = a;
          spec.upper[axis] = b;
        }
        if (spec.kind == MonitorSpec::Kind::kWallLoad) {
          // The moment's reference point: [x, z] in 2-D, [x, y, z] in 3-D.
          const auto p = m.numbers("about");
          if (p.size() != (three_d ? 3u : 2u)) {
            m.fail("about", three_d ? "expected [x, y, z] (m)" : "expected [x, z] (m, 2-D)");
          }
          spec.about =
              three_d ? Eigen::Vector3d(p[0], p[1], p[2]) : Eigen::Vector3d(p[0], ymid, p[1]);
        }
      } else if (kind == "vent") {
        // The air outflow of a [[vent]] (the last step's, from the projection).
        spec.kind = MonitorSpec::Kind::kVent;
        spec.vent = m.string("vent");
        bool known = false;
        for (const auto& v : s.air.vents) known = known || v.name == spec.vent;
        if (!known) m.fail("vent", "no [[vent]] is named '" + spec.vent + "'");
      } else {
        m.fail("kind", "unknown monitor '" + kind +
                           "' (height | pressure | volume | water | front | force | wall_load |"
                           " flow | section_flow | vent)");
      }
      m.reject_unknown_keys();
      s.monitors.push_back(spec);
    }
  }
  root.reject_unknown_keys();
  return s;
}

ns::RectilinearGrid TankScenario::grid() const {
  if (nodes[0].empty() && nodes[1].empty() && nodes[2].empty()) {
    return ns::RectilinearGrid::uniform(lower, upper, cells);
  }
  std::array<Eigen::VectorXd, 3> n;
  for (int k = 0; k < 3; ++k) {
    n[k] = nodes[k].empty()
               ? Eigen::VectorXd(Eigen::VectorXd::LinSpaced(cells[k] + 1, lower[k], upper[k]))
               : Eigen::Map<const Eigen::VectorXd>(nodes[k].data(),
                                                   static_cast<Eigen::Index>(nodes[k].size()));
  }
  return ns::RectilinearGrid(n[0], n[1], n[2]);
}

ns::NsCase TankScenario::ns_case() const {
  ns::NsCase c(grid());
  for (const auto& p : plates) {
    const Eigen::VectorXd& nodes = c.grid.nodes(p.axis);
    Eigen::Index n = 0;
    (nodes.array() - p.at).abs().minCoeff(&n);
    const auto dims = c.grid.face_dims(p.axis);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          std::array<int, 3> ijk{i, j, k};
          if (ijk[p.axis] != n) continue;
          bool inside = true;
          for (int a = 0; a < 3; ++a) {
            if (a == p.axis) continue;
            const double centre = c.grid.centres(a)[ijk[a]];
            inside = inside && centre >= p.lower[a] && centre <= p.upper[a];
          }
          if (inside) c.grid.set_blocked_face(p.axis, i, j, k);
        }
  }
  for (const auto& b : solids) {
    for (int k = 0; k < cells[2]; ++k)
      for (int j = 0; j < cells[1]; ++j)
        for (int i = 0; i < cells[0]; ++i) {
          const Eigen::Vector3d centre = c.grid.cell_centre(i, j, k);
          if ((centre.array() >= b.lower.array()).all() &&
              (centre.array() <= b.upper.array()).all())
            c.grid.set_solid(i, j, k);
        }
  }
  c.fluids = fluids;
  c.boundaries = boundaries;
  c.gravity = gravity;
  c.time_step = time_step;
  c.pressure_solver = pressure_solver;
  c.vof_scheme = vof_scheme;
  c.vof_time = vof_time;
  c.face_weight = face_weight;
  c.forcing_time = forcing_time;
  c.bubble_drift = bubble_drift;
  c.air = air;
  const auto boxes = water;
  c.initial_water = [boxes](const Eigen::Vector3d& p) {
    for (const auto& b : boxes) {
      if ((p.array() >= b.lower.array()).all() && (p.array() <= b.upper.array()).all()) return 1.0;
    }
    return 0.0;
  };
  if (motion.type == "horizontal_oscillation") {
    c.frame_motion = ns::horizontal_oscillation(motion.amplitude, motion.omega, gravity);
  }
  if (waves.height > 0.0) {
    // Earth axes: X, Y the grid's x, y; Z up from the calm surface.
    const auto wave = seakeeping::IncidentWave::regular(0.5 * waves.height, waves.omega,
                                                        waves.heading, 0.0, -gravity.z());
    const WaveSpec spec = waves;
    c.sea = [wave, spec](double x, double y, double t) {
      return spec.calm_level + wave_pressure_head(wave, spec.ramp, t, {x, y, 0.0});
    };
    const double rho_g = fluids.water_density * -gravity.z();
    c.sea_wave_pressure = [wave, spec, rho_g](const Eigen::Vector3d& p, double t) {
      const double z = p.z() - spec.calm_level;
      if (z >= 0.0) return 0.0;
      return rho_g * (wave_pressure_head(wave, spec.ramp, t, {p.x(), p.y(), z}) -
                      wave_pressure_head(wave, spec.ramp, t, {p.x(), p.y(), 0.0}));
    };
  }
  return c;
}

std::vector<std::string> monitor_columns(const TankScenario& scenario) {
  const bool two_d = scenario.cells[1] == 1;
  std::vector<std::string> out;
  auto add = [&](const std::string& name, std::initializer_list<const char*> values) {
    for (const char* v : values) out.push_back(name + "." + v);
  };
  for (const auto& m : scenario.monitors) {
    switch (m.kind) {
      case MonitorSpec::Kind::kForce:
        add(m.name, {"fx", "fy", "fz"});
        break;
      case MonitorSpec::Kind::kWallLoad:
        if (two_d) {
          add(m.name, {"fx", "fz", "my"});
        } else {
          add(m.name, {"fx", "fy", "fz", "mx", "my", "mz"});
        }
        break;
      case MonitorSpec::Kind::kWater:
        if (two_d) {
          add(m.name, {"volume", "xc", "zc"});
        } else {
          add(m.name, {"volume", "xc", "yc", "zc"});
        }
        break;
      case MonitorSpec::Kind::kFlow:
      case MonitorSpec::Kind::kSectionFlow:
        add(m.name, {"q", "qw", "vw"});
        break;
      default:
        out.push_back(m.name);
    }
  }
  return out;
}

std::vector<double> evaluate_monitors(const TankScenario& scenario, const ns::Solver& solver) {
  const auto& grid = solver.grid();
  const auto& f = solver.fields();
  const bool two_d = scenario.cells[1] == 1;
  std::vector<double> out;
  for (const auto& m : scenario.monitors) {
    switch (m.kind) {
      case MonitorSpec::Kind::kHeight:
        out.push_back(ns::water_height(grid, f.alpha, m.point.x(), m.point.y()));
        break;
      case MonitorSpec::Kind::kPressure:
        out.push_back(ns::pressure_at(grid, f.pressure, m.point));
        break;
      case MonitorSpec::Kind::kVolume:
        out.push_back(ns::water_inventory(grid, f.alpha).volume);
        break;
      case MonitorSpec::Kind::kFront:
        out.push_back(ns::surge_front(grid, f.alpha));
        break;
      case MonitorSpec::Kind::kForce: {
        const auto force = ns::wall_pressure_force(grid, f.pressure, m.side, m.lower, m.upper);
        out.insert(out.end(), {force.x(), force.y(), force.z()});
        break;
      }
      case MonitorSpec::Kind::kWallLoad: {
        const auto motion = solver.frame_motion(solver.time());
        const auto load =
            ns::wall_load(grid, solver.face_topology(), f.pressure, solver.mixture().density,
                          motion.gravity - motion.acceleration, m.lower, m.upper,
                          m.has_side ? static_cast<int>(m.side) : -1, m.about);
        if (two_d) {
          out.insert(out.end(), {load.force.x(), load.force.z(), load.moment.y()});
        } else {
          out.insert(out.end(), {load.force.x(), load.force.y(), load.force.z(), load.moment.x(),
                                 load.moment.y(), load.moment.z()});
        }
        break;
      }
      case MonitorSpec::Kind::kWater: {
        const auto water = ns::water_inventory(grid, f.alpha, m.lower, m.upper);
        out.push_back(water.volume);
        out.push_back(water.centroid.x());
        if (!two_d) out.push_back(water.centroid.y());
        out.push_back(water.centroid.z());
        break;
      }
      case MonitorSpec::Kind::kFlow: {
        const auto flow = ns::open_side_flow(grid, solver.face_topology(), f.velocity, f.alpha,
                                             solver.open_boundary_values(), m.side, m.lower,
                                             m.upper, &solver.passed_water());
        out.insert(out.end(), {flow.volume, flow.water, flow.passed_water});
        break;
      }
      case MonitorSpec::Kind::kVent: {
        const auto flows = solver.vent_flows();
        double q = 0.0;
        for (std::size_t v = 0; v < scenario.air.vents.size(); ++v) {
          if (scenario.air.vents[v].name == m.vent && v < flows.size()) q = flows[v];
        }
        out.push_back(q);
        break;
      }
      case MonitorSpec::Kind::kSectionFlow: {
        const auto flow = ns::section_flow(grid, solver.face_topology(), f.velocity, f.alpha,
                                           m.axis, m.at, m.lower, m.upper, &solver.passed_water());
        out.insert(out.end(), {flow.volume, flow.water, flow.passed_water});
        break;
      }
    }
  }
  return out;
}

std::string resolved_toml(const TankScenario& s) {
  const bool two_d = s.cells[1] == 1 && s.lower.y() == 0.0 && s.upper.y() == 1.0;
  std::ostringstream o;
  o << std::setprecision(12);
  o << "# Every setting of this run, defaults included (seaflood run). SI units: m, s, kg, Pa.\n"
    << "# Read from " << s.source.string() << "\n"
    << "kind = \"tank\"\n"
    << "title = \"" << s.title << "\"\n\n"
    << "[domain]\n"
    << "x = [" << s.lower.x() << ", " << s.upper.x() << "]\n";
  if (!two_d) o << "y = [" << s.lower.y() << ", " << s.upper.y() << "]\n";
  o << "z = [" << s.lower.z() << ", " << s.upper.z() << "]\n";
  for (int k = 0; k < 3; ++k) {
    if (s.nodes[k].empty()) continue;
    o << "xyz"[k] << "_nodes = [" << std::setprecision(17);
    for (std::size_t i = 0; i < s.nodes[k].size(); ++i) o << (i ? ", " : "") << s.nodes[k][i];
    o << std::setprecision(12) << "]   # m\n";
  }
  if (two_d) {
    o << "cells = [" << s.cells[0] << ", " << s.cells[2] << "]\n\n";
  } else {
    o << "cells = [" << s.cells[0] << ", " << s.cells[1] << ", " << s.cells[2] << "]\n\n";
  }
  o << "[fluids]\n"
    << "water_density = " << s.fluids.water_density << "    # kg/m^3\n"
    << "water_viscosity = " << s.fluids.water_viscosity << "  # Pa s\n"
    << "air_density = " << s.fluids.air_density << "\n"
    << "air_viscosity = " << s.fluids.air_viscosity << "\n"
    << "gravity = " << -s.gravity.z() << "          # m/s^2\n\n"
    << "[boundaries]\n";
  for (int k = 0; k < 6; ++k) {
    if (two_d && (k == 2 || k == 3)) continue;
    o << kSideKeys[k] << " = \""
      << (s.boundaries.stream[static_cast<std::size_t>(k)] ? "stream"
                                                           : boundary_name(s.boundaries.kind[k]))
      << "\"\n";
    if (s.boundaries.kind[k] == ns::BoundaryKind::kHydrostatic) {
      o << kSideKeys[k] << "_level = " << s.boundaries.level[k] << "  # m, still-water level\n";
    }
  }
  if (s.boundaries.has_stream()) {
    o << "stream_velocity_m_s = [" << s.boundaries.stream_velocity[0] << ", "
      << s.boundaries.stream_velocity[1] << "]   # the uniform stream, m/s\n"
      << "stream_ramp_s = " << s.boundaries.stream_ramp << "\n";
  }
  o << "open_inflow = \""
    << (s.boundaries.inflow == ns::OpenInflow::kStatic ? "static" : "total_pressure")
    << "\"   # total_pressure | static: what inflow through an open side meets\n";
  for (const auto& w : s.water) {
    o << "\n[[water]]\n"
      << "x = [" << w.lower.x() << ", " << w.upper.x() << "]\n";
    if (!two_d && w.lower.y() > -1e299) o << "y = [" << w.lower.y() << ", " << w.upper.y() << "]\n";
    o << "z = [" << w.lower.z() << ", " << w.upper.z() << "]\n";
  }
  for (const auto& b : s.solids) {
    o << "\n[[solid]]\n"
      << "x = [" << b.lower.x() << ", " << b.upper.x() << "]\n";
    if (!two_d && b.lower.y() > -1e299) o << "y = [" << b.lower.y() << ", " << b.upper.y() << "]\n";
    o << "z = [" << b.lower.z() << ", " << b.upper.z() << "]\n";
  }
  for (const auto& p : s.plates) {
    const char* names[3] = {"x", "y", "z"};
    o << "\n[[plate]]   # zero-thickness wall\nnormal = \"" << names[p.axis] << "\"\nat = " << p.at
      << "\n";
    for (int a = 0; a < 3; ++a) {
      if (a == p.axis || p.lower[a] < -1e299) continue;
      o << names[a] << " = [" << p.lower[a] << ", " << p.upper[a] << "]\n";
    }
  }
  o << "\n[motion]\n"
    << "type = \"" << s.motion.type << "\"\n";
  if (s.motion.type == "horizontal_oscillation") {
    o << "amplitude = " << s.motion.amplitude << "  # m, x_frame = amplitude sin(omega t)\n"
      << "omega = " << s.motion.omega << "  # rad/s\n";
  }
  if (s.waves.height > 0.0) {
    o << "\n[waves]   # a regular deep-water wave through the hydrostatic sides\n"
      << "height_m = " << s.waves.height << "\nomega_rad_s = " << s.waves.omega
      << "\nheading_deg = " << std::round(s.waves.heading * 180.0 / std::numbers::pi)
      << "\nramp_s = " << s.waves.ramp << "\n";
  }
  o << "\n[numerics]\n"
    << "courant = " << s.time_step.courant_limit << "\n"
    << "air_courant = " << s.time_step.air_courant_limit << "\n"
    << "max_step = " << s.time_step.max_step << "\n"
    << "min_step = " << s.time_step.min_step << "\n"
    << "fixed_step = " << s.time_step.fixed_step << "\n"
    << "pressure_solver = \"" << ns::pressure_solver_name(s.pressure_solver) << "\"\n"
    << "vof_scheme = \""
    << (s.vof_scheme == ns::CicsamAdvection::FaceScheme::kHric ? "hric" : "cicsam") << "\"\n"
    << "vof_time = \""
    << (s.vof_time == ns::CicsamAdvection::TimeScheme::kCrankNicolson ? "crank_nicolson"
                                                                      : "explicit")
    << "\"   # explicit | crank_nicolson (Eq. 5.13)\n"
    << "face_weight = \"" << (s.face_weight == ns::FaceWeight::kLevel ? "level" : "arithmetic")
    << "\"   # arithmetic | level (ns/mixture.hpp)\n"
    << "forcing = \""
    << (s.forcing_time == ns::ForcingTime::kStepEnd      ? "step_end"
        : s.forcing_time == ns::ForcingTime::kStepMiddle ? "step_middle"
                                                         : "step_start")
    << "\"   # step_start | step_middle | step_end: when in a step the motion is felt\n"
    << "bubble_rise_m_s = " << s.bubble_drift.slip_speed
    << "   # m/s, air's slip through the water in mixed cells (0: off)\n\n";
  const char* air_models[3] = {"incompressible", "isothermal", "adiabatic"};
  o << "[air]\n"
    << "model = \"" << air_models[static_cast<int>(s.air.model)]
    << "\"   # incompressible | isothermal | adiabatic\n"
    << "atmospheric_pressure_pa = " << s.air.atmospheric_pressure << "  # absolute, at p = 0\n";
  if (s.air.model == ns::AirModel::kAdiabatic) o << "gamma = " << s.air.gamma << "\n";
  for (const auto& v : s.air.vents) {
    o << "\n[[vent]]\n"
      << "name = \"" << v.name << "\"\n"
      << "at = [" << v.at.x() << ", " << v.at.y() << ", " << v.at.z() << "]  # m\n"
      << "area_m2 = " << v.area << "\n"
      << "discharge_coefficient = " << v.discharge_coefficient << "\n";
  }
  o << "\n[time]\n"
    << "end = " << s.end_time << "\n\n"
    << "[output]\n"
    << "every = " << s.output_every << "\n"
    << "vtk_every = " << s.vtk_every << "\n"
    << "checkpoint_every = " << s.checkpoint_every << "\n";
  for (const auto& m : s.monitors) {
    o << "\n[[monitor]]\n"
      << "name = \"" << m.name << "\"\n"
      << "kind = \"" << monitor_kind_name(m.kind) << "\"\n";
    switch (m.kind) {
      case MonitorSpec::Kind::kHeight:
        o << "x = " << m.point.x() << "\n";
        if (!two_d) o << "y = " << m.point.y() << "\n";
        break;
      case MonitorSpec::Kind::kPressure:
        o << "x = " << m.point.x() << "\n";
        if (!two_d) o << "y = " << m.point.y() << "\n";
        o << "z = " << m.point.z() << "\n";
        break;
      case MonitorSpec::Kind::kVent:
        o << "vent = \"" << m.vent << "\"\n";
        break;
      case MonitorSpec::Kind::kForce:
      case MonitorSpec::Kind::kWallLoad:
      case MonitorSpec::Kind::kFlow:
      case MonitorSpec::Kind::kWater:
      case MonitorSpec::Kind::kSectionFlow: {
        if (m.kind == MonitorSpec::Kind::kSectionFlow) {
          const char* normals[3] = {"x", "y", "z"};
          o << "normal = \"" << normals[m.axis] << "\"\n"
            << "at = " << m.at << "  # m, the plane (the grid node plane nearest it)\n";
        }
        const bool sided =
            m.kind != MonitorSpec::Kind::kWater && m.kind != MonitorSpec::Kind::kSectionFlow;
        if (sided && m.has_side) o << "side = \"" << kSideKeys[static_cast<int>(m.side)] << "\"\n";
        const char* axes[3] = {"x", "y", "z"};
        for (int axis = 0; axis < 3; ++axis) {
          if (two_d && axis == 1) continue;
          if (m.lower[axis] > -1e299)
            o << axes[axis] << " = [" << m.lower[axis] << ", " << m.upper[axis] << "]\n";
        }
        if (m.kind == MonitorSpec::Kind::kWallLoad) {
          o << "about = [" << m.about.x() << ", ";
          if (!two_d) o << m.about.y() << ", ";
          o << m.about.z() << "]  # m, the moment's reference point\n";
        }
        break;
      }
      default:
        break;
    }
  }
  return o.str();
}

}  // namespace seaflood::coupling
