// Was this process started by an MPI launcher (mpirun, srun)? Read from the
// launcher's environment variables, without MPI, so that a build without MPI
// can refuse to run as several copies that would write the same files.
#pragma once

namespace stride {

// True when a launcher's variables are set (Open MPI's OMPI_COMM_WORLD_SIZE,
// PMIx's PMIX_RANK, PMI's PMI_SIZE): only then is MPI initialized, so a plain
// start never touches MPI.
bool launchedByMpi();

// The number of processes the launcher started, as far as its variables say
// (1 when not launched by one or unknown).
int launchedProcessCount();

}  // namespace stride
