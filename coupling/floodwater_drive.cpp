#include "coupling/floodwater_drive.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "coupling/motion_analysis.hpp"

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
