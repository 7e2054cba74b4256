// Unit tests of seakeeping/wave_field: the incident wave seen from a frame advancing at
// forward speed (IncidentWave::frame_speed) is the earth's wave at the advanced position.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "seakeeping/hydrostatics.hpp"
#include "seakeeping/wave_field.hpp"

namespace sk = seaflood::seakeeping;
using std::numbers::pi;

namespace {
constexpr double kDeg = pi / 180.0;
constexpr double kG = 9.80665;
}  // namespace

// At U = 5 m/s a wave of 0.6 rad/s (K = 0.0367 /m) is met at w + K U = 0.7835 rad/s in head
// seas, w in beam seas and w - K U = 0.4165 rad/s in following seas (thesis Sec. 6.1.3), and
// the elevation at frame point (x, y) is the earth's at (x + U t, y): identities, to
// rounding.
TEST(IncidentWave, AnAdvancingFrameMeetsTheWaveAtItsEncounterFrequency) {
  const double w = 0.6, U = 5.0, K = w * w / kG;
  for (double heading_deg : {180.0, 135.0, 90.0, 30.0, 0.0}) {
    const double b = heading_deg * kDeg;
    auto earth = sk::IncidentWave::regular(0.7, w, b, 0.4, kG);
    auto frame = earth;
    frame.frame_speed = U;
    const double we = frame.encounter_omega(frame.components.front());
    EXPECT_NEAR(we, w - K * U * std::cos(b), 1e-14) << heading_deg;
    EXPECT_DOUBLE_EQ(earth.encounter_omega(earth.components.front()), w);
    for (double t : {0.0, 3.7, 125.0}) {
      for (double x : {-60.0, 0.0, 45.0}) {
        EXPECT_NEAR(frame.elevation(x, 8.0, t), earth.elevation(x + U * t, 8.0, t), 1e-12)
            << heading_deg << " " << t << " " << x;
      }
    }
    // A fixed frame point sees the elevation repeat after one encounter period.
    const double te = 2.0 * pi / we;
    EXPECT_NEAR(frame.elevation(20.0, -3.0, 11.0 + te), frame.elevation(20.0, -3.0, 11.0), 1e-12);
  }
  EXPECT_NEAR(sk::IncidentWave::regular(1.0, w, pi, 0.0, kG).components[0].wavenumber, K, 1e-15);
}

// The exact-surface Froude-Krylov load of a ship advancing at U, with the wave given in its
// frame, equals the load of the same wave in the earth frame on the ship moved to X = U t
// (ShipPose::surge): the two ways of placing the ship in the wave agree.
TEST(IncidentWave, WaveLoadsInTheAdvancingFrameEqualThoseAtTheAdvancedPose) {
  sk::Hull h;
  h.name = "box";
  h.draft = 4.0;
  h.depth = 10.0;
  for (int i = 0; i < 21; ++i) {
    sk::Station s;
    s.x = -50.0 + 5.0 * i;
    s.points = {{-8.0, 10.0}, {-8.0, 0.0}, {8.0, 0.0}, {8.0, 10.0}};
    h.stations.push_back(s);
  }
  h.mass.mass = h.water_density * 100.0 * 16.0 * 4.0;
  h.mass.cog = {0.0, 0.0, 5.0};
  sk::WaveLoads a(h), b(h);
  const double U = 6.0;
  auto earth = sk::IncidentWave::regular(1.0, 0.7, 150.0 * kDeg, 0.2, kG);
  auto frame = earth;
  frame.frame_speed = U;
  sk::ShipPose pose;
  pose.sway = 0.3;
  pose.heave = -0.1;
  pose.roll = 2.0 * kDeg;
  pose.pitch = 0.5 * kDeg;
  for (double t : {0.0, 2.5, 40.0}) {
    sk::ShipPose advanced = pose;
    advanced.surge = U * t;
    const auto fa = a.compute(pose, frame, t, Eigen::Vector3d::Zero());
    const auto fb = b.compute(advanced, earth, t, Eigen::Vector3d::Zero());
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(fa(j), fb(j), 1e-9 * fb.cwiseAbs().maxCoeff()) << t << " " << j;
    }
  }
}
