#pragma once

// Whether `tandem` was started by an MPI launcher (issue 17, docs/cluster.md), read from the
// environment the launchers set, without initialising MPI: `tandem sweep` initialises MPI only
// then, so a sweep without mpirun is the threaded one, unchanged, in every build.
#include <cstdlib>
#include <string>

namespace tandem::app {

namespace detail {
inline long environment_number(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return -1;
  char* end = nullptr;
  const long number = std::strtol(value, &end, 10);
  return *end == '\0' ? number : -1;
}
}  // namespace detail

// Open MPI's mpirun (OMPI_COMM_WORLD_*), PMIx (srun --mpi=pmix, Open MPI 4's launcher), PMI-1/2
// (srun --mpi=pmi2, MPICH's mpiexec).
inline bool launched_by_mpi() {
  for (const char* name :
       {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

// The processes the launcher started, when its environment says (0: unknown), and this one's
// rank (-1: unknown).
inline long launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"}) {
    if (const long n = detail::environment_number(name); n > 0 && launched_by_mpi()) return n;
  }
  return 0;
}
inline long launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (const long n = detail::environment_number(name); n >= 0) return n;
  }
  return -1;
}

}  // namespace tandem::app
