// Forced oscillation of a ship case's floodwater (the forced-roll or forced-sway test of an
// anti-roll tank): the ship moved harmonically in one DOF about its calm-water equilibrium.
#pragma once

#include <functional>

#include "coupling/floodwater_model.hpp"
#include "coupling/ship_motion.hpp"
#include "coupling/ship_run.hpp"

namespace seaflood::coupling {

// The motion: x(t) = x_eq + r(t) A sin(w t) in DOF `dof` (the other DOFs held at the
// equilibrium), the amplitude ramped up smoothly from rest, r = 3 s^2 - 2 s^3 with
// s = t / ramp (1 beyond the ramp), so that the free sloshing it sets off stays small
// (a tank started abruptly rings at its own modes, whose damping is weak). Velocity and
// acceleration are the exact derivatives. This is the test of a passive anti-roll tank
// (e.g. Field and Martin, "Comparative effects of U-tube and free surface type passive roll
// stabilization systems", Trans. RINA 118, 1976): the tank's moment against the imposed
// motion, here without a hull (the ship's own loads are not computed).
struct ForcedOscillation {
  int dof = seakeeping::Roll;
  double amplitude = 0.0;    // m (sway, heave) or rad (roll, pitch, yaw)
  double omega = 0.0;        // rad/s
  double ramp = 0.0;         // s
  double end = 0.0;          // s
  double output_step = 0.1;  // s, rounded down to whole coupling steps
};

ShipKinematics forced_kinematics(const ForcedOscillation& f, const seakeeping::Vector5d& mean,
                                 double t);

// Runs `model`, the case's floodwater model fresh from make_floodwater (ship_run.hpp; at the
// equilibrium pose, in calm water), under the forced motion about setup.equilibrium.x and hands
// each output sample to observer: t, x, v, a, loads.floodwater (the model's load F_W - M_W x'',
// the other parts zero) and the model's outputs. Only a model with a solver of its own (cfd)
// has a response of its own to a motion; for another one throws core::InputError naming
// floodwater.model.
void run_forced_oscillation(const ShipSetup& setup, FloodwaterModel& model,
                            const ForcedOscillation& f,
                            const std::function<void(const ShipMotionSample&)>& observer);

}  // namespace seaflood::coupling
