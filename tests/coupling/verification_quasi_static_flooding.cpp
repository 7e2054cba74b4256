// The quasi-static floodwater model (quasi_static_flooding.hpp) against closed-form
// solutions: Bernoulli filling of a box, levelling of two boxes, flow through a full
// (pressurised) double bottom, the box barge fixed and free, and its static loads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "coupling/equilibrium.hpp"
#include "coupling/frozen_floodwater.hpp"
#include "coupling/ode_integrator.hpp"
#include "coupling/quasi_static_flooding.hpp"
#include "coupling/ship_frame.hpp"
#include "coupling/ship_run.hpp"
#include "coupling/ship_scenario.hpp"

namespace fs = std::filesystem;
using namespace seaflood::coupling;
using seaflood::seakeeping::Vector5d;

namespace {

constexpr double kRho = 1000.0, kG = 9.80665;
constexpr double kDraft = 0.5;  // design draft: the ship frame's O is 0.5 m above the baseline

Compartment box(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Compartment c;
  c.name = name;
  c.shape = make_box(lo, hi);
  c.floodable_volume = volume(c.shape);
  return c;
}

Opening opening(const std::string& name, int a, int b, OpeningKind kind, Eigen::Vector3d centre,
                double width, double height, double cd = 0.6) {
  Opening o;
  o.name = name;
  o.compartment = {a, b};
  o.connects = {a < 0 ? "sea" : "a", b < 0 ? "sea" : "b"};
  o.kind = kind;
  o.normal_axis = kind == OpeningKind::kHorizontal ? 2 : 0;
  o.centre = centre;
  o.width = width;
  o.height = height;
  o.area = width * height;
  o.discharge_coefficient = cd;
  return o;
}

QuasiStaticOptions options() {
  QuasiStaticOptions o;
  o.rho = kRho;
  o.gravity = kG;
  o.design_draft = kDraft;
  o.linear_head = 0.0;  // the pure orifice law, as the closed forms assume
  return o;
}

// Integrates the model's states with the ship held at pose x (every DOF frozen): the
// model's own derivatives, CVODE BDF at rel_tol 1e-8, abs_tol 1e-12 m^3, with its modes
// set and switched at its events as ShipMotion does.
struct FixedShipRun {
  QuasiStaticFloodwater& model;
  Vector5d x = Vector5d::Zero();
  std::unique_ptr<CvodeIntegrator> ode;
  FixedShipRun(QuasiStaticFloodwater& m, const Vector5d& pose) : model(m), x(pose) {
    Eigen::VectorXd s0(static_cast<Eigen::Index>(m.state_size()));
    m.initial_state(s0);
    m.set_modes(0.0, x, s0);
    OdeOptions o;
    o.rel_tol = 1e-8;
    o.abs_tol = 1e-12;
    o.max_steps = 1000000;
    o.switch_count = m.switch_count();
    o.switches = [this](double t, Eigen::Ref<const Eigen::VectorXd> s,
                        Eigen::Ref<Eigen::VectorXd> g) { model.switches(t, x, s, g); };
    o.on_switch = [this](double, const Eigen::VectorXd&, const std::vector<int>& crossed) {
      model.switch_modes(crossed);
    };
    ode = std::make_unique<CvodeIntegrator>(
        [this](double t, Eigen::Ref<const Eigen::VectorXd> s, Eigen::Ref<Eigen::VectorXd> sd) {
          model.loads(t, x, Vector5d::Zero(), s, sd);
        },
        0.0, s0, o);
  }
  const Eigen::VectorXd& at(double t) { return ode->advance_to(t); }
};

// Earth height of the water surface in compartment c holding `volume` at pose 0.
double head_of(const Compartment& c, double volume) {
  return compartment_water(c, ShipFrame(Vector5d::Zero(), kDraft), volume).head;
}

}  // namespace

// (a) A box compartment (area A_c = 0.4 x 0.5 m, floor on the baseline, earth -0.5 m) fills
// through a horizontal bottom opening A_o = 25 x 25 mm from a calm sea at earth 0. The head
// difference at the opening is H_s - h (h the inside surface), so A_c h' = Cd A_o
// sqrt(2 g (H_s - h)) and sqrt(H_s - h(t)) = sqrt(H_s - h0) - Cd A_o sqrt(2g) / (2 A_c) t
// until t* where the surface reaches the sea (h0 = the floor). Checked at 20 times up to
// 0.98 t*: tolerance 1e-7 m on h, a hundred times the local error the ODE tolerance allows
// per unit of level (rel_tol 1e-10 x 0.5 m) to cover its accumulation over ~1000 steps; a
// wrong Cd, area, g or head (e.g. measured from the floor, not the opening) is off by
// centimetres. After t* the level rests at the sea's to 1e-6 m (the flow vanishes like the
// square root there, which slows the solver's last approach). The volume that passed the
// opening (its ODE state) equals the water in the compartment to 1e-9 relative: the model
// must put every flow into exactly one compartment state and the opening's state.
TEST(QuasiStaticFlooding, BoxFillsByBernoulliClosedForm) {
  Compartments cs;
  cs.compartments.push_back(box("C", {-0.2, -0.25, 0.0}, {0.2, 0.25, 1.0}));
  cs.openings.push_back(
      opening("damage_bottom", 0, -1, OpeningKind::kHorizontal, {0.0, 0.0, 0.0}, 0.025, 0.025));
  QuasiStaticFloodwater model(cs, {0.0}, options());
  const double ac = 0.4 * 0.5, ao = 0.025 * 0.025, cd = 0.6, hs = 0.0, h0 = -kDraft;
  const double k = cd * ao * std::sqrt(2.0 * kG) / (2.0 * ac);
  const double t_star = std::sqrt(hs - h0) / k;
  FixedShipRun run(model, Vector5d::Zero());
  double worst = 0.0;
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.98 * t_star * i / 20.0;
    const auto& s = run.at(t);
    const double h = head_of(cs.compartments[0], s(0));
    const double r = std::sqrt(hs - h0) - k * t;
    const double expect = hs - r * r;
    worst = std::max(worst, std::abs(h - expect));
    EXPECT_NEAR(h, expect, 1e-7) << "t = " << t << " s of t* = " << t_star << " s";
    EXPECT_NEAR(s(1), s(0), 1e-9 * s(0)) << "opening volume vs compartment volume";
  }
  std::printf("[ measured ] box fill: t* = %.3f s, worst level error %.2e m\n", t_star, worst);
  const auto& s = run.at(1.5 * t_star);
  EXPECT_NEAR(head_of(cs.compartments[0], s(0)), hs, 1e-6);
  EXPECT_NEAR(s(1), s(0), 1e-9 * s(0));
}

// (b) Two boxes of different areas (A_a = 0.2, A_b = 0.08 m^2, 1 m high) joined by a
// vertical opening 50 mm wide from the floor up to 20 mm, no sea: a starts at h_a, b at
// 0.2 m, so the opening stays submerged on both sides and Q = Cd A_o sqrt(2 g dh) exactly.
// Then sqrt(dh(t)) = sqrt(dh0) - Cd A_o sqrt(2g) (1/A_a + 1/A_b) t / 2, the levels meet at
// the level that holds the total volume, and the total volume is a sum of two states whose
// rates cancel: conserved to 1e-12 relative (round-off of the solver's linear algebra).
// Level tolerance 1e-7 m as in (a).
namespace {
void check_two_boxes_level_out(double ha) {
  Compartments cs;
  cs.compartments.push_back(box("A", {-0.2, -0.25, 0.0}, {0.2, 0.25, 1.0}));
  cs.compartments.push_back(box("B", {0.2, -0.1, 0.0}, {0.6, 0.1, 1.0}));
  cs.openings.push_back(opening("a_b", 0, 1, OpeningKind::kVertical, {0.2, 0.0, 0.01}, 0.05, 0.02));
  const double aa = 0.2, ab = 0.08, ao = 0.05 * 0.02, cd = 0.6;
  const double va = aa * ha, vb = ab * 0.2, total = va + vb;
  QuasiStaticFloodwater model(cs, {va, vb}, options());
  const double k = cd * ao * std::sqrt(2.0 * kG) * (1.0 / aa + 1.0 / ab) / 2.0;
  const double dh0 = ha - 0.2, t_star = std::sqrt(dh0) / k;
  FixedShipRun run(model, Vector5d::Zero());
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.98 * t_star * i / 10.0;
    const auto& s = run.at(t);
    const double dh = head_of(cs.compartments[0], s(0)) - head_of(cs.compartments[1], s(1));
    const double r = std::sqrt(dh0) - k * t;
    EXPECT_NEAR(dh, r * r, 1e-7) << "t = " << t;
    EXPECT_NEAR(s(0) + s(1), total, 1e-12 * total);
    EXPECT_NEAR(s(2), vb - s(1), 1e-9 * vb);  // into A is positive: A lost what B gained
  }
  const auto& s = run.at(2.0 * t_star);
  const double level = total / (aa + ab);  // both floors on the baseline
  EXPECT_NEAR(head_of(cs.compartments[0], s(0)), level - kDraft, 1e-6);
  EXPECT_NEAR(head_of(cs.compartments[1], s(1)), level - kDraft, 1e-6);
  EXPECT_NEAR(s(0) + s(1), total, 1e-12 * total);
}
}  // namespace

TEST(QuasiStaticFlooding, TwoCompartmentsLevelOut) { check_two_boxes_level_out(0.8); }

// (b') The same with a full at the start: it drains from the first instant, so it must
// start with a free surface at its top (set_modes), not as a pressurised node held at its
// top, whose level would not fall.
TEST(QuasiStaticFlooding, FullCompartmentThatDrainsHasAFreeSurface) {
  check_two_boxes_level_out(1.0);
}

// (c) A full double bottom DB (0.15 m deep) with a bottom opening A1 to the sea and a deck
// opening A2 up into an empty hold H above it. The full DB is a pressurised node: its head
// p balances the two orifices, Cd A1 sqrt(2g (H_s - p)) = Cd A2 sqrt(2g (p - h)), so the
// pair acts as one orifice of area A_e, 1/A_e^2 = 1/A1^2 + 1/A2^2, between the sea and the
// hold (h the hold's surface, its floor at the deck opening while dry). The hold then fills
// by the closed form of (a) with A_e, and ends at the sea level; the DB stays full. Level
// tolerance 1e-7 m as in (a) (the Newton balance of the heads is exact to round-off); a
// full DB held at its top head (no pressurisation) passes no water at all, and one that
// used A1 or A2 alone misses the level by centimetres.
TEST(QuasiStaticFlooding, WaterPassesThroughFullDoubleBottom) {
  Compartments cs;
  cs.compartments.push_back(box("DB", {-0.2, -0.25, 0.0}, {0.2, 0.25, 0.15}));
  cs.compartments.push_back(box("H", {-0.2, -0.25, 0.15}, {0.2, 0.25, 1.0}));
  cs.openings.push_back(
      opening("damage_bottom", 0, -1, OpeningKind::kHorizontal, {0.0, 0.0, 0.0}, 0.025, 0.025));
  cs.openings.push_back(
      opening("db_h", 1, 0, OpeningKind::kHorizontal, {0.0, 0.0, 0.15}, 0.03, 0.02));
  const double a1 = 0.025 * 0.025, a2 = 0.03 * 0.02, cd = 0.6, ah = 0.2;
  const double ae = 1.0 / std::sqrt(1.0 / (a1 * a1) + 1.0 / (a2 * a2));
  const double cap = cs.compartments[0].floodable_volume;
  QuasiStaticFloodwater model(cs, {cap, 0.0}, options());
  const double hs = 0.0, h0 = 0.15 - kDraft;
  const double k = cd * ae * std::sqrt(2.0 * kG) / (2.0 * ah);
  const double t_star = std::sqrt(hs - h0) / k;
  // At t = 0 the DB's head lies between the hold's floor and the sea, at the balance.
  {
    Eigen::VectorXd v(2);
    v << cap, 0.0;
    const auto h = model.hydraulics(0.0, Vector5d::Zero(), v);
    const double p = h.head[0];
    EXPECT_NEAR(a1 * a1 * (hs - p), a2 * a2 * (p - h0), 1e-9 * a1 * a1);
    EXPECT_NEAR(h.flow[0], h.flow[1], 1e-9 * h.flow[0]);
    EXPECT_NEAR(h.flow[0], cd * ae * std::sqrt(2.0 * kG * (hs - h0)), 1e-8 * h.flow[0]);
  }
  FixedShipRun run(model, Vector5d::Zero());
  double worst_full = 0.0, worst_balance = 0.0;
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.98 * t_star * i / 10.0;
    const auto& s = run.at(t);
    const double r = std::sqrt(hs - h0) - k * t;
    worst_full = std::max(worst_full, std::abs(s(0) - cap) / cap);
    worst_balance = std::max(worst_balance, std::abs(s(2) - s(1) - (s(0) - cap)) / s(1));
    EXPECT_NEAR(head_of(cs.compartments[1], s(1)), hs - r * r, 1e-7) << "t = " << t;
    // Full to the solver's tolerance (rel_tol 1e-8 of the state per step; 1e-7 allowed):
    // its rate is zero only through the pressurised balance.
    EXPECT_NEAR(s(0), cap, 1e-7 * cap) << "the double bottom stays full";
    // What came in from the sea is in the double bottom or went on to the hold: a linear
    // invariant of the ODE (every opening's flow leaves one side and enters the other, and
    // nothing is clamped), which CVODE keeps to round-off; 1e-12 allowed.
    EXPECT_NEAR(s(2), s(1) + (s(0) - cap), 1e-12 * s(1)) << "volume balance";
  }
  std::printf("[ measured ] full double bottom: volume off by %.1e of it, balance %.1e\n",
              worst_full, worst_balance);
  const auto& s = run.at(1.5 * t_star);
  EXPECT_NEAR(head_of(cs.compartments[1], s(1)), hs, 1e-6);
}

// (e) Static loads. A box 0.4 x 0.5 x 1.0 m off the centreline (y from 0.1 to 0.6) with
// 0.1 m^3 of water, the ship heeled 3 deg and heaved: the load must be the weight at the
// flat-surface centroid, which for a wall-sided box whose surface cuts only the side walls
// is (Biran 2003, Sec. 6.8; the wedge moment) y = y0 - b^2 tan(phi) / (12 d), z = z0 + d/2 +
// b^2 tan^2(phi) / (24 d) in ship axes (water depth d = V / (l b) on the centreline of the
// box). Compared to 1e-9 of m g and m g |r|: the geometry is exact for planes.
TEST(QuasiStaticFlooding, LoadIsWeightAtFlatSurfaceCentroid) {
  Compartments cs;
  cs.compartments.push_back(box("C", {-0.2, 0.1, 0.1}, {0.2, 0.6, 1.1}));
  const double l = 0.4, b = 0.5, vol = 0.1, d = vol / (l * b);
  auto o = options();
  QuasiStaticFloodwater model(cs, {vol}, o);
  Vector5d x = Vector5d::Zero();
  x(seaflood::seakeeping::Heave) = -0.03;
  const double phi = 3.0 * std::numbers::pi / 180.0;
  x(seaflood::seakeeping::Roll) = phi;
  Eigen::VectorXd s(2), sd(2);
  s << vol, 0.0;
  const auto f = model.loads(0.0, x, Vector5d::Zero(), s, sd).force;
  const Eigen::Vector3d c(0.0, 0.35 - b * b * std::tan(phi) / (12.0 * d),
                          0.1 + d / 2.0 + b * b * std::tan(phi) * std::tan(phi) / (24.0 * d));
  const double m = kRho * vol;
  const Vector5d expect = weight_load(m, kG, ShipFrame(x, kDraft).arm(c));
  EXPECT_NEAR(f(1), -m * kG, 1e-9 * m * kG);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(f(j), expect(j), 1e-9 * m * kG) << "dof " << j;
  EXPECT_LT(sd.norm(), 1e-300) << "no openings: no flow";
}

// (e) The free-surface effect. With the volume held (no openings) the roll moment of the
// water changes with heel as d M / d phi = m g z_O + rho g i_T at phi = 0: the solid part
// (the weight at height z_O above O turned with the ship) plus the surface's second moment
// i_T = l b^3 / 12 (the centroid's shift -i_T phi / V to the low side). Central difference
// at +-1e-4 rad: truncation ~1e-8 relative; tolerance 1e-6 relative. The frozen model puts
// the same term in explicitly; both must agree with the formula and each other.
TEST(QuasiStaticFlooding, RollMomentCarriesFreeSurfaceEffect) {
  Compartments cs;
  cs.compartments.push_back(box("C", {-0.2, 0.1, 0.1}, {0.2, 0.6, 1.1}));
  const double l = 0.4, b = 0.5, vol = 0.1, d = vol / (l * b);
  QuasiStaticFloodwater model(cs, {vol}, options());
  FrozenFloodwater frozen(cs, {vol}, Vector5d::Zero(), kDraft, kRho, kG);
  const double dphi = 1e-4;
  auto moment = [&](FloodwaterModel& fm, double phi) {
    Vector5d x = Vector5d::Zero();
    x(seaflood::seakeeping::Roll) = phi;
    Eigen::VectorXd s(2), sd(2);
    s << vol, 0.0;
    return fm.loads(0.0, x, Vector5d::Zero(), s, sd).force(seaflood::seakeeping::Roll);
  };
  const double m = kRho * vol, zo = 0.1 + d / 2.0 - kDraft, it = l * b * b * b / 12.0;
  const double expect = m * kG * zo + kRho * kG * it;
  const double qs = (moment(model, dphi) - moment(model, -dphi)) / (2.0 * dphi);
  const double fr = (moment(frozen, dphi) - moment(frozen, -dphi)) / (2.0 * dphi);
  std::printf("[ measured ] dM/dphi: formula %.9g, quasi-static %.9g, frozen %.9g N m/rad\n",
              expect, qs, fr);
  EXPECT_NEAR(qs, expect, 1e-6 * std::abs(expect));
  EXPECT_NEAR(fr, expect, 1e-6 * std::abs(expect));
  EXPECT_NEAR(frozen.free_surface_ixx(), it, 1e-12);
  // The free-surface part is not small here (28% of the solid part), so a model that moved
  // the water as a solid would miss the tolerance by five orders of magnitude.
  EXPECT_GT(kRho * kG * it, 0.2 * std::abs(m * kG * zo));
}

namespace {

// The box-barge case (scenarios/box-barge-flooding-quasistatic.toml) with a lighter
// database (20 frequencies, 12 panels: the coefficients matter only for the free case's
// transient, not for where it ends) and `free` DOFs; returns the setup and the last sample.
// ShipSetup::flood points into its own `compartments`, so a setup must not be moved or
// copied: it is built in place on the heap.
struct BargeRun {
  std::unique_ptr<ShipSetup> setup_ptr;
  const ShipSetup& setup() const { return *setup_ptr; }
  ShipMotionSample last;
  std::vector<std::string> columns;
  double value(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return last.floodwater[i];
    }
    ADD_FAILURE() << "no column " << name;
    return std::nan("");
  }
};

BargeRun run_barge(bool free, double end) {
  auto sc = read_ship_scenario(fs::path(SEAFLOOD_SOURCE_DIR) /
                               "scenarios/box-barge-flooding-quasistatic.toml");
  sc.omegas.clear();
  for (int i = 1; i <= 20; ++i) sc.omegas.push_back(0.75 * i);
  sc.panels = 12;
  sc.end_time = end;
  sc.output_every = 10.0;
  sc.radiation_memory = free;  // fixed: no motion, no memory needed
  for (int j = 0; j < 5; ++j) sc.free[static_cast<std::size_t>(j)] = false;
  if (free) {
    sc.free[seaflood::seakeeping::Heave] = true;
    sc.free[seaflood::seakeeping::Roll] = true;
    sc.free[seaflood::seakeeping::Pitch] = true;
  }
  BargeRun r;
  // new T(prvalue) constructs in place (guaranteed elision); make_unique would move it.
  r.setup_ptr.reset(new ShipSetup(prepare_ship(sc)));
  ShipSimulation sim(r.setup(), seaflood::seakeeping::IncidentWave{});
  r.columns = sim.floodwater().output_columns();
  sim.run([&](const ShipMotionSample& s) { r.last = s; });
  return r;
}

}  // namespace

// (d) The barge held at its 0.5 m draft, dry at t = 0, bottom damage into DB2 (Table 8.2,
// case 01 openings). Every compartment reachable from the sea through open openings ends at
// the outside level: the ones whose deckhead is below 0.5 m full, R22 and R12 (floors at
// 0.47 m) with their surfaces at 0.5 m. Levels to 1e-4 m after 900 s: the last approach is
// the square-root law of (a) (finite time, ~650 s here), and 1e-4 m is a hundred times the
// level the solver's rel_tol 1e-6 leaves in the volumes' last steps; a path that did not
// conduct (e.g. R11 -> R12 through the full, pressurised R11) leaves R12 at 0.47 m. DB1
// floods too through the 20 mm pipe from DB2: the model vents every compartment, while in
// the experiment DB1 was airtight and only half filled (Sec. 8.1, 8.3): a known limit (no
// air). A full compartment stops at the volume the solver's root finding puts at its switch
// to full (the state's interpolant there, within 10 x rel_tol of its volume; measured up to
// 1.5e-7); the water aboard equals what came through the damage to round-off (no clamp).
TEST(QuasiStaticFlooding, BoxBargeFixedEndsAtOutsideLevel) {
  const auto r = run_barge(false, 900.0);
  for (const char* full : {"DB1", "DB2", "R11", "R21", "R21P", "R21S"}) {
    const int k = r.setup().compartments->index_of(full);
    const double cap =
        r.setup().compartments->compartments[static_cast<std::size_t>(k)].floodable_volume;
    EXPECT_NEAR(r.value(std::string(full) + ".volume_m3"), cap, 1e-5 * cap) << full;
  }
  for (const char* top : {"R12", "R22"}) {
    const double level = r.value(std::string(top) + ".level_m");
    std::printf("[ measured ] fixed barge, t = %.0f s: %s level %.7f m\n", r.last.t, top, level);
    EXPECT_NEAR(level, 0.5, 1e-4) << top;
  }
  // The water came in through the damage only: its opening's volume is the total.
  double total = 0.0;
  for (const auto& c : r.setup().compartments->compartments)
    total += r.value(c.name + ".volume_m3");
  // A linear invariant of the ODE (nothing is clamped), kept but for the round-off that the
  // Newton iterations' difference-quotient Jacobian brings in: measured 7e-12, 1e-10 allowed.
  std::printf("[ measured ] fixed barge: water aboard %.12f m^3, through the damage %.12f m^3\n",
              total, r.value("damage_case01_db2_bottom.volume_m3"));
  EXPECT_NEAR(r.value("damage_case01_db2_bottom.volume_m3"), total, 1e-10 * total);
}

// (d) The same floating in heave, roll and pitch: it sinks as the water comes in and comes
// to rest at the flooded equilibrium of find_equilibrium (every reachable compartment at
// the outside level, the lost-buoyancy condition). The run must end within 0.1 mm of that
// draft and 0.05 deg of its heel and trim: the radiation damping of the 4 m barge brings
// its heave and pitch to rest within seconds, and the residual is the flooding's last
// slow approach (levels within 1e-4 m, as in the fixed case, over rooms of a tenth of the
// waterplane) and the roll transient left by the asymmetric R11/R21 inflow. Measured at
// 900 s: heave -0.0882352 m against the flooded equilibrium's -0.0882352 m (draft
// 0.58824 m), roll and pitch 0.0000 deg; 0.9 s wall (109 s before the modes of the
// compartments were switched at events: the solver crawled across their switches).
TEST(QuasiStaticFlooding, BoxBargeFreeEndsAtFloodedEquilibrium) {
  const auto r = run_barge(true, 900.0);
  FloodedCondition fc = r.setup().flood;
  fc.sea_level = true;
  const auto eq = find_equilibrium(r.setup().hull, fc);
  const double deg = std::numbers::pi / 180.0;
  using seaflood::seakeeping::Heave;
  using seaflood::seakeeping::Pitch;
  using seaflood::seakeeping::Roll;
  std::printf(
      "[ measured ] free barge, t = %.0f s: heave %.7f m (equilibrium %.7f, draft %.5f m), "
      "roll %.4f deg (%.4f), pitch %.4f deg (%.4f)\n",
      r.last.t, r.last.x(Heave), eq.x(Heave), eq.draft, r.last.x(Roll) / deg, eq.x(Roll) / deg,
      r.last.x(Pitch) / deg, eq.x(Pitch) / deg);
  EXPECT_LT(eq.x(Heave), -0.02) << "the flooded barge sinks";
  EXPECT_NEAR(r.last.x(Heave), eq.x(Heave), 1e-4);
  EXPECT_NEAR(r.last.x(Roll), eq.x(Roll), 0.05 * deg);
  EXPECT_NEAR(r.last.x(Pitch), eq.x(Pitch), 0.05 * deg);
}

// At forward speed the sea at an opening is the wave seen from the ship's advancing frame
// (case_wave sets IncidentWave::frame_speed to the case's speed): the Froude-Krylov head at a
// frame point equals the earth's at the point advanced by U t, below and at the surface, so
// the quasi-static openings and the CFD sea sides (the same function) meet each wave at its
// encounter frequency. Identities, to rounding.
TEST(QuasiStaticFlooding, TheSeaAtAnOpeningAtSpeedIsMetAtTheEncounterFrequency) {
  const auto sc =
      read_ship_scenario(fs::path(SEAFLOOD_SOURCE_DIR) / "scenarios/prr1-like-intact-rao.toml",
                         {"motion.speed_m_s=4", "waves.heading_deg=180"});
  const auto frame = case_wave(sc, kG, 0.6);
  EXPECT_DOUBLE_EQ(frame.frame_speed, 4.0);
  auto earth = frame;
  earth.frame_speed = 0.0;
  for (double t : {0.0, 7.3, 90.0}) {
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(30.0, -12.0, -4.0), Eigen::Vector3d(-50.0, 12.0, 0.0)}) {
      EXPECT_NEAR(wave_pressure_head(frame, 0.0, t, p),
                  wave_pressure_head(earth, 0.0, t, p + Eigen::Vector3d(4.0 * t, 0.0, 0.0)), 1e-12)
          << t;
    }
  }
}
