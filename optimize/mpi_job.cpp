#include "optimize/mpi_job.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "common/input_error.h"
#include "optimize/mpi_evaluator.h"
#include "optimize/optimizer_registry.h"
#include "optimize/runner_evaluator.h"
#include "optimize/sweep.h"

namespace stride {

namespace {

// MPI for the lifetime of the job. Only each process's main thread calls MPI.
class MpiSession {
public:
    MpiSession() {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiSession() { MPI_Finalize(); }
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

// Say why, then end every rank: the others may be waiting for this one.
[[noreturn]] void abortJob(int rank, const char* prefix, const std::exception& ex, int status) {
    std::fprintf(stderr, "%s (rank %d): %s\n", prefix, rank, ex.what());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, status);
    std::abort();  // not reached
}

// How long a rank may hold a candidate (one it evaluates and one queued
// behind it): the option, or a generous multiple of the model's CPU-time cap
// per simulation, so that even oversubscribed cores stay within it.
double rankTimeoutFor(const OptimizeJobOptions& o, const Experiment& e) {
    if (o.rankTimeout > 0) return o.rankTimeout;
    SimulationSettings s;
    if (e.model.has("simulation")) s = SimulationSettings::fromConfig(e.model["simulation"]);
    return 60.0 + 10.0 * s.maxCpuSeconds;
}

}  // namespace

int runOptimizeJobOverMpi(const OptimizeJobOptions& o) {
    MpiSession mpi;
    const int rank = mpi.rank(), size = mpi.size();
    // One thread per rank unless asked: a rank per core is the usual layout.
    const int threads = o.threads > 0 ? o.threads : 1;

    // Every rank reads the job; a bad input ends it on every rank, reported
    // once (by rank 0 when it saw it, else by the lowest rank that did).
    std::vector<JobPart> parts;
    int status = 0;
    std::exception_ptr error;
    try {
        OptimizeJobOptions mine = o;
        mine.checkOutputDirectory = rank == 0;  // DIR is rank 0's to check (optimize_job.h)
        parts = loadJobParts(mine);
    } catch (const InputError&) {
        status = 2;
        error = std::current_exception();
    } catch (const std::exception&) {
        status = 1;
        error = std::current_exception();
    }
    int worst = 0, reporter = status ? rank : size;
    MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &reporter, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (worst != 0) {
        if (rank == reporter) {
            if (rank == 0) std::rethrow_exception(error);
            try {
                std::rethrow_exception(error);
            } catch (const std::exception& ex) {
                std::fprintf(stderr, "error (rank %d): %s\n", rank, ex.what());
            }
        }
        return worst;
    }

    // Groups of ranks, each running its share of the optimizations.
    std::size_t batchSize = 1;
    for (const JobPart& p : parts)
        batchSize = std::max(
            batchSize, makeOptimizer(p.experiment.optimizer)->candidatesPerBatch(p.experiment.dimension()));
    const RankGroups plan = planRankGroups(size, threads, batchSize, parts.size());
    const int group = plan.groupOfRank[static_cast<std::size_t>(rank)];
    MPI_Comm comm;
    MPI_Comm_split(MPI_COMM_WORLD, group, rank, &comm);
    int groupRank = 0, groupSize = 1;
    MPI_Comm_rank(comm, &groupRank);
    MPI_Comm_size(comm, &groupSize);
    if (rank == 0 && !o.quiet)
        std::fprintf(stderr,
                     "mpi: %d ranks x %d thread(s); %zu optimization(s) of up to %zu candidates per batch on "
                     "%d group(s) of ranks\n",
                     size, threads, parts.size(), batchSize, plan.groups);

    status = 0;
    if (groupRank == 0) {
        try {
            for (std::size_t i = static_cast<std::size_t>(group); i < parts.size();
                 i += static_cast<std::size_t>(plan.groups)) {
                const BatchEvaluatorMaker overRanks = [&, i](const Experiment& e,
                                                             const std::atomic<bool>& interrupt) {
                    return std::make_unique<MpiBatchEvaluator>(comm, i, e, threads, rankTimeoutFor(o, e),
                                                               interrupt, o.quiet);
                };
                status = runJobPart(parts[i], o, overRanks, threads, groupSize);
                if (status != 0) break;  // interrupted
            }
        } catch (const InputError& ex) {
            abortJob(rank, "error", ex, 2);
        } catch (const std::exception& ex) {
            abortJob(rank, "stride", ex, 1);
        }
        releaseMpiWorkers(comm);
    } else {
        try {
            serveMpiLeader(comm, parts, threads);
        } catch (const std::exception& ex) {
            abortJob(rank, "stride", ex, 1);
        }
    }
    MPI_Comm_free(&comm);
    MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return worst;
}

}  // namespace stride
