#include "seakeeping/wave_field.hpp"

#include <algorithm>
#include <cmath>

namespace seaflood::seakeeping {

IncidentWave IncidentWave::regular(double amplitude, double omega, double heading, double phase,
                                   double gravity) {
  IncidentWave w;
  w.components.push_back({amplitude, omega, deep_water_wavenumber(omega, gravity), heading, phase});
  return w;
}

double IncidentWave::encounter_omega(const WaveComponent& c) const {
  return c.omega - c.wavenumber * frame_speed * std::cos(c.heading);
}

double IncidentWave::elevation(double X, double Y, double t) const {
  double eta = 0.0;
  for (const auto& c : components) {
    eta +=
        c.amplitude * std::cos(c.wavenumber * (X * std::cos(c.heading) - Y * std::sin(c.heading)) -
                               encounter_omega(c) * t + c.phase);
  }
  return eta;
}

std::array<double, 3> IncidentWave::velocity(double X, double Y, double Z, double t) const {
  std::array<double, 3> u{0.0, 0.0, 0.0};
  const double z = std::min(Z, 0.0);
  for (const auto& c : components) {
    const double cb = std::cos(c.heading), sb = std::sin(c.heading);
    const double th = c.wavenumber * (X * cb - Y * sb) - encounter_omega(c) * t + c.phase;
    const double s = c.amplitude * c.omega * std::exp(c.wavenumber * z);
    u[0] += s * std::cos(th) * cb;
    u[1] -= s * std::cos(th) * sb;
    u[2] += s * std::sin(th);
  }
  return u;
}

}  // namespace seaflood::seakeeping
