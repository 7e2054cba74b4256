// The CFD floodwater model coupled to the ship motion (cfd_floodwater.hpp): a heavy tank
// stays stable with the mass partition and gives the frozen water's natural frequency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>

#include "core/input_error.hpp"
#include "coupling/cfd_floodwater.hpp"
#include "coupling/floodwater_drive.hpp"
#include "coupling/forced_oscillation.hpp"
#include "coupling/ns_domain.hpp"
#include "coupling/ship_motion.hpp"
#include "ns/solver.hpp"
#include "seakeeping/hull.hpp"
#include "seakeeping/hydrostatics.hpp"
#include "tests/ns/sloshing_roll_reference.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;
using namespace seaflood::seakeeping;

namespace {

// The box barge (L x B x D = 4 x 0.8 x 0.8 m, 1600 kg) with a fraction of its mass taken
// out of the hull and put back as water in a tank over nearly the whole length and breadth
// (3.8 x 0.7 m, 0.05 to 0.75 m above the keel), so that it floats at the same draft: at
// the fraction 0.5 the water weighs as much as the body that carries it.
struct HeavyTank {
  Hull hull = read_hull(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/hull.toml");
  Compartments cs;
  double water_mass = 0.0;
  explicit HeavyTank(double water_fraction) {
    water_mass = water_fraction * hull.mass.mass;
    hull.mass.mass -= water_mass;
    Compartment c;
    c.name = "T";
    c.shape = make_box({-1.9, -0.35, 0.05}, {1.9, 0.35, 0.75});
    c.floodable_volume = volume(c.shape);
    cs.compartments.push_back(c);
    cs.file = "heavy-tank (test)";
  }
  double water_volume() const { return water_mass / hull.water_density; }
};

HydroDatabase heave_database(const Hull& hull) {
  DatabaseSpec spec;
  for (int i = 1; i <= 30; ++i) spec.omegas.push_back(0.5 * i);
  spec.drafts = {hull.draft};
  spec.heels_rad = {0.0};
  spec.headings_rad = {std::numbers::pi / 2};
  spec.bem.body_panels = 20;
  spec.bem.rho = hull.water_density;
  return build_hydro_database(hull, spec);
}

// Mean period of the heave record from its upward zero crossings (linear interpolation).
double mean_period(const std::vector<double>& t, const std::vector<double>& z) {
  std::vector<double> up;
  for (std::size_t k = 1; k < z.size(); ++k) {
    if (z[k - 1] < 0.0 && z[k] >= 0.0)
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * -z[k - 1] / (z[k] - z[k - 1]));
  }
  if (up.size() < 2) return std::nan("");
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

struct HeaveRun {
  double period = 0.0, omega_frozen = 0.0, max_amplitude = 0.0;
  double added_mass = 0.0, water_mass = 0.0;  // A33(inf), m_w (kg)
  double mean = 0.0;                          // m, the oscillation's centre
};

// probe (optional): called with each output sample and the model.
HeaveRun heave_decay(
    double water_fraction, double periods = 6.0,
    const std::function<void(const ShipMotionSample&, const CfdFloodwater&)>& probe = {}) {
  HeavyTank tank(water_fraction);
  const HydroDatabase db = heave_database(tank.hull);
  CfdFloodwaterOptions o;
  o.domain.cell = 0.1;
  o.coupling_step = 0.01;
  o.design_draft = tank.hull.draft;
  o.gravity = tank.hull.gravity;
  o.fluids.water_density = tank.hull.water_density;
  o.time_step.courant_limit = 0.5;
  o.time_step.max_step = 0.01;
  CfdFloodwater cfd(tank.cs, {tank.water_volume()}, o);
  ShipMotionOptions so;
  so.radiation_memory = false;
  so.free = {false, true, false, false, false};
  ShipMotion sm(tank.hull, db, IncidentWave{}, cfd, so);
  HeaveRun out;
  out.added_mass = sm.mass_matrix()(Heave, Heave) - tank.hull.mass.mass;
  out.water_mass = tank.water_mass;
  // Frozen water in heave: the hull's restoring rho g A_wp against the whole mass (hull +
  // water, the barge's original) plus A33(inf).
  const auto hs = compute_hydrostatics(tank.hull, Waterplane{tank.hull.draft, 0.0, 0.0});
  const double c33 = tank.hull.water_density * tank.hull.gravity * hs.waterplane_area;
  out.omega_frozen = std::sqrt(c33 / (sm.mass_matrix()(Heave, Heave) + tank.water_mass));
  ShipMotionInitial init;
  init.x[Heave] = 0.02;
  const double period = 2.0 * std::numbers::pi / out.omega_frozen;
  std::vector<double> t, z;
  double z_min = 0.0, z_max = 0.0;
  sm.run(init, periods * period, 0.01, [&](const ShipMotionSample& s) {
    if (probe) probe(s, cfd);
    t.push_back(s.t);
    z.push_back(s.x(Heave));
    z_min = std::min(z_min, s.x(Heave));
    z_max = std::max(z_max, s.x(Heave));
  });
  out.max_amplitude = 0.5 * (z_max - z_min);
  const double mean = 0.5 * (z_max + z_min);
  for (double& zk : z) zk -= mean;
  out.period = mean_period(t, z);
  out.mean = mean;
  return out;
}

}  // namespace

// In heave the water of a box tank moves with the barge as a solid: the pressure in the
// tank is rho (g + z'') d at every instant, so the coupled system is the frozen-water
// oscillator, omega = sqrt(rho g A_wp / (M + m_w + A33(inf))). With the quasi-static mass
// carried implicitly (the partition of cfd_floodwater.hpp) the CFD's inertial load is that
// of the acceleration it was given, exactly, and the period matches to the zero-crossing
// interpolation and the coupling step (0.01 s of a 2 s period: 0.5%); the amplitude
// stays at the initial 0.02 m (radiation memory off: no damping), within 2.5%, about a
// centre within 1 mm of the design draft (the pressure integral over the walls puts the
// weight 0.13% low on the surface cells: 0.3 mm of sinkage). Water as
// heavy as the body (fraction 0.5) and nine times the body (0.9). Without the water's
// inertia the period would be 20% (0.5) or 40% (0.9) shorter; with the water's weight
// misplaced by the initial fractions the barge would oscillate about a shifted mean (the
// sampled fractions put 23 kg too much water in the 0.9 tank: |z| reached 0.034 m).
TEST(CfdFloodwater, HeavyTankHeaveHasTheFrozenWaterFrequency) {
  for (const double fraction : {0.5, 0.9}) {
    const HeaveRun r = heave_decay(fraction);
    const double expected = 2.0 * std::numbers::pi / r.omega_frozen;
    std::printf(
        "heavy tank %.1f, mass partition: m_w %.0f kg, body %.0f kg + A33 %.0f kg; period %.4f "
        "s, frozen water %.4f s (%+.2f%%), amplitude %.5f m about %.5f m\n",
        fraction, r.water_mass, 1600.0 - r.water_mass, r.added_mass, r.period, expected,
        100.0 * (r.period / expected - 1.0), r.max_amplitude, r.mean);
    EXPECT_NEAR(r.period, expected, 5e-3 * expected) << "fraction " << fraction;
    EXPECT_NEAR(r.max_amplitude, 0.02, 5e-4) << "fraction " << fraction;
    EXPECT_LT(std::abs(r.mean), 1e-3) << "fraction " << fraction;
  }
}

// The hydrostatic/dynamic split of the floodwater's load in flooding.csv (thesis Sec. 9.3.2).
// In the heaving box tank the water moves as a solid, its pressure is rho (g + z'') d, so
// the load is the flat water's weight -m_w g (hydrostatic) plus -m_w z'' (dynamic). The
// hydrostatic part must be the weight of the grid's water, which the model starts at the
// given volume (measured: equal to 1e-5; 0.5% tolerance). The dynamic part is fitted as
// -k m_w z'' over two periods: k = 1 within 3% (measured 1.0024). The load is that of the
// last coupling step (0.01 s of a 2 s period, a phase lag of 2%), and the surface cells put
// the weight 0.13% low. A split that left the inertia in the hydrostatic part, or the
// weight in the dynamic one, misses by 100% or more.
TEST(CfdFloodwater, HeavingTankLoadSplitsIntoTheWeightAndTheWatersInertia) {
  const double fraction = 0.5;
  const HeavyTank tank(fraction);
  const double water_mass = tank.water_mass, g = tank.hull.gravity;
  double sum_da = 0.0, sum_aa = 0.0, worst_weight = 0.0;
  int heave_h = -1, heave_d = -1;
  const HeaveRun r =
      heave_decay(fraction, 2.0, [&](const ShipMotionSample& s, const CfdFloodwater& cfd) {
        if (heave_h < 0) {
          const auto cols = cfd.output_columns();
          for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
            if (cols[k] == "floodwater.heave_hydrostatic_N") heave_h = k;
            if (cols[k] == "floodwater.heave_dynamic_N") heave_d = k;
          }
          ASSERT_GE(heave_h, 0);
          ASSERT_GE(heave_d, 0);
        }
        worst_weight =
            std::max(worst_weight, std::abs(s.floodwater[heave_h] / (-water_mass * g) - 1));
        if (s.t < 0.05) return;  // (the first coupling steps: the acceleration still unknown)
        const double inertia = -water_mass * s.a(Heave);
        sum_da += s.floodwater[heave_d] * inertia;
        sum_aa += inertia * inertia;
      });
  const double k = sum_da / sum_aa;
  std::printf(
      "heaving tank: hydrostatic heave within %.3f%% of -m_w g; dynamic = %.4f (-m_w z'')\n",
      100.0 * worst_weight, k);
  EXPECT_LT(worst_weight, 5e-3);
  EXPECT_NEAR(k, 1.0, 0.03);
  EXPECT_GT(r.max_amplitude, 0.01);  // it did heave
}

namespace {

// The tank of Liu and Lin (2008; 0.57 m across, 0.15 m of water, thesis Sec. 7.2) as the one
// compartment of a CFD floodwater model, `width` m long along x, its bottom 0.1 m above the
// baseline and O (the design draft, 0.5 m) 0.25 m above its still surface, moved by `motion`
// from rest for `end` s on `cell` m cells. Returns the free surface's moment per apparent heel
// (floodwater_drive.hpp, fitted over the last two periods at w) of the CFD and of the linear
// potential solution (tests/ns/sloshing_roll_reference.hpp, the same motion from rest), each
// against the same water frozen as a rigid body: its weight turned with the roll and its
// whole inertia about O (the second moment of the rectangle, not of a point mass).
struct TankDrive {
  FloodwaterDrive cfd, linear;
};
TankDrive liu_lin_tank_drive(double omega, double end, double cell, double width,
                             const std::function<ShipKinematics(double)>& motion) {
  seaflood::test::RolledTank tank;
  const double bottom = 0.1, draft = 0.5;
  tank.axis_height = draft - (bottom + tank.depth);
  Compartments cs;
  cs.file = "liu-lin-tank (test)";
  Compartment c;
  c.name = "T";
  c.shape = make_box({-0.5 * width, -0.5 * tank.length, bottom},
                     {0.5 * width, 0.5 * tank.length, bottom + 0.30});
  c.floodable_volume = volume(c.shape);
  cs.compartments.push_back(c);
  CfdFloodwaterOptions o;
  o.domain.cell = cell;
  o.coupling_step = 0.005;
  o.design_draft = draft;
  o.gravity = tank.gravity;
  o.fluids.water_density = tank.density;
  o.time_step.courant_limit = 0.5;
  o.time_step.max_step = 2e-3;
  const double mass = tank.density * tank.length * width * tank.depth;
  CfdFloodwater cfd(cs, {mass / tank.density}, o);
  const auto cols = cfd.output_columns();
  auto column = [&](const std::string& name) {
    const auto at = std::find(cols.begin(), cols.end(), name);
    EXPECT_NE(at, cols.end()) << name;
    return static_cast<std::size_t>(at - cols.begin());
  };
  const std::size_t hydrostatic = column("floodwater.roll_hydrostatic_Nm"),
                    dynamic = column("floodwater.roll_dynamic_Nm"), zc = column("T.zc_m");
  auto tank_motion = [&](double t) {
    const ShipKinematics k = motion(t);
    return seaflood::test::TankMotion{k.a[Sway], k.x[Roll], k.a[Roll]};
  };
  seaflood::test::ModalSloshing linear(tank, tank_motion);
  FloodwaterDriveRecord got, exact;
  cfd.start(0.0, motion(0.0));
  Eigen::VectorXd none;
  double centroid = 0.0;
  for (int n = 0; (n + 1) * o.coupling_step < end + 1e-9; ++n) {
    const double t0 = n * o.coupling_step, t1 = (n + 1) * o.coupling_step;
    cfd.advance(t0, motion(t0), t1, motion(t1));
    linear.advance_to(t1);
    const auto m = motion(t1);
    const auto out = cfd.outputs(t1, m.x, none);
    centroid = out[zc];
    for (FloodwaterDriveRecord* r : {&got, &exact}) {
      r->t.push_back(t1);
      r->wave.push_back(1.0 * std::sin(omega * t1));  // (a unit reference signal)
      r->sway.push_back(m.x[Sway]);
      r->heave.push_back(0.0);
      r->roll.push_back(m.x[Roll]);
      r->moment.push_back(r == &exact ? width * linear.roll_moment()
                                      : out[hydrostatic] + out[dynamic]);
    }
  }
  // The rigid water: mass, first and second moments about O (y, z from O).
  const double zo = tank.axis_height, h = tank.depth;
  const double second = width * seaflood::test::rigid_water_roll_inertia(tank);
  got.frozen = {mass, 0.0, mass * (centroid - draft), second};
  got.centroid_height = centroid - draft;
  exact.frozen = {mass, 0.0, -mass * (0.5 * h + zo), second};
  exact.centroid_height = -(0.5 * h + zo);
  const double period = 2.0 * std::numbers::pi / omega;
  return {floodwater_drive(got, omega, end - 2.0 * period, end, tank.gravity),
          floodwater_drive(exact, omega, end - 2.0 * period, end, tank.gravity)};
}

void expect_drive_as_linear_theory(const TankDrive& d, const char* what, double ratio, double cell,
                                   double limit) {
  const double deg = 180.0 / std::numbers::pi;
  std::printf(
      "%s tank at %.3f w1, %.0f mm cells: free-surface moment %.4g N m/rad of apparent heel at "
      "%.1f deg, linear theory %.4g at %.1f deg (%+.1f%%)\n",
      what, ratio, 1e3 * cell, d.cfd.free_surface_per_heel, d.cfd.free_surface_phase * deg,
      d.linear.free_surface_per_heel, d.linear.free_surface_phase * deg,
      100.0 * (d.cfd.free_surface_per_heel / d.linear.free_surface_per_heel - 1.0));
  EXPECT_NEAR(d.cfd.free_surface_per_heel / d.linear.free_surface_per_heel, 1.0, limit) << ratio;
  EXPECT_LT(std::abs(std::remainder(d.cfd.free_surface_phase - d.linear.free_surface_phase,
                                    2.0 * std::numbers::pi)),
            5.0 / deg)
      << ratio;
}

}  // namespace

// The floodwater driven by the ship's sway: the tank of Liu and Lin as a compartment
// (liu_lin_tank_drive), swayed as y = -a sin(w t) from rest (fluid at rest in the tank at
// t = 0), upright, below its first sloshing mode w1 (w = 0.583 w1, a = 5 mm, the non-resonant
// case) and above it (1.4 w1, a = 2 mm). The free surface's roll moment about O set against
// the heel of the apparent gravity a_y / g must be the linear potential solution's, the same
// transient from rest included, both fitted over the same last two periods: magnitude within
// 5% and phase within 5 deg. Measured on 2 cm cells: -0.5% and -0.1 deg below, -0.9% and
// -0.3 deg above (on 1 cm cells -2.1% and +0.5 deg, -2.7% and -0.3 deg: 28 times the cost);
// the VOF's elevation in this tank is within 5% of the linear solution over 2 s on 5 mm cells
// (tests/ns/validation_sloshing.cpp). The linear solution is in phase with the apparent heel
// below the mode (4.6 N m/rad in the steady state, against rho g i = 6.06 in the quasi-static
// limit: the lateral sloshing force's moment about O, above the water, takes part of it) and
// above it (11.4). A frame acceleration of the wrong sign puts the phase 180 deg off; the
// frozen water's moment left in (its rigid inertia, m g (z_c - z_O) = -10.9 N m/rad of
// apparent heel) would turn the phase by 180 deg below the mode and cut the magnitude by 79%
// above it.
TEST(CfdFloodwater, SwayedTankAnswersTheApparentHeelAsLinearSloshingTheory) {
  const double w1 = 6.0578, cell = 0.02;
  for (const double ratio : {0.583, 1.4}) {
    const double w = ratio * w1, a = ratio < 1.0 ? 0.005 : 0.002;
    auto motion = [&](double t) {
      ShipKinematics m;
      m.x[Sway] = -a * std::sin(w * t);
      m.v[Sway] = -a * w * std::cos(w * t);
      m.a[Sway] = a * w * w * std::sin(w * t);
      return m;
    };
    const double period = 2.0 * std::numbers::pi / w;
    const TankDrive d =
        liu_lin_tank_drive(w, ratio < 1.0 ? 3.0 * period : 6.0 * period, cell, 0.04, motion);
    EXPECT_LT(std::abs(d.linear.free_surface_phase), 20.0 * std::numbers::pi / 180.0)
        << ratio;  // (the theory, in phase)
    expect_drive_as_linear_theory(d, "swayed", ratio, cell, 0.05);
  }
}

// The floodwater driven by the ship's roll: the same tank rolled about O (0.25 m above its
// still surface) as phi = phi_0 r(t) sin(w t), r ramping from 0 to 1 over the first period as
// 3 s^2 - 2 s^3 (no rate at t = 0: a tank already turning would hold water in rigid rotation,
// which the potential solution has not), below the mode (0.583 w1, phi_0 = 0.01 rad, 4
// periods) and above it (1.4 w1, 0.004 rad, 6 periods), on 1 cm cells one cell long: the
// magnitude within 10%, the phase within 5 deg. This checks the frame's angular acceleration,
// gravity turned with the roll and the load's moment arms about O, which the swayed tank
// leaves out. The roll's own modal forcing (psi_n in tests/ns/sloshing_roll_reference.hpp)
// and the water's rotational inertia, less than the frozen solid's, make the moment per
// apparent heel unlike the sway's: in the steady state 86.8 N m/rad per metre of width against
// the sway's 114.7 below the mode (32% apart), 416 against 285 above it (46%); the water
// frozen as a point mass instead of a body would put its own inertia m (L^2 + h^2) / 12 into
// M_fs, 0.61 and 0.31 times the linear M_fs there. Measured: -12.7% and 0.0 deg below, +5.5% and
// 0.0 deg above on 2 cm cells; -6.7% and +0.5 deg, +2.2% and 0.0 deg on 1 cm; -4.2% and
// +3.5 deg, +0.5% and +0.2 deg on 5 mm (74 s against 11 s): the CFD converges on the
// theory, at about first order below the mode, where the surface's moment is 0.39 times the
// rigid water's it is the difference from.
TEST(CfdFloodwater, RolledTankAnswersTheApparentHeelAsLinearSloshingTheory) {
  const double w1 = 6.0578, cell = 0.01;
  for (const double ratio : {0.583, 1.4}) {
    const double w = ratio * w1, amplitude = ratio < 1.0 ? 0.01 : 0.004;
    const double period = 2.0 * std::numbers::pi / w;
    ForcedOscillation forced;  // (forced_oscillation.hpp: the ramp 3 s^2 - 2 s^3)
    forced.dof = Roll;
    forced.amplitude = amplitude;
    forced.omega = w;
    forced.ramp = period;
    auto motion = [&](double t) { return forced_kinematics(forced, Vector5d::Zero(), t); };
    const TankDrive d =
        liu_lin_tank_drive(w, ratio < 1.0 ? 4.0 * period : 6.0 * period, cell, cell, motion);
    expect_drive_as_linear_theory(d, "rolled", ratio, cell, 0.10);
  }
}

namespace {

// A side tank of the box barge (x -0.5..0.5 m, y -0.3 m to the port shell at 0.4 m, keel to
// 0.7 m), empty, with a side damage 0.4 m long and 0.1 m high (one cell row, so that the
// air cannot bubble out through its upper part) at its bottom into a box of sea; the barge
// held at its design draft (0.5 m) for `duration` s, advancing at `speed` (m/s). Returns the
// tank's water (m^3) and the mean x velocity of the water on the sea box's faces 0.1 m or
// more off the shell (m/s).
struct SideTankFill {
  double volume = 0.0;
  double sea_u = 0.0;
};
SideTankFill held_side_tank_fill(bool vented, double duration, double speed = 0.0) {
  const Hull hull = read_hull(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/hull.toml");
  Compartments cs;
  cs.file = "side-tank (test)";
  Compartment t;
  t.name = "T";
  t.shape = make_box({-0.5, -0.3, 0.0}, {0.5, 0.4, 0.7});
  t.floodable_volume = volume(t.shape);
  cs.compartments.push_back(t);
  Opening damage;
  damage.name = "damage";
  damage.connects = {"T", "sea"};
  damage.compartment = {0, -1};
  damage.kind = OpeningKind::kVertical;
  damage.normal_axis = 1;
  damage.centre = {0.0, 0.4, 0.05};
  damage.width = 0.4;
  damage.height = 0.1;
  damage.area = 0.04;
  cs.openings.push_back(damage);
  if (vented) {
    Vent v;
    v.name = "air_pipe";
    v.compartment = "T";
    v.compartment_index = 0;
    v.at = {0.0, 0.0, 0.65};
    v.area = 0.01;  // (an air pipe of 0.11 m: under 100 Pa to pass the inflow's air)
    cs.vents.push_back(v);
  }
  CfdFloodwaterOptions o;
  o.domain.cell = 0.1;
  NsDomainOptions::SeaBox sea;
  sea.min = {-0.7, 0.0, -0.2};
  sea.max = {0.7, 0.8, 0.8};
  o.domain.sea = sea;
  o.domain.hull = &hull;
  o.coupling_step = 0.02;
  o.design_draft = hull.draft;
  o.gravity = hull.gravity;
  o.fluids.water_density = hull.water_density;
  o.time_step.courant_limit = 0.5;
  o.time_step.max_step = 0.01;
  o.speed = speed;
  CfdFloodwater cfd(cs, {0.0}, o);
  const ShipKinematics held;  // at the design draft, upright, at rest
  cfd.start(0.0, held);
  for (int n = 0; n * o.coupling_step < duration - 1e-9; ++n) {
    cfd.advance(n * o.coupling_step, held, (n + 1) * o.coupling_step, held);
  }
  Eigen::VectorXd none;
  SideTankFill out;
  out.volume = cfd.outputs(duration, held.x, none).at(0);  // T.volume_m3
  // (the grid's frame is the ship's, its y from the centreline: the shell at y = 0.4 m)
  const auto& g = cfd.solver().grid();
  const auto& f = cfd.solver().fields();
  double sum = 0.0, weight = 0.0;
  const auto dims = g.face_dims(0);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 1; i + 1 < dims[0]; ++i) {
        const int lower = g.cell_index(i - 1, j, k), upper = g.cell_index(i, j, k);
        if (g.is_solid(lower) || g.is_solid(upper) || g.cell_centre(lower).y() < 0.5) continue;
        const double a = 0.5 * (f.alpha[lower] + f.alpha[upper]);
        sum += a * f.velocity[0][g.face_index(0, i, j, k)];
        weight += a;
      }
  out.sea_u = weight > 0.0 ? sum / weight : 0.0;
  return out;
}

}  // namespace

// A compartment flooded through a side damage at its bottom fills to the sea's level only
// if its air can leave. With a [[vent]] (an air pipe to the atmosphere, ns::Vent) the tank
// fills to the outside level: the orifice law (Cd 0.6, 0.04 m^2, 0.45 m of head to the
// opening's centre) fills its 0.35 m^3 in about 9 s; after 12 s it must hold that within
// half a cell row (0.035 m^3). Without one its air, an isothermal gas shut in at
// atmospheric pressure, is compressed by the head only (p V = const: about 5% of its
// 0.49 m^3), so some 0.02-0.03 m^3 enters.
TEST(CfdFloodwater, AVentedSideTankFillsToTheSeaLevelAnUnventedOneHardly) {
  const double full_to_draft = 1.0 * 0.7 * 0.5;
  const double vented = held_side_tank_fill(true, 12.0).volume;
  const double sealed = held_side_tank_fill(false, 12.0).volume;
  std::printf("side tank after 12 s: vented %.4f m^3, sealed %.4f m^3 (to the draft %.4f m^3)\n",
              vented, sealed, full_to_draft);
  EXPECT_NEAR(vented, full_to_draft, 0.035);
  EXPECT_GT(sealed, 0.01);  // the air does compress
  EXPECT_LT(sealed, 0.04);
}

// The same vented tank on a barge advancing at 1 m/s (CfdFloodwaterOptions::speed): the sea
// box's fore and aft sides carry the stream (-1, 0, 0) m/s, ramped over 10 s, so the sea
// beside the tank must stream aft at 1 m/s: its water's mean x velocity within 1% (measured
// 0.01%; the shell's no-slip faces and the opening's draw are what could slow it). A
// uniform stream's static pressure is the hydrostatic one, so the tank must still fill to
// the sea's level, within the same half cell row (measured 0.3505 against 0.3500 m^3).
TEST(CfdFloodwater, AtForwardSpeedTheSeaBoxStreamsAndTheTankStillFills) {
  const double full_to_draft = 1.0 * 0.7 * 0.5;
  const auto r = held_side_tank_fill(true, 16.0, 1.0);
  std::printf("side tank at 1 m/s after 16 s: %.4f m^3 (to the draft %.4f), sea's u %.4f m/s\n",
              r.volume, full_to_draft, r.sea_u);
  EXPECT_NEAR(r.sea_u, -1.0, 0.01);
  EXPECT_NEAR(r.volume, full_to_draft, 0.035);
}

// A vent whose inner end lies inside its compartment but in a cell that the grid's
// staircase gives to no compartment (a tank with a chamfered top corner on 0.1 m cells):
// refused by name, before anything runs.
TEST(CfdFloodwater, AVentEndingInAWallCellOfTheGridIsRefusedByName) {
  Compartments cs;
  cs.file = "chamfered-tank (test)";
  Compartment t;
  t.name = "T";
  t.shape = make_prism(-0.5, 0.5, {{-0.3, 0.0}, {0.4, 0.0}, {0.4, 0.7}, {0.05, 0.7}, {-0.3, 0.35}});
  t.floodable_volume = volume(t.shape);
  cs.compartments.push_back(t);
  CfdFloodwaterOptions o;
  o.domain.cell = 0.1;
  // A point of T in a cell the grid does not give to T (sampled, so the test does not
  // depend on how the grid rounds the chamfer).
  const NsDomain domain = build_ns_domain(cs, o.domain);
  const auto& g = domain.grid;
  std::optional<Eigen::Vector3d> in_wall;
  for (int c = 0; c < g.cell_count() && !in_wall; ++c) {
    if (domain.cell_compartment[static_cast<std::size_t>(c)] == 0) continue;
    const auto [i, j, k] = g.cell_ijk(c);
    for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const Eigen::Vector3d p(g.nodes(0)[i] + f * g.widths(0)[i],
                              g.nodes(1)[j] + f * g.widths(1)[j],
                              g.nodes(2)[k] + (1.0 - f) * g.widths(2)[k]);
      if (outside_distance(t.shape, p) < -1e-6) {
        in_wall = p;
        break;
      }
    }
  }
  ASSERT_TRUE(in_wall.has_value()) << "the staircase gave every point of T to T";
  Vent v;
  v.name = "air_pipe";
  v.compartment = "T";
  v.compartment_index = 0;
  v.at = *in_wall;
  v.area = 0.01;
  cs.vents.push_back(v);
  try {
    CfdFloodwater cfd(cs, {0.0}, o);
    FAIL() << "a vent at (" << in_wall->transpose() << ") was accepted";
  } catch (const seaflood::core::InputError& e) {
    EXPECT_EQ(e.key(), "air_pipe") << e.what();
    EXPECT_NE(std::string(e.what()).find("not T's on the CFD grid"), std::string::npos) << e.what();
  }
}
