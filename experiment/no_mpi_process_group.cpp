// join_process_group in a build without MPI (FARLAB_MPI=OFF): always this process alone.
#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "experiment/process_group.h"

namespace farlab::experiment {

std::unique_ptr<ProcessGroup> join_process_group(int threads) {
  // Open MPI's mpirun and MPICH's (or Slurm's PMI) say how many copies they started.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* size = std::getenv(name); size && std::atoi(size) > 1)
      throw std::runtime_error(
          fmt::format("started as one of {} MPI processes, but this farlab-headless was built without MPI: build with "
                      "-DFARLAB_MPI=ON, or run it alone",
                      size));
  return single_process_group(threads);
}

}  // namespace farlab::experiment
