// Entry point of the seaflood command: finds the subcommand, runs it, and turns every
// error into one message and an exit status (2 bad input or usage, 1 run failure).
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "tools/cli_args.hpp"
#include "tools/commands.hpp"

namespace {

using seaflood::cli::CommandEntry;

// Two-word commands ("hydro section") are matched before one-word ones.
const CommandEntry kCommands[] = {
    // commands: one line each, kept in the order --help shows them
    {"run", "run a case file (scenarios/*.toml): ship motion or VOF tank", &seaflood::cli::cmd_run},
    {"rao", "roll/heave RAO sweep of a ship case over wave frequencies (parallel, resumable)",
     &seaflood::cli::cmd_rao},
    {"decay", "natural frequency and damping of a roll decay run", &seaflood::cli::cmd_decay},
    {"compare", "finished runs and RAO sweeps side by side: one table, one set of plots",
     &seaflood::cli::cmd_compare},
    {"forced", "forced-oscillation test of a ship case's floodwater (an anti-roll tank's test)",
     &seaflood::cli::cmd_forced},
    {"hydrostatics", "hydrostatics of a hull at a draft, heel and trim; GZ curve",
     &seaflood::cli::cmd_hydrostatics},
    {"hydro section", "2-D BEM added mass, damping, excitation of one section",
     &seaflood::cli::cmd_hydro_section},
    {"hydro database", "hydrodynamic database over frequency, draft, heel, heading",
     &seaflood::cli::cmd_hydro_database},
    {"hydro rao", "linear RAOs of the intact ship in regular waves", &seaflood::cli::cmd_hydro_rao},
    {"hull generate", "build a hull form (offsets) from principal particulars",
     &seaflood::cli::cmd_hull_generate},
};

void print_usage(std::ostream& out) {
  out << "seaflood: flooding and seakeeping of damaged ships (SI units throughout)\n\n"
         "usage: seaflood COMMAND [options]   (seaflood COMMAND --help for its options)\n\n"
         "commands:\n";
  for (const auto& c : kCommands) {
    std::string name = c.name;
    name.resize(18, ' ');
    out << "  " << name << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "seaflood 0.1.0\n";
    return 0;
  }
  const CommandEntry* found = nullptr;
  std::size_t words = 0;
  for (const auto& c : kCommands) {
    const std::string name = c.name;
    const auto space = name.find(' ');
    if (space == std::string::npos) {
      if (!found && args[0] == name) {
        found = &c;
        words = 1;
      }
    } else if (args.size() >= 2 && args[0] == name.substr(0, space) &&
               args[1] == name.substr(space + 1)) {
      found = &c;
      words = 2;
      break;
    }
  }
  if (!found) {
    std::cerr << "seaflood: unknown command '" << args[0]
              << (args.size() >= 2 && args[1].rfind("-", 0) != 0 ? " " + args[1] : std::string())
              << "'\n\n";
    print_usage(std::cerr);
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + static_cast<long>(words), args.end());
  try {
    return found->run(rest);
  } catch (const seaflood::cli::UsageError& e) {
    std::cerr << "seaflood " << found->name << ": " << e.what() << "\n(see seaflood " << found->name
              << " --help)\n";
    return 2;
  } catch (const seaflood::core::InputError& e) {
    std::cerr << "seaflood " << found->name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "seaflood " << found->name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "seaflood " << found->name << ": failed: " << e.what() << "\n";
    return 1;
  }
}
