// Time-step selection (see time_step.hpp).
#include "ns/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace seaflood::ns {

namespace {

// visit(cell, rate) for every fluid cell, rate = max(outflow, inflow) / V (1/s). A partly
// open face's velocity, the open part's, is larger than its flux says: the rate is also at
// least that velocity over the whole face, |u| A / V, which the explicit momentum advection
// of that velocity needs (without counting it into the flux sums twice: the cells beside a
// damage's cut faces then halved the box barge's step).
template <class Visit>
void for_each_cell_rate(const RectilinearGrid& grid, const FaceTopology& faces,
                        const std::array<Eigen::VectorXd, 3>& velocity, Visit&& visit) {
  const int n = grid.cell_count();
  std::vector<double> outflow(static_cast<size_t>(n), 0.0), inflow(static_cast<size_t>(n), 0.0);
  std::vector<double> partly;  // per cell, the largest |u| A of its partly open faces
  if (grid.has_partly_open_faces()) partly.assign(static_cast<size_t>(n), 0.0);
  for_each_open_face(grid, faces, [&](const OpenFace& of) {
    const double q = velocity[of.axis][of.face] * of.area;
    if (of.lower >= 0) (q > 0.0 ? outflow : inflow)[of.lower] += std::abs(q);
    if (of.upper >= 0) (q > 0.0 ? inflow : outflow)[of.upper] += std::abs(q);
    if (of.open_fraction < 1.0) {
      const double whole = std::abs(q) / of.open_fraction;
      for (const int c : {of.lower, of.upper})
        if (c >= 0) partly[c] = std::max(partly[c], whole);
    }
  });
  for (int c = 0; c < n; ++c) {
    if (grid.is_solid(c)) continue;
    const auto [i, j, k] = grid.cell_ijk(c);
    double q = std::max(outflow[c], inflow[c]);
    if (!partly.empty()) q = std::max(q, partly[c]);
    visit(c, q / grid.cell_volume(i, j, k));
  }
}

}  // namespace

double max_courant_rate(const RectilinearGrid& grid, const FaceTopology& faces,
                        const std::array<Eigen::VectorXd, 3>& velocity) {
  double rate = 0.0;
  for_each_cell_rate(grid, faces, velocity, [&](int, double r) { rate = std::max(rate, r); });
  return rate;
}

CourantRates courant_rates(const RectilinearGrid& grid, const FaceTopology& faces,
                           const std::array<Eigen::VectorXd, 3>& velocity,
                           const std::vector<unsigned char>& deep_air) {
  if (deep_air.size() != static_cast<size_t>(grid.cell_count())) {
    throw std::invalid_argument("time step: the deep-air flags do not match the grid");
  }
  CourantRates rates;
  for_each_cell_rate(grid, faces, velocity, [&](int c, double r) {
    double& rate = deep_air[c] ? rates.deep_air : rates.other;
    rate = std::max(rate, r);
  });
  return rates;
}

std::vector<unsigned char> deep_air_cells(const RectilinearGrid& grid, const FaceTopology& faces,
                                          const Eigen::VectorXd& alpha, double no_water) {
  const int n = grid.cell_count();
  std::vector<unsigned char> deep(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c) deep[c] = !grid.is_solid(c) && alpha[c] < no_water ? 1 : 0;
  for_each_open_face(grid, faces, [&](const OpenFace& of) {
    if (of.kind != FaceKind::kInterior) {
      if (of.lower >= 0) deep[of.lower] = 0;
      if (of.upper >= 0) deep[of.upper] = 0;
      return;
    }
    if (alpha[of.upper] >= no_water) deep[of.lower] = 0;
    if (alpha[of.lower] >= no_water) deep[of.upper] = 0;
  });
  return deep;
}

double viscous_step_limit(const RectilinearGrid& grid, const FluidProperties& fluids) {
  const double nu = std::max(fluids.water_viscosity / fluids.water_density,
                             fluids.air_viscosity / fluids.air_density);
  int dimensions = 0;
  for (int axis = 0; axis < 3; ++axis) dimensions += grid.cells(axis) > 1 || axis != 1 ? 1 : 0;
  const double h = grid.min_width();
  return nu > 0.0 ? h * h / (2.0 * dimensions * nu) : std::numeric_limits<double>::infinity();
}

double choose_time_step(const RectilinearGrid& grid, const FaceTopology& faces,
                        const std::array<Eigen::VectorXd, 3>& velocity,
                        const FluidProperties& fluids, const TimeStepControl& control,
                        const std::vector<unsigned char>* deep_air) {
  if (!(control.courant_limit > 0.0)) {
    throw std::invalid_argument("time step: the Courant limit must be positive, got " +
                                std::to_string(control.courant_limit));
  }
  if (!(control.air_courant_limit >= 0.0 && control.air_courant_limit <= 1.0)) {
    throw std::invalid_argument("time step: the air's Courant limit must be in [0, 1], got " +
                                std::to_string(control.air_courant_limit));
  }
  if (!(control.min_step > 0.0) || !(control.max_step >= control.min_step)) {
    throw std::invalid_argument("time step: need 0 < min_step <= max_step");
  }
  const bool split = deep_air != nullptr && control.air_courant_limit > 0.0;
  const CourantRates rates = split ? courant_rates(grid, faces, velocity, *deep_air)
                                   : CourantRates{max_courant_rate(grid, faces, velocity), 0.0};
  const double rate = std::max(rates.other, rates.deep_air);
  const double viscous = viscous_step_limit(grid, fluids);
  if (control.fixed_step > 0.0) {
    if (rate * control.fixed_step > 1.0 || control.fixed_step > viscous) {
      throw std::runtime_error("time step: the fixed step " + std::to_string(control.fixed_step) +
                               " s gives a cell Courant number of " +
                               std::to_string(rate * control.fixed_step) +
                               " (> 1) or exceeds the viscous limit");
    }
    return control.fixed_step;
  }
  double dt = std::min(control.max_step, viscous);
  if (rates.other > 0.0) dt = std::min(dt, control.courant_limit / rates.other);
  if (rates.deep_air > 0.0) dt = std::min(dt, control.air_courant_limit / rates.deep_air);
  if (dt < control.min_step) {
    throw std::runtime_error("time step: the Courant limit needs dt = " + std::to_string(dt) +
                             " s, below the minimum " + std::to_string(control.min_step) +
                             " s (velocity blow-up: max cell Courant rate " + std::to_string(rate) +
                             " 1/s)");
  }
  return dt;
}

}  // namespace seaflood::ns
