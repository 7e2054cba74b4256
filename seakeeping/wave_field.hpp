// Incident waves for the sea loads: linear (Airy) deep-water wave components, regular or
// a sum for irregular seas (thesis Eqs. 6.20, 6.21), with their elevation and pressure.
#pragma once

#include <vector>

namespace seaflood::seakeeping {

// Earth-fixed frame: X, Y horizontal, Z up, Z = 0 the calm free surface; at rest the
// ship-fixed frame (x forward, y port, z up, origin on the calm waterline amidships)
// coincides with it.
//
// One component (thesis Eq. 6.20, the convention of section_bem.hpp):
//   eta = amplitude * cos(K (X cos(heading) - Y sin(heading)) - omega t + phase)
// heading is the angle between the direction the wave travels and +X: 0 following
// seas, 180 deg head seas, 90 deg travels toward -Y (comes from port).
// Deep water: K = omega^2 / g. The linear dynamic (Froude-Krylov) pressure is
//   p_FK = rho g amplitude e^{K Z} cos(...)   (Z <= 0; extrapolated above, see hydrostatics.hpp)
struct WaveComponent {
  double amplitude = 0.0;   // m
  double omega = 0.0;       // rad/s
  double wavenumber = 0.0;  // rad/m
  double heading = 0.0;     // rad
  double phase = 0.0;       // rad
};

struct IncidentWave {
  std::vector<WaveComponent> components;  // empty: calm water
  // m/s: the frame the positions (X, Y) are given in advances along +X at this speed (a
  // ship at forward speed U0: its frame's origin is at earth X = U0 t; thesis Sec. 6.1.3).
  // The wave at frame (X, Y) is the earth's at (X + U0 t, Y), so each component is met at
  // its encounter frequency, encounter_omega(); its wavenumber is unchanged.
  double frame_speed = 0.0;

  // omega - K U0 cos(heading): the frequency at which a component passes a fixed point of
  // the advancing frame (head seas, 180 deg: omega + K U0). Its time phase in the frame is
  // -encounter_omega(c) t + c.phase.
  double encounter_omega(const WaveComponent& c) const;

  // A regular deep-water wave, K from the dispersion relation omega^2 = g K.
  static IncidentWave regular(double amplitude, double omega, double heading, double phase = 0.0,
                              double gravity = 9.80665);

  // Elevation eta(X, Y, t) of Eq. 6.21 (sum of the components).
  double elevation(double X, double Y, double t) const;
};

// Deep-water dispersion: K = omega^2 / g.
inline double deep_water_wavenumber(double omega, double gravity) {
  return omega * omega / gravity;
}

}  // namespace seaflood::seakeeping
