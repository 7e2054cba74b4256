// The NS time-step sequence (see solver.hpp).
#include "ns/solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seaflood::ns {

Eigen::VectorXd initial_volume_fraction(const RectilinearGrid& grid,
                                        const std::function<double(const Eigen::Vector3d&)>& water,
                                        int subsamples) {
  if (!water) throw std::invalid_argument("NS case: no initial water function");
  const int s = std::max(1, subsamples);
  std::array<int, 3> samples{};
  for (int axis = 0; axis < 3; ++axis) samples[axis] = grid.cells(axis) == 1 && axis == 1 ? 1 : s;
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(grid.cell_count());
  for (int c = 0; c < grid.cell_count(); ++c) {
    if (grid.is_solid(c)) continue;
    const auto [i, j, k] = grid.cell_ijk(c);
    double sum = 0.0;
    for (int sk = 0; sk < samples[2]; ++sk)
      for (int sj = 0; sj < samples[1]; ++sj)
        for (int si = 0; si < samples[0]; ++si) {
          const Eigen::Vector3d point(
              grid.nodes(0)[i] + (si + 0.5) / samples[0] * grid.widths(0)[i],
              grid.nodes(1)[j] + (sj + 0.5) / samples[1] * grid.widths(1)[j],
              grid.nodes(2)[k] + (sk + 0.5) / samples[2] * grid.widths(2)[k]);
          sum += std::clamp(water(point), 0.0, 1.0);
        }
    alpha[c] = sum / (samples[0] * samples[1] * samples[2]);
  }
  return alpha;
}

Solver::Solver(NsCase ns_case)
    : case_(std::move(ns_case)),
      faces_(case_.grid, case_.boundaries),
      fields_(case_.grid),
      cicsam_(case_.grid, faces_, case_.vof_scheme, case_.vof_time),
      momentum_(case_.grid, faces_, case_.boundaries),
      projection_(case_.grid, faces_,
                  make_pressure_solver(case_.pressure_solver, case_.pressure_tolerance),
                  case_.boundaries.stream) {
  if (!(case_.bubble_drift.slip_speed >= 0.0 && case_.bubble_drift.slip_speed < 10.0)) {
    throw std::invalid_argument("NS case: the bubbles' slip speed must be in [0, 10) m/s, got " +
                                std::to_string(case_.bubble_drift.slip_speed));
  }
  if (case_.bubble_drift.slip_speed > 0.0) drift_.emplace(case_.grid, faces_);
  if (!(case_.time_step.courant_limit > 0.0)) {
    throw std::invalid_argument("NS case: the Courant limit must be positive, got " +
                                std::to_string(case_.time_step.courant_limit));
  }
  for (int side = 4; side < 6; ++side) {
    if (case_.boundaries.kind[side] == BoundaryKind::kHydrostatic) {
      throw std::invalid_argument("NS case: a hydrostatic open side must be an x or y side");
    }
  }
  for (int side = 0; side < 6; ++side) {
    if (case_.boundaries.stream[side] &&
        (side >= 4 || case_.boundaries.kind[side] != BoundaryKind::kHydrostatic)) {
      throw std::invalid_argument("NS case: a stream side must be a hydrostatic x or y side");
    }
  }
  if (case_.boundaries.has_stream()) {
    bool fixed = false;  // a side that fixes the pressure (the stream's faces do not)
    for (int side = 0; side < 6; ++side) {
      fixed = fixed || (is_open(case_.boundaries.kind[side]) && !case_.boundaries.stream[side]);
    }
    if (!fixed) {
      throw std::invalid_argument(
          "NS case: a domain with stream sides needs another open side (an atmospheric top or "
          "a hydrostatic side) to fix its pressure");
    }
    if (!(case_.boundaries.stream_ramp >= 0.0)) {
      throw std::invalid_argument("NS case: the stream's ramp time must be >= 0 s");
    }
    for_each_open_face(case_.grid, faces_, [&](const OpenFace& of) {
      if (of.kind == FaceKind::kOpen &&
          case_.boundaries.stream[side_index(of.axis, of.lower >= 0)]) {
        StreamFace f;
        f.axis = of.axis;
        f.face = of.face;
        const RectilinearGrid& g = case_.grid;
        for (int a = 0; a < 3; ++a) {
          f.centre[a] = a == of.axis ? g.nodes(a)[of.ijk[a]] : g.centres(a)[of.ijk[a]];
        }
        const int k = of.axis == 2 ? std::min(of.ijk[2], g.cells(2) - 1) : of.ijk[2];
        f.z_low = g.nodes(2)[k];
        f.z_high = g.nodes(2)[k + 1];
        stream_faces_.push_back(f);
      }
    });
  }
  for (int side = 2; side < 4; ++side) {
    if (case_.grid.two_dimensional() && is_open(case_.boundaries.kind[side])) {
      throw std::invalid_argument("NS case: a 2-D case has no open y sides");
    }
  }
  const AirSettings& air = case_.air;
  if (air.model != AirModel::kIncompressible && !(air.atmospheric_pressure > 0.0)) {
    throw std::invalid_argument("NS case: the atmospheric pressure must be positive");
  }
  if (air.model == AirModel::kAdiabatic && !(air.gamma > 0.0)) {
    throw std::invalid_argument("NS case: gamma must be positive");
  }
  for (const Vent& vent : air.vents) {
    const std::string what = "NS case: vent '" + vent.name + "' ";
    if (!(vent.area > 0.0)) throw std::invalid_argument(what + "needs a positive area");
    if (!(vent.discharge_coefficient > 0.0 && vent.discharge_coefficient <= 1.0)) {
      throw std::invalid_argument(what + "needs a discharge coefficient in (0, 1]");
    }
    const int cell = case_.grid.cell_containing(vent.at);
    if (cell < 0) throw std::invalid_argument(what + "lies outside the grid");
    if (case_.grid.is_solid(cell)) throw std::invalid_argument(what + "lies in a solid cell");
    vent_patches_.push_back(vent_patch(case_.grid, faces_, vent.at, vent.area));
  }
  fields_.alpha =
      initial_volume_fraction(case_.grid, case_.initial_water, case_.initial_subsamples);
  open_values_ = open_boundary_values();
  mixture_.update(case_.grid, faces_, case_.fluids, fields_.alpha, &open_values_, level_gravity());
  for (int axis = 0; axis < 3; ++axis) predicted_[axis].setZero(case_.grid.face_count(axis));
  reset_passed_water();
  initialise_pressure();
  if (air.model != AirModel::kIncompressible) start_trapped_air_at_atmospheric_pressure();
}

const AirTerms* Solver::air_terms(double t) {
  const AirSettings& air = case_.air;
  if (air.model == AirModel::kIncompressible && air.vents.empty()) return nullptr;
  air_terms_.polytropic_index = air.polytropic_index();
  air_terms_.atmospheric_pressure = air.atmospheric_pressure;
  air_terms_.air_density = case_.fluids.air_density;
  air_terms_.alpha = &fields_.alpha;
  // Outside a vent, the atmosphere's own column: p = 0 at the datum z_max, rho_air g more
  // per metre down (hydrostatic_side.hpp), so that a vent at rest passes nothing.
  const Eigen::Vector3d gravity = frame_motion(t).gravity;
  air_terms_.vents.clear();
  for (size_t v = 0; v < air.vents.size(); ++v) {
    const VentPatch& patch = vent_patches_[v];
    for (size_t n = 0; n < patch.cells.size(); ++n) {
      AirTerms::VentCell cell;
      cell.cell = patch.cells[n];
      cell.area = patch.areas[n];
      cell.discharge_coefficient = air.vents[v].discharge_coefficient;
      cell.outside_pressure =
          atmosphere_pressure(case_.grid, case_.fluids, gravity, case_.grid.cell_centre(cell.cell));
      air_terms_.vents.push_back(cell);
    }
  }
  return &air_terms_;
}

std::vector<double> Solver::vent_flows() const {
  // The projection gives one flow per patch cell, in air_terms()'s order.
  const auto& flows = projection_.vent_flows();
  std::vector<double> sums(vent_patches_.size(), 0.0);
  std::size_t n = 0;
  for (const auto& patch : vent_patches_) n += patch.cells.size();
  if (flows.size() != n) return sums;  // no step yet
  n = 0;
  for (size_t v = 0; v < vent_patches_.size(); ++v) {
    for (size_t c = 0; c < vent_patches_[v].cells.size(); ++c) sums[v] += flows[n++];
  }
  return sums;
}

double Solver::vent_step_limit() const {
  double limit = std::numeric_limits<double>::infinity();
  if (vent_patches_.empty()) return limit;
  const Eigen::Vector3d gravity = frame_motion(time_).gravity;
  for (size_t v = 0; v < vent_patches_.size(); ++v) {
    const VentPatch& patch = vent_patches_[v];
    for (size_t n = 0; n < patch.cells.size(); ++n) {
      const int c = patch.cells[n];
      const auto [i, j, k] = case_.grid.cell_ijk(c);
      const double outside =
          atmosphere_pressure(case_.grid, case_.fluids, gravity, case_.grid.cell_centre(c));
      const double flow =
          case_.air.vents[v].discharge_coefficient * patch.areas[n] *
          std::sqrt(2.0 * std::abs(fields_.pressure[c] - outside) / case_.fluids.air_density);
      if (flow > 0.0) {
        limit =
            std::min(limit, case_.time_step.courant_limit * case_.grid.cell_volume(i, j, k) / flow);
      }
    }
  }
  return limit;
}

void Solver::clip_compressed_cells() {
  // With compressible air the face fluxes of a cell need not balance: a cell nearly full
  // of water whose last bit of air was compressed by a fraction r in the last projection
  // gains water beyond alpha = 1 when r + Co > 1 (the upwind bound of the flux form holds
  // only for a divergence-free field). Such a cell is full: clip, and count the water
  // volume the clip removed (or, below 0, added).
  const RectilinearGrid& g = case_.grid;
  for (int c = 0; c < g.cell_count(); ++c) {
    const double a = fields_.alpha[c];
    if (a >= 0.0 && a <= 1.0) continue;
    const auto [i, j, k] = g.cell_ijk(c);
    const double clipped = std::clamp(a, 0.0, 1.0);
    clipped_water_ += (a - clipped) * g.cell_volume(i, j, k);
    fields_.alpha[c] = clipped;
  }
}

void Solver::start_trapped_air_at_atmospheric_pressure() {
  const RectilinearGrid& g = case_.grid;
  const int n = g.cell_count();
  bool any_open = false;
  for (int side = 0; side < 6; ++side) any_open = any_open || is_open(case_.boundaries.kind[side]);
  if (!any_open) return;
  auto is_air = [&](int c) { return !g.is_solid(c) && fields_.alpha[c] < 0.5; };
  std::vector<int> region(static_cast<size_t>(n), -1), stack, members;
  const Eigen::Vector3d gravity = frame_motion(time_).gravity;
  for (int seed = 0; seed < n; ++seed) {
    if (!is_air(seed) || region[seed] >= 0) continue;
    // Flood fill through interior faces; an open face anywhere makes the region open.
    bool open = false;
    members.clear();
    stack.assign(1, seed);
    region[seed] = seed;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      members.push_back(c);
      const auto ijk = g.cell_ijk(c);
      for (int axis = 0; axis < 3; ++axis) {
        for (int upper = 0; upper < 2; ++upper) {
          std::array<int, 3> f = ijk;
          f[axis] += upper;
          const FaceKind kind = faces_.kind(axis, g.face_index(axis, f[0], f[1], f[2]));
          if (kind == FaceKind::kOpen) open = true;
          if (kind != FaceKind::kInterior) continue;
          const int next = c + (upper ? 1 : -1) * g.cell_stride(axis);
          if (is_air(next) && region[next] < 0) {
            region[next] = seed;
            stack.push_back(next);
          }
        }
      }
    }
    if (open) continue;
    // The pocket's highest cell (against gravity) starts at the atmosphere's pressure.
    int top = members.front();
    for (int c : members) {
      if (gravity.dot(g.cell_centre(c)) < gravity.dot(g.cell_centre(top))) top = c;
    }
    const double atmosphere = atmosphere_pressure(g, case_.fluids, gravity, g.cell_centre(top));
    const double shift = atmosphere - fields_.pressure[top];
    for (int c : members) fields_.pressure[c] += shift;
  }
}

OpenBoundaryValues Solver::open_boundary_values(double t) const {
  const Eigen::Vector3d gravity = frame_motion(t).gravity;
  if (case_.sea) {
    return OpenBoundaryValues(case_.grid, case_.boundaries, case_.fluids, gravity, case_.sea, t,
                              case_.sea_wave_pressure);
  }
  return OpenBoundaryValues(case_.grid, case_.boundaries, case_.fluids, gravity);
}

void Solver::impose_stream(std::array<Eigen::VectorXd, 3>& velocity, double t,
                           double factor) const {
  if (stream_faces_.empty()) return;
  const double u = factor * case_.boundaries.stream_factor(t);
  for (const StreamFace& f : stream_faces_) {
    double v = u * case_.boundaries.stream_velocity[f.axis];
    if (factor != 0.0 && case_.sea && case_.sea_wave_velocity) {
      // The incident wave's own velocity where the face row is under the sea's surface, in
      // proportion to the water of the row (a stream side faces still water to that level).
      const double surface = case_.sea(f.centre.x(), f.centre.y(), t);
      const double wet = std::clamp((surface - f.z_low) / (f.z_high - f.z_low), 0.0, 1.0);
      if (wet > 0.0) v += factor * wet * case_.sea_wave_velocity(f.centre, t)[f.axis];
    }
    velocity[f.axis][f.face] = v;
  }
}

std::optional<Eigen::Vector3d> Solver::level_gravity(double t) const {
  if (case_.face_weight != FaceWeight::kLevel) return std::nullopt;
  // At rest in the frame the surface is normal to the effective gravity g - dU/dt (the
  // rotation's terms vary in space and are left out).
  const FrameMotion motion = frame_motion(t);
  return Eigen::Vector3d(motion.gravity - motion.acceleration);
}

void Solver::initialise_pressure() {
  // The predictor on a fluid at rest over 1 s gives u* = a on every face (no advection,
  // no stress), and the projection of a over 1 s gives the pressure that balances it.
  std::array<Eigen::VectorXd, 3> rest;
  for (int axis = 0; axis < 3; ++axis) rest[axis].setZero(case_.grid.face_count(axis));
  momentum_.predict(rest, mixture_, mixture_, frame_motion(time_), case_.frame_origin, 1.0,
                    predicted_);
  impose_stream(predicted_, time_, 0.0);
  open_values_ = open_boundary_values();
  projection_.project(mixture_, 1.0, predicted_, fields_.pressure, &open_values_);
}

void Solver::set_passed_water(const std::array<Eigen::VectorXd, 3>& passed) {
  for (int axis = 0; axis < 3; ++axis) {
    if (passed[axis].size() != passed_water_[axis].size()) {
      throw std::invalid_argument("NS solver: the saved passed water does not match this grid");
    }
  }
  passed_water_ = passed;
}

void Solver::restore(const FlowFields& fields, double time, long step_count, double last_step) {
  if (fields.alpha.size() != fields_.alpha.size() ||
      fields.pressure.size() != fields_.pressure.size() ||
      fields.velocity[0].size() != fields_.velocity[0].size() ||
      fields.velocity[1].size() != fields_.velocity[1].size() ||
      fields.velocity[2].size() != fields_.velocity[2].size()) {
    throw std::invalid_argument("NS solver: the saved fields do not match this grid");
  }
  fields_ = fields;
  time_ = time;
  step_count_ = step_count;
  last_step_ = last_step;
  reset_passed_water();
  // As the last step left them: its open values and face weights were those of its forcing.
  open_values_ = open_boundary_values(forced_at());
  mixture_.update(case_.grid, faces_, case_.fluids, fields_.alpha, &open_values_,
                  level_gravity(forced_at()));
}

void Solver::reset_passed_water() {
  for (int axis = 0; axis < 3; ++axis) passed_water_[axis].setZero(case_.grid.face_count(axis));
}

namespace {

// The instant of the forcing of a step of dt from t (NsCase::forcing_time).
double forcing_instant(ForcingTime forcing, double t, double dt) {
  return forcing == ForcingTime::kStepEnd      ? t + dt
         : forcing == ForcingTime::kStepMiddle ? t + 0.5 * dt
                                               : t;
}

}  // namespace

double Solver::forced_at() const {
  if (step_count_ == 0) return time_;
  return forcing_instant(case_.forcing_time, time_ - last_step_, last_step_);
}

FrameMotion Solver::frame_motion(double time) const {
  if (case_.frame_motion) return case_.frame_motion(time);
  FrameMotion still;
  still.gravity = case_.gravity;
  return still;
}

void Solver::step(double max_step) {
  const std::vector<unsigned char> deep_air = deep_air_flags();
  take_step(std::min(max_step, step_limit(deep_air)), deep_air);
}

void Solver::take_step(double dt, const std::vector<unsigned char>& deep_air) {
  const RectilinearGrid& grid = case_.grid;
  // 1. The time step dt: from the cell Courant limit, Eq. (5.15) (step_limit), or less; the
  // forcing of the step taken at its start, middle or end (NsCase::forcing_time).
  const double forced = forcing_instant(case_.forcing_time, time_, dt);
  // 2. Volume fraction, Eq. (5.3), with the divergence-free velocity of the last step
  // (inflow through a hydrostatic side carries the outside water below its level).
  open_values_ = open_boundary_values(forced);
  cicsam_.advance(fields_.velocity, dt, fields_.alpha, &open_values_);
  for (int axis = 0; axis < 3; ++axis) passed_water_[axis] += cicsam_.passed_water()[axis];
  // The water's slip against the air in mixed cells, along the apparent gravity (the
  // uniform part of Eq. E.4) at the forcing's instant (ns/bubble_drift.hpp).
  if (drift_) {
    const FrameMotion motion = frame_motion(forced);
    drift_->advance(case_.bubble_drift, motion.gravity - motion.acceleration, dt, fields_.alpha,
                    passed_water_);
  }
  if (case_.air.model != AirModel::kIncompressible) clip_compressed_cells();
  // 3. Mixture density and viscosity (those of t^n kept for the momentum's mass balance).
  std::swap(old_mixture_, mixture_);
  mixture_.update(grid, faces_, case_.fluids, fields_.alpha, &open_values_, level_gravity(forced));
  // 4. Momentum predictor with the external acceleration of Eq. (E.4) at the forcing's
  // instant; the cells deep in air at t^n advected upwind (time_step.hpp): no more than a
  // wisp of water reaches them within this step, which keeps their neighbours under the
  // ordinary limit.
  momentum_.predict(fields_.velocity, old_mixture_, mixture_, frame_motion(forced),
                    case_.frame_origin, dt, predicted_, deep_air.empty() ? nullptr : &deep_air);
  impose_stream(predicted_, time_ + dt, 1.0);  // the stream's faces: u^{n+1} given
  // 5. Projection: p^{n+1} and a divergence-free u^{n+1} (with compressible air, the
  // divergence that the air's compression and the vents' outflow give).
  projection_.project(mixture_, dt, predicted_, fields_.pressure, &open_values_, air_terms(forced),
                      &fields_.velocity);
  std::swap(fields_.velocity, predicted_);

  time_ += dt;
  last_step_ = dt;
  ++step_count_;
  for (int axis = 0; axis < 3; ++axis) {
    if (!fields_.velocity[axis].allFinite()) {
      throw std::runtime_error(
          "NS solver diverged: non-finite velocity at t = " + std::to_string(time_) + " s (step " +
          std::to_string(step_count_) + ")");
    }
  }
  const double lowest = fields_.alpha.minCoeff(), highest = fields_.alpha.maxCoeff();
  if (lowest < -1e-6 || highest > 1.0 + 1e-6) {
    throw std::runtime_error("NS solver: alpha left [0, 1] (range " + std::to_string(lowest) +
                             " .. " + std::to_string(highest) +
                             ") at t = " + std::to_string(time_) + " s");
  }
}

std::vector<unsigned char> Solver::deep_air_flags() const {
  if (!(case_.time_step.air_courant_limit > 0.0)) return {};
  return deep_air_cells(case_.grid, faces_, fields_.alpha);
}

double Solver::step_limit(const std::vector<unsigned char>& deep_air) const {
  return std::min(choose_time_step(case_.grid, faces_, fields_.velocity, case_.fluids,
                                   case_.time_step, deep_air.empty() ? nullptr : &deep_air),
                  vent_step_limit());
}

void Solver::advance_to(double end_time) {
  // A step shorter than 1e-12 s is not worth taking (round-off of the time sum).
  while (time_ < end_time - 1e-12) {
    const std::vector<unsigned char> deep_air = deep_air_flags();
    const double left = end_time - time_, limit = step_limit(deep_air);
    // What is left within round-off of one step is one step: the time's sum is not exact,
    // and 0.05 s in steps of at most 0.01 s left 0.0100000000000002 after four, which as
    // "more than one step" became two of 0.005 s (six steps where five do).
    if (left <= limit * (1.0 + 1e-9)) {
      take_step(left, deep_air);
    } else {
      take_step(left < 2.0 * limit ? 0.5 * left : limit, deep_air);
    }
  }
}

}  // namespace seaflood::ns
