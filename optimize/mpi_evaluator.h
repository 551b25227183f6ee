// Batches over MPI ranks (built only when Open MPI is found: STRIDE_HAVE_MPI).
//
// A group of ranks runs one optimization at a time: its rank 0, the leader,
// runs the optimizer and writes every file; the other ranks, the workers,
// each hold their own Systems (one RunnerEvaluator per thread, built from the
// same experiment file) and evaluate the candidates the leader sends them.
// The leader evaluates too, on its own threads, while its main thread hands
// out candidates one at a time to whichever rank or thread is free (dynamic,
// since simulations differ in cost; each rank holds one more than its threads
// while the batch has more left than slots, so no thread waits for a round
// trip) and places each result at its candidate's index, so the batch's
// results, and the whole run, do not depend on how many ranks or threads
// there are, nor on timing.
//
// Only the main thread of a process calls MPI (MPI_THREAD_FUNNELED). Waits
// poll with short sleeps instead of MPI's blocking calls, which spin and would
// take a core from the simulations of a rank sharing it.
//
// Failure: a candidate a worker holds longer than the rank timeout ends the
// batch with an error naming the rank (a hung or lost rank); the job then
// aborts every rank. A worker process that dies makes mpirun end the job.
// Either way the last checkpoint (written atomically between batches) is
// whole and resumes the run.
#pragma once
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "optimize/evaluator.h"
#include "optimize/optimize_job.h"

namespace stride {

class LocalEvaluators;
class Outbox;

// What the leader measured of the communication, for the benchmark and the
// report at the end of a run.
struct MpiStatistics {
    std::int64_t batches = 0;
    std::int64_t localCandidates = 0;
    std::int64_t remoteCandidates = 0;
    double batchSeconds = 0;           // wall time inside evaluate()
    double betweenBatchSeconds = 0;    // and between its calls (the optimizer, files)
    double mpiCallSeconds = 0;         // the leader's time inside MPI calls
    double mpiCallCpuSeconds = 0;      // the CPU time of those calls
    std::int64_t mpiCalls = 0;         // and their number
    double remoteOverheadSeconds = 0;  // per remote candidate: round trip minus its evaluation, summed
    double evaluationSeconds = 0;      // wall time of the evaluations themselves, on every rank, summed
    double evaluationCpuSeconds = 0;   // their CPU time (below the wall time when cores are shared)
};

class MpiBatchEvaluator : public BatchEvaluator {
public:
    // Starts optimization `part` of the job on every other rank of `comm`
    // (they must be in serveMpiLeader) and waits until each has built its
    // evaluators; throws if one could not. `e` must have its cost scales set
    // (they are sent, so every rank uses the leader's).
    MpiBatchEvaluator(MPI_Comm comm, std::size_t part, const Experiment& e, int threads,
                      double timeoutSeconds, const std::atomic<bool>& interrupt, bool quiet);
    // Ends the part on the workers (unless the run failed) and reports the
    // statistics unless quiet.
    ~MpiBatchEvaluator() override;
    MpiBatchEvaluator(const MpiBatchEvaluator&) = delete;
    MpiBatchEvaluator& operator=(const MpiBatchEvaluator&) = delete;

    void evaluate(const std::vector<std::vector<double>>& xs, std::vector<Evaluation>& out) override;
    int concurrency() const override;
    std::vector<std::string> partNames() const override { return partNames_; }
    const MpiStatistics& statistics() const { return stats_; }

private:
    struct InFlight {
        std::size_t index;
        std::chrono::steady_clock::time_point sent;
    };

    MPI_Comm comm_;
    int size_ = 1;
    double timeoutSeconds_;
    const std::atomic<bool>& interrupt_;
    bool quiet_;
    bool failed_ = false;
    std::unique_ptr<Outbox> outbox_;
    std::unique_ptr<LocalEvaluators> local_;
    std::vector<int> capacity_;  // per rank (index 0: the leader's threads)
    std::vector<std::string> partNames_;
    std::uint64_t batch_ = 0;
    std::optional<std::chrono::steady_clock::time_point> lastBatchEnd_;
    MpiStatistics stats_;
};

// The loop of a worker rank (rank > 0 of `comm`): builds `threads` evaluators
// for each part its leader starts, evaluates what it is sent, and returns when
// the leader says the job is over. `parts` are the job's optimizations, loaded
// on this rank.
void serveMpiLeader(MPI_Comm comm, std::vector<JobPart>& parts, int threads);

// Tell the workers of `comm` that the job is over (the leader, at the end).
void releaseMpiWorkers(MPI_Comm comm);

}  // namespace stride
