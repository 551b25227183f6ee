// `optimizer: {type: collocation, ...}` in an experiment: the one-step
// problem by direct collocation with IPOPT (docs/collocation.md). Writes
// best.yaml (replayable by `stride simulate`), the simulation files of its
// forward replay, collocation.sto (the mesh trajectory), ipopt.log and
// summary.yaml with a `collocation:` block (status, sizes, times, the replay
// gap); with `polish:`, a shooting optimization from the replayed solution in
// DIR/polish.
#pragma once
#include "optimize/optimize_job.h"

namespace stride {

// Registers `collocation` with the job (optimize_job.h PartRunnerSignature).
void registerCollocation();

// One part of a job by collocation. Exit status: 0 converged or stopped by
// its budget (iterations, wall time), 1 when IPOPT failed (its status said).
int runCollocationPart(JobPart& part, const OptimizeJobOptions& o, int threads);

}  // namespace stride
