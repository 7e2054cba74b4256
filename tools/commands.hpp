// The seaflood subcommands: each takes its arguments (after the subcommand name) and
// returns the exit status; errors are thrown and turned into messages by main().
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace seaflood::coupling {
struct ShipSetup;
class ShipSimulation;
}  // namespace seaflood::coupling
namespace seaflood::seakeeping {
struct IncidentWave;
}  // namespace seaflood::seakeeping

namespace seaflood::cli {

using Command = int (*)(const std::vector<std::string>& args);

struct CommandEntry {
  const char* name;     // e.g. "hydrostatics" or "hydro section"
  const char* summary;  // one line for `seaflood --help`
  Command run;
};

int cmd_hydrostatics(const std::vector<std::string>& args);
int cmd_hydro_section(const std::vector<std::string>& args);
int cmd_hydro_database(const std::vector<std::string>& args);
int cmd_hydro_rao(const std::vector<std::string>& args);
int cmd_hull_generate(const std::vector<std::string>& args);
int cmd_run(const std::vector<std::string>& args);
int cmd_rao(const std::vector<std::string>& args);
int cmd_decay(const std::vector<std::string>& args);
int cmd_compare(const std::vector<std::string>& args);
int cmd_forced(const std::vector<std::string>& args);

// `seaflood run` of a kind = "ship" case (tools/cmd_run_ship.cpp).
int run_ship(const std::filesystem::path& case_file, const std::filesystem::path& out,
             const std::vector<std::string>& sets, bool restart);

// A ship case's simulation in `wave` (tools/cmd_run_ship.cpp), the case's faults (a Munk-
// unstable free yaw, a wave the database cannot serve) thrown as core::InputErrors by key.
std::unique_ptr<coupling::ShipSimulation> make_simulation(const coupling::ShipSetup& setup,
                                                          const seakeeping::IncidentWave& wave);

}  // namespace seaflood::cli
