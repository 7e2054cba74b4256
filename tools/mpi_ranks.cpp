// MPI ranks of a sweep (see mpi_ranks.hpp).
#include "tools/mpi_ranks.hpp"

#include <cstdlib>

#ifdef SEAFLOOD_WITH_MPI
#include <mpi.h>
#endif

namespace seaflood::cli {

namespace {

// Started by a process manager (Open MPI's mpirun, or PMI/PMIx of another): initialising
// MPI in a plain run would only cost start-up time and warnings.
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace

MpiRanks::MpiRanks() {
#ifdef SEAFLOOD_WITH_MPI
  if (!launched_by_mpirun()) return;
  MPI_Init(nullptr, nullptr);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiRanks::~MpiRanks() {
#ifdef SEAFLOOD_WITH_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void MpiRanks::barrier() const {
#ifdef SEAFLOOD_WITH_MPI
  if (initialised_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

long MpiRanks::sum(long count) const {
#ifdef SEAFLOOD_WITH_MPI
  if (initialised_) {
    long total = 0;
    MPI_Allreduce(&count, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    return total;
  }
#endif
  return count;
}

}  // namespace seaflood::cli
