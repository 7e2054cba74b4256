// Reader and writer of the ship case files (kind = "ship").
#include "coupling/ship_scenario.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_list.hpp"
#include "core/toml_override.hpp"
#include "core/toml_reader.hpp"
#include "seakeeping/strip_theory.hpp"

namespace seaflood::coupling {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<const char*, seakeeping::kDofs> kDofNames = {"sway", "heave", "roll", "pitch",
                                                                  "yaw"};

// A number list given as an array or as the command-line form "0.3:1.1:0.05".
std::vector<double> number_list(const core::TomlTable& t, const std::string& key) {
  try {
    return core::parse_number_list(t.string(key));
  } catch (const core::InputError&) {
    return t.numbers(key);
  } catch (const std::invalid_argument& e) {
    t.fail(key, e.what());
  }
}

}  // namespace

ShipScenario read_ship_scenario(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  auto root_value = core::parse_toml_file(file);
  for (const auto& o : overrides) core::apply_override(root_value, o);
  const core::TomlTable root(root_value, file.string());
  ShipScenario s;
  s.source = file;
  if (root.string("kind") != "ship") root.fail("kind", "this reader takes kind = \"ship\"");
  s.title = root.string_or("title", file.stem().string());
  s.hull = root.path("hull");

  const auto db = root.table("database");
  if (db.has("path")) s.database_path = db.path("path");
  if (db.has("omegas")) {
    s.omegas = number_list(db, "omegas");
    for (std::size_t i = 0; i < s.omegas.size(); ++i) {
      if (!(s.omegas[i] > 0.0) || !std::isfinite(s.omegas[i]) ||
          (i > 0 && !(s.omegas[i] > s.omegas[i - 1]))) {
        db.fail("omegas", "frequencies must be finite, > 0 and increasing (rad/s)");
      }
    }
  } else if (!s.database_path) {
    db.fail("omegas", "give the database frequencies (rad/s), e.g. \"0.05:3.0:0.05\", or a path");
  }
  s.panels = static_cast<int>(db.integer_or("panels", s.panels));
  if (s.panels < 8 || s.panels > 400) db.fail("panels", "panels per section: 8 to 400");
  s.memory_fit_error = db.positive_or("memory_fit_error", s.memory_fit_error);
  if (s.memory_fit_error > 0.5) db.fail("memory_fit_error", "a relative fit error below 0.5");
  s.memory_max_order = static_cast<int>(db.integer_or("memory_max_order", s.memory_max_order));
  if (s.memory_max_order < 2 || s.memory_max_order > 20 || s.memory_max_order % 2 != 0) {
    db.fail("memory_max_order", "an even order from 2 to 20");
  }
  s.coefficients = db.string_or("coefficients", s.coefficients);
  if (s.coefficients != "equilibrium" && s.coefficients != "instantaneous") {
    db.fail("coefficients", "unknown '" + s.coefficients + "' (equilibrium | instantaneous)");
  }
  s.draft_step_m = db.positive_or("draft_step_m", s.draft_step_m);
  s.heel_step_deg = db.positive_or("heel_step_deg", s.heel_step_deg);
  if (s.heel_step_deg > 20.0) db.fail("heel_step_deg", "a heel step up to 20 deg");
  db.reject_unknown_keys();

  if (const auto f = root.optional_table("floodwater")) {
    s.floodwater = f->string_or("model", s.floodwater);
    if (s.floodwater != "none" && s.floodwater != "frozen" && s.floodwater != "quasi_static" &&
        s.floodwater != "cfd") {
      f->fail("model", "unknown floodwater model '" + s.floodwater +
                           "' (none | frozen | quasi_static | cfd)");
    }
    if (const auto c = f->optional_table("cfd")) {
      auto& cfd = s.cfd;
      cfd.cell_m = c->positive_or("cell_m", cfd.cell_m);
      if (c->has("opening_cell_m")) {
        cfd.opening_cell_m = c->positive_or("opening_cell_m", cfd.cell_m);
        if (cfd.opening_cell_m > cfd.cell_m) {
          c->fail("opening_cell_m", "the cell width at the openings is at most cell_m");
        }
      }
      cfd.expansion = c->positive_or("expansion", cfd.expansion);
      if (!(cfd.expansion > 1.0 && cfd.expansion <= 2.0)) {
        c->fail("expansion", "a width ratio of neighbouring cells above 1, up to 2");
      }
      cfd.courant = c->positive_or("courant", cfd.courant);
      if (cfd.courant > 1.0) c->fail("courant", "a Courant limit up to 1");
      cfd.air_courant = c->number_or("air_courant", cfd.air_courant);
      if (!(cfd.air_courant >= 0.0 && cfd.air_courant <= 1.0)) {
        c->fail("air_courant", "a Courant limit in [0, 1] for the cells deep in air (0 = off)");
      }
      cfd.max_step_s = c->positive_or("max_step_s", cfd.max_step_s);
      cfd.pressure_solver = c->string_or("pressure_solver", cfd.pressure_solver);
      if (cfd.pressure_solver != "cholmod" && cfd.pressure_solver != "cg" &&
          cfd.pressure_solver != "cg_mg") {
        c->fail("pressure_solver", "unknown '" + cfd.pressure_solver + "' (cholmod | cg | cg_mg)");
      }
      cfd.pressure_tolerance = c->positive_or("pressure_tolerance", cfd.pressure_tolerance);
      if (!(cfd.pressure_tolerance >= 1e-14 && cfd.pressure_tolerance <= 1e-3)) {
        c->fail("pressure_tolerance", "a relative residual from 1e-14 to 1e-3");
      }
      if (c->has("compartments")) cfd.compartments = c->strings("compartments");
      cfd.sea_extent_m = c->positive_or("sea_extent_m", cfd.sea_extent_m);
      cfd.face_weight = c->string_or("face_weight", cfd.face_weight);
      if (cfd.face_weight != "level" && cfd.face_weight != "arithmetic") {
        c->fail("face_weight", "unknown '" + cfd.face_weight + "' (level | arithmetic)");
      }
      cfd.bubble_rise_m_s = c->number_or("bubble_rise_m_s", cfd.bubble_rise_m_s);
      if (!(cfd.bubble_rise_m_s >= 0.0 && cfd.bubble_rise_m_s <= 1.0)) {
        c->fail("bubble_rise_m_s",
                "a bubble rise speed in [0, 1] m/s (0 = off; bubbles of a few "
                "mm: about 0.25)");
      }
      cfd.opening_faces = c->string_or("opening_faces", cfd.opening_faces);
      if (cfd.opening_faces != "partly_open" && cfd.opening_faces != "whole") {
        c->fail("opening_faces", "unknown '" + cfd.opening_faces + "' (partly_open | whole)");
      }
      cfd.forcing = c->string_or("forcing", cfd.forcing);
      if (cfd.forcing != "step_start" && cfd.forcing != "step_middle" &&
          cfd.forcing != "step_end") {
        c->fail("forcing", "unknown '" + cfd.forcing + "' (step_start | step_middle | step_end)");
      }
      cfd.air = c->string_or("air", cfd.air);
      if (cfd.air != "isothermal" && cfd.air != "adiabatic" && cfd.air != "incompressible") {
        c->fail("air",
                "unknown air model '" + cfd.air + "' (isothermal | adiabatic | incompressible)");
      }
      cfd.open_inflow = c->string_or("open_inflow", cfd.open_inflow);
      if (cfd.open_inflow != "total_pressure" && cfd.open_inflow != "static") {
        c->fail("open_inflow", "unknown '" + cfd.open_inflow + "' (total_pressure | static)");
      }
      c->reject_unknown_keys();
    }
    if (f->has("compartments")) s.compartments = f->path("compartments");
    if (s.floodwater != "none" && !s.compartments) {
      f->fail("model", "the " + s.floodwater + " model needs compartments = \"...toml\"");
    }
    s.initial_water = f->string_or("initial", s.initial_water);
    if (s.initial_water != "sea_level" && s.initial_water != "given") {
      f->fail("initial",
              "initial water: sea_level (compartments open to the sea filled to the "
              "outside level) | given (initial_volumes_m3 only)");
    }
    if (const auto v = f->optional_table("initial_volumes_m3")) {
      for (const auto& k : v->keys()) {
        const double vol = v->number(k);
        if (!(vol >= 0.0)) v->fail(k, "a volume is >= 0 (m^3)");
        s.initial_volumes.emplace_back(k, vol);
      }
      v->reject_unknown_keys();
    }
    if (f->has("open")) s.open_openings = f->strings("open");
    if (f->has("closed")) s.closed_openings = f->strings("closed");
    f->reject_unknown_keys();
  }

  if (const auto w = root.optional_table("waves")) {
    auto& ws = s.waves;
    ws.type = w->string_or("type", ws.type);
    if (ws.type != "none" && ws.type != "regular" && ws.type != "jonswap" && ws.type != "ittc") {
      w->fail("type", "unknown wave type '" + ws.type + "' (none | regular | jonswap | ittc)");
    }
    ws.heading_deg = w->number_or("heading_deg", ws.heading_deg);
    if (!(ws.heading_deg >= 0.0 && ws.heading_deg < 360.0)) {
      w->fail("heading_deg", "the heading lies in [0, 360) deg");
    }
    ws.ramp = w->number_or("ramp_s", ws.ramp);
    if (ws.ramp < 0.0) w->fail("ramp_s", "the ramp time is >= 0 s");
    // Both sets of keys may stand in one file (switch with --set waves.type=...); the
    // type's own are required.
    const bool regular = ws.type == "regular",
               irregular = ws.type == "jonswap" || ws.type == "ittc";
    if (regular || w->has("height_m")) ws.height = w->positive("height_m");
    if (regular || w->has("omega_rad_s")) ws.omega = w->positive("omega_rad_s");
    ws.phase_deg = w->number_or("phase_deg", ws.phase_deg);
    if (irregular || w->has("hs_m")) {
      const double hs = w->positive("hs_m");
      if (irregular) ws.height = hs;
    }
    if (ws.type == "jonswap" || w->has("tp_s")) {
      const double tp = w->positive("tp_s");
      if (ws.type == "jonswap") ws.peak_period = tp;
    }
    if (ws.type == "ittc" || w->has("t1_s")) {
      const double t1 = w->positive("t1_s");
      if (ws.type == "ittc") ws.peak_period = t1;
    }
    ws.gamma = w->positive_or("gamma", ws.gamma);
    ws.components = static_cast<int>(w->integer_or("components", ws.components));
    if (ws.components < 1) w->fail("components", "at least one wave component");
    ws.omega_min = w->positive_or("omega_min_rad_s", ws.omega_min);
    ws.omega_max = w->positive_or("omega_max_rad_s", ws.omega_max);
    if (!(ws.omega_max > ws.omega_min)) w->fail("omega_max_rad_s", "needs omega_max > omega_min");
    ws.seed = w->integer_or("seed", ws.seed);
    w->reject_unknown_keys();
  }

  if (const auto m = root.optional_table("motion")) {
    if (m->has("free")) {
      s.free.fill(false);
      for (const auto& n : m->strings("free")) {
        int j = 0;
        while (j < seakeeping::kDofs && n != kDofNames[static_cast<std::size_t>(j)]) ++j;
        if (j == seakeeping::kDofs) {
          m->fail("free", "unknown DOF '" + n + "' (sway, heave, roll, pitch, yaw)");
        }
        s.free[static_cast<std::size_t>(j)] = true;
      }
    }
    s.station_keeping_period = m->number_or("station_keeping_period_s", 0.0);
    if (s.station_keeping_period < 0.0) m->fail("station_keeping_period_s", "a period is >= 0 s");
    s.station_keeping_damping = m->number_or("station_keeping_damping", s.station_keeping_damping);
    if (!(s.station_keeping_damping >= 0.0 && s.station_keeping_damping <= 2.0)) {
      m->fail("station_keeping_damping", "a damping ratio in [0, 2]");
    }
    // Forward speed U0 (thesis Sec. 6.1; coupling/ship_motion.hpp "Forward speed").
    s.speed = m->number_or("speed_m_s", 0.0);
    if (!(s.speed >= 0.0) || !std::isfinite(s.speed)) m->fail("speed_m_s", "a speed >= 0 m/s");
    if (s.speed > 0.0) {
      // Strip theory at speed needs every wave met at a positive encounter frequency
      // w - w^2 U cos(heading) / g; it is concave in w, so the band's ends bound it.
      const double heading = s.waves.heading_deg * kDeg;
      std::vector<double> ends;
      if (s.waves.type == "regular") ends = {s.waves.omega};
      if (s.waves.type == "jonswap" || s.waves.type == "ittc")
        ends = {s.waves.omega_min, s.waves.omega_max};
      for (double w : ends) {
        const double we = seakeeping::encounter_frequency(w, s.speed, heading, 9.80665);
        if (!(we > 0.0)) {
          std::ostringstream e;
          e << "at " << s.speed << " m/s the wave of " << w << " rad/s from " << s.waves.heading_deg
            << " deg is met at the encounter frequency " << we
            << " rad/s: the ship overtakes it (following seas); strip theory at speed needs a "
               "positive encounter frequency";
          m->fail("speed_m_s", e.str());
        }
      }
      if (s.coefficients != "equilibrium") {
        m->fail("speed_m_s", "forward speed needs database.coefficients = \"equilibrium\"");
      }
    }
    m->reject_unknown_keys();
  }

  s.initial_x.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (const auto i = root.optional_table("initial")) {
    if (i->has("sway_m")) s.initial_x(seakeeping::Sway) = i->number("sway_m");
    if (i->has("heave_m")) s.initial_x(seakeeping::Heave) = i->number("heave_m");
    if (i->has("roll_deg")) s.initial_x(seakeeping::Roll) = i->number("roll_deg") * kDeg;
    if (i->has("pitch_deg")) s.initial_x(seakeeping::Pitch) = i->number("pitch_deg") * kDeg;
    if (i->has("yaw_deg")) s.initial_x(seakeeping::Yaw) = i->number("yaw_deg") * kDeg;
    for (int j = 2; j < 4; ++j) {
      if (std::abs(s.initial_x(j)) > 40.0 * kDeg) {
        i->fail(j == 2 ? "roll_deg" : "pitch_deg", "an initial angle beyond 40 deg");
      }
    }
    i->reject_unknown_keys();
  }

  if (const auto d = root.optional_table("damping")) {
    s.viscous_roll = d->string_or("viscous_roll", s.viscous_roll);
    if (s.viscous_roll != "ikeda" && s.viscous_roll != "none" && s.viscous_roll != "given") {
      d->fail("viscous_roll",
              "unknown viscous roll damping '" + s.viscous_roll + "' (ikeda | none | given)");
    }
    s.ikeda_amplitude_deg = d->positive_or("ikeda_amplitude_deg", s.ikeda_amplitude_deg);
    if (d->has("ikeda_omega_rad_s")) s.ikeda_omega = d->positive("ikeda_omega_rad_s");
    if (s.viscous_roll == "given") {
      s.roll_b1 = d->number("b1");
      s.roll_b2 = d->number_or("b2", 0.0);
      if (s.roll_b1 < 0.0) d->fail("b1", "damping is >= 0 (N m s)");
      if (s.roll_b2 < 0.0) d->fail("b2", "damping is >= 0 (N m s^2)");
    }
    s.radiation_memory = d->boolean_or("radiation_memory", s.radiation_memory);
    s.diffraction = d->boolean_or("diffraction", s.diffraction);
    d->reject_unknown_keys();
  }

  const auto t = root.table("time");
  s.end_time = t.positive("end");
  s.output_every = t.positive_or("output_every", s.output_every);
  s.rel_tol = t.positive_or("rel_tol", s.rel_tol);
  s.abs_tol = t.positive_or("abs_tol", s.abs_tol);
  if (s.output_every > s.end_time) t.fail("output_every", "longer than the run");
  s.coupling_step = t.positive_or("coupling_step", s.coupling_step);
  s.vtk_every = t.number_or("vtk_every", s.vtk_every);
  if (s.vtk_every < 0.0) t.fail("vtk_every", "an interval is >= 0 s (0: no snapshots)");
  if (s.vtk_every > 0.0 && s.floodwater != "cfd") {
    t.fail("vtk_every", "snapshots are of the cfd floodwater model's fields");
  }
  s.checkpoint_every = t.number_or("checkpoint_every", s.checkpoint_every);
  if (s.checkpoint_every < 0.0) t.fail("checkpoint_every", "an interval is >= 0 s (0: at the end)");
  if (t.has("checkpoint_every") && s.floodwater != "cfd") {
    t.fail("checkpoint_every", "checkpoints are of runs with the cfd floodwater model");
  }
  if (s.floodwater == "cfd") {
    const double ratio = s.output_every / s.coupling_step;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 0.5) {
      t.fail("coupling_step", "the output interval must be a whole number of coupling steps");
    }
  }
  t.reject_unknown_keys();
  root.reject_unknown_keys();
  return s;
}

std::string resolved_toml(const ShipScenario& s) {
  std::ostringstream o;
  o << std::setprecision(12);
  auto list = [&](const auto& v, bool quote) {
    o << "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      o << (i ? ", " : "");
      if (quote)
        o << "\"" << v[i] << "\"";
      else
        o << v[i];
    }
    o << "]";
  };
  o << "# Every setting of this run, defaults included (seaflood run). SI units: m, s, kg, rad/s;\n"
    << "# angles in deg where the key says so. Read from " << s.source.string() << "\n"
    << "kind = \"ship\"\n"
    << "title = \"" << s.title << "\"\n"
    << "hull = \"" << std::filesystem::absolute(s.hull).lexically_normal().string() << "\"\n\n"
    << "[database]\n";
  if (s.database_path) {
    o << "path = \"" << std::filesystem::absolute(*s.database_path).lexically_normal().string()
      << "\"\n";
  }
  if (!s.omegas.empty()) {
    o << "omegas = ";
    list(s.omegas, false);
    o << "   # rad/s\n";
  }
  o << "panels = " << s.panels << "\n"
    << "memory_fit_error = " << s.memory_fit_error
    << "   # target relative L2 error of each state-space entry of K(iw)\n"
    << "memory_max_order = " << s.memory_max_order << "\n"
    << "coefficients = \"" << s.coefficients << "\"   # equilibrium | instantaneous\n"
    << "draft_step_m = " << s.draft_step_m << "\nheel_step_deg = " << s.heel_step_deg << "\n\n"
    << "[floodwater]\n"
    << "model = \"" << s.floodwater << "\"   # none | frozen | quasi_static | cfd\n";
  if (s.compartments) {
    o << "compartments = \""
      << std::filesystem::absolute(*s.compartments).lexically_normal().string() << "\"\n";
  }
  o << "initial = \"" << s.initial_water << "\"\n";
  if (!s.open_openings.empty()) {
    o << "open = ";
    list(s.open_openings, true);
    o << "\n";
  }
  if (!s.closed_openings.empty()) {
    o << "closed = ";
    list(s.closed_openings, true);
    o << "\n";
  }
  if (s.floodwater == "cfd") {
    o << "[floodwater.cfd]\ncell_m = " << s.cfd.cell_m << "   # largest cell width, m\n";
    if (s.cfd.opening_cell_m > 0.0) {
      o << "opening_cell_m = " << s.cfd.opening_cell_m << "   # cell width at the openings, m\n"
        << "expansion = " << s.cfd.expansion << "   # growth of cells away from them\n";
    }
    o << "courant = " << s.cfd.courant << "\nair_courant = " << s.cfd.air_courant
      << "   # cells deep in air (0: as courant)\nmax_step_s = " << s.cfd.max_step_s
      << "   # largest NS step\npressure_solver = \"" << s.cfd.pressure_solver
      << "\"   # cholmod | cg | cg_mg\npressure_tolerance = " << s.cfd.pressure_tolerance
      << "   # relative residual of cg and cg_mg\n"
      << "sea_extent_m = " << s.cfd.sea_extent_m << "   # the sea box around the damage\n"
      << "face_weight = \"" << s.cfd.face_weight << "\"   # level | arithmetic\n"
      << "opening_faces = \"" << s.cfd.opening_faces << "\"   # partly_open | whole\n"
      << "forcing = \"" << s.cfd.forcing << "\"   # step_start | step_middle | step_end\n"
      << "air = \"" << s.cfd.air << "\"   # isothermal | adiabatic | incompressible\n"
      << "open_inflow = \"" << s.cfd.open_inflow << "\"   # total_pressure | static\n"
      << "bubble_rise_m_s = " << s.cfd.bubble_rise_m_s
      << "   # m/s, air's slip through the water in mixed cells (0: off)\n";
    if (!s.cfd.compartments.empty()) {
      o << "compartments = ";
      list(s.cfd.compartments, true);
      o << "\n";
    }
  }
  if (!s.initial_volumes.empty()) {
    o << "[floodwater.initial_volumes_m3]\n";
    for (const auto& [n, v] : s.initial_volumes) o << n << " = " << v << "\n";
  }
  const auto& w = s.waves;
  o << "\n[waves]\ntype = \"" << w.type << "\"   # none | regular | jonswap | ittc\n"
    << "heading_deg = " << w.heading_deg << "   # 90: beam seas from port\n"
    << "ramp_s = " << w.ramp << "\n";
  if (w.type == "regular") {
    o << "height_m = " << w.height << "\nomega_rad_s = " << w.omega
      << "\nphase_deg = " << w.phase_deg << "\n";
  } else if (w.type != "none") {
    o << "hs_m = " << w.height << "\n"
      << (w.type == "jonswap" ? "tp_s = " : "t1_s = ") << w.peak_period << "\n";
    if (w.type == "jonswap") o << "gamma = " << w.gamma << "\n";
    o << "components = " << w.components << "\nomega_min_rad_s = " << w.omega_min
      << "\nomega_max_rad_s = " << w.omega_max << "\nseed = " << w.seed << "\n";
  }
  o << "\n[motion]\nfree = [";
  bool first = true;
  for (int j = 0; j < seakeeping::kDofs; ++j) {
    if (!s.free[static_cast<std::size_t>(j)]) continue;
    o << (first ? "" : ", ") << "\"" << kDofNames[static_cast<std::size_t>(j)] << "\"";
    first = false;
  }
  o << "]\nspeed_m_s = " << s.speed
    << "   # forward speed U0\nstation_keeping_period_s = " << s.station_keeping_period
    << "   # soft sway/yaw spring, 0 = off\nstation_keeping_damping = " << s.station_keeping_damping
    << "\n\n[initial]   # absent entries: the equilibrium's\n";
  const char* keys[] = {"sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int j = 0; j < seakeeping::kDofs; ++j) {
    if (std::isnan(s.initial_x(j))) continue;
    o << keys[j] << " = " << s.initial_x(j) / (j >= 2 ? kDeg : 1.0) << "\n";
  }
  o << "\n[damping]\nviscous_roll = \"" << s.viscous_roll << "\"   # ikeda | none | given\n"
    << "ikeda_amplitude_deg = " << s.ikeda_amplitude_deg << "\n";
  if (s.ikeda_omega) o << "ikeda_omega_rad_s = " << *s.ikeda_omega << "\n";
  if (s.viscous_roll == "given") o << "b1 = " << s.roll_b1 << "\nb2 = " << s.roll_b2 << "\n";
  o << "radiation_memory = " << (s.radiation_memory ? "true" : "false") << "\n"
    << "diffraction = " << (s.diffraction ? "true" : "false") << "\n\n"
    << "[time]\nend = " << s.end_time << "   # s\noutput_every = " << s.output_every
    << "\nrel_tol = " << s.rel_tol << "\nabs_tol = " << s.abs_tol
    << "   # m, rad, m/s, rad/s, radiation states, m^3\n";
  if (s.floodwater == "cfd") {
    o << "coupling_step = " << s.coupling_step << "   # s\nvtk_every = " << s.vtk_every
      << "   # s, CFD snapshots (0: none)\ncheckpoint_every = " << s.checkpoint_every
      << "   # s, checkpoint.bin for --restart (0: at the end only)\n";
  }
  return o.str();
}

}  // namespace seaflood::coupling
