// The CFD floodwater model (see cfd_floodwater.hpp).
#include "coupling/cfd_floodwater.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "coupling/quasi_static_flooding.hpp"
#include "coupling/ship_frame.hpp"
#include "ns/checkpoint.hpp"
#include "ns/monitors.hpp"
#include "ns/plane_fraction.hpp"
#include "ns/solver.hpp"

namespace seaflood::coupling {

namespace {

using seakeeping::Vector5d;

// Fraction of cell (i, j, k) below the plane up . p = level: exact, by the same relation
// whose inverse the solver's level face weight uses (ns/plane_fraction.hpp), so that water
// started flat is at rest to round-off.
double fraction_below(const ns::RectilinearGrid& g, int i, int j, int k, const Eigen::Vector3d& up,
                      double level) {
  const Eigen::Vector3d lo(g.nodes(0)[i], g.nodes(1)[j], g.nodes(2)[k]);
  const Eigen::Vector3d hi(g.nodes(0)[i + 1], g.nodes(1)[j + 1], g.nodes(2)[k + 1]);
  return ns::box_fraction_below(up, level, lo, hi);
}

// The generalised 5-vector (sway, heave force; roll, pitch, yaw moment) of an earth-axes
// force and moment about O.
Vector5d generalised(const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
  Vector5d f;
  f << force.y(), force.z(), moment.x(), moment.y(), moment.z();
  return f;
}

}  // namespace

CfdFloodwater::CfdFloodwater(const Compartments& compartments, std::vector<double> initial_volumes,
                             CfdFloodwaterOptions options)
    : compartments_(compartments),
      initial_volumes_(std::move(initial_volumes)),
      options_(std::move(options)),
      domain_(build_ns_domain(compartments, options_.domain)) {
  if (initial_volumes_.size() != compartments.compartments.size()) {
    throw std::invalid_argument("CfdFloodwater: one initial volume per compartment needed");
  }
  if (!(options_.coupling_step > 0.0)) {
    throw std::invalid_argument("CfdFloodwater: the coupling step must be > 0");
  }
  for (std::size_t c = 0; c < compartments.compartments.size(); ++c) {
    const bool in =
        std::count(domain_.included.begin(), domain_.included.end(), static_cast<int>(c)) > 0;
    if (!in && initial_volumes_[c] > 0.0) {
      throw core::InputError(compartments.file.string(), 0, compartments.compartments[c].name,
                             "holds water but is not in the CFD domain");
    }
  }
  // The vents of the domain's compartments: each ends in a cell of its compartment on the
  // grid (a vent into a wall, a plate's side or another space is refused by name).
  for (const Vent& v : compartments.vents) {
    if (std::count(domain_.included.begin(), domain_.included.end(), v.compartment_index) == 0) {
      continue;
    }
    const int cell = domain_.grid.cell_containing(v.at);
    if (cell < 0 ||
        domain_.cell_compartment[static_cast<std::size_t>(cell)] != v.compartment_index) {
      std::ostringstream m;
      m << "the vent ends in a cell that is not " << v.compartment << "'s on the CFD grid of "
        << options_.domain.cell << " m cells (in a wall or another space): move at_m "
        << "half a cell into " << v.compartment;
      throw core::InputError(compartments.file.string(), 0, v.name, m.str());
    }
    ns::Vent vent;
    vent.name = v.name;
    vent.at = v.at;
    vent.area = v.area;
    vent.discharge_coefficient = v.discharge_coefficient;
    vents_.push_back(vent);
  }
  volumes_.assign(compartments.compartments.size(), 0.0);
  opening_volume_.assign(compartments.openings.size(), 0.0);
  opening_flow_.assign(compartments.openings.size(), 0.0);
}

CfdFloodwater::~CfdFloodwater() = default;

ns::FrameMotion CfdFloodwater::frame_motion(double t) const {
  const ShipKinematics k = kinematics_at(t);
  const Vector5d& x = k.x;
  const Vector5d& v = k.v;
  const Vector5d& a = k.a;
  using seakeeping::Heave, seakeeping::Pitch, seakeeping::Roll, seakeeping::Sway, seakeeping::Yaw;
  const Eigen::Matrix3d rt = seakeeping::body_to_earth(x(Roll), x(Pitch), x(Yaw)).transpose();
  ns::FrameMotion m;
  m.gravity = rt * Eigen::Vector3d(0.0, 0.0, -options_.gravity);
  m.acceleration = rt * Eigen::Vector3d(0.0, a(Sway), a(Heave));
  m.angular_velocity = rt * Eigen::Vector3d(v(Roll), v(Pitch), v(Yaw));
  m.angular_acceleration = rt * Eigen::Vector3d(a(Roll), a(Pitch), a(Yaw));
  return m;
}

long CfdFloodwater::ns_step_count() const { return solver_ ? solver_->step_count() : 0; }

// The NS solver over the domain, its water not yet set (start() or restore_state() does).
void CfdFloodwater::make_solver() {
  ns::NsCase c(domain_.grid);
  c.boundaries = domain_.boundaries;
  c.boundaries.inflow = options_.open_inflow;
  if (options_.speed > 0.0 && domain_.has_sea) {  // (compartments alone meet no stream)
    for (const ns::Side side : {ns::Side::kXMin, ns::Side::kXMax}) {
      if (c.boundaries[side] == ns::BoundaryKind::kHydrostatic) {
        c.boundaries.stream[static_cast<std::size_t>(side)] = true;
      }
    }
    if (!c.boundaries.has_stream()) {
      throw std::invalid_argument(
          "cfd floodwater: forward speed needs the sea box to reach the domain's fore and aft "
          "sides, and it reaches neither");
    }
    c.boundaries.stream_velocity = {-options_.speed, 0.0, 0.0};
    // (The stream sides carry the stream alone, not also the wave's own velocity
    // (ns::NsCase::sea_wave_velocity): with it the sea's surface rate came out 12-16% off
    // in the boxes tried, against 2-4% with the stream alone, the hydrostatic side along the
    // stream bringing the wave in; docs/validation/cfd-coupling.md, "Forward speed".)
    c.boundaries.stream_ramp = options_.wave_ramp_time > 0.0 ? options_.wave_ramp_time : 10.0;
  }
  if (domain_.has_sea) {
    // The sea's surface above the grid point (x, y): the ship-axes height z where the earth
    // height Z(x, y, z) = Z_O + R_2 . (p - O) equals the wave's elevation there (linear in
    // z; the elevation taken at the point's earth position at the design waterline).
    c.sea = [this](double x, double y, double t) {
      const ShipFrame frame(kinematics_at(t).x, options_.design_draft);
      const Eigen::Vector3d at_waterline(x, y, options_.design_draft);
      const Eigen::Vector3d e = frame.to_earth(at_waterline);
      const double eta = wave_pressure_head(options_.wave, options_.wave_ramp_time, t,
                                            Eigen::Vector3d(e.x(), e.y(), 0.0));
      return options_.design_draft + (eta - e.z()) / frame.rotation(2, 2);
    };
    if (!options_.wave.components.empty()) {
      // Below the calm surface the wave's pressure decays as e^{K Z} (the Froude-Krylov
      // pressure that the hull and the quasi-static openings see, Eq. 6.20's potential);
      // the column to the elevation above carries it undecayed. The difference gives the
      // inflow the wave's velocity (tests/ns/verification_wave_inflow.cpp).
      const double rho_g = options_.fluids.water_density * options_.gravity;
      c.sea_wave_pressure = [this, rho_g](const Eigen::Vector3d& x, double t) {
        const ShipFrame frame(kinematics_at(t).x, options_.design_draft);
        const Eigen::Vector3d e = frame.to_earth(x);
        if (e.z() >= 0.0) return 0.0;
        const double ramp = options_.wave_ramp_time;
        return rho_g * (wave_pressure_head(options_.wave, ramp, t, e) -
                        wave_pressure_head(options_.wave, ramp, t, {e.x(), e.y(), 0.0}));
      };
    }
  }
  c.fluids = options_.fluids;
  c.time_step = options_.time_step;
  c.pressure_solver = options_.pressure_solver;
  c.pressure_tolerance = options_.pressure_tolerance;
  c.face_weight = options_.face_weight;
  c.forcing_time = options_.forcing_time;
  c.bubble_drift = options_.bubble_drift;
  c.air.model = options_.air;
  c.air.vents = vents_;
  c.frame_origin = Eigen::Vector3d(0.0, 0.0, options_.design_draft);
  c.frame_motion = [this](double t) { return frame_motion(t); };
  c.initial_water = [](const Eigen::Vector3d&) { return 0.0; };  // set exactly below
  c.initial_subsamples = 1;
  solver_ = std::make_unique<ns::Solver>(std::move(c));
  const ns::RectilinearGrid& g = domain_.grid;
  compartment_cells_.assign(static_cast<std::size_t>(g.cell_count()), 0);
  for (int cell = 0; cell < g.cell_count(); ++cell) {
    compartment_cells_[static_cast<std::size_t>(cell)] =
        domain_.cell_compartment[static_cast<std::size_t>(cell)] >= 0 ? 1 : 0;
  }
}

void CfdFloodwater::start(double t0, const ShipKinematics& k0) {
  t0_ = t1_ = t0;
  k0_ = k1_ = k0;
  // Each compartment's water at rest below a flat earth-level plane that holds its initial
  // volume ON THE GRID (the staircase of an inclined shell changes a compartment's volume
  // by up to a few per cent at coarse cells, so the polyhedron's level would put a
  // different mass in the ship than the equilibrium was found with); a compartment given
  // full stays full. The fractions of the cut cells are exact (the clipped cell).
  const ShipFrame frame(k0.x, options_.design_draft);
  const Eigen::Vector3d up = frame.up();
  const ns::RectilinearGrid& g = domain_.grid;
  const double full = std::numeric_limits<double>::infinity();
  std::vector<double> level(compartments_.compartments.size(), -full);
  std::vector<std::vector<int>> cells_of(compartments_.compartments.size());
  for (int cell = 0; cell < g.cell_count(); ++cell) {
    const int comp = domain_.cell_compartment[static_cast<std::size_t>(cell)];
    if (comp >= 0) cells_of[static_cast<std::size_t>(comp)].push_back(cell);
  }
  auto grid_water = [&](int comp, double lv) {
    double v = 0.0;
    for (int cell : cells_of[static_cast<std::size_t>(comp)]) {
      const auto ijk = g.cell_ijk(cell);
      v +=
          fraction_below(g, ijk[0], ijk[1], ijk[2], up, lv) * g.cell_volume(ijk[0], ijk[1], ijk[2]);
    }
    return v;
  };
  for (int ci : domain_.included) {
    const auto& comp = compartments_.compartments[static_cast<std::size_t>(ci)];
    if (static_cast<std::size_t>(ci) < options_.at_sea_level.size() &&
        options_.at_sea_level[static_cast<std::size_t>(ci)]) {
      level[static_cast<std::size_t>(ci)] = frame.level_of_height(0.0);
      continue;
    }
    const double v = initial_volumes_[static_cast<std::size_t>(ci)];
    if (!(v > 0.0)) continue;
    if (v >= comp.floodable_volume * (1.0 - 1e-5)) {  // full to the given volume's rounding
      level[static_cast<std::size_t>(ci)] = full;
      continue;
    }
    double lo = full, hi = -full;  // bracket: the heights of the compartment's cells
    for (int cell : cells_of[static_cast<std::size_t>(ci)]) {
      const auto ijk = g.cell_ijk(cell);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p(g.nodes(0)[ijk[0] + (corner & 1)],
                                g.nodes(1)[ijk[1] + ((corner >> 1) & 1)],
                                g.nodes(2)[ijk[2] + ((corner >> 2) & 1)]);
        lo = std::min(lo, up.dot(p));
        hi = std::max(hi, up.dot(p));
      }
    }
    for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
      const double mid = 0.5 * (lo + hi);
      (grid_water(ci, mid) < v ? lo : hi) = mid;
    }
    level[static_cast<std::size_t>(ci)] = 0.5 * (lo + hi);
  }
  make_solver();
  ns::FlowFields fields = solver_->fields();
  const double sea_level = frame.level_of_height(0.0);  // the calm sea at the initial pose
  for (int cell = 0; cell < g.cell_count(); ++cell) {
    const int comp = domain_.cell_compartment[static_cast<std::size_t>(cell)];
    if (comp == NsDomain::kSolid) continue;
    const auto ijk = g.cell_ijk(cell);
    const double lv = comp == NsDomain::kSea ? sea_level : level[static_cast<std::size_t>(comp)];
    fields.alpha[cell] = fraction_below(g, ijk[0], ijk[1], ijk[2], up, lv);
  }
  solver_->restore(fields, t0, 0);
  solver_->initialise_pressure();
  // Air that no open face reaches (a compartment whose openings are all under water) was
  // shut in at atmospheric pressure, before the damage let the sea push on it.
  if (options_.air != ns::AirModel::kIncompressible) {
    solver_->start_trapped_air_at_atmospheric_pressure();
  }
  update_load();
}

void CfdFloodwater::advance(double t0, const ShipKinematics& k0, double t1,
                            const ShipKinematics& k1) {
  t0_ = t0;
  t1_ = t1;
  k0_ = k0;
  k1_ = k1;
  solver_->reset_passed_water();
  solver_->advance_to(t1);
  update_load();
  measure_opening_flows(t1 - t0);
}

namespace {

constexpr char kStateTag[8] = {'S', 'F', 'C', 'F', 'D', 'W', '0', '1'};

void put_doubles(std::ostream& out, const double* v, std::size_t n) {
  out.write(reinterpret_cast<const char*>(v), static_cast<std::streamsize>(n * sizeof(double)));
}

void put_kinematics(std::ostream& out, const ShipKinematics& k) {
  for (const auto* v : {&k.x, &k.v, &k.a}) put_doubles(out, v->data(), seakeeping::kDofs);
}

}  // namespace

// Layout: a tag, the coupling step's ends (t0, t1 and the motions there), the water passed
// through each opening so far, the NS solver's state (ns/checkpoint.hpp) and its last step.
// Raw doubles: a restored model continues bit for bit.
void CfdFloodwater::save_state(std::ostream& out) const {
  out.write(kStateTag, sizeof kStateTag);
  put_doubles(out, &t0_, 1);
  put_doubles(out, &t1_, 1);
  put_kinematics(out, k0_);
  put_kinematics(out, k1_);
  const auto openings = static_cast<std::int64_t>(opening_volume_.size());
  out.write(reinterpret_cast<const char*>(&openings), sizeof openings);
  put_doubles(out, opening_volume_.data(), opening_volume_.size());
  ns::SolverState state(domain_.grid);
  state.time = solver_->time();
  state.step_count = solver_->step_count();
  state.fields = solver_->fields();
  ns::write_solver_state(out, domain_.grid, state);
  const double last = solver_->last_step();
  put_doubles(out, &last, 1);
}

void CfdFloodwater::restore_state(std::istream& in) {
  auto get = [&](double* v, std::size_t n) {
    in.read(reinterpret_cast<char*>(v), static_cast<std::streamsize>(n * sizeof(double)));
    if (!in) throw std::runtime_error("the CFD state of the checkpoint is truncated");
  };
  char tag[8];
  in.read(tag, sizeof tag);
  if (!in || std::memcmp(tag, kStateTag, sizeof kStateTag) != 0) {
    throw std::runtime_error("the checkpoint holds no CFD floodwater state (version 01)");
  }
  get(&t0_, 1);
  get(&t1_, 1);
  for (auto* k : {&k0_, &k1_})
    for (auto* v : {&k->x, &k->v, &k->a}) get(v->data(), seakeeping::kDofs);
  std::int64_t openings = 0;
  in.read(reinterpret_cast<char*>(&openings), sizeof openings);
  if (!in || openings != static_cast<std::int64_t>(opening_volume_.size())) {
    throw std::runtime_error("the checkpoint's CFD state has " + std::to_string(openings) +
                             " openings, this case " + std::to_string(opening_volume_.size()));
  }
  get(opening_volume_.data(), opening_volume_.size());
  make_solver();  // (before the fields: restoring evaluates the frame's motion at t1)
  const ns::SolverState state = ns::read_solver_state(in, domain_.grid, "the CFD state");
  double last = 0.0;
  get(&last, 1);
  solver_->restore(state.fields, state.time, state.step_count, last);
  update_load();
}

std::vector<CfdFloodwater::WaterOfCompartment> CfdFloodwater::water() const {
  std::vector<WaterOfCompartment> out(compartments_.compartments.size());
  const ns::RectilinearGrid& g = domain_.grid;
  const Eigen::VectorXd& alpha = solver_->fields().alpha;
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < g.cells(1); ++j)
      for (int i = 0; i < g.cells(0); ++i) {
        const int cell = g.cell_index(i, j, k);
        const int comp = domain_.cell_compartment[static_cast<std::size_t>(cell)];
        if (comp < 0) continue;
        const double v = std::clamp(alpha[cell], 0.0, 1.0) * g.cell_volume(i, j, k);
        auto& w = out[static_cast<std::size_t>(comp)];
        w.volume += v;
        w.centroid += v * g.cell_centre(i, j, k);
      }
  for (auto& w : out)
    if (w.volume > 0.0) w.centroid /= w.volume;
  return out;
}

ShipKinematics CfdFloodwater::kinematics_at(double t) const {
  const double span = t1_ - t0_;
  const double s = span > 0.0 ? std::clamp((t - t0_) / span, 0.0, 1.0) : 1.0;
  return {(1.0 - s) * k0_.x + s * k1_.x, (1.0 - s) * k0_.v + s * k1_.v,
          (1.0 - s) * k0_.a + s * k1_.a};
}

seakeeping::Vector5d CfdFloodwater::flat_water_load(const seakeeping::Vector5d& x) const {
  const ShipFrame frame(x, options_.design_draft);
  const double rho = options_.fluids.water_density;
  Vector5d f = Vector5d::Zero();
  for (int c : domain_.included) {
    const double v = volumes_[static_cast<std::size_t>(c)];
    if (!(v > 0.0)) continue;
    const auto& comp = compartments_.compartments[static_cast<std::size_t>(c)];
    const CompartmentWater w = compartment_water(comp, frame, std::min(v, comp.floodable_volume));
    // The whole mass at the flat body's centroid (a grid that holds more than the shape,
    // full, puts the excess there too: it is the same in F_cfd and cancels in the remainder).
    f += weight_load(rho * v, options_.gravity, frame.arm(w.centroid));
  }
  return f;
}

void CfdFloodwater::update_load() {
  const ns::RectilinearGrid& g = domain_.grid;
  // The NS step that ended at time() felt the frame's motion at its start, middle or end (the
  // body force of Eq. E.4, ns::ForcingTime), and its pressure balances that: the load belongs
  // to the pose and acceleration of that instant.
  const double t_felt = solver_->forced_at();
  const ShipKinematics k = kinematics_at(t_felt);
  const ns::FrameMotion m = frame_motion(t_felt);
  const Eigen::Vector3d about(0.0, 0.0, options_.design_draft);
  const Eigen::Vector3d big = Eigen::Vector3d::Constant(1e30);
  // Pressure on every wall and plate of the domain from the compartments' side (Eqs.
  // 6.22-6.23 over S_C; the sea's side of the shell is strip theory's).
  const ns::WallLoad wl = ns::wall_load(g, solver_->face_topology(), solver_->fields().pressure,
                                        solver_->mixture().density, m.gravity - m.acceleration,
                                        -big, big, -1, about, &compartment_cells_);
  const ShipFrame frame(k.x, options_.design_draft);
  cfd_load_ = generalised(frame.rotation * wl.force, frame.rotation * wl.moment);
  // The partition (header): the quasi-static inertia M_w goes to the mass matrix, the
  // flat-surface weight W(x) is evaluated at the ODE's pose, and what is exchanged is the
  // remainder F_cfd + M_w a - W(x) at the instant the CFD felt.
  mass_.setZero();
  const double rho = options_.fluids.water_density;
  const auto waters = water();
  for (std::size_t c = 0; c < waters.size(); ++c) {
    const auto& w = waters[c];
    volumes_[c] = w.volume;
    if (w.volume > 0.0) mass_ += point_mass_matrix(rho * w.volume, frame.arm(w.centroid));
  }
  flat_felt_ = flat_water_load(k.x);
  dynamic_ = cfd_load_ + mass_ * k.a - flat_felt_;
}

void CfdFloodwater::measure_opening_flows(double dt) {
  // The water through each opening's faces over the step, from the VOF transport's own
  // face fluxes (ns::Solver::passed_water: the water alone, where through a side damage
  // spanning the surface water leaves below while air enters above), positive into the
  // first-named space; the flow is the step's mean. The compartments' water then changes
  // by exactly what their openings passed (and any vent-clipped volume).
  const ns::RectilinearGrid& g = domain_.grid;
  const auto& passed = solver_->passed_water();
  std::fill(opening_flow_.begin(), opening_flow_.end(), 0.0);
  for (const auto& of : domain_.openings) {
    const Opening& op = compartments_.openings[static_cast<std::size_t>(of.opening)];
    double volume = 0.0;
    for (int f : of.faces) {
      const auto dims = g.face_dims(of.axis);
      const std::array<int, 3> ijk{f % dims[0], (f / dims[0]) % dims[1], f / (dims[0] * dims[1])};
      const int upper =
          domain_.cell_compartment[static_cast<std::size_t>(g.cell_index(ijk[0], ijk[1], ijk[2]))];
      const int space = upper == NsDomain::kSea ? -1 : upper;  // (-1: the sea in Opening)
      volume += (space == op.compartment[0] ? 1.0 : -1.0) * passed[of.axis][f];
    }
    const auto o = static_cast<std::size_t>(of.opening);
    opening_volume_[o] += volume;
    opening_flow_[o] = dt > 0.0 ? volume / dt : 0.0;
  }
}

FloodwaterLoads CfdFloodwater::loads(double, const seakeeping::Vector5d& x,
                                     const seakeeping::Vector5d&, Eigen::Ref<const Eigen::VectorXd>,
                                     Eigen::Ref<Eigen::VectorXd>) {
  FloodwaterLoads out;
  out.mass = mass_;
  out.force = flat_water_load(x) + dynamic_;
  return out;
}

std::vector<std::string> CfdFloodwater::output_columns() const {
  auto cols = flooding_columns(compartments_);
  const char* dofs[] = {"sway", "heave", "roll", "pitch", "yaw"};
  for (int d = 0; d < seakeeping::kDofs; ++d) {
    const std::string unit = d < 2 ? "_N" : "_Nm";
    cols.push_back(std::string("floodwater.") + dofs[d] + "_hydrostatic" + unit);
    cols.push_back(std::string("floodwater.") + dofs[d] + "_dynamic" + unit);
  }
  cols.push_back("cfd.steps");
  return cols;
}

std::vector<double> CfdFloodwater::outputs(double, const seakeeping::Vector5d& x,
                                           Eigen::Ref<const Eigen::VectorXd>) {
  std::vector<double> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rho = options_.fluids.water_density;
  const Eigen::Vector3d up = ShipFrame(x, options_.design_draft).up();
  const auto waters = water();
  for (std::size_t c = 0; c < waters.size(); ++c) {
    const auto& w = waters[c];
    const bool wet = w.volume > 0.0;
    // The level of the flat surface that would hold this volume (as the quasi-static
    // model reports it: ship-axes height at the surface's centroid).
    double level = nan;
    if (wet) {
      const auto& shape = compartments_.compartments[c].shape;
      const WaterBody body = water_below(shape, up, level_for_volume(shape, up, w.volume));
      if (body.surface_area > 0.0) {
        level = body.surface_centroid.z();
      } else {  // full (the grid's staircase may hold more than the shape): the ceiling
        level = -std::numeric_limits<double>::infinity();
        for (const auto& v : shape.vertices) level = std::max(level, v.z());
      }
    }
    out.insert(out.end(), {w.volume, rho * w.volume, level, wet ? w.centroid.x() : nan,
                           wet ? w.centroid.y() : nan, wet ? w.centroid.z() : nan});
  }
  for (std::size_t o = 0; o < compartments_.openings.size(); ++o) {
    out.push_back(opening_flow_[o]);
    out.push_back(opening_volume_[o]);
  }
  for (int d = 0; d < seakeeping::kDofs; ++d) {
    out.push_back(flat_felt_[d]);
    out.push_back(cfd_load_[d] - flat_felt_[d]);
  }
  out.push_back(static_cast<double>(solver_->step_count()));
  return out;
}

std::string CfdFloodwater::describe() const {
  const ns::RectilinearGrid& g = domain_.grid;
  std::vector<long> count(compartments_.compartments.size(), 0);
  long sea = 0, fluid = 0;
  for (int cell : domain_.cell_compartment) {
    if (cell >= 0) ++count[static_cast<std::size_t>(cell)];
    if (cell == NsDomain::kSea) ++sea;
    if (cell != NsDomain::kSolid) ++fluid;
  }
  std::ostringstream o;
  double narrowest = std::numeric_limits<double>::infinity(), widest = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    narrowest = std::min(narrowest, g.widths(axis).minCoeff());
    widest = std::max(widest, g.widths(axis).maxCoeff());
  }
  o << "cfd domain: " << g.cells(0) << " x " << g.cells(1) << " x " << g.cells(2) << " = "
    << g.cell_count() << " cells of " << narrowest << " to " << widest << " m, " << fluid
    << " fluid (";
  for (std::size_t n = 0; n < domain_.included.size(); ++n) {
    const int c = domain_.included[n];
    o << (n ? ", " : "") << compartments_.compartments[static_cast<std::size_t>(c)].name << " "
      << count[static_cast<std::size_t>(c)] << " cells, " << domain_.grid_volume[n] << " m^3 of "
      << volume(compartments_.compartments[static_cast<std::size_t>(c)].shape);
  }
  if (domain_.has_sea) o << ", sea " << sea;
  o << "), " << g.blocked_face_count() << " plate faces";
  for (const auto& of : domain_.openings) {
    const Opening& op = compartments_.openings[static_cast<std::size_t>(of.opening)];
    o << "; " << op.name << " " << of.faces.size() << " faces, " << of.area << " m^2 (opening "
      << op.area << ")";
  }
  for (const ns::Vent& v : vents_) o << "; vent " << v.name << " " << v.area << " m^2";
  return o.str();
}

}  // namespace seaflood::coupling
