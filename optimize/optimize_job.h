// `stride optimize EXPERIMENT.yaml -o DIR`: the whole job, from the experiment
// file to best.yaml, history.csv, checkpoint and the simulation of the best.
// An experiment with a `sweep:` is one optimization per variant, each into
// DIR/<variant>/. Started by mpirun (or srun), the job runs over MPI ranks
// (optimize/mpi_job.h) and gives the same files as on one machine.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "optimize/evaluator.h"
#include "optimize/experiment.h"

namespace stride {

struct OptimizeJobOptions {
    std::string experimentFile;
    std::string outDir;
    int threads = 0;                 // per process; 0: all cores (one per rank under MPI)
    bool resume = false;
    bool force = false;              // replace a previous run in outDir (else refused, unless resume)
    // Check DIR before running (refused if it holds a run; writable). Over MPI only
    // rank 0 checks: the ranks share DIR, and one rank's clean-up of stale
    // temporary files would race another's write probe.
    bool checkOutputDirectory = true;
    std::int64_t maxEvaluations = -1;  // -1: the experiment's budget
    double maxSeconds = -1;
    // MPI: seconds a rank may hold a candidate before the run fails as hung;
    // 0: 60 s plus 10 times the model's CPU-time cap per simulation.
    double rankTimeout = 0;
    bool quiet = false;
    // A sweep's variants to run (file order kept); empty: all of them.
    std::vector<std::string> variants;
};

// Returns the process exit status (0 done, 1 interrupted). Input errors throw
// InputError.
int runOptimizeJob(const OptimizeJobOptions& o);

// --- the pieces of a job, shared by the one-machine and the MPI drivers ---

// One optimization of a job: the experiment (or one variant of its sweep) and
// the directory it writes.
struct JobPart {
    Experiment experiment;
    std::string outDir;
};

// Every optimization of the job, all checked before any runs (input errors
// first). Creates no files.
std::vector<JobPart> loadJobParts(const OptimizeJobOptions& o);

// The evaluator of one optimization; `e` outlives it. `interrupt` is set by
// SIGINT or SIGTERM while the optimization runs (an evaluator waiting on other
// processes may give up then).
using BatchEvaluatorMaker =
    std::function<std::unique_ptr<BatchEvaluator>(const Experiment& e, const std::atomic<bool>& interrupt)>;

// The "initial" cost scales: each term's magnitude at the start point.
void setInitialScales(Experiment& e);

// Runs one part: scales, optimizer, checkpoints, history, best.yaml and the
// simulation of the best. With a `bound_rule:` (experiment.h BoundRule) the
// part is a series of attempts, DIR/attempt_0, attempt_1, ...: each next one
// widens the variable's bounds and starts from the last optimum, while that
// optimum sits above threshold x its upper bound (at most max_repeats);
// DIR gets the last attempt's best.yaml, its simulation files and a
// summary.yaml whose `bound_rule:` block records every attempt. The cost
// scales ("initial") stay those of the first attempt. --resume resumes the
// attempt that was running (finished ones only re-write their files). `ranks` is only reported (summary.yaml). Exit
// status as runOptimizeJob; an error of the evaluator propagates with the
// state of the last checkpoint in its message.
int runJobPart(JobPart& part, const OptimizeJobOptions& o, const BatchEvaluatorMaker& makeEvaluator,
               int threads, int ranks);

// best.yaml of `best` in outDir (its model relative to DIR, or DIR/model.yaml
// for a changed model), the simulation files of the best and the measures'
// part of summary.yaml.
std::string writeBest(const std::string& outDir, const Experiment& e, Solution best,
                      const std::string& experimentFile, double* speed, std::string* status);

// An optimizer that takes the whole problem rather than a cost function (the
// collocation library registers `collocation`): runJobPart hands it the part
// when the experiment's optimizer `type:` names it. Returns the exit status.
using PartRunnerSignature = int(JobPart& part, const OptimizeJobOptions& o, int threads);

// Threads per process: the option, or all cores.
int threadsOf(const OptimizeJobOptions& o);

}  // namespace stride
