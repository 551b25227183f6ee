// `stride optimize` started by mpirun or srun: the job over MPI ranks.
//
// Every rank reads the experiment file (all ranks must see the same files at
// the same paths, as on a cluster's shared file system). The ranks form
// groups (one group unless a sweep has more ranks than one optimization can
// use, optimize/sweep.h); in each group rank 0 runs the group's optimizations
// one after another, writing every file, and the other ranks evaluate
// (optimize/mpi_evaluator.h). The files written are those of a one-machine run.
#pragma once
#include "optimize/mpi_launch.h"
#include "optimize/optimize_job.h"

namespace stride {

// The whole job over MPI; every rank returns the same exit status. A rank
// that fails or hangs aborts every rank (MPI_Abort) after saying why.
int runOptimizeJobOverMpi(const OptimizeJobOptions& o);

}  // namespace stride
