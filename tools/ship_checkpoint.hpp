// checkpoint.bin of a ship run with the cfd floodwater (seaflood run, and each frequency of
// seaflood rao): the coupled run's state and its floodwater model's, to continue from.
#pragma once

#include <filesystem>

#include "coupling/floodwater_model.hpp"
#include "coupling/ship_motion.hpp"

namespace seaflood::cli {

// Layout: "SFSHIP01", the coupling steps done, the ODE state, the motion at that time, the
// model's own state (FloodwaterModel::save_state), "ENDSHIP.". Raw doubles: a restart
// continues bit for bit. Written atomically.
void write_ship_checkpoint(const std::filesystem::path& path, const coupling::CouplingState& state,
                           const coupling::FloodwaterModel& model);

// Reads the run's state and restores the model's; throws std::runtime_error naming the file.
coupling::CouplingState read_ship_checkpoint(const std::filesystem::path& path,
                                             coupling::FloodwaterModel& model);

}  // namespace seaflood::cli
