// Unit tests of the forced motion (forced_oscillation.hpp): the ramped harmonic and its exact
// derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/forced_oscillation.hpp"

namespace seaflood::coupling {
namespace {

// Velocity and acceleration are the derivatives of the displacement (central differences to
// 1e-6 of their scale), inside the ramp and past it; the motion starts from rest
// (x = v = a = 0 beyond the mean at t = 0) and is A sin(w t) past the ramp; the other DOFs stay
// at the mean.
TEST(ForcedOscillation, TheRampedMotionStartsFromRestAndItsRatesAreItsDerivatives) {
  ForcedOscillation f;
  f.dof = seakeeping::Roll;
  f.amplitude = 0.02;
  f.omega = 0.8;
  f.ramp = 3.0 * 2.0 * std::numbers::pi / 0.8;
  seakeeping::Vector5d mean;
  mean << 0.1, -0.7, -0.05, 0.004, 0.0;
  const auto k0 = forced_kinematics(f, mean, 0.0);
  EXPECT_EQ(k0.x, mean);
  EXPECT_EQ(k0.v.norm(), 0.0);
  EXPECT_NEAR(k0.a.norm(), 0.0, 1e-15);
  const double h = 1e-4;
  for (const double t : {1.0, 0.5 * f.ramp, f.ramp - 0.3, f.ramp + 2.0, 60.0}) {
    const auto k = forced_kinematics(f, mean, t);
    const auto lo = forced_kinematics(f, mean, t - h), hi = forced_kinematics(f, mean, t + h);
    const double scale = f.amplitude * f.omega;
    EXPECT_NEAR(k.v[f.dof], (hi.x[f.dof] - lo.x[f.dof]) / (2 * h), 1e-6 * scale) << t;
    EXPECT_NEAR(k.a[f.dof], (hi.v[f.dof] - lo.v[f.dof]) / (2 * h), 1e-6 * scale * f.omega) << t;
    for (int j = 0; j < seakeeping::kDofs; ++j) {
      if (j != f.dof) {
        EXPECT_EQ(k.x[j], mean[j]);
      }
    }
    if (t > f.ramp) {
      EXPECT_NEAR(k.x[f.dof] - mean[f.dof], f.amplitude * std::sin(f.omega * t), 1e-15);
    }
  }
}

}  // namespace
}  // namespace seaflood::coupling
