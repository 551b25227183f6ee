// The one optimizer interface: minimize f over the unit box [0,1]^n from a
// start point, within a budget, evaluating candidates in batches through a
// BatchEvaluator. Every optimizer is reproducible from its seed whatever the
// evaluator's thread count, checkpoints its full state as YAML text at
// intervals, and resumes from such a text to a bitwise identical end.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/config.h"
#include "optimize/evaluator.h"

namespace stride {

// Limits of one run; 0 means "no limit".
struct Budget {
    // Evaluations of the whole run, counted across resumes. An optimizer never
    // truncates a batch to fit (that would make the path depend on the budget),
    // so a run may end up to one batch short of this number.
    std::int64_t maxEvaluations = 0;
    // Wall time of this call (one session); a resumed run gets the time anew,
    // as a job on a cluster gets a new allocation.
    double maxSeconds = 0;
};

struct Progress {
    std::int64_t evaluations = 0;      // of the whole run
    double bestCost = 0;
    double evaluationsPerSecond = 0;   // in this session
    double elapsedSeconds = 0;         // in this session
    double secondsLeft = -1;           // by the budget at the current rate; -1 unknown
};

using ProgressCallback = std::function<void(const Progress&)>;
// Receives a complete checkpoint text; write it with writeFileAtomically
// (common/atomic_file.h). It may throw to abort the run.
using CheckpointWriter = std::function<void(const std::string& checkpointText)>;

struct CheckpointPolicy {
    CheckpointWriter write;           // empty: no checkpoints
    std::int64_t everyEvaluations = 0;  // 0: not by count
    double everySeconds = 0;            // 0: not by time
    // Checkpoints are taken between batches (the only point where the state
    // is consistent), and once more when the run ends, whatever stopped it.
};

struct RunSettings {
    std::vector<double> start;  // in [0,1]^n; may be empty when resuming
    std::uint64_t seed = 1;     // ignored when resuming (the RNG state is in the checkpoint)
    Budget budget;
    // Common stop rule: stop once the best cost is <= this. Optimizer-specific
    // rules (temperature EPS, CMA-ES tolerances, NLopt tolerances) are options.
    double targetCost = -std::numeric_limits<double>::infinity();

    ProgressCallback onProgress;
    double progressEverySeconds = 1.0;  // progress is also reported once at the end

    CheckpointPolicy checkpoint;
    // A checkpoint to resume from (for example Config::loadFile(path)); its
    // errors name the file, line and key.
    std::optional<Config> resume;

    // Set (for example by a signal handler) to stop after the current batch.
    const std::atomic<bool>* interrupt = nullptr;
};

enum class StopReason {
    Converged,       // the optimizer's own stop rule (detail says which)
    TargetReached,   // best cost <= targetCost (or NLopt's stopval)
    MaxEvaluations,
    MaxTime,
    Interrupted,
};
const char* toString(StopReason r);

// Throws std::invalid_argument unless x is non-empty, finite and in [0,1]^n.
void checkUnitBoxPoint(const std::vector<double>& x, const char* what);

struct OptimizationResult {
    std::vector<double> bestX;
    double bestCost = std::numeric_limits<double>::infinity();
    Evaluation bestEvaluation;    // the full evaluation of bestX (parts, status)
    std::int64_t evaluations = 0; // of the whole run, across resumes
    StopReason reason = StopReason::Converged;
    std::string detail;           // human-readable, e.g. "tol_fun: ..."
    // The optimizer's own convergence figures for the summary's
    // `optimization:` block (gradient norm, violations, ...): key, YAML value.
    std::vector<std::pair<std::string, std::string>> report;
    bool infeasible = false;      // a constrained run that ended outside its constraints
};

class Optimizer {
public:
    virtual ~Optimizer() = default;
    // The registry name ("cmaes", ...), also written into checkpoints.
    virtual std::string name() const = 0;
    // Canonical text of the options; a checkpoint only resumes under the
    // same options.
    virtual std::string optionsText() const = 0;
    // The candidates of a batch on a problem of this dimension (before
    // any restart grows it): how many evaluations can run at once, so how many
    // ranks and threads one optimization can use.
    virtual std::size_t candidatesPerBatch(std::size_t dimension) const {
        (void)dimension;
        return 1;
    }
    // The candidates of the first batch: the fewest evaluations a run can do
    // (CMA-ES adds its start point to its first generation).
    virtual std::size_t firstBatchSize(std::size_t dimension) const { return candidatesPerBatch(dimension); }
    // Exceptions of the evaluator or the checkpoint writer propagate; the last
    // checkpoint written stays valid to resume from.
    virtual OptimizationResult minimize(BatchEvaluator& evaluator, const RunSettings& settings) = 0;
};

}  // namespace stride
