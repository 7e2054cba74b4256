// The conventional floodwater model (thesis Sec. 6.3, the "quasi-static" method it compares
// with): Bernoulli flow through each opening, a flat horizontal surface in each compartment.
#pragma once

#include <string>
#include <vector>

#include "coupling/compartments.hpp"
#include "coupling/floodwater_model.hpp"
#include "coupling/opening_flow.hpp"
#include "coupling/ship_frame.hpp"
#include "seakeeping/wave_field.hpp"

namespace seaflood::coupling {

// The water of each compartment has a flat horizontal (earth) free surface at the level
// that holds its volume (compartment_geometry.hpp); its weight acts at the centroid of that
// body, so the free-surface effect on stability comes out of the geometry, not a GM
// correction. The water's inertia is carried as a point mass at each centroid
// (point_mass_matrix): the water follows the ship's translation, and its rotation only as
// its centroid moves, not as a solid (a flat-surface liquid does not spin with the hull).
// The momentum the entering water brings is left out (the usual choice of the hydraulic
// models; it is of order rho Q^2 / A against the pressure forces).
//
// ODE states: the water volume of each compartment (m^3), then the volume that has passed
// each opening (m^3, positive into the compartment the opening names first). Their rates:
// dV_c/dt = sum of the flows into c (opening_flow.hpp). The sea's head at an opening is the
// pressure head of the incident wave at the opening's earth centre, sum of zeta_i e^{K_i Z}
// cos(...) (Z <= 0; the linear Froude-Krylov pressure that the hull's load uses, ramped like
// the wave loads), taken uniform over the opening; diffraction and radiation pressures and
// the water's dynamic pressure in the compartment are left out.
//
// A compartment that is full is a pressurised node: its head rises above its top until the
// flows through its openings balance, so water passes through a full double bottom into the
// hold above it (water is incompressible: a full compartment takes in nothing more). The
// heads of all full compartments are solved together, by an active-set Newton iteration
// to round-off (solve_pressurised in the .cpp), with Gauss-Seidel bisection as its fallback.
// Whether a compartment is full is a mode, changed only at events (switches(): the ODE
// solver locates them and restarts there): it turns full when its volume reaches the
// floodable volume (1e-9 short of it) and back to a free surface when its balanced head
// comes down to its top and its net inflow turns negative. Between events the load and the
// rates are smooth in the states. No rate is clamped: every opening's flow leaves one side
// and enters the other, so the water aboard is conserved to round-off.
// (Before, the regime was chosen from each trial state's volume, the heads by Gauss-Seidel
// sweeps that stopped short, and a full compartment's inflow was clamped to zero: at
// rel_tol 1e-6 the free box barge lost 2.5 L of its 195 L. Without the clamp, but with the
// regime still chosen per trial state, CVODE's Newton iteration scattered across the jump
// and a wing room of the fixed barge went 0.3% over full; docs/architecture.md.)
// Compartments are vented (no trapped air; issue 5 models that in the CFD).
struct QuasiStaticOptions {
  double rho = 1025.0;            // kg/m^3
  double gravity = 9.80665;       // m/s^2
  double design_draft = 0.0;      // m, places O (ship_frame.hpp)
  seakeeping::IncidentWave wave;  // the sea outside (calm: empty)
  double wave_ramp_time = 0.0;    // s, as ShipMotionOptions::wave_ramp_time
  bool inertia = true;            // carry the point-mass inertia (false: weight only, for checks)
  double linear_head = 1e-4;      // m: the orifice law is continued linearly below this head
                                  // difference (opening_flow.hpp)
};

struct CompartmentWater;  // below

class QuasiStaticFloodwater final : public FloodwaterModel {
 public:
  // initial_volumes: water per compartment (m^3, at most its floodable volume).
  QuasiStaticFloodwater(const Compartments& compartments, std::vector<double> initial_volumes,
                        QuasiStaticOptions options);

  std::size_t state_size() const override;
  void initial_state(Eigen::Ref<Eigen::VectorXd> s) const override;
  // Floodable volume of each compartment; for an opening's volume integral, that of the
  // larger compartment it joins.
  std::vector<double> state_scales() const override;
  // One mode per compartment, free surface or full (the header comment), and one switch:
  // free, its volume less the volume at which it counts as full (1e-9 short of the
  // floodable volume); full, its head's rise above its top, or at the top its net inflow
  // (falling through zero as it starts to drain).
  std::size_t switch_count() const override;
  void switches(double t, const seakeeping::Vector5d& x, Eigen::Ref<const Eigen::VectorXd> s,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  bool switch_modes(const std::vector<int>& crossed) override;
  void set_modes(double t, const seakeeping::Vector5d& x,
                 Eigen::Ref<const Eigen::VectorXd> s) override;
  FloodwaterLoads loads(double t, const seakeeping::Vector5d& x, const seakeeping::Vector5d& v,
                        Eigen::Ref<const Eigen::VectorXd> s,
                        Eigen::Ref<Eigen::VectorXd> sdot) override;
  std::vector<std::string> output_columns() const override;
  std::vector<double> outputs(double t, const seakeeping::Vector5d& x,
                              Eigen::Ref<const Eigen::VectorXd> s) override;

  // Flows (m^3/s, positive into the first-named side) of each opening at a state; the
  // heads used (m, earth) of each compartment.
  struct Hydraulics {
    std::vector<double> flow;
    std::vector<double> head;
    std::vector<double> top;  // m, earth: each compartment's highest point
    std::vector<double> net;  // m^3/s: each compartment's net inflow
  };
  Hydraulics hydraulics(double t, const seakeeping::Vector5d& x,
                        Eigen::Ref<const Eigen::VectorXd> volumes) const;
  // The same with each compartment's water at these volumes already computed (the level
  // solve is most of the model's cost; loads() needs the water for the weight as well).
  Hydraulics hydraulics(double t, const seakeeping::Vector5d& x,
                        Eigen::Ref<const Eigen::VectorXd> volumes,
                        const std::vector<CompartmentWater>& waters) const;

 private:
  double sea_head(double t, const Eigen::Vector3d& earth) const;

  const Compartments& compartments_;
  std::vector<double> initial_;
  QuasiStaticOptions options_;
  std::vector<OpeningShape> shapes_;
  std::vector<bool> full_;  // the modes: full (pressurised) or free surface
};

// The pressure head (m) of the linear incident wave at the earth point `earth` and time t,
// ramped as ShipMotionOptions::wave_ramp_time: sum of zeta_i e^{K_i min(Z, 0)} cos(K_i (X
// cos b - Y sin b) - w_i t + s_i) (the Froude-Krylov pressure / (rho g) of wave_field.hpp,
// not decayed above the calm surface); at Z = 0 the wave's elevation. `earth` is in the
// wave's frame (IncidentWave::frame_speed: the ship's, advancing), w_i its encounter
// frequency.
double wave_pressure_head(const seakeeping::IncidentWave& wave, double ramp_time, double t,
                          const Eigen::Vector3d& earth);

// The flooding.csv columns of a compartments file (issue 4 layout, plus centroids): per
// compartment <name>.volume_m3, .mass_kg, .level_m, .xc_m, .yc_m, .zc_m; per opening
// <name>.flow_m3s, .volume_m3. Both floodwater models write these.
std::vector<std::string> flooding_columns(const Compartments& compartments);

// Volumes that put every compartment reachable from the sea through open openings at the
// outside still-water level (earth z = 0) at pose x (its water below that plane), the
// others at `others` (m^3): the "flooded to the external level" condition. An opening
// whose lowest point is above z = 0 at x passes no water (it does not make the compartment
// behind it reachable).
std::vector<double> volumes_at_sea_level(const Compartments& compartments,
                                         const seakeeping::Vector5d& x, double design_draft,
                                         const std::vector<double>& others);

// Water body (volume, centroid in baseline coordinates) of compartment c holding `volume`
// at pose x; level_m is the free surface's ship-axes height above the baseline at the
// surface centroid (what a gauge fixed in the ship reads; the floor when empty, the
// ceiling when full).
struct CompartmentWater {
  double volume = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double level_m = 0.0;
  double head = 0.0;  // earth height of the free surface
  WaterBody body;     // of the polyhedron (before permeability)
};
CompartmentWater compartment_water(const Compartment& c, const ShipFrame& frame, double volume);

}  // namespace seaflood::coupling
