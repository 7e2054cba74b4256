// The ranks of an `mpirun -np N seaflood rao ...` launch: which of the sweep's frequencies
// this process runs, and a barrier before rank 0 gathers rao.csv. One rank without MPI.
#pragma once

#include <cstddef>

namespace seaflood::cli {

// Initialises MPI when the process was started by mpirun (and seaflood was built with MPI;
// otherwise, or when started alone, it is rank 0 of 1) and finalises it on destruction.
class MpiRanks {
 public:
  MpiRanks();
  ~MpiRanks();
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Whether this rank runs item i of a list dealt round-robin over the ranks.
  bool owns(std::size_t i) const {
    return static_cast<int>(i % static_cast<std::size_t>(size_)) == rank_;
  }
  // Waits for every rank (no-op with one).
  void barrier() const;
  // The sum over the ranks of `count` (failures), on every rank.
  long sum(long count) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace seaflood::cli
