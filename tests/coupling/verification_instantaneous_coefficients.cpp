// The database approach (ShipMotionOptions::instantaneous_coefficients): A(inf), memory and
// diffraction are those of the ship's current draft, bilinear between database conditions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "coupling/ship_motion.hpp"
#include "seakeeping/hull.hpp"
#include "seakeeping/hydrostatics.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;
using namespace seaflood::seakeeping;

namespace {

HydroDatabase box_database(const Hull& hull, std::vector<double> drafts) {
  DatabaseSpec spec;
  for (int i = 1; i <= 20; ++i) spec.omegas.push_back(0.5 * i);  // to 10 rad/s: B33 > 0
  spec.drafts = std::move(drafts);
  spec.heels_rad = {0.0};
  spec.headings_rad = {std::numbers::pi / 2};
  spec.bem.body_panels = 20;
  spec.bem.rho = hull.water_density;
  return build_hydro_database(hull, spec);
}

// Heave decay from z0 with the memory on, heave free only.
std::vector<double> heave_decay(const Hull& hull, const HydroDatabase& db, ShipMotionOptions o,
                                double z0, double t_end) {
  NoFloodwater none;
  o.free = {false, true, false, false, false};
  o.ode.rel_tol = 1e-9;
  o.ode.abs_tol = 1e-12;
  ShipMotion sm(hull, db, IncidentWave{}, none, o);
  ShipMotionInitial init;
  init.x[Heave] = z0;
  return sm.run(init, t_end, 0.05).x[Heave];
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

}  // namespace

// The box floats at its design draft T, the middle of the database's drafts T - 0.3, T,
// T + 0.3 m. Following the instantaneous draft, the heave decay must be the one with the
// coefficients held at T, up to the weights' change over the +-z0 = 1 cm oscillation
// (|dw| <= z0 / 0.3 m = 3%, second order in the motion): asserted within 1e-3 z0. Taking
// the coefficients of another draft (a wrong node index or weight) moves the period by
// A33(inf)'s change, 10-20% over 0.3 m for this barge, and the decay by tens of percent
// of z0 within the 30 s: the run held at T - 0.3 m must differ by more than 20 times that.
TEST(InstantaneousCoefficients, TakeTheCoefficientsOfTheCurrentDraft) {
  const Hull hull = read_hull(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/hull.toml");
  const double T = hull.draft, z0 = 0.01, t_end = 30.0;
  const HydroDatabase db3 = box_database(hull, {T - 0.3, T, T + 0.3});
  ShipMotionOptions follow;
  follow.instantaneous_coefficients = true;
  const auto z_follow = heave_decay(hull, db3, follow, z0, t_end);
  ShipMotionOptions held;
  held.condition_draft = T;
  const auto z_held = heave_decay(hull, db3, held, z0, t_end);
  held.condition_draft = T - 0.3;
  const auto z_other = heave_decay(hull, db3, held, z0, t_end);
  const double d_held = max_difference(z_follow, z_held) / z0;
  const double d_other = max_difference(z_follow, z_other) / z0;
  std::printf("instantaneous against held at T: %.3e z0; against held at T - 0.3 m: %.3e z0\n",
              d_held, d_other);
  EXPECT_LT(d_held, 1e-3);
  EXPECT_GT(d_other, 20.0 * d_held);
  EXPECT_GT(d_other, 0.02);
}

// Half-way between two conditions the weights are 1/2 each: A(inf) is then exactly the
// held (interpolated) condition's, and the memory force the mean of the two conditions'
// models where the held run fits the mean kernel; the two differ by the fits' errors
// (memory_fit_error 2%, a few per cent of a memory force that is itself a fraction of the
// load): asserted within 1e-2 z0 over 30 s.
TEST(InstantaneousCoefficients, BlendBetweenConditionsIsTheInterpolatedCondition) {
  const Hull hull = read_hull(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/hull.toml");
  const double T = hull.draft, z0 = 0.01, t_end = 30.0;
  const HydroDatabase db2 = box_database(hull, {T - 0.25, T + 0.25});
  ShipMotionOptions follow;
  follow.instantaneous_coefficients = true;
  const auto z_follow = heave_decay(hull, db2, follow, z0, t_end);
  ShipMotionOptions held;
  held.condition_draft = T;
  const auto z_held = heave_decay(hull, db2, held, z0, t_end);
  const double d = max_difference(z_follow, z_held) / z0;
  std::printf("half-way: instantaneous against held at the interpolated draft: %.3e z0\n", d);
  EXPECT_LT(d, 1e-2);
}
