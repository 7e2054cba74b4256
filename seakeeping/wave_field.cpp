#include "seakeeping/wave_field.hpp"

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

}  // namespace seaflood::seakeeping
