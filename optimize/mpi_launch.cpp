#include "optimize/mpi_launch.h"

#include <cstdlib>
#include <initializer_list>

namespace stride {

bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(v)) return true;
    return false;
}

int launchedProcessCount() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
        if (const char* n = std::getenv(v)) {
            const int count = std::atoi(n);
            if (count > 0) return count;
        }
    return 1;
}

}  // namespace stride
