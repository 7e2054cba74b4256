// checkpoint.bin of a ship run with the cfd floodwater (see ship_checkpoint.hpp).
#include "tools/ship_checkpoint.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "tools/csv_rows.hpp"

namespace seaflood::cli {

namespace {

constexpr char kShipMagic[8] = {'S', 'F', 'S', 'H', 'I', 'P', '0', '1'};
constexpr char kShipEnd[8] = {'E', 'N', 'D', 'S', 'H', 'I', 'P', '.'};

}  // namespace

void write_ship_checkpoint(const std::filesystem::path& path, const coupling::CouplingState& state,
                           const coupling::FloodwaterModel& model) {
  core::write_file_atomically(path, [&](std::ostream& out) {
    auto put = [&](const double* v, std::size_t n) {
      out.write(reinterpret_cast<const char*>(v), static_cast<std::streamsize>(n * sizeof(double)));
    };
    out.write(kShipMagic, sizeof kShipMagic);
    const auto step = static_cast<std::int64_t>(state.step);
    const auto n = static_cast<std::int64_t>(state.y.size());
    out.write(reinterpret_cast<const char*>(&step), sizeof step);
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    put(state.y.data(), static_cast<std::size_t>(n));
    for (const auto* v : {&state.previous.x, &state.previous.v, &state.previous.a}) {
      put(v->data(), seakeeping::kDofs);
    }
    model.save_state(out);
    out.write(kShipEnd, sizeof kShipEnd);
  });
}

coupling::CouplingState read_ship_checkpoint(const std::filesystem::path& path,
                                             coupling::FloodwaterModel& model) {
  const std::string name = "checkpoint " + path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot open");
  auto get = [&](void* v, std::size_t bytes) {
    in.read(static_cast<char*>(v), static_cast<std::streamsize>(bytes));
    if (!in) throw std::runtime_error(name + ": truncated");
  };
  char tag[8];
  get(tag, sizeof tag);
  if (std::memcmp(tag, kShipMagic, sizeof tag) != 0) {
    throw std::runtime_error(name + ": not a checkpoint of a ship run (version 01)");
  }
  std::int64_t step = 0, n = 0;
  get(&step, sizeof step);
  get(&n, sizeof n);
  if (step < 0 || n < 0 || n > 100000000) throw std::runtime_error(name + ": corrupt header");
  coupling::CouplingState state;
  state.step = static_cast<std::size_t>(step);
  state.y.resize(n);
  get(state.y.data(), static_cast<std::size_t>(n) * sizeof(double));
  for (auto* v : {&state.previous.x, &state.previous.v, &state.previous.a}) {
    get(v->data(), seakeeping::kDofs * sizeof(double));
  }
  try {
    model.restore_state(in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(name + ": " + e.what() + " (was it written for this case?)");
  }
  get(tag, sizeof tag);
  if (std::memcmp(tag, kShipEnd, sizeof tag) != 0) {
    throw std::runtime_error(name + ": truncated (no end tag)");
  }
  return state;
}

coupling::CouplingCheckpoint ship_checkpointing(const coupling::ShipScenario& scenario,
                                                const std::filesystem::path& path,
                                                const coupling::FloodwaterModel& model,
                                                const coupling::CouplingState* resume,
                                                std::function<void(double)> written) {
  coupling::CouplingCheckpoint c;
  c.every =
      static_cast<std::size_t>(std::lround(scenario.checkpoint_every / scenario.coupling_step));
  const double step = scenario.coupling_step;
  c.write = [path, &model, step, written](const coupling::CouplingState& state) {
    write_ship_checkpoint(path, state, model);
    if (written) written(static_cast<double>(state.step) * step);
  };
  c.resume = resume;
  return c;
}

void keep_ship_rows_up_to(const std::filesystem::path& dir, double t, double output_every) {
  const double keep_to = t + 0.5 * output_every;
  keep_rows_up_to(dir / "motions.csv", keep_to);
  keep_rows_up_to(dir / "loads.csv", keep_to);
  if (std::filesystem::exists(dir / "flooding.csv")) keep_rows_up_to(dir / "flooding.csv", keep_to);
}

}  // namespace seaflood::cli
