// checkpoint.bin of a ship run with the cfd floodwater (seaflood run, and each frequency of
// seaflood rao): the coupled run's state and its floodwater model's, to continue from.
#pragma once

#include <filesystem>
#include <functional>

#include "coupling/floodwater_model.hpp"
#include "coupling/ship_motion.hpp"
#include "coupling/ship_scenario.hpp"

namespace seaflood::cli {

// Layout: "SFSHIP01", the coupling steps done, the ODE state, the motion at that time, the
// model's own state (FloodwaterModel::save_state), "ENDSHIP.". Raw doubles: a restart
// continues bit for bit. Written atomically.
void write_ship_checkpoint(const std::filesystem::path& path, const coupling::CouplingState& state,
                           const coupling::FloodwaterModel& model);

// Reads the run's state and restores the model's; throws std::runtime_error naming the file.
coupling::CouplingState read_ship_checkpoint(const std::filesystem::path& path,
                                             coupling::FloodwaterModel& model);

// The checkpoints of a CFD ship run into `path` (ShipMotion::run's CouplingCheckpoint): every
// scenario.checkpoint_every s and at the end; `resume` (or nullptr) the state to continue
// from; `written` (if set) is told each checkpoint's time (s).
coupling::CouplingCheckpoint ship_checkpointing(const coupling::ShipScenario& scenario,
                                                const std::filesystem::path& path,
                                                const coupling::FloodwaterModel& model,
                                                const coupling::CouplingState* resume,
                                                std::function<void(double)> written = {});

// Cuts a ship run's motions.csv and loads.csv (and flooding.csv, if there is one) in `dir`
// back to the checkpoint's sample at time t, which the continued run does not write again
// (the rows carry 9 digits: half an output interval of margin). Throws std::runtime_error
// naming a missing file.
void keep_ship_rows_up_to(const std::filesystem::path& dir, double t, double output_every);

}  // namespace seaflood::cli
