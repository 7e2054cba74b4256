// Set-up and running of a ship case (database, equilibrium, floodwater model, memory fit).
#include "coupling/ship_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/input_error.hpp"
#include "coupling/cfd_floodwater.hpp"
#include "coupling/database_condition.hpp"
#include "coupling/frozen_floodwater.hpp"
#include "coupling/quasi_static_flooding.hpp"
#include "coupling/restoring_load.hpp"
#include "coupling/ship_frame.hpp"
#include "seakeeping/frequency_response.hpp"
#include "seakeeping/wave_spectrum.hpp"

namespace seaflood::coupling {

using seakeeping::Roll;
using seakeeping::Vector5d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kDofNameList[] = {"sway", "heave", "roll", "pitch", "yaw"};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Roll moment of the ship and its floodwater (volumes following the pose as `flood` says).
double static_roll_moment(const ShipSetup& s, seakeeping::WaveLoads& loads, const Vector5d& x) {
  double m = buoyancy_and_weight(loads, s.hull, seakeeping::IncidentWave{}, 0.0, x)(Roll);
  if (s.flood.compartments) {
    m += floodwater_weight_load(s.hull, *s.flood.compartments, flooded_volumes(s.hull, s.flood, x),
                                x, s.flood.rho)(Roll);
  }
  return m;
}

}  // namespace

seakeeping::IncidentWave case_wave(const ShipScenario& sc, double gravity, double omega) {
  auto wave =
      seakeeping::IncidentWave::regular(0.5 * sc.waves.height, omega, sc.waves.heading_deg * kDeg,
                                        sc.waves.phase_deg * kDeg, gravity);
  wave.frame_speed = sc.speed;  // seen from the ship's advancing frame (encounter frequency)
  return wave;
}

seakeeping::IncidentWave case_wave(const ShipScenario& sc, double gravity) {
  const auto& w = sc.waves;
  if (w.type == "none") return {};
  if (w.type == "regular") return case_wave(sc, gravity, w.omega);
  const auto spectrum = w.type == "jonswap"
                            ? seakeeping::jonswap(w.height, w.peak_period, w.gamma)
                            : seakeeping::ittc_two_parameter(w.height, w.peak_period);
  seakeeping::IrregularSeaOptions o;
  o.components = w.components;
  o.omega_min = w.omega_min;
  o.omega_max = w.omega_max;
  o.heading = w.heading_deg * kDeg;
  o.seed = static_cast<std::uint64_t>(w.seed);
  o.gravity = gravity;
  auto wave = seakeeping::irregular_sea(spectrum, o);
  wave.frame_speed = sc.speed;
  return wave;
}

namespace {

// The state-space memory of one condition (radiation_memory.hpp), fitted to the
// frequencies below the first negative diagonal damping only. Negative damping is
// unphysical (the section BEM's irregular frequencies at high K B); fitted, it made the
// fit put nearly undamped poles at the irregular frequency (1-10% worse fits, passivity
// margin -0.12 instead of -0.006 for the damaged prr1-like).
RadiationStateSpace fit_memory(const RadiationData& data, const ShipScenario& sc,
                               const std::string& label,
                               const std::function<void(const std::string&)>& say) {
  std::size_t usable = data.omegas.size();
  for (std::size_t w = 0; w < data.omegas.size() && usable == data.omegas.size(); ++w) {
    for (int j = 0; j < seakeeping::kDofs; ++j) {
      if (data.damping[w](j, j) < 0.0) usable = w;
    }
  }
  RadiationData fitted = data;
  if (usable < data.omegas.size()) {
    if (usable < 4) {
      throw core::InputError(
          sc.source, 0, "database.omegas",
          label + ": the damping is negative from the fourth database frequency on (" +
              std::to_string(data.omegas[usable]) +
              " rad/s): too few frequencies for the radiation memory fit");
    }
    fitted.omegas.resize(usable);
    fitted.added_mass.resize(usable);
    fitted.damping.resize(usable);
  }
  StateSpaceOptions so;
  so.target_error = sc.memory_fit_error;
  so.max_order = sc.memory_max_order;
  RadiationStateSpace ss = fit_radiation_state_space(fitted, so);
  double worst = 0.0;
  for (const auto& f : ss.fits) worst = std::max(worst, f.relative_error);
  std::ostringstream m;
  m << label << ": state-space fit to " << fitted.omegas.size() << " frequencies up to "
    << fitted.omegas.back() << " rad/s, " << ss.states() << " states, worst entry " << 100.0 * worst
    << "% (target " << 100.0 * sc.memory_fit_error << "%), passivity margin "
    << ss.passivity_margin;
  say(m.str());
  for (const auto& f : ss.fits) {
    if (f.target_met) continue;
    std::ostringstream w;
    w << label << ": WARNING: entry K" << f.row << f.col << " fits to " << 100.0 * f.relative_error
      << "% only (order " << f.order
      << "); check the database frequencies (database.omegas) or raise memory_max_order";
    say(w.str());
  }
  return ss;
}

}  // namespace

ShipSetup prepare_ship(const ShipScenario& sc, const std::function<void(const std::string&)>& log) {
  auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  ShipSetup s;
  s.scenario = sc;
  s.hull = seakeeping::read_hull(sc.hull);
  const std::string file = sc.source.string();
  if (sc.floodwater != "none") {
    auto read = std::make_shared<Compartments>(read_compartments(*sc.compartments));
    auto& c = *read;
    auto set_open = [&](const std::vector<std::string>& names, bool open, const char* key) {
      for (const auto& n : names) {
        bool found = false;
        for (auto& o : c.openings) {
          if (o.name == n) {
            o.open = open;
            found = true;
          }
        }
        if (!found) {
          throw core::InputError(file, 0, std::string("floodwater.") + key,
                                 "no opening called '" + n + "' in " + c.file.string());
        }
      }
    };
    set_open(sc.open_openings, true, "open");
    set_open(sc.closed_openings, false, "closed");
    s.compartments = read;
    s.flood.compartments = s.compartments.get();
    s.flood.rho = s.hull.water_density;
    s.flood.sea_level = sc.initial_water == "sea_level";
    s.flood.fixed.assign(c.compartments.size(), 0.0);
    for (const auto& [name, v] : sc.initial_volumes) {
      const int k = c.index_of(name);
      if (k < 0) {
        throw core::InputError(file, 0, "floodwater.initial_volumes_m3." + name,
                               "no compartment called '" + name + "' in " + c.file.string());
      }
      if (v > c.compartments[static_cast<std::size_t>(k)].floodable_volume * (1 + 1e-9)) {
        throw core::InputError(
            file, 0, "floodwater.initial_volumes_m3." + name,
            "more water than the compartment holds (" +
                std::to_string(c.compartments[static_cast<std::size_t>(k)].floodable_volume) +
                " m^3)");
      }
      s.flood.fixed[static_cast<std::size_t>(k)] = v;
    }
  }
  auto t0 = std::chrono::steady_clock::now();
  s.equilibrium = find_equilibrium(s.hull, s.flood);
  {
    std::ostringstream m;
    m << "equilibrium: draft " << s.equilibrium.draft << " m, heel " << s.equilibrium.x(Roll) / kDeg
      << " deg, trim (pitch) " << s.equilibrium.x(seakeeping::Pitch) / kDeg << " deg";
    double water = 0.0;
    for (double v : s.equilibrium.volumes) water += v;
    if (s.flood.compartments) m << ", floodwater " << water * s.flood.rho / 1e3 << " t";
    m << " (" << s.equilibrium.evaluations << " evaluations, " << seconds_since(t0) << " s)";
    say(m.str());
  }
  const double draft = s.equilibrium.draft, heel = s.equilibrium.x(Roll);
  const double heading = sc.waves.heading_deg * kDeg;
  t0 = std::chrono::steady_clock::now();
  if (sc.database_path) {
    s.database = seakeeping::read_hydro_database(*sc.database_path);
    try {
      (void)database_condition(s.database, draft, heel, s.hull.draft, 1e-6);
    } catch (const std::invalid_argument& e) {
      throw core::InputError(file, 0, "database.path",
                             sc.database_path->string() + ": " + e.what());
    }
    say("database: read " + sc.database_path->string());
  } else {
    seakeeping::DatabaseSpec spec;
    spec.omegas = sc.omegas;
    spec.drafts = {draft};
    spec.heels_rad = {heel};
    if (sc.coefficients == "instantaneous") {
      // The grid covers the initial pose as well (a decay starts away from equilibrium).
      double dd = sc.draft_step_m, dh = sc.heel_step_deg * kDeg;
      if (!std::isnan(sc.initial_x(Roll)))
        dh = std::max(dh, 1.25 * std::abs(sc.initial_x(Roll) - heel));
      if (!std::isnan(sc.initial_x(seakeeping::Heave))) {
        dd = std::max(dd, 1.25 * std::abs(sc.initial_x(seakeeping::Heave) -
                                          s.equilibrium.x(seakeeping::Heave)));
      }
      if (!(draft - dd > 0.0)) {
        throw core::InputError(file, 0, "database.draft_step_m",
                               "the draft step reaches below the keel (equilibrium draft " +
                                   std::to_string(draft) + " m)");
      }
      spec.drafts = {draft - dd, draft, draft + dd};
      spec.heels_rad = {heel - dh, heel, heel + dh};
    }
    spec.headings_rad = {heading};
    spec.bem.body_panels = sc.panels;
    spec.bem.rho = s.hull.water_density;
    spec.bem.gravity = s.hull.gravity;
    spec.threads = 1;
    s.database = seakeeping::build_hydro_database(s.hull, spec);
    std::ostringstream m;
    m << "database: " << sc.omegas.size() << " frequencies at draft " << draft << " m, heel "
      << heel / kDeg << " deg";
    if (sc.coefficients == "instantaneous") {
      m << " (conditions: drafts " << spec.drafts.front() << " to " << spec.drafts.back()
        << " m, heels " << spec.heels_rad.front() / kDeg << " to " << spec.heels_rad.back() / kDeg
        << " deg)";
    }
    m << ", " << sc.panels << " panels (" << seconds_since(t0) << " s)";
    say(m.str());
  }
  const DatabaseCondition cond = database_condition(s.database, draft, heel, s.hull.draft, 1e-6);
  for (int j = 0; j < seakeeping::kDofs; ++j) {
    std::vector<double> bad;
    for (std::size_t w = 0; w < cond.radiation.omegas.size(); ++w) {
      if (cond.radiation.damping[w](j, j) < 0.0) bad.push_back(cond.radiation.omegas[w]);
    }
    if (bad.empty()) continue;
    std::ostringstream m;
    m << "database: WARNING: negative " << kDofNameList[j] << " damping at " << bad.size()
      << " frequencies from " << bad.front()
      << " rad/s (section BEM irregular frequencies); keep database.omegas below it";
    say(m.str());
  }
  t0 = std::chrono::steady_clock::now();
  if (sc.radiation_memory && sc.coefficients == "instantaneous") {
    for (std::size_t d = 0; d < s.database.drafts.size(); ++d) {
      for (std::size_t h = 0; h < s.database.heels_rad.size(); ++h) {
        const DatabaseCondition c = database_condition(s.database, s.database.drafts[d],
                                                       s.database.heels_rad[h], s.hull.draft);
        std::ostringstream label;
        label << "radiation memory at draft " << c.draft << " m, heel " << c.heel_rad / kDeg
              << " deg";
        s.condition_models.push_back(fit_memory(c.radiation, sc, label.str(), say));
      }
    }
    std::ostringstream m;
    m << "radiation memory: " << s.condition_models.size() << " conditions fitted ("
      << seconds_since(t0) << " s); coefficients follow the instantaneous draft and heel";
    say(m.str());
  } else if (sc.radiation_memory) {
    s.memory = fit_memory(cond.radiation, sc, "radiation memory", say);
    std::ostringstream m;
    m << "radiation memory: fitted in " << seconds_since(t0) << " s";
    say(m.str());
  }
  // Natural roll frequency at the equilibrium: C44 by central differences (the floodwater
  // volumes following the pose as in the equilibrium), inertia M44 + floodwater + A44(w).
  seakeeping::WaveLoads loads(s.hull);
  Vector5d xp = s.equilibrium.x, xm = s.equilibrium.x;
  const double d = 0.25 * kDeg;
  xp(Roll) += d;
  xm(Roll) -= d;
  s.roll_restoring =
      -(static_roll_moment(s, loads, xp) - static_roll_moment(s, loads, xm)) / (2 * d);
  // Inertia about the roll axis with sway free: the Schur complement of sway in the
  // (sway, roll) block of M + M_W + A(w), so the roll centre is where the sway coupling puts it.
  seakeeping::Matrix5d m = seakeeping::rigid_body_mass(s.hull);
  if (s.flood.compartments) {
    const ShipFrame frame(s.equilibrium.x, s.hull.draft);
    for (std::size_t k = 0; k < s.compartments->compartments.size(); ++k) {
      const auto w =
          compartment_water(s.compartments->compartments[k], frame, s.equilibrium.volumes[k]);
      if (w.volume > 0) m += point_mass_matrix(s.flood.rho * w.volume, frame.arm(w.centroid));
    }
  }
  const auto& om = cond.radiation.omegas;
  auto added = [&](double w) -> seakeeping::Matrix5d {
    if (w <= om.front()) return cond.radiation.added_mass.front();
    if (w >= om.back()) return cond.radiation.added_mass.back();
    std::size_t i = 0;
    while (om[i + 1] < w) ++i;
    const double t = (w - om[i]) / (om[i + 1] - om[i]);
    return (1 - t) * cond.radiation.added_mass[i] + t * cond.radiation.added_mass[i + 1];
  };
  auto roll_inertia = [&](double w) {
    const seakeeping::Matrix5d mt = m + added(w);
    const bool sway_free = sc.free[seakeeping::Sway];
    return mt(Roll, Roll) - (sway_free ? mt(Roll, seakeeping::Sway) * mt(seakeeping::Sway, Roll) /
                                             mt(seakeeping::Sway, seakeeping::Sway)
                                       : 0.0);
  };
  double wn = 0.5;
  for (int it = 0; it < 50 && s.roll_restoring > 0; ++it) {
    wn = std::sqrt(s.roll_restoring / roll_inertia(wn));
  }
  if (!(s.roll_restoring > 0)) wn = 0.0;
  s.natural_roll_omega = wn;
  {
    std::ostringstream m;
    m << "roll: restoring " << s.roll_restoring << " N m/rad (GM_eff "
      << s.roll_restoring / ((s.hull.mass.mass + 0.0) * s.hull.gravity)
      << " m on the intact mass), "
      << "estimated natural frequency " << wn << " rad/s";
    say(m.str());
  }
  return s;
}

namespace {

// The cfd model of a case: its domain holds the compartments named in [floodwater.cfd]
// (default: those holding water) and, when an open opening joins one of them to the sea,
// a box of sea around the damage (thesis Fig. 6.1).
std::unique_ptr<FloodwaterModel> make_cfd_floodwater(const ShipSetup& setup,
                                                     const std::vector<double>& volumes,
                                                     const seakeeping::IncidentWave& wave) {
  const auto& sc = setup.scenario;
  const Compartments& cs = *setup.compartments;
  CfdFloodwaterOptions c;
  c.domain.cell = sc.cfd.cell_m;
  c.domain.opening_cell = sc.cfd.opening_cell_m;
  c.domain.expansion = sc.cfd.expansion;
  c.domain.partly_open_faces = sc.cfd.opening_faces == "partly_open";
  c.domain.compartments = sc.cfd.compartments;
  if (c.domain.compartments.empty()) {
    for (std::size_t k = 0; k < cs.compartments.size(); ++k) {
      if (volumes[k] > 0.0) c.domain.compartments.push_back(cs.compartments[k].name);
    }
  }
  const std::string file = sc.source.string();
  if (c.domain.compartments.empty()) {
    throw core::InputError(file, 0, "floodwater.cfd.compartments",
                           "no compartment holds water: name those the CFD domain holds");
  }
  // The sea box around the open damage openings of the domain's compartments: from the
  // centreline out to sea_extent beyond the outermost opening (the hull's inside is not
  // sea: build_ns_domain), fore and aft over the compartments and the openings' ends plus
  // sea_extent, from sea_extent below the lowest opening to sea_extent above the design
  // waterline or the compartments' top, whichever is higher.
  const double e = sc.cfd.sea_extent_m;
  std::optional<NsDomainOptions::SeaBox> sea;
  Eigen::AlignedBox3d extent;
  for (const auto& name : c.domain.compartments) {
    const int k = cs.index_of(name);
    if (k < 0) continue;  // (build_ns_domain names it)
    extent.extend(bounding_box(cs.compartments[static_cast<std::size_t>(k)].shape));
  }
  const Eigen::Vector3d cmin = extent.min(), cmax = extent.max();
  for (const auto& o : cs.openings) {
    if (!o.open || !o.to_sea()) continue;
    const int inside = o.compartment[0] >= 0 ? o.compartment[0] : o.compartment[1];
    const auto& name = cs.compartments[static_cast<std::size_t>(inside)].name;
    if (std::count(c.domain.compartments.begin(), c.domain.compartments.end(), name) == 0) {
      continue;
    }
    const bool side_damage = o.kind == OpeningKind::kVertical && o.normal_axis == 1;
    if (!side_damage && o.kind != OpeningKind::kHorizontal) {
      throw core::InputError(file, 0, "floodwater.model",
                             "the cfd model's sea box is built for side damage (a vertical "
                             "opening with normal y) and bottom damage (a horizontal one); '" +
                                 o.name + "' is neither");
    }
    NsDomainOptions::SeaBox box;
    const double top = std::max(setup.hull.draft + e, cmax.z());
    if (side_damage) {
      const double side = o.centre.y() >= 0.0 ? 1.0 : -1.0;
      box.min =
          Eigen::Vector3d(std::min(o.centre.x() - 0.5 * o.width - e, cmin.x()),
                          side > 0 ? 0.0 : o.centre.y() - e, o.centre.z() - 0.5 * o.height - e);
      box.max = Eigen::Vector3d(std::max(o.centre.x() + 0.5 * o.width + e, cmax.x()),
                                side > 0 ? o.centre.y() + e : 0.0, top);
    } else {
      // Bottom damage: the sea from sea_extent below the opening up, over the compartments'
      // plan and sea_extent beyond the opening's edges, so that it reaches the domain's
      // sides (open there) under the hull and, where it passes the hull's side, the
      // atmosphere above the waterline.
      const double hw = 0.5 * o.width, hh = 0.5 * (o.circular ? o.width : o.height);
      box.min = Eigen::Vector3d(std::min(o.centre.x() - hw - e, cmin.x()),
                                std::min(o.centre.y() - hh - e, cmin.y()), o.centre.z() - e);
      box.max = Eigen::Vector3d(std::max(o.centre.x() + hw + e, cmax.x()),
                                std::max(o.centre.y() + hh + e, cmax.y()), top);
    }
    if (!sea) {
      sea = box;
    } else {
      sea->min = sea->min.cwiseMin(box.min);
      sea->max = sea->max.cwiseMax(box.max);
    }
  }
  c.domain.sea = sea;
  if (sea) c.domain.refine_level_z = setup.hull.draft;  // (used when opening_cell_m is set)
  c.domain.hull = &setup.hull;
  // "sea_level": the compartments the sea reaches start at the sea's level on the grid.
  if (setup.flood.sea_level && sea) {
    const auto reached = volumes_at_sea_level(cs, setup.equilibrium.x, setup.hull.draft,
                                              std::vector<double>(cs.compartments.size(), 0.0));
    c.at_sea_level.assign(cs.compartments.size(), false);
    for (std::size_t k = 0; k < reached.size(); ++k) c.at_sea_level[k] = reached[k] > 0.0;
  }
  c.wave = wave;
  c.wave_ramp_time = sc.waves.ramp;
  c.speed = sc.speed;
  c.coupling_step = sc.coupling_step;
  c.design_draft = setup.hull.draft;
  c.gravity = setup.hull.gravity;
  c.fluids.water_density = setup.hull.water_density;
  c.face_weight =
      sc.cfd.face_weight == "arithmetic" ? ns::FaceWeight::kArithmetic : ns::FaceWeight::kLevel;
  c.forcing_time = sc.cfd.forcing == "step_end"      ? ns::ForcingTime::kStepEnd
                   : sc.cfd.forcing == "step_middle" ? ns::ForcingTime::kStepMiddle
                                                     : ns::ForcingTime::kStepStart;
  c.air = sc.cfd.air == "incompressible" ? ns::AirModel::kIncompressible
          : sc.cfd.air == "adiabatic"    ? ns::AirModel::kAdiabatic
                                         : ns::AirModel::kIsothermal;
  c.open_inflow =
      sc.cfd.open_inflow == "static" ? ns::OpenInflow::kStatic : ns::OpenInflow::kTotalPressure;
  c.bubble_drift.slip_speed = sc.cfd.bubble_rise_m_s;
  c.time_step.courant_limit = sc.cfd.courant;
  c.time_step.air_courant_limit = sc.cfd.air_courant;
  c.time_step.max_step = std::min(sc.cfd.max_step_s, sc.coupling_step);
  // A Courant-limited NS step below 0.1 ms needs a speed above 1 km/s on these cells: a
  // blow-up, which stops the run with its reason rather than crawling on.
  c.time_step.min_step = std::min(1e-4, 0.01 * c.time_step.max_step);
  c.pressure_solver = sc.cfd.pressure_solver == "cholmod" ? ns::PressureSolverKind::kCholmod
                      : sc.cfd.pressure_solver == "cg"
                          ? ns::PressureSolverKind::kConjugateGradient
                          : ns::PressureSolverKind::kMultigridConjugateGradient;
  c.pressure_tolerance = sc.cfd.pressure_tolerance;
  return std::make_unique<CfdFloodwater>(cs, volumes, c);
}

}  // namespace

std::unique_ptr<FloodwaterModel> make_floodwater(const ShipSetup& setup,
                                                 const seakeeping::Vector5d& x0,
                                                 const seakeeping::IncidentWave& wave) {
  const auto& sc = setup.scenario;
  if (sc.floodwater == "none") return std::make_unique<NoFloodwater>();
  if (sc.floodwater == "frozen") {
    return std::make_unique<FrozenFloodwater>(*setup.compartments, setup.equilibrium.volumes,
                                              setup.equilibrium.x, setup.hull.draft,
                                              setup.hull.water_density, setup.hull.gravity);
  }
  const auto volumes = flooded_volumes(setup.hull, setup.flood, x0);
  if (sc.floodwater == "cfd") return make_cfd_floodwater(setup, volumes, wave);
  QuasiStaticOptions q;
  q.rho = setup.hull.water_density;
  q.gravity = setup.hull.gravity;
  q.design_draft = setup.hull.draft;
  q.wave = wave;
  q.wave_ramp_time = sc.waves.ramp;
  return std::make_unique<QuasiStaticFloodwater>(*setup.compartments, volumes, q);
}

ShipSimulation::ShipSimulation(const ShipSetup& setup, const seakeeping::IncidentWave& wave,
                               SimulationLimits limits)
    : setup_(setup), limits_(limits) {
  const auto& sc = setup.scenario;
  initial_.x = setup.equilibrium.x;
  for (int j = 0; j < seakeeping::kDofs; ++j) {
    if (!std::isnan(sc.initial_x(j))) initial_.x(j) = sc.initial_x(j);
  }
  floodwater_ = make_floodwater(setup, initial_.x, wave);
  ShipMotionOptions o;
  o.condition_draft = setup.equilibrium.draft;
  o.condition_heel = setup.equilibrium.x(Roll);
  o.radiation_memory = sc.radiation_memory;
  o.instantaneous_coefficients = sc.coefficients == "instantaneous";
  if (sc.radiation_memory && o.instantaneous_coefficients) {
    o.condition_models = setup.condition_models;
  } else if (sc.radiation_memory) {
    o.radiation_model = setup.memory;
  }
  o.diffraction = sc.diffraction;
  o.free = sc.free;
  o.wave_ramp_time = sc.waves.ramp;
  o.station_keeping_period = sc.station_keeping_period;
  o.station_keeping_damping = sc.station_keeping_damping;
  o.speed = sc.speed;
  o.bem.body_panels = sc.panels;  // (the database's, prepare_ship)
  o.ode.rel_tol = sc.rel_tol;
  o.ode.abs_tol = sc.abs_tol;
  if (sc.viscous_roll == "ikeda") {
    o.viscous.kind = ViscousRollDampingOptions::Kind::ikeda;
    o.viscous.omega = sc.ikeda_omega ? *sc.ikeda_omega
                      : sc.waves.type == "regular" && !wave.components.empty()
                          ? wave.encounter_omega(wave.components.front())
                          : setup.natural_roll_omega;
    o.viscous.amplitude_rad = sc.ikeda_amplitude_deg * kDeg;
    o.viscous.ikeda.draft = setup.equilibrium.draft;
  } else if (sc.viscous_roll == "given") {
    o.viscous.kind = ViscousRollDampingOptions::Kind::given;
    o.viscous.b1 = sc.roll_b1;
    o.viscous.b2 = sc.roll_b2;
  }
  motion_ = std::make_unique<ShipMotion>(setup.hull, setup.database, wave, *floodwater_, o);
}

ShipSimulation::~ShipSimulation() = default;

ShipMotionResult ShipSimulation::run(const std::function<void(const ShipMotionSample&)>& observer,
                                     const CouplingCheckpoint* checkpoint) {
  const auto& eq = setup_.equilibrium;
  return motion_->run(
      initial_, setup_.scenario.end_time, setup_.scenario.output_every,
      [&](const ShipMotionSample& s) {
        observer(s);
        if (setup_.scenario.coefficients == "instantaneous") {
          // The coefficients are interpolated, not extrapolated: stop where the database ends.
          const auto& db = setup_.database;
          const auto [draft, heel] = motion_->condition_of(s.x);
          const double tol = 1e-6;
          if (!std::isfinite(draft) || !std::isfinite(heel) || draft < db.drafts.front() - tol ||
              draft > db.drafts.back() + tol || heel < db.heels_rad.front() - tol ||
              heel > db.heels_rad.back() + tol) {
            std::ostringstream m;
            m << "at t = " << s.t << " s the ship left the database's conditions (drafts "
              << db.drafts.front() << " to " << db.drafts.back() << " m, heels "
              << db.heels_rad.front() / kDeg << " to " << db.heels_rad.back() / kDeg
              << " deg): draft " << draft << " m, heel " << heel / kDeg
              << " deg; widen database.draft_step_m / heel_step_deg";
            throw std::runtime_error(m.str());
          }
          return;
        }
        const double dd = s.x(seakeeping::Heave) - eq.x(seakeeping::Heave);
        const double dh = s.x(Roll) - eq.x(Roll);
        if (!std::isfinite(dd) || !std::isfinite(dh) || std::abs(dd) > limits_.draft_margin ||
            std::abs(dh) > limits_.heel_margin) {
          std::ostringstream m;
          m << "at t = " << s.t << " s the ship left the range of the database "
            << "condition (draft " << eq.draft << " m +- " << limits_.draft_margin << " m, heel "
            << eq.x(Roll) / kDeg << " deg +- " << limits_.heel_margin / kDeg
            << " deg): draft change " << dd << " m, heel change " << dh / kDeg << " deg";
          throw std::runtime_error(m.str());
        }
      },
      checkpoint);
}

}  // namespace seaflood::coupling
