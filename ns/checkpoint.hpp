// Checkpoints of the NS solution: the fields, the time and the step count in one binary
// file, written atomically, that restarts a run to the same answer as an unbroken one.
#pragma once

#include <array>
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
  // Solver::passed_water() at `time` (m^3 per face; zeros in a version-01 checkpoint).
  std::array<Eigen::VectorXd, 3> passed_water;
  explicit SolverState(const RectilinearGrid& grid) : fields(grid) {
    for (int axis = 0; axis < 3; ++axis) passed_water[axis].setZero(grid.face_count(axis));
  }
};

// Layout: "SFCKPT02", the three cell counts, time, step count, then alpha, pressure, the
// three velocity arrays and the three passed-water arrays as raw doubles (native byte
// order), and a closing tag ("SFCKPT01", read too, has no passed water). Bitwise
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
