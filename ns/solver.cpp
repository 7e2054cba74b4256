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
                  make_pressure_solver(case_.pressure_solver, case_.pressure_tolerance)) {
  if (!(case_.time_step.courant_limit > 0.0)) {
    throw std::invalid_argument("NS case: the Courant limit must be positive, got " +
                                std::to_string(case_.time_step.courant_limit));
  }
  for (int side = 4; side < 6; ++side) {
    if (case_.boundaries.kind[side] == BoundaryKind::kHydrostatic) {
      throw std::invalid_argument("NS case: a hydrostatic open side must be an x or y side");
    }
  }
  for (int side = 2; side < 4; ++side) {
    if (case_.grid.two_dimensional() && is_open(case_.boundaries.kind[side])) {
      throw std::invalid_argument("NS case: a 2-D case has no open y sides");
    }
  }
  fields_.alpha =
      initial_volume_fraction(case_.grid, case_.initial_water, case_.initial_subsamples);
  open_values_ = open_boundary_values();
  mixture_.update(case_.grid, faces_, case_.fluids, fields_.alpha, &open_values_);
  for (int axis = 0; axis < 3; ++axis) predicted_[axis].setZero(case_.grid.face_count(axis));
  initialise_pressure();
}

OpenBoundaryValues Solver::open_boundary_values() const {
  return OpenBoundaryValues(case_.grid, case_.boundaries, case_.fluids,
                            frame_motion(time_).gravity.z());
}

void Solver::initialise_pressure() {
  // The predictor on a fluid at rest over 1 s gives u* = a on every face (no advection,
  // no stress), and the projection of a over 1 s gives the pressure that balances it.
  std::array<Eigen::VectorXd, 3> rest;
  for (int axis = 0; axis < 3; ++axis) rest[axis].setZero(case_.grid.face_count(axis));
  momentum_.predict(rest, mixture_, mixture_, frame_motion(time_), case_.frame_origin, 1.0,
                    predicted_);
  open_values_ = open_boundary_values();
  projection_.project(mixture_, 1.0, predicted_, fields_.pressure, &open_values_);
}

void Solver::restore(const FlowFields& fields, double time, long step_count) {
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
  open_values_ = open_boundary_values();
  mixture_.update(case_.grid, faces_, case_.fluids, fields_.alpha, &open_values_);
}

FrameMotion Solver::frame_motion(double time) const {
  if (case_.frame_motion) return case_.frame_motion(time);
  FrameMotion still;
  still.gravity = case_.gravity;
  return still;
}

void Solver::step(double max_step) {
  const RectilinearGrid& grid = case_.grid;
  // 1. Time step from the cell Courant limit, Eq. (5.15).
  const double dt = std::min(
      max_step, choose_time_step(grid, faces_, fields_.velocity, case_.fluids, case_.time_step));
  // 2. Volume fraction, Eq. (5.3), with the divergence-free velocity of the last step
  // (inflow through a hydrostatic side carries the outside water below its level).
  open_values_ = open_boundary_values();
  cicsam_.advance(fields_.velocity, dt, fields_.alpha, &open_values_);
  // 3. Mixture density and viscosity (those of t^n kept for the momentum's mass balance).
  std::swap(old_mixture_, mixture_);
  mixture_.update(grid, faces_, case_.fluids, fields_.alpha, &open_values_);
  // 4. Momentum predictor with the external acceleration of Eq. (E.4) at t^n.
  momentum_.predict(fields_.velocity, old_mixture_, mixture_, frame_motion(time_),
                    case_.frame_origin, dt, predicted_);
  // 5. Projection: p^{n+1} and a divergence-free u^{n+1}.
  projection_.project(mixture_, dt, predicted_, fields_.pressure, &open_values_);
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

void Solver::advance_to(double end_time) {
  // A step shorter than 1e-12 s is not worth taking (round-off of the time sum).
  while (time_ < end_time - 1e-12) step(end_time - time_);
}

}  // namespace seaflood::ns
