#include "coupling/floodwater_drive.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "coupling/motion_analysis.hpp"
#include "coupling/ship_frame.hpp"

namespace seaflood::coupling {

namespace {

using Complex = std::complex<double>;

// The complex amplitude X of x ~ mean + Re(X e^{i w t}) over the window (motion_analysis.hpp:
// amplitude cos(w t + phase) = c1 cos(w t) + s1 sin(w t)).
Complex response(const std::vector<double>& t, const std::vector<double>& x, double omega,
                 double t_start, double t_end, const char* name) {
  if (x.size() != t.size()) {
    throw std::invalid_argument(std::string("floodwater_drive: ") + name + " has " +
                                std::to_string(x.size()) + " samples, t " +
                                std::to_string(t.size()));
  }
  const auto f = fit_harmonic_window(t, x, omega, t_start, t_end, true);
  return {f.cos_coefficient, -f.sin_coefficient};
}

}  // namespace

FrozenWater frozen_water(const std::vector<double>& t, const std::vector<double>& roll,
                         const std::vector<CompartmentWaterSeries>& compartments, double start,
                         double z_o) {
  double heel = 0.0;
  int samples = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!(t[k] > start)) continue;
    heel += roll.at(k);
    ++samples;
  }
  heel /= std::max(samples, 1);
  FrozenWater f;
  for (const auto& c : compartments) {
    double mass = 0.0, y = 0.0, z = 0.0;
    int wet = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (!(t[k] > start) || !(c.mass.at(k) > 0.0)) continue;
      mass += c.mass[k];
      y += c.y.at(k);
      z += c.z.at(k) - z_o;
      ++wet;
    }
    if (wet == 0) continue;
    mass /= samples;
    y /= wet;
    z /= wet;
    const double ry = y * std::cos(heel) - z * std::sin(heel);
    const double rz = y * std::sin(heel) + z * std::cos(heel);
    f.mass += mass;
    f.first_y += mass * ry;
    f.first_z += mass * rz;
    f.second += mass * (ry * ry + rz * rz);
    if (c.compartment != nullptr && mass > 0.0) {
      if (!(c.density > 0.0)) {
        throw std::invalid_argument("frozen_water: compartment " + c.compartment->name +
                                    " without a positive water density");
      }
      // The roll inertia about an axis along x is the same in ship and earth axes (a turn
      // about x), so the body is taken in ship axes below the mean heel's level.
      seakeeping::Vector5d pose = seakeeping::Vector5d::Zero();
      pose(seakeeping::Roll) = heel;
      const Eigen::Vector3d up = ShipFrame(pose, z_o).up();
      const double volume = mass / c.density;
      const WaterBody w = floodwater_below(*c.compartment, up,
                                           level_for_floodwater(*c.compartment, up, volume), true);
      f.second += c.density * w.volume_inertia(0, 0);
    }
  }
  return f;
}

FloodwaterDrive floodwater_drive(const FloodwaterDriveRecord& r, double omega, double t_start,
                                 double t_end, double gravity) {
  auto fit = [&](const std::vector<double>& x, const char* name) {
    return response(r.t, x, omega, t_start, t_end, name);
  };
  const Complex wave = fit(r.wave, "wave");
  if (std::abs(wave) == 0.0) throw std::invalid_argument("floodwater_drive: no wave in the window");
  const Complex roll = fit(r.roll, "roll") / wave;
  const Complex sway = fit(r.sway, "sway") / wave;
  const Complex heave = fit(r.heave, "heave") / wave;
  const double w2 = omega * omega;
  const Complex accel = -w2 * (sway - r.centroid_height * roll);  // a_y per metre
  const Complex apparent = roll + accel / gravity;
  if (!(std::abs(apparent) > 1e-9 * (std::abs(roll) + std::abs(accel) / gravity))) {
    throw std::invalid_argument("floodwater_drive: no apparent heel in the window");
  }
  const Complex moment = fit(r.moment, "moment") / wave;
  const FrozenWater& f = r.frozen;
  const Complex frozen =
      gravity * f.first_z * roll + w2 * (f.second * roll - f.first_z * sway + f.first_y * heave);
  const Complex free_surface = moment - frozen;
  FloodwaterDrive d;
  d.roll = std::abs(roll);
  d.sway_heel = std::abs(accel) / gravity;
  d.apparent_heel = std::abs(apparent);
  d.moment = std::abs(moment);
  d.free_surface_moment = std::abs(free_surface);
  d.free_surface_per_heel = std::abs(free_surface / apparent);
  d.free_surface_phase = std::arg(free_surface / apparent);
  return d;
}

}  // namespace seaflood::coupling
