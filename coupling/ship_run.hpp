// Sets up and runs a ship case: hull, database at the run's condition, floodwater model,
// equilibrium and memory fit, shared by `seaflood run` and the RAO sweep of `seaflood rao`.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "coupling/compartments.hpp"
#include "coupling/equilibrium.hpp"
#include "coupling/floodwater_model.hpp"
#include "coupling/radiation_memory.hpp"
#include "coupling/ship_motion.hpp"
#include "coupling/ship_scenario.hpp"
#include "seakeeping/hull.hpp"
#include "seakeeping/hydro_database.hpp"

namespace seaflood::coupling {

// Everything a ship case needs before its first time step; independent of the wave, so an
// RAO sweep prepares it once and runs every frequency from it (read-only, thread-safe).
struct ShipSetup {
  ShipScenario scenario;
  seakeeping::Hull hull;
  // Shared and immutable, so that `flood` (which points at it) stays valid when the setup
  // is copied or moved.
  std::shared_ptr<const Compartments> compartments;
  FloodedCondition flood;         // how the floodwater's volumes follow the pose
  EquilibriumResult equilibrium;  // calm water, with the floodwater
  seakeeping::HydroDatabase database;
  RadiationStateSpace memory;  // fitted at the equilibrium's condition
  // coefficients = "instantaneous": one model per database condition (condition_index).
  std::vector<RadiationStateSpace> condition_models;
  double natural_roll_omega = 0.0;  // rad/s, estimated at the equilibrium (restoring by
                                    // finite differences, inertia with A44 at that frequency)
  double roll_restoring = 0.0;      // N m / rad, dM/dphi at the equilibrium (with floodwater)
};

// log receives one line per stage (database, equilibrium, fit). Throws core::InputError for
// bad case data (unknown opening names, volumes of unknown compartments, a database read
// from disk that does not cover the condition or the wave frequencies: which ones).
ShipSetup prepare_ship(const ShipScenario& scenario,
                       const std::function<void(const std::string&)>& log = {});

// The incident wave of the case, or a regular wave of the case's height and heading at
// omega (RAO sweeps), as seen from the ship's frame advancing at the case's forward speed
// (IncidentWave::frame_speed): each component passes the ship at its encounter frequency.
seakeeping::IncidentWave case_wave(const ShipScenario& scenario, double gravity);
seakeeping::IncidentWave case_wave(const ShipScenario& scenario, double gravity, double omega);

// The case's floodwater model (floodwater.model: none, frozen, quasi_static, cfd) in a fresh
// state, its water at the volumes the case's flooded condition gives at the pose x0, its sea
// (quasi-static openings, the CFD's sea box) in `wave`.
std::unique_ptr<FloodwaterModel> make_floodwater(const ShipSetup& setup,
                                                 const seakeeping::Vector5d& x0,
                                                 const seakeeping::IncidentWave& wave);

// One time-domain simulation of the setup in `wave`: builds the floodwater model (fresh
// state) and ShipMotion, integrates to the case's end time and hands each output sample to
// observer. The run stops with std::runtime_error when the ship leaves the database's
// validity (draft beyond +-`draft_margin` m or heel beyond +-`heel_margin` rad of the
// condition the coefficients were taken at); the samples before were delivered.
struct SimulationLimits {
  double draft_margin = 1.5;  // m
  double heel_margin = 0.35;  // rad (20 deg)
};
class ShipSimulation {
 public:
  ShipSimulation(const ShipSetup& setup, const seakeeping::IncidentWave& wave,
                 SimulationLimits limits = {});
  ~ShipSimulation();
  // checkpoint: for a coupled (CFD) run, ShipMotion::run's; restore the model's state
  // (floodwater().restore_state) before a resume.
  ShipMotionResult run(const std::function<void(const ShipMotionSample&)>& observer,
                       const CouplingCheckpoint* checkpoint = nullptr);
  FloodwaterModel& floodwater() { return *floodwater_; }
  const ShipMotion& motion() const { return *motion_; }
  const ShipMotionInitial& initial() const { return initial_; }

 private:
  const ShipSetup& setup_;
  SimulationLimits limits_;
  std::unique_ptr<FloodwaterModel> floodwater_;
  std::unique_ptr<ShipMotion> motion_;
  ShipMotionInitial initial_;
};

}  // namespace seaflood::coupling
