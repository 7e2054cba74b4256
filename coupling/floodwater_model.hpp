// The floodwater load interface of the ship-motion equation (DESIGN.md, coupling/): each
// model returns the load of the water inside the ship, the F_W of thesis Eqs. 6.22-6.23.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "seakeeping/dof.hpp"

namespace seaflood::coupling {

// Load of the floodwater on the ship in the frame of ShipMotion (earth-aligned axes,
// moments about the reference point O of strip theory: centreline, design waterline,
// amidships): (sway, heave) force in N, (roll, pitch, yaw) moment in N m. The ship's own
// mass matrix and weight are the intact ship's; a model carries its water's weight in
// `force`, and the part of the water's inertia that moves with the ship in `mass` (a 5x5
// generalised mass about O, kg / kg m / kg m^2), which ShipMotion adds to M + A(inf) on
// the left-hand side. Carrying the quasi-static inertia there rather than as a force of
// the previous step's acceleration is what keeps a heavy floodwater stable (issue 6).
struct FloodwaterLoads {
  seakeeping::Vector5d force = seakeeping::Vector5d::Zero();
  seakeeping::Matrix5d mass = seakeeping::Matrix5d::Zero();
};

// A model may own ODE states (e.g. the water volume of each compartment), integrated with
// the ship's by the same CVODE solver: ShipMotion appends them to its state vector, asks
// for their initial values and passes their current values and derivative slots to
// loads(). loads() must be a function of its arguments and of its modes, which change only
// at events (switch_modes below): the ODE solver calls it at trial states, not in time
// order. A model with a solver of its own (CFD) advances it between coupling steps instead
// and keeps no ODE states.
// The ship's motion at one instant, as a model with its own solver needs it: displacement,
// velocity and acceleration of the 5 DOFs (m, rad; /s; /s^2).
struct ShipKinematics {
  seakeeping::Vector5d x = seakeeping::Vector5d::Zero();
  seakeeping::Vector5d v = seakeeping::Vector5d::Zero();
  seakeeping::Vector5d a = seakeeping::Vector5d::Zero();
};

class FloodwaterModel {
 public:
  virtual ~FloodwaterModel() = default;

  // A model with a solver of its own (CFD) is advanced in coupling steps of this length (s;
  // 0: none, the model is a function of the ODE state). ShipMotion then integrates the
  // ship over [t_n, t_n+1] with the load of t_n held (loads() must not depend on t within
  // the step), calls advance() with the motion at both ends, and restarts the ODE solver
  // with the new load: the conventional serial staggered scheme of thesis Fig. 6.2.
  virtual double coupling_step() const { return 0.0; }
  // Called once before the first step with the initial motion (a = 0: not yet known).
  virtual void start(double /*t0*/, const ShipKinematics& /*k0*/) {}
  virtual void advance(double /*t0*/, const ShipKinematics& /*k0*/, double /*t1*/,
                       const ShipKinematics& /*k1*/) {}

  virtual std::size_t state_size() const { return 0; }
  virtual void initial_state(Eigen::Ref<Eigen::VectorXd> /*s*/) const {}
  // A typical magnitude of each state in its unit (e.g. a compartment's floodable volume
  // in m^3): the ODE's absolute tolerance of a state is the motions' one times this, so
  // that a volume is held to the same relative accuracy as a motion, not to 1e-7 m^3.
  virtual std::vector<double> state_scales() const {
    return std::vector<double>(state_size(), 1.0);
  }
  // A model whose loads() switches between regimes (e.g. a compartment filling with a free
  // surface, then full and pressurised) keeps the regime as a discrete mode and changes it
  // only at events, so that loads() is smooth in the states between them (a regime chosen
  // from the trial states themselves made CVODE's Newton iteration scatter across the jump
  // and land on over-full states). switches() writes switch_count() functions of the
  // state whose sign changes are the events; the ODE solver locates each one, calls
  // switch_modes() with the direction of each crossing (+1 rising, -1 falling, 0 none; it
  // returns whether a mode changed), and restarts there. set_modes() sets the modes from a
  // state, at the start of a run (t, x: the ship's time and pose there).
  virtual std::size_t switch_count() const { return 0; }
  virtual void switches(double /*t*/, const seakeeping::Vector5d& /*x*/,
                        Eigen::Ref<const Eigen::VectorXd> /*s*/,
                        Eigen::Ref<Eigen::VectorXd> /*g*/) const {}
  virtual bool switch_modes(const std::vector<int>& /*crossed*/) { return false; }
  virtual void set_modes(double /*t*/, const seakeeping::Vector5d& /*x*/,
                         Eigen::Ref<const Eigen::VectorXd> /*s*/) {}

  // x: ship displacement (sway, heave in m; roll, pitch, yaw in rad) at t, v its rate;
  // s: the model's states, sdot: their derivatives (written by the model).
  virtual FloodwaterLoads loads(double t, const seakeeping::Vector5d& x,
                                const seakeeping::Vector5d& v, Eigen::Ref<const Eigen::VectorXd> s,
                                Eigen::Ref<Eigen::VectorXd> sdot) = 0;

  // The state of a model with a solver of its own (CFD) at the end of a coupling step, to
  // continue a run from (CouplingCheckpoint of ship_motion.hpp): save_state() after an
  // advance(); restore_state() on a model just built from the same case, instead of
  // start(), continues exactly (bit for bit) as the saved model would have. A model whose
  // state is all in the ODE state writes nothing. Throws std::runtime_error when the
  // saved state does not fit this model (another grid, another domain).
  virtual void save_state(std::ostream& /*out*/) const {}
  virtual void restore_state(std::istream& /*in*/) {}

  // A line on what the model is (e.g. the CFD grid), for the run's log; empty: nothing.
  virtual std::string describe() const { return {}; }

  // Output columns of flooding.csv (names with their unit, e.g. "DB2.volume_m3") and their
  // values at a state; empty for the intact ship.
  virtual std::vector<std::string> output_columns() const { return {}; }
  virtual std::vector<double> outputs(double /*t*/, const seakeeping::Vector5d& /*x*/,
                                      Eigen::Ref<const Eigen::VectorXd> /*s*/) {
    return {};
  }
};

// The intact ship: no floodwater, zero load.
class NoFloodwater final : public FloodwaterModel {
 public:
  FloodwaterLoads loads(double, const seakeeping::Vector5d&, const seakeeping::Vector5d&,
                        Eigen::Ref<const Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) override {
    return {};
  }
};

}  // namespace seaflood::coupling
