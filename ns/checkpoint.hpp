// Checkpoints of the NS solution: the fields, the time and the step count in one binary
// file, written atomically, that restarts a run to the same answer as an unbroken one.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "ns/flow_fields.hpp"
#include "ns/grid.hpp"

namespace seaflood::ns {

struct SolverState {
  double time = 0.0;
  long step_count = 0;
  FlowFields fields;
  explicit SolverState(const RectilinearGrid& grid) : fields(grid) {}
};

// Layout: "SFCKPT01", the three cell counts, time, step count, then alpha, pressure and
// the three velocity arrays as raw doubles (native byte order), and a closing tag. Bitwise
// copies of the doubles, so a restart continues exactly.
void write_checkpoint(const std::filesystem::path& path, const RectilinearGrid& grid,
                      const SolverState& state);

// Throws std::runtime_error naming the file when it is missing, truncated, of another
// format or written for a grid with other cell counts.
SolverState read_checkpoint(const std::filesystem::path& path, const RectilinearGrid& grid);

// The same layout on a stream (a part of a larger checkpoint, e.g. a ship run's with CFD);
// `name` names the source in the errors.
void write_solver_state(std::ostream& out, const RectilinearGrid& grid, const SolverState& state);
SolverState read_solver_state(std::istream& in, const RectilinearGrid& grid,
                              const std::string& name);

}  // namespace seaflood::ns
