// The CFD floodwater model (thesis Ch. 6, Fig. 6.2): the VOF Navier-Stokes solver in the
// ship-fixed frame over the compartments, driven by the ship's motion every coupling step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coupling/compartments.hpp"
#include "coupling/floodwater_model.hpp"
#include "coupling/ns_domain.hpp"
#include "ns/ns_case.hpp"
#include "seakeeping/wave_field.hpp"

namespace seaflood::ns {
class Solver;
}

namespace seaflood::coupling {

// The model
// ---------
// - Domain: the included compartments on one grid (ns_domain.hpp) in ship axes, solid
//   outside them, plates between them, and a sea box when a damage opens one to the sea;
//   each compartment's water starts at rest below a flat earth-level surface holding its
//   initial volume on the grid, or at the calm sea's level (at_sea_level). Permeability is
//   not modelled: the grid's cells are empty spaces.
// - Frame (Eq. E.4): origin O = (0, 0, T) in baseline coordinates, the point whose motion
//   ShipMotion integrates. Over a coupling step [t0, t1] the frame's translational
//   acceleration, angular velocity and angular acceleration are the ship's, interpolated
//   linearly in time between the two ends and turned into ship axes with R^T (R of the pose
//   at that time); gravity in the frame is R^T (0, 0, -g). The rates of the Euler angles are
//   taken as the angular velocity, as in ShipMotion's linearisation.
// - Load (Eqs. 6.22-6.23): the pressure on every wall and plate face of the domain from
//   the compartments' side (ns::wall_load), about O, turned to earth axes with R at the
//   instant t* below; viscous stress is left out (of order mu U / L against rho g h, 1e-6
//   here).
// - Partition (issue 6, DESIGN.md coupling/): explicit staggering lags the whole CFD load by
//   a step, and two parts of it are large and depend on the ship's state at once: the
//   water's inertial reaction -M_w a, which makes the scheme unstable once the water's mass
//   is comparable to the ship's (the added-mass instability of partitioned coupling), and
//   the weight of the water as the ship heels, whose lag is a negative roll damping of order
//   (d M_w / d phi) h / (2 I omega). Both are carried at the ODE's own state, with the
//   quasi-static model's physics: `mass` is M_w, each compartment's water as a point mass
//   at its centroid (point_mass_matrix), and the force is
//     F(x) = W(x; V_n) + [F_cfd(t*) + M_w a(t*) - W(x(t*); V_n)],
//   W the weight of each compartment's CFD volume V_n with a flat earth-level surface at
//   the pose x (compartment_water, as the quasi-static model), t* the instant whose motion
//   the CFD's last step felt. The bracket, the dynamic remainder (sloshing, jets), is what
//   is exchanged explicitly, held over the next step; in the quasi-static limit it is zero
//   and the coupled system is the quasi-static one exactly.
// - Sea (when the domain has a sea box): each column of faces of its open sides faces
//   still water up to the sea's surface above it, the linear incident wave's elevation
//   (Eq. 6.21) at the column's earth position, hydrostatic below it with the solver's own
//   discrete weights (hydrostatic_side.hpp: still water at the outside level stays at rest);
//   inflow carries water below the surface and air above. Below the calm surface the
//   column takes the wave's pressure decay with depth (Froude-Krylov, e^{K Z}): the sides
//   hold the incident wave's pressure, and the flow they drive in is the wave's velocity
//   (thesis Sec. 6.1.6 imposes that velocity, Eq. 6.20's potential; in the linear wave one
//   fixes the other; tests/ns/verification_wave_inflow.cpp: within 7% in a box of sea).
//   The diffraction and radiation at the boundary are left out; the tangential velocity
//   there is zero-gradient. The sea cells start at rest below the calm
//   surface; their walls (the shell seen from outside, the box's bottom) load the ship with
//   nothing: that pressure is strip theory's (the hull's Froude-Krylov load).
struct CfdFloodwaterOptions {
  NsDomainOptions domain;
  // Per compartment of the file (empty: none): start it at the calm sea level of the
  // initial pose instead of its initial volume (a compartment open to the sea: the grid's
  // staircase holds a different volume below that level than the compartment does, and the
  // volume's level would stand above or below the sea's and drain).
  std::vector<bool> at_sea_level;
  seakeeping::IncidentWave wave;  // the sea outside (calm: empty)
  double wave_ramp_time = 0.0;    // s, as ShipMotionOptions::wave_ramp_time
  double coupling_step = 0.02;    // s
  double design_draft = 0.0;      // m, places O (ship_frame.hpp)
  double gravity = 9.80665;       // m/s^2
  ns::FluidProperties fluids;     // water density: the sea water's, kg/m^3
  ns::TimeStepControl time_step;
  ns::PressureSolverKind pressure_solver = ns::PressureSolverKind::kCholmod;
  double pressure_tolerance = 1e-8;
  // The weight of the faces (ns/mixture.hpp): kLevel keeps the floodwater of a heeled ship at
  // rest, where the arithmetic face density drives spurious currents.
  ns::FaceWeight face_weight = ns::FaceWeight::kLevel;
  // When within each NS step the ship's motion is felt (ns::ForcingTime): at its start (the
  // records so far), middle or end; each step's load is assigned to that instant.
  ns::ForcingTime forcing_time = ns::ForcingTime::kStepStart;
  // The air in the domain: a gas cushions air caught in a corner of the hold, where
  // incompressible air must leave at once through whatever gap is left (5e4 m/s at the
  // damaged prr1-like's opening, docs/validation/cfd-coupling.md).
  ns::AirModel air = ns::AirModel::kIsothermal;
  // What inflow through the sea box's open sides and top meets (ns/boundary_conditions.hpp):
  // the sea and the atmosphere are reservoirs at rest. With static pressure a flow through
  // the sea box, once started, never decays: the damaged prr1-like's decay grew 9 m/s
  // currents at the box's sides and 38 m/s air at its top (docs/validation/cfd-coupling.md).
  ns::OpenInflow open_inflow = ns::OpenInflow::kTotalPressure;
  // The slip of the water against entrained air in mixed cells (ns/bubble_drift.hpp; off).
  ns::BubbleDrift bubble_drift;
  // Forward speed U0 (m/s; thesis Sec. 6.1.6): the sea box's fore and aft sides (x, where
  // the sea reaches them) become stream sides carrying the incoming uniform flow (-U0, 0, 0)
  // in ship axes (x forward), ramped up over wave_ramp_time (10 s in calm water). The
  // ship's oscillation is not added to it (as the thesis), nor the incident wave's own
  // velocity along x (zero in beam seas; see make_solver for why it is left out in other
  // headings). The sea's levels and pressures meet the wave at its encounter frequency
  // (IncidentWave::frame_speed).
  double speed = 0.0;
};

class CfdFloodwater final : public FloodwaterModel {
 public:
  // initial_volumes: water per compartment of the file (m^3); compartments left out of the
  // domain must hold none. Throws core::InputError as build_ns_domain does.
  CfdFloodwater(const Compartments& compartments, std::vector<double> initial_volumes,
                CfdFloodwaterOptions options);
  ~CfdFloodwater() override;

  double coupling_step() const override { return options_.coupling_step; }
  void start(double t0, const ShipKinematics& k0) override;
  void advance(double t0, const ShipKinematics& k0, double t1, const ShipKinematics& k1) override;
  FloodwaterLoads loads(double t, const seakeeping::Vector5d& x, const seakeeping::Vector5d& v,
                        Eigen::Ref<const Eigen::VectorXd> s,
                        Eigen::Ref<Eigen::VectorXd> sdot) override;
  // The coupling step's ends, the openings' water so far and the NS solver's state.
  void save_state(std::ostream& out) const override;
  void restore_state(std::istream& in) override;
  // flooding.csv columns (flooding_columns of quasi_static_flooding.hpp): per compartment
  // volume, mass, level (of the flat surface holding that volume, as the quasi-static
  // model reports it), centroid; per opening its volume flow (positive into the first-named space)
  // and its integral (the water through it: each face's volume flux times its upwind cell's alpha).
  // Then the floodwater's pressure load on the compartments (Eqs. 6.22-6.23, generalised about
  // O as loads.csv, of the last coupling step) split as thesis Sec. 9.3.2 does: per DOF
  // "floodwater.<dof>_hydrostatic_<unit>", the weight of the same volumes with flat level
  // surfaces (the quasi-static model's load), and "floodwater.<dof>_dynamic_<unit>", the
  // rest (sloshing, impacts, the water's inertia); N for sway and heave, N m for roll, pitch
  // and yaw. Then cfd.steps (NS steps so far).
  std::vector<std::string> output_columns() const override;
  std::vector<double> outputs(double t, const seakeeping::Vector5d& x,
                              Eigen::Ref<const Eigen::VectorXd> s) override;

  // "cfd domain: nx x ny x nz cells, ... fluid (per compartment, sea), openings ..."
  std::string describe() const override;
  const NsDomain& domain() const { return domain_; }
  const ns::Solver& solver() const { return *solver_; }  // (made when the run starts)
  // NS steps taken so far (0 before the run starts; a restored run's count from its start).
  long ns_step_count() const;
  // The CFD load of the last coupling step, before the mass partition (generalised, O).
  const seakeeping::Vector5d& cfd_load() const { return cfd_load_; }

 private:
  struct WaterOfCompartment {
    double volume = 0.0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // baseline coordinates
  };
  std::vector<WaterOfCompartment> water() const;
  void make_solver();
  void update_load();
  void measure_opening_flows(double dt);         // opening_flow_ and opening_volume_ over a step
  ShipKinematics kinematics_at(double t) const;  // linear in the coupling step
  ns::FrameMotion frame_motion(double t) const;
  // Weight load of each included compartment's water (volumes_) with a flat earth-level
  // surface at pose x (the quasi-static model's body, compartment_water).
  seakeeping::Vector5d flat_water_load(const seakeeping::Vector5d& x) const;

  const Compartments& compartments_;
  std::vector<double> initial_volumes_;
  CfdFloodwaterOptions options_;
  NsDomain domain_;
  std::unique_ptr<ns::Solver> solver_;
  // The coupling step being advanced (frame_motion interpolates between its ends).
  double t0_ = 0.0, t1_ = 0.0;
  ShipKinematics k0_, k1_;
  seakeeping::Vector5d cfd_load_ = seakeeping::Vector5d::Zero();
  seakeeping::Matrix5d mass_ = seakeeping::Matrix5d::Zero();       // M_w of the last step
  seakeeping::Vector5d dynamic_ = seakeeping::Vector5d::Zero();    // the exchanged remainder
  seakeeping::Vector5d flat_felt_ = seakeeping::Vector5d::Zero();  // flat_water_load, felt pose
  std::vector<double> volumes_;                  // m^3 per compartment at the last coupling time
  std::vector<double> opening_volume_;           // m^3 passed so far, per opening of the file
  std::vector<double> opening_flow_;             // m^3/s, the last coupling step's mean
  std::vector<std::uint8_t> compartment_cells_;  // the cells whose pressure loads the ship
  std::vector<ns::Vent> vents_;                  // the domain's compartments' [[vent]]s
};

}  // namespace seaflood::coupling
