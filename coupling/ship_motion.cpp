// The 5-DOF Cummins equation (thesis Eq. D.26, C.5): right-hand side and integration.
#include "coupling/ship_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "coupling/database_condition.hpp"
#include "coupling/restoring_load.hpp"
#include "seakeeping/frequency_response.hpp"
#include "seakeeping/strip_theory.hpp"

namespace seaflood::coupling {

using seakeeping::Heave;
using seakeeping::Pitch;
using seakeeping::Roll;
using seakeeping::Sway;
using seakeeping::Yaw;

namespace {

// Heading of a wave component matched to a database heading (radians, modulo 2 pi).
std::size_t heading_index(const seakeeping::HydroDatabase& db, double heading) {
  for (std::size_t b = 0; b < db.headings_rad.size(); ++b) {
    const double d = std::remainder(db.headings_rad[b] - heading, 2.0 * std::numbers::pi);
    if (std::abs(d) < 1e-9) return b;
  }
  throw std::invalid_argument("ShipMotion: wave heading " + std::to_string(heading) +
                              " rad is not one of the database's headings");
}

// Diffraction per unit amplitude at omega, linear between the database frequencies.
seakeeping::Vector5cd diffraction_at(const std::vector<double>& w,
                                     const std::vector<seakeeping::Vector5cd>& f, double omega) {
  if (w.empty() || omega < w.front() || omega > w.back()) {
    throw std::invalid_argument(
        "ShipMotion: wave frequency " + std::to_string(omega) +
        " rad/s is outside the database's frequencies [" +
        (w.empty() ? std::string("none")
                   : std::to_string(w.front()) + ", " + std::to_string(w.back())) +
        "] rad/s");
  }
  if (w.size() == 1) return f[0];
  std::size_t i = 0;
  while (i + 2 < w.size() && omega > w[i + 1]) ++i;
  const double s = (omega - w[i]) / (w[i + 1] - w[i]);
  return (1.0 - s) * f[i] + s * f[i + 1];
}

// The diagonal blocks (first, size) of a square matrix: the finest partition into
// consecutive index ranges with no non-zero entry between two ranges (the fitted
// realisations of the memory kernel's entries, radiation_memory.hpp).
std::vector<std::pair<Eigen::Index, Eigen::Index>> radiation_blocks(const Eigen::MatrixXd& a) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> blocks;
  const Eigen::Index n = a.rows();
  for (Eigen::Index first = 0; first < n;) {
    Eigen::Index end = first + 1;
    for (Eigen::Index i = first; i < end; ++i) {
      for (Eigen::Index j = end; j < n; ++j) {
        if (a(i, j) != 0.0 || a(j, i) != 0.0) end = j + 1;
      }
    }
    blocks.emplace_back(first, end - first);
    first = end;
  }
  return blocks;
}

// Index i and fraction s of v between g[i] and g[i + 1] (clamped to the grid's ends; one
// node: i = 0, s = 0).
std::pair<std::size_t, double> bracket(const std::vector<double>& g, double v) {
  if (g.size() < 2 || v <= g.front()) return {0, 0.0};
  if (v >= g.back()) return {g.size() - 2, 1.0};
  std::size_t i = 0;
  while (i + 2 < g.size() && v > g[i + 1]) ++i;
  return {i, (v - g[i]) / (g[i + 1] - g[i])};
}

// The forward-speed maps of STF 1970 (ship_motion.hpp, "Forward speed"; the ev and ew of
// apply_forward_speed in strip_theory.cpp): T_v takes pitch to heave and yaw to sway (minus),
// T_w heave to pitch (minus) and sway to yaw.
Matrix5d speed_map_v() {
  Matrix5d t = Matrix5d::Zero();
  t(Heave, Pitch) = 1.0;
  t(Sway, Yaw) = -1.0;
  return t;
}
Matrix5d speed_map_w() {
  Matrix5d t = Matrix5d::Zero();
  t(Pitch, Heave) = -1.0;
  t(Yaw, Sway) = 1.0;
  return t;
}

// The memory's forward-speed copies (ship_motion.hpp): the realisation (a, b, c) driven by
// T_v (x - x0) with the output U c + U^2 T_w c a^-1, and driven by x - x0 with the output
// U T_w c; blocks of a copy with no input or no output are left out. Appends them to ss
// (zero velocity input) and returns their input from the displacement (states x 5).
Eigen::MatrixXd add_speed_copies(RadiationStateSpace& ss, double speed) {
  const Matrix5d tv = speed_map_v(), tw = speed_map_w();
  const auto n = static_cast<Eigen::Index>(ss.states());
  const Eigen::MatrixXd input_a = ss.b * tv;
  Eigen::MatrixXd c_over_a(kDofs, n);  // c a^-1, block by block
  const auto blocks = radiation_blocks(ss.a);
  for (const auto& [first, size] : blocks) {
    c_over_a.middleCols(first, size) = ss.a.block(first, first, size, size)
                                           .transpose()
                                           .partialPivLu()
                                           .solve(ss.c.middleCols(first, size).transpose())
                                           .transpose();
  }
  const Eigen::MatrixXd output_a = speed * ss.c + speed * speed * tw * c_over_a;
  const Eigen::MatrixXd output_x = speed * tw * ss.c;
  struct Kept {
    Eigen::Index first, size;
    const Eigen::MatrixXd *input, *output;
  };
  std::vector<Kept> kept;
  Eigen::Index added = 0;
  const Eigen::MatrixXd input_x = ss.b;
  for (const Eigen::MatrixXd* copy : {&input_a, &input_x}) {
    const Eigen::MatrixXd& out = copy == &input_a ? output_a : output_x;
    for (const auto& [first, size] : blocks) {
      if (copy->middleRows(first, size).isZero(0.0) || out.middleCols(first, size).isZero(0.0))
        continue;
      kept.push_back(Kept{first, size, copy, &out});
      added += size;
    }
  }
  const Eigen::MatrixXd a = ss.a, b = ss.b, c = ss.c;
  ss.a = Eigen::MatrixXd::Zero(n + added, n + added);
  ss.b = Eigen::MatrixXd::Zero(n + added, kDofs);
  ss.c = Eigen::MatrixXd::Zero(kDofs, n + added);
  ss.a.topLeftCorner(n, n) = a;
  ss.b.topRows(n) = b;
  ss.c.leftCols(n) = c;
  Eigen::MatrixXd input = Eigen::MatrixXd::Zero(n + added, kDofs);
  Eigen::Index at = n;
  for (const Kept& k : kept) {
    ss.a.block(at, at, k.size, k.size) = a.block(k.first, k.first, k.size, k.size);
    input.middleRows(at, k.size) = k.input->middleRows(k.first, k.size);
    ss.c.middleCols(at, k.size) = k.output->middleCols(k.first, k.size);
    at += k.size;
  }
  return input;
}

}  // namespace

ShipMotion::ShipMotion(const seakeeping::Hull& hull, const seakeeping::HydroDatabase& db,
                       const seakeeping::IncidentWave& wave, FloodwaterModel& floodwater,
                       ShipMotionOptions options)
    : hull_(hull),
      wave_(wave),
      ramped_wave_(wave),
      floodwater_(floodwater),
      options_(std::move(options)),
      wave_loads_(hull, options_.wave_loads) {
  if (!(hull.mass.mass > 0.0))
    throw std::invalid_argument("ShipMotion: the ship's mass must be > 0");
  if (!wave_.components.empty() &&
      std::abs(wave_.frame_speed - options_.speed) > 1e-9 * std::max(1.0, options_.speed)) {
    std::ostringstream m;
    m << "ShipMotion: the wave is seen from a frame advancing at " << wave_.frame_speed
      << " m/s, the ship at " << options_.speed << " m/s (IncidentWave::frame_speed)";
    throw std::invalid_argument(m.str());
  }
  rigid_mass_ = seakeeping::rigid_body_mass(hull);
  // The conditions whose coefficients are used: the one held condition, or (database
  // approach) every condition of the database, each with its own memory model.
  std::vector<DatabaseCondition> conds;
  std::vector<RadiationStateSpace> models;
  if (options_.instantaneous_coefficients) {
    node_drafts_ = db.drafts;
    node_heels_ = db.heels_rad;
    if (!options_.condition_models.empty() &&
        options_.condition_models.size() != db.drafts.size() * db.heels_rad.size()) {
      throw std::invalid_argument("ShipMotion: one memory model per database condition needed");
    }
    for (std::size_t d = 0; d < db.drafts.size(); ++d) {
      for (std::size_t h = 0; h < db.heels_rad.size(); ++h) {
        conds.push_back(database_condition(db, db.drafts[d], db.heels_rad[h], hull.draft, 1e-9));
        if (options_.radiation_memory) {
          models.push_back(
              options_.condition_models.empty()
                  ? fit_radiation_state_space(conds.back().radiation, options_.radiation)
                  : options_.condition_models[db.condition_index(d, h)]);
        }
      }
    }
  } else {
    const double draft =
        std::isnan(options_.condition_draft) ? hull.draft : options_.condition_draft;
    conds.push_back(database_condition(db, draft, options_.condition_heel, hull.draft, 1e-9));
    if (options_.radiation_memory) {
      models.push_back(options_.radiation_model
                           ? *options_.radiation_model
                           : fit_radiation_state_space(conds.back().radiation, options_.radiation));
    }
  }
  // All realisations side by side (block-diagonal a, stacked b); each node keeps its c.
  Eigen::Index states = 0;
  for (const auto& m : models) states += static_cast<Eigen::Index>(m.states());
  ss_ = models.size() == 1 ? models.front() : RadiationStateSpace{};
  if (models.size() != 1) {
    ss_.a = Eigen::MatrixXd::Zero(states, states);
    ss_.b = Eigen::MatrixXd::Zero(states, kDofs);
    ss_.c = Eigen::MatrixXd::Zero(kDofs, states);
  }
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < conds.size(); ++i) {
    ConditionNode node;
    node.added_mass_inf = conds[i].radiation.added_mass_inf;
    if (i < models.size()) {
      const auto& m = models[i];
      node.first_state = at;
      node.states = static_cast<Eigen::Index>(m.states());
      node.c = m.c;
      if (models.size() != 1) {
        ss_.a.block(at, at, node.states, node.states) = m.a;
        ss_.b.block(at, 0, node.states, kDofs) = m.b;
        ss_.c.block(0, at, kDofs, node.states) = m.c;
      }
      at += node.states;
    }
    // (At forward speed the diffraction is solved at the encounter frequency instead, in
    // set_up_speed(): the zero-speed database's is met at the wave's.)
    if (options_.diffraction && options_.speed == 0.0) {
      for (const auto& c : wave_.components) {
        const std::size_t b = heading_index(db, c.heading);
        node.diffraction.push_back(diffraction_at(db.omegas, conds[i].diffraction[b], c.omega));
      }
    }
    nodes_.push_back(std::move(node));
  }
  if (options_.diffraction) {
    for (const auto& c : wave_.components) {
      diffraction_.push_back(
          {c.amplitude, wave_.encounter_omega(c), c.phase, c.wavenumber, c.heading});
    }
  }
  // Eq. D.26: generalised mass about O plus the infinite-frequency added mass (at the
  // initial condition for the station keeping's stiffness; per pose in accelerations()).
  {
    const Weights w0 =
        weights_for(std::isnan(options_.condition_draft) ? hull.draft : options_.condition_draft,
                    options_.condition_heel);
    added_mass_inf_.setZero();
    for (int k = 0; k < w0.n; ++k) added_mass_inf_ += w0.w[k] * nodes_[w0.node[k]].added_mass_inf;
    mass_ = rigid_mass_ + added_mass_inf_;
  }
  if (options_.speed != 0.0) set_up_speed();
  const auto& visc = options_.viscous;
  if (visc.kind == ViscousRollDampingOptions::Kind::ikeda) {
    seakeeping::IkedaInput ikeda = visc.ikeda;
    ikeda.speed = options_.speed;
    const auto ik = seakeeping::ikeda_roll_damping(hull, ikeda, visc.omega, visc.amplitude_rad);
    b1_ = ik.b1();
    b2_ = ik.b2();
  } else if (visc.kind == ViscousRollDampingOptions::Kind::given) {
    b1_ = visc.b1;
    b2_ = visc.b2;
  }
  for (int j = 0; j < kDofs; ++j) {
    if (options_.free[static_cast<std::size_t>(j)]) free_dofs_.push_back(j);
  }
  station_height_ = hull.mass.cog.z() - hull.draft;
  if (options_.station_keeping_period > 0.0) {
    const double ws = 2.0 * std::numbers::pi / options_.station_keeping_period;
    for (int j : {static_cast<int>(Sway), static_cast<int>(Yaw)}) {
      station_c_(j) = mass_(j, j) * ws * ws;
      station_b_(j) =
          2.0 * options_.station_keeping_damping * std::sqrt(station_c_(j) * mass_(j, j));
    }
  }
  if (options_.speed != 0.0 && options_.free[Yaw]) {
    // The Munk moment: at speed the yaw sees a negative stiffness U^2 A22 (speed_stiffness_,
    // and the memory's part at low frequency, A22(0) - A22(inf)); potential flow has no
    // directional stability, which a ship gets from its rudder and its hull's lift. Free yaw
    // needs a yaw spring (station keeping, or course keeping) above it.
    const double w_low = db.omegas.front();  // rad/s, the database's lowest frequency
    const double a22_low = ss_.states() > 0 ? ss_.response(w_low)(Sway, Sway).imag() / w_low : 0.0;
    const double munk = options_.speed * options_.speed * (added_mass_inf_(Sway, Sway) + a22_low);
    if (!(station_c_(Yaw) > munk)) {
      std::ostringstream m;
      m << "ShipMotion: at the forward speed " << options_.speed
        << " m/s the Munk moment's negative yaw stiffness U^2 A22 = " << munk
        << " N m/rad exceeds the yaw spring's " << station_c_(Yaw)
        << " N m/rad: the free yaw is unstable (potential flow has no course stability). Hold "
           "yaw (leave it out of motion.free) or shorten motion.station_keeping_period_s (the "
           "spring grows as its inverse square)";
      throw UnstableYawError(m.str());
    }
  }
  const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
  Eigen::MatrixXd mff(nf, nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    for (Eigen::Index k = 0; k < nf; ++k) mff(i, k) = mass_(free_dofs_[i], free_dofs_[k]);
  }
  free_mass_inverse_ = nf > 0 ? Eigen::MatrixXd(mff.inverse()) : Eigen::MatrixXd(0, 0);
}

ShipMotion::~ShipMotion() = default;

void ShipMotion::set_up_speed() {
  const double U = options_.speed;
  if (!(U > 0.0) || !std::isfinite(U)) {
    throw std::invalid_argument("ShipMotion: the forward speed must be finite and >= 0 m/s");
  }
  if (options_.instantaneous_coefficients) {
    throw std::invalid_argument(
        "ShipMotion: forward speed is built with held coefficients only (not the database "
        "approach)");
  }
  for (const auto& c : wave_.components) {
    if (!(wave_.encounter_omega(c) > 0.0)) {
      std::ostringstream m;
      m << "ShipMotion: the wave component of " << c.omega << " rad/s at heading "
        << c.heading * 180.0 / std::numbers::pi << " deg is met at the encounter frequency "
        << wave_.encounter_omega(c) << " rad/s at " << U
        << " m/s: the ship overtakes it or keeps pace (following seas); strip theory at speed "
           "needs a positive encounter frequency";
      throw std::invalid_argument(m.str());
    }
  }
  if (options_.diffraction && !wave_.components.empty()) {
    // The diffraction at speed (STF 1970; thesis Eq. D.21 with its w_j speed terms for pitch
    // and yaw): the sections at the held condition solved at each component's encounter
    // frequency, the incident potential at its own wavenumber (strip_excitation), as the
    // frequency domain does (frequency_response.cpp).
    const double draft =
        std::isnan(options_.condition_draft) ? hull_.draft : options_.condition_draft;
    const auto sections = seakeeping::cut_sections(
        hull_, seakeeping::SectionCondition{draft, options_.condition_heel});
    seakeeping::BemOptions bem = options_.bem;
    bem.rho = hull_.water_density;
    bem.gravity = hull_.gravity;
    const auto solvers = seakeeping::prepare_strips(sections, bem);
    for (const auto& c : wave_.components) {
      const double we = wave_.encounter_omega(c);
      seakeeping::Vector5cd fk, diffraction;
      seakeeping::strip_excitation(sections, seakeeping::solve_strips(solvers, we), we, c.omega,
                                   c.heading, U, bem.rho, bem.gravity, fk, diffraction);
      nodes_.front().diffraction.push_back(diffraction);
    }
  }
  const Matrix5d tv = speed_map_v(), tw = speed_map_w();
  speed_damping_ = U * (added_mass_inf_ * tv + tw * added_mass_inf_);
  speed_stiffness_ = U * U * tw * added_mass_inf_ * tv;
  if (options_.radiation_memory && ss_.states() > 0) {
    speed_input_ = add_speed_copies(ss_, U);
    nodes_.front().states = static_cast<Eigen::Index>(ss_.states());
    nodes_.front().c = ss_.c;
  }
}

std::pair<double, double> ShipMotion::condition_of(const Vector5d& x) const {
  // As EquilibriumResult::draft: the baseline's depth at x = 0 below the still water,
  // measured along the ship's vertical.
  const double c = std::cos(x(Roll)) * std::cos(x(Pitch));
  return {hull_.draft - x(Heave) / c, x(Roll)};
}

ShipMotion::Weights ShipMotion::weights_for(double draft, double heel) const {
  Weights w;
  if (!options_.instantaneous_coefficients) {
    w.n = 1;
    w.node[0] = 0;
    w.w[0] = 1.0;
    return w;
  }
  const auto [d, sd] = bracket(node_drafts_, draft);
  const auto [h, sh] = bracket(node_heels_, heel);
  const std::size_t nh = node_heels_.size();
  const std::size_t dn = node_drafts_.size() > 1 ? 1 : 0, hn = nh > 1 ? 1 : 0;
  // Corners (d, h), (d, h+1), (d+1, h), (d+1, h+1), in the condition_index order.
  for (std::size_t a = 0; a <= dn; ++a) {
    for (std::size_t b = 0; b <= hn; ++b) {
      const double wt = (a == 0 ? 1.0 - sd : sd) * (b == 0 ? 1.0 - sh : sh);
      if (wt == 0.0) continue;
      w.node[static_cast<std::size_t>(w.n)] = (d + a) * nh + (h + b);
      w.w[static_cast<std::size_t>(w.n)] = wt;
      ++w.n;
    }
  }
  return w;
}

ShipMotion::Weights ShipMotion::weights_at(const Vector5d& x) const {
  if (!options_.instantaneous_coefficients) return weights_for(0.0, 0.0);
  const auto [draft, heel] = condition_of(x);
  return weights_for(draft, heel);
}

double ShipMotion::ramp(double t) const {
  const double tr = options_.wave_ramp_time;
  if (tr <= 0.0 || t >= tr) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / tr));
}

Vector5d ShipMotion::restoring_and_froude_krylov(double t, const Vector5d& x) {
  const double r = ramp(t);
  for (std::size_t k = 0; k < wave_.components.size(); ++k) {
    ramped_wave_.components[k].amplitude = r * wave_.components[k].amplitude;
  }
  return buoyancy_and_weight(wave_loads_, hull_, ramped_wave_, t, x);
}

Vector5d ShipMotion::diffraction(double t, double sway) const {
  return diffraction(
      t, sway,
      weights_for(std::isnan(options_.condition_draft) ? hull_.draft : options_.condition_draft,
                  options_.condition_heel));
}

Vector5d ShipMotion::diffraction(double t, double sway, const Weights& wts) const {
  seakeeping::Vector5cd sum = seakeeping::Vector5cd::Zero();
  for (std::size_t k = 0; k < diffraction_.size(); ++k) {
    const auto& c = diffraction_[k];
    seakeeping::Vector5cd force = seakeeping::Vector5cd::Zero();
    for (int i = 0; i < wts.n; ++i) force += wts.w[i] * nodes_[wts.node[i]].diffraction[k];
    // eta = a cos(K (X cos b - Y sin b) - w t + s): at (0, y) the phase w t - s + K y sin b
    // (w the encounter frequency: X in the ship's advancing frame).
    const double shift = c.wavenumber * sway * std::sin(c.heading);
    sum += force * (c.amplitude * std::polar(1.0, c.omega * t - c.phase + shift));
  }
  return ramp(t) * sum.real();
}

// The station keeping's spring (or damper) as a 5 x 5 matrix from its per-DOF coefficients
// (accelerations(): the sway one at G, y_G = y - h phi, its moment -h f on roll; yaw's).
Matrix5d ShipMotion::station_matrix(const Vector5d& coefficient) const {
  const double h = station_height_;
  Matrix5d m = Matrix5d::Zero();
  m(Sway, Sway) = coefficient(Sway);
  m(Sway, Roll) = m(Roll, Sway) = -h * coefficient(Sway);
  m(Roll, Roll) = h * h * coefficient(Sway);
  m(Yaw, Yaw) = coefficient(Yaw);
  return m;
}

double ShipMotion::viscous_roll_moment(double roll_rate) const {
  return -b1_ * roll_rate - b2_ * std::abs(roll_rate) * roll_rate;
}

void ShipMotion::accelerations(double t, const Vector5d& x, const Vector5d& v,
                               const Vector5d& restoring_fk, Eigen::Ref<const Eigen::VectorXd> xr,
                               Eigen::Ref<const Eigen::VectorXd> s,
                               Eigen::Ref<Eigen::VectorXd> sdot, Terms& terms) {
  const Weights wts = weights_at(x);
  Vector5d mu = Vector5d::Zero();
  for (int i = 0; i < wts.n; ++i) {
    const ConditionNode& node = nodes_[wts.node[i]];
    if (node.states > 0) mu += wts.w[i] * (node.c * xr.segment(node.first_state, node.states));
  }
  const bool held = !options_.instantaneous_coefficients;
  if (held) {
    terms.added_mass_inf = added_mass_inf_;
  } else {
    terms.added_mass_inf.setZero();
    for (int i = 0; i < wts.n; ++i)
      terms.added_mass_inf += wts.w[i] * nodes_[wts.node[i]].added_mass_inf;
  }
  terms.diff = diffraction(t, x(Sway), wts);
  terms.w = floodwater_.loads(t, x, v, s, sdot);
  const FloodwaterLoads& w = terms.w;
  Vector5d& radiation = terms.radiation;
  radiation.setZero();
  radiation(Roll) = viscous_roll_moment(v(Roll));
  radiation -= mu;  // Eq. C.5 by the state-space model (and its forward-speed copies)
  if (options_.speed != 0.0) radiation -= speed_damping_ * v + speed_stiffness_ * (x - x0_);
  // Sway spring-damper at G (height h above O): y_G = y - h phi, small angles; the yaw one
  // on the yaw angle.
  const double h = station_height_;
  const double f_sway =
      -station_c_(Sway) * ((x(Sway) - h * x(Roll)) - (x0_(Sway) - h * x0_(Roll))) -
      station_b_(Sway) * (v(Sway) - h * v(Roll));
  Vector5d& station = terms.station;
  station.setZero();
  station(Sway) = f_sway;
  station(Roll) = -h * f_sway;
  station(Yaw) = -station_c_(Yaw) * (x(Yaw) - x0_(Yaw)) - station_b_(Yaw) * v(Yaw);
  const Vector5d f = restoring_fk + terms.diff + w.force + radiation + station;
  const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kDofs, 1> ff(nf);
  for (Eigen::Index i = 0; i < nf; ++i) ff(i) = f(free_dofs_[i]);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kDofs, 1> acc(nf);
  if (held && w.mass.isZero(0.0)) {
    acc = free_mass_inverse_ * ff;
  } else {
    const Matrix5d total = rigid_mass_ + terms.added_mass_inf + w.mass;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kDofs, kDofs> m(nf, nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      for (Eigen::Index k = 0; k < nf; ++k) m(i, k) = total(free_dofs_[i], free_dofs_[k]);
    }
    acc = m.partialPivLu().solve(ff);
  }
  terms.a.setZero();
  for (Eigen::Index i = 0; i < nf; ++i) terms.a(free_dofs_[i]) = acc(i);
}

void ShipMotion::rhs(double t, Eigen::Ref<const Eigen::VectorXd> y,
                     Eigen::Ref<Eigen::VectorXd> ydot, ShipMotionSample* sample) {
  const Vector5d x = y.head<kDofs>();
  const Vector5d v = y.segment<kDofs>(kDofs);
  const auto nr = static_cast<Eigen::Index>(ss_.states());
  const auto nw = static_cast<Eigen::Index>(floodwater_.state_size());
  const auto fo = static_cast<Eigen::Index>(flood_offset_);
  const Vector5d restoring_fk = restoring_and_froude_krylov(t, x);
  const auto xr = y.segment(2 * kDofs, nr);
  if (nr > 0) {
    ydot.segment(2 * kDofs, nr) = ss_.a * xr + ss_.b * v;
    if (speed_input_.size() > 0) ydot.segment(2 * kDofs, nr) += speed_input_ * (x - x0_);
  }
  Terms terms;
  accelerations(t, x, v, restoring_fk, xr, y.segment(fo, nw), ydot.segment(fo, nw), terms);
  const Vector5d& a = terms.a;
  ydot.head<2 * kDofs>().setZero();
  for (int j : free_dofs_) {
    ydot(j) = v(j);
    ydot(kDofs + j) = a(j);
  }
  if (sample) {
    sample->t = t;
    sample->x = x;
    sample->v = v;
    sample->a = a;
    // The calm-water part of the exact-surface load: the same pose without the wave.
    sample->loads.hydrostatic =
        buoyancy_and_weight(wave_loads_, hull_, seakeeping::IncidentWave{}, t, x);
    sample->loads.wave_excitation = restoring_fk - sample->loads.hydrostatic + terms.diff;
    sample->loads.radiation = terms.radiation - terms.added_mass_inf * a;
    sample->loads.floodwater = terms.w.force - terms.w.mass * a;
    sample->floodwater = floodwater_.outputs(t, x, y.segment(fo, nw));
  }
}

void ShipMotion::jacobian(double t, Eigen::Ref<const Eigen::VectorXd> y,
                          Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<const Eigen::VectorXd> inc,
                          Eigen::Ref<Eigen::MatrixXd> jac) {
  const Vector5d x = y.head<kDofs>();
  const Vector5d v = y.segment<kDofs>(kDofs);
  const auto nr = static_cast<Eigen::Index>(ss_.states());
  const auto nw = static_cast<Eigen::Index>(floodwater_.state_size());
  const auto fo = static_cast<Eigen::Index>(flood_offset_);
  const auto s = y.segment(fo, nw);
  jac.setZero();
  // The base point, evaluated like every difference below (the same code, so the
  // differences hold only the perturbation).
  const auto xr = y.segment(2 * kDofs, nr);
  const Vector5d restoring_fk = restoring_and_froude_krylov(t, x);
  Eigen::VectorXd sdot0(nw), sdot(nw), sp = s;
  Terms base, terms;
  accelerations(t, x, v, restoring_fk, xr, s, sdot0, base);
  // Column of the accelerations and floodwater rates for a perturbation of size d.
  auto difference_column = [&](Eigen::Index col, double d) {
    for (int j : free_dofs_) jac(kDofs + j, col) = (terms.a(j) - base.a(j)) / d;
    if (nw > 0) jac.col(col).segment(fo, nw) = (sdot - sdot0) / d;
  };
  // Frozen DOFs never move, so their columns do not change the Newton corrections; they
  // are formed all the same, as CVODE's difference quotients form them, so that the
  // factorisation (and its round-off) is that of the difference-quotient Jacobian.
  for (int j = 0; j < kDofs; ++j) {
    Vector5d xp = x;
    xp(j) += inc(j);
    accelerations(t, xp, v, restoring_and_froude_krylov(t, xp), xr, s, sdot, terms);
    difference_column(j, inc(j));
    Vector5d vp = v;
    vp(j) += inc(kDofs + j);
    accelerations(t, x, vp, restoring_fk, xr, s, sdot, terms);
    difference_column(kDofs + j, inc(kDofs + j));
    if (options_.free[static_cast<std::size_t>(j)]) jac(j, kDofs + j) = 1.0;  // x' = v
  }
  for (Eigen::Index k = 0; k < nw; ++k) {
    sp(k) = s(k) + inc(fo + k);
    accelerations(t, x, v, restoring_fk, xr, sp, sdot, terms);
    difference_column(fo + k, inc(fo + k));
    sp(k) = s(k);
  }
  if (nr > 0) {
    // x_r' = A x_r + B v; the memory force -C_w x_r (C_w: each node's c times its weight
    // at this pose) enters f linearly, and the mass matrix (with the floodwater's at this
    // state) does not depend on x_r.
    jac.block(2 * kDofs, 2 * kDofs, nr, nr) = ss_.a;
    jac.block(2 * kDofs, kDofs, nr, kDofs) = ss_.b;
    if (speed_input_.size() > 0) jac.block(2 * kDofs, 0, nr, kDofs) = speed_input_;
    const bool held = !options_.instantaneous_coefficients;
    Eigen::MatrixXd cw;
    if (held) {
      cw = ss_.c;
    } else {
      cw = Eigen::MatrixXd::Zero(kDofs, nr);
      const Weights wts = weights_at(x);
      for (int i = 0; i < wts.n; ++i) {
        const ConditionNode& node = nodes_[wts.node[i]];
        cw.middleCols(node.first_state, node.states) = wts.w[i] * node.c;
      }
    }
    const Matrix5d total = rigid_mass_ + base.added_mass_inf + base.w.mass;
    const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
    Eigen::MatrixXd cf(nf, nr);
    Eigen::MatrixXd m(nf, nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      cf.row(i) = cw.row(free_dofs_[i]);
      for (Eigen::Index k = 0; k < nf; ++k) m(i, k) = total(free_dofs_[i], free_dofs_[k]);
    }
    const Eigen::MatrixXd da =
        -(held && base.w.mass.isZero(0.0) ? Eigen::MatrixXd(free_mass_inverse_ * cf)
                                          : Eigen::MatrixXd(m.partialPivLu().solve(cf)));
    for (Eigen::Index i = 0; i < nf; ++i) {
      jac.block(kDofs + free_dofs_[i], 2 * kDofs, 1, nr) = da.row(i);
    }
  }
}

ShipMotionResult ShipMotion::run(const ShipMotionInitial& initial, double t_end, double dt) {
  ShipMotionResult out;
  const auto n = static_cast<std::size_t>(std::floor(t_end / dt + 1e-9));
  out.t.reserve(n + 1);
  for (int j = 0; j < kDofs; ++j) {
    out.x[static_cast<std::size_t>(j)].reserve(n + 1);
    out.v[static_cast<std::size_t>(j)].reserve(n + 1);
  }
  const ShipMotionResult stats = run(initial, t_end, dt, [&](const ShipMotionSample& s) {
    out.t.push_back(s.t);
    for (int j = 0; j < kDofs; ++j) {
      out.x[static_cast<std::size_t>(j)].push_back(s.x(j));
      out.v[static_cast<std::size_t>(j)].push_back(s.v(j));
    }
  });
  out.steps = stats.steps;
  out.rhs_evaluations = stats.rhs_evaluations;
  out.jacobian_evaluations = stats.jacobian_evaluations;
  out.error_test_failures = stats.error_test_failures;
  out.convergence_failures = stats.convergence_failures;
  return out;
}

ShipMotionResult ShipMotion::run(const ShipMotionInitial& initial, double t_end, double dt,
                                 const std::function<void(const ShipMotionSample&)>& observer,
                                 const CouplingCheckpoint* checkpoint) {
  if (!(dt > 0.0) || !(t_end >= 0.0)) {
    throw std::invalid_argument("ShipMotion::run: need dt > 0 and t_end >= 0");
  }
  flood_offset_ = 2 * kDofs + ss_.states();
  x0_ = initial.x;
  const auto nw = static_cast<Eigen::Index>(floodwater_.state_size());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flood_offset_) + nw);
  y0.head<kDofs>() = initial.x;
  // Frozen DOFs keep x and have zero velocity (their derivatives are zero in rhs()).
  for (int j : free_dofs_) y0(kDofs + j) = initial.v(j);
  floodwater_.initial_state(y0.tail(nw));
  OdeJacobian jac;
  OdeOptions ode_options = options_.ode;
  if (ode_options.abs_tol_vector.size() == 0 && nw > 0) {
    // Motions and radiation states at abs_tol; the floodwater's states at abs_tol times
    // their scale (FloodwaterModel::state_scales).
    ode_options.abs_tol_vector = Eigen::VectorXd::Constant(y0.size(), ode_options.abs_tol);
    const auto scales = floodwater_.state_scales();
    for (Eigen::Index k = 0; k < nw; ++k) {
      ode_options.abs_tol_vector(static_cast<Eigen::Index>(flood_offset_) + k) *=
          scales.at(static_cast<std::size_t>(k));
    }
  }
  if (options_.analytic_jacobian) {
    // The analytic Jacobian has exactly A in the radiation block: its independent
    // realisations (diagonal blocks of A) are decoupled in the Newton matrix.
    for (const auto& [first, size] : radiation_blocks(ss_.a)) {
      ode_options.decoupled_blocks.emplace_back(2 * kDofs + first, size);
    }
    jac = [this](double t, Eigen::Ref<const Eigen::VectorXd> y,
                 Eigen::Ref<const Eigen::VectorXd> fy, Eigen::Ref<const Eigen::VectorXd> inc,
                 Eigen::Ref<Eigen::MatrixXd> j) { jacobian(t, y, fy, inc, j); };
  }
  if (floodwater_.switch_count() > 0) {
    const auto fo = static_cast<Eigen::Index>(flood_offset_);
    ode_options.switch_count = floodwater_.switch_count();
    ode_options.switches = [this, fo, nw](double t, Eigen::Ref<const Eigen::VectorXd> y,
                                          Eigen::Ref<Eigen::VectorXd> g) {
      floodwater_.switches(t, y.head<kDofs>(), y.segment(fo, nw), g);
    };
    ode_options.on_switch = [this](double, const Eigen::VectorXd&, const std::vector<int>& c) {
      floodwater_.switch_modes(c);
    };
  }
  const bool coupled = floodwater_.coupling_step() > 0.0;
  if (checkpoint != nullptr && !coupled) {
    throw std::invalid_argument("ShipMotion::run: checkpoints are for coupled runs (CFD)");
  }
  const CouplingState* resume = checkpoint != nullptr ? checkpoint->resume : nullptr;
  if (resume != nullptr && resume->y.size() != y0.size()) {
    throw std::runtime_error("the checkpoint's ODE state has " + std::to_string(resume->y.size()) +
                             " entries, this case's " + std::to_string(y0.size()) +
                             ": not a checkpoint of this case");
  }
  const double t_start =
      resume != nullptr ? static_cast<double>(resume->step) * floodwater_.coupling_step() : 0.0;
  {
    const Eigen::VectorXd& ys = resume != nullptr ? resume->y : y0;
    floodwater_.set_modes(t_start, ys.head<kDofs>(), ys.tail(nw));
  }
  CvodeIntegrator ode([this](double t, Eigen::Ref<const Eigen::VectorXd> y,
                             Eigen::Ref<Eigen::VectorXd> ydot) { rhs(t, y, ydot); },
                      t_start, resume != nullptr ? resume->y : y0, ode_options, std::move(jac));
  const auto n = static_cast<std::size_t>(std::floor(t_end / dt + 1e-9));
  Eigen::VectorXd ydot(y0.size());
  ShipMotionSample sample;
  if (coupled) return run_coupled(ode, y0, n, dt, observer, checkpoint);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Eigen::VectorXd y = k == 0 ? y0 : ode.advance_to(t);
    rhs(t, y, ydot, &sample);
    observer(sample);
  }
  ShipMotionResult out;
  out.steps = ode.steps();
  out.rhs_evaluations = ode.rhs_evaluations();
  out.jacobian_evaluations = ode.jacobian_evaluations();
  const auto diagnostics = ode.diagnostics();
  out.error_test_failures = diagnostics.error_test_failures;
  out.convergence_failures = diagnostics.convergence_failures;
  return out;
}

// The serial staggered coupling of a model with its own solver (FloodwaterModel::
// coupling_step, thesis Fig. 6.2): the ship over [t_m, t_m+1] with the model's load of t_m
// held, then the model over the same interval with the ship's motion at both ends, then a
// restart of the ODE solver, whose history must not reach across the load's jump.
ShipMotionResult ShipMotion::run_coupled(
    CvodeIntegrator& ode, const Eigen::VectorXd& y0, std::size_t samples, double dt,
    const std::function<void(const ShipMotionSample&)>& observer,
    const CouplingCheckpoint* checkpoint) {
  const double h = floodwater_.coupling_step();
  const double ratio = dt / h;
  const auto per_sample = static_cast<std::size_t>(std::lround(ratio));
  if (per_sample < 1 || std::abs(ratio - static_cast<double>(per_sample)) > 1e-6 * ratio) {
    throw std::invalid_argument("ShipMotion::run: the output interval " + std::to_string(dt) +
                                " s is not a whole number of coupling steps of " +
                                std::to_string(h) + " s");
  }
  ShipMotionResult out;
  auto add_counters = [&] {
    out.steps += ode.steps();
    out.rhs_evaluations += ode.rhs_evaluations();
    out.jacobian_evaluations += ode.jacobian_evaluations();
    const auto diagnostics = ode.diagnostics();
    out.error_test_failures += diagnostics.error_test_failures;
    out.convergence_failures += diagnostics.convergence_failures;
  };
  Eigen::VectorXd ydot(y0.size());
  ShipMotionSample sample;
  ShipKinematics previous;
  const CouplingState* resume = checkpoint != nullptr ? checkpoint->resume : nullptr;
  std::size_t first = 1;
  if (resume != nullptr) {
    // (the model's state is restored; the sample at this time was delivered before)
    previous = resume->previous;
    first = resume->step + 1;
  } else {
    previous.x = y0.head<kDofs>();
    previous.v = y0.segment<kDofs>(kDofs);
    floodwater_.start(0.0, previous);
    rhs(0.0, y0, ydot, &sample);
    observer(sample);
    previous.a = sample.a;
  }
  const std::size_t steps = samples * per_sample;
  for (std::size_t m = first; m <= steps; ++m) {
    const double t0 = static_cast<double>(m - 1) * h;
    const double t1 = static_cast<double>(m) * h;
    const Eigen::VectorXd y = ode.advance_to_boundary(t1);
    rhs(t1, y, ydot, &sample);
    ShipKinematics current{sample.x, sample.v, sample.a};
    floodwater_.advance(t0, previous, t1, current);
    add_counters();
    ode.restart();
    if (m % per_sample == 0) {
      rhs(t1, y, ydot, &sample);  // with the model's new load
      observer(sample);
    }
    previous = current;
    if (checkpoint != nullptr && checkpoint->write &&
        (m == steps ||
         (checkpoint->every > 0 && m % per_sample == 0 && m % checkpoint->every == 0))) {
      checkpoint->write(CouplingState{m, y, previous});
    }
  }
  add_counters();
  return out;
}

}  // namespace seaflood::coupling
