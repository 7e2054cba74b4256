#include "ns/checkpoint.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/atomic_file.hpp"

namespace seaflood::ns {

namespace {

constexpr char kMagic[8] = {'S', 'F', 'C', 'K', 'P', 'T', '0', '2'};
constexpr char kMagicV1[8] = {'S', 'F', 'C', 'K', 'P', 'T', '0', '1'};
constexpr char kEnd[8] = {'E', 'N', 'D', 'C', 'K', 'P', 'T', '.'};

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

void put_array(std::ostream& out, const Eigen::VectorXd& v) {
  const std::int64_t n = v.size();
  put(out, n);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(n * sizeof(double)));
}

}  // namespace

void write_solver_state(std::ostream& out, const RectilinearGrid& grid, const SolverState& state) {
  out.write(kMagic, sizeof kMagic);
  for (int axis = 0; axis < 3; ++axis) put(out, static_cast<std::int32_t>(grid.cells(axis)));
  put(out, state.time);
  put(out, static_cast<std::int64_t>(state.step_count));
  put_array(out, state.fields.alpha);
  put_array(out, state.fields.pressure);
  for (int axis = 0; axis < 3; ++axis) put_array(out, state.fields.velocity[axis]);
  for (int axis = 0; axis < 3; ++axis) put_array(out, state.passed_water[axis]);
  out.write(kEnd, sizeof kEnd);
}

void write_checkpoint(const std::filesystem::path& path, const RectilinearGrid& grid,
                      const SolverState& state) {
  core::write_file_atomically(path,
                              [&](std::ostream& out) { write_solver_state(out, grid, state); });
}

SolverState read_checkpoint(const std::filesystem::path& path, const RectilinearGrid& grid) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint " + path.string() + ": cannot open");
  return read_solver_state(in, grid, path.string());
}

SolverState read_solver_state(std::istream& in, const RectilinearGrid& grid,
                              const std::string& name) {
  auto get = [&](auto& v) {
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!in) throw std::runtime_error("checkpoint " + name + ": truncated");
  };
  char magic[8];
  in.read(magic, sizeof magic);
  const bool v1 = in && std::memcmp(magic, kMagicV1, sizeof kMagicV1) == 0;
  if (!in || (!v1 && std::memcmp(magic, kMagic, sizeof kMagic) != 0)) {
    throw std::runtime_error("checkpoint " + name +
                             ": not a seaflood checkpoint (versions 01 and 02)");
  }
  for (int axis = 0; axis < 3; ++axis) {
    std::int32_t n = 0;
    get(n);
    if (n != grid.cells(axis)) {
      throw std::runtime_error("checkpoint " + name + ": written for another grid (axis " +
                               std::to_string(axis) + " has " + std::to_string(n) +
                               " cells, the case " + std::to_string(grid.cells(axis)) + ")");
    }
  }
  SolverState state(grid);
  get(state.time);
  std::int64_t steps = 0;
  get(steps);
  state.step_count = static_cast<long>(steps);
  auto get_array = [&](Eigen::VectorXd& v) {
    std::int64_t n = 0;
    get(n);
    if (n != v.size())
      throw std::runtime_error("checkpoint " + name + ": array size does not match the grid");
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
    if (!in) throw std::runtime_error("checkpoint " + name + ": truncated");
  };
  get_array(state.fields.alpha);
  get_array(state.fields.pressure);
  for (int axis = 0; axis < 3; ++axis) get_array(state.fields.velocity[axis]);
  if (!v1) {
    for (int axis = 0; axis < 3; ++axis) get_array(state.passed_water[axis]);
  }
  char end[8];
  in.read(end, sizeof end);
  if (!in || std::memcmp(end, kEnd, sizeof kEnd) != 0) {
    throw std::runtime_error("checkpoint " + name + ": truncated (no end tag)");
  }
  return state;
}

}  // namespace seaflood::ns
