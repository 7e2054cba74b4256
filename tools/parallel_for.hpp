// Runs the items of a sweep (one frequency each) on a few threads: `seaflood rao` and
// `seaflood forced`.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace seaflood::cli {

// Calls item(i) for every i in [0, n), on min(threads, n) threads, each taking the next
// index when it is free (the items differ in cost). item must not throw (each sweep catches
// and records its own failures).
template <class Item>
void parallel_for(std::size_t n, int threads, Item item) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) item(i);
  };
  std::vector<std::thread> pool;
  const auto count = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n);
  for (std::size_t k = 0; k < count; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
}

}  // namespace seaflood::cli
