// Crash safety of `stride optimize`: a run killed with SIGKILL at a random
// moment (no handler runs, nothing is flushed) and then resumed with --resume
// ends with the same best.yaml, bit for bit, as a run that was never
// interrupted. And whatever a kill leaves behind is whole: every result file
// a reader can see parses (they are written to a temporary name and renamed,
// common/atomic_file.h), at worst with a stray hidden temporary beside them.
//
// The experiment (test/data/kill_resume_experiment.yaml) has cheap
// evaluations (every candidate falls within ~50 ms of simulated time) and a
// checkpoint every batch, so kills land before, between and after checkpoints
// and during the final simulation.
//
// A kill moment is progress plus a delay: a phase of the uninterrupted run
// (start-up to the first checkpoint, one checkpoint to the next, the last
// checkpoint to the end) among those the job still has ahead, and a time
// within that phase's length. The kill waits until the job's checkpoint shows
// the phase's start, so it hits a running job however fast the machine is at
// the moment. (A delay drawn from wall time alone missed many: a resumed job
// has less left, and the uninterrupted run was timed at another load.) Phase
// lengths are the shorter of two uninterrupted runs', so a load spike in one
// does not widen a window; a kill late in a job can still come after its end
// if the machine got faster since. The draws come from a seeded generator;
// the seed and the trial count are printed and can be set with
// STRIDE_KILL_SEED and STRIDE_KILL_TRIALS to repeat or extend a run.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "common/config.h"
#include "common/table.h"
#include "model_fixture.h"
#include "simulate/solution.h"

extern char** environ;

namespace fs = std::filesystem;
using stride::testing::readText;
using stride::testing::sourcePath;

namespace {

const std::string kExe = STRIDE_EXE;
using Clock = std::chrono::steady_clock;

long envOr(const char* name, long fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

// `stride optimize` of the fixture into `dir`, output to `log`; returns the pid.
pid_t startOptimize(const std::string& dir, bool resume, const std::string& log) {
    std::vector<std::string> args = {kExe, "optimize", sourcePath("test/data/kill_resume_experiment.yaml"),
                                     "-o", dir, "--threads", "2", "--quiet"};
    if (resume) args.push_back("--resume");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("posix_spawn failed");
    return pid;
}

int waitExitStatus(pid_t pid) {
    int raw = 0;
    while (::waitpid(pid, &raw, 0) < 0) {
        if (errno != EINTR) return -1;
    }
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
}

constexpr auto kPoll = std::chrono::milliseconds(2);

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// True once `pid` has ended (and is reaped); its exit status (as
// waitExitStatus) into `status` if given.
bool ended(pid_t pid, int* status = nullptr) {
    int raw = 0;
    if (::waitpid(pid, &raw, WNOHANG) != pid) return false;
    if (status) *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
    return true;
}

// How far a job in `dir` has got: the evaluations of its checkpoint, -1
// without one. The file is re-read only when it was replaced (it is written to
// a temporary name and renamed, so a reader sees the old or the new one whole).
class CheckpointWatch {
public:
    explicit CheckpointWatch(const std::string& dir) : path_(dir + "/checkpoint") {}
    long evaluations() {
        struct stat st {};
        if (::stat(path_.c_str(), &st) != 0) return evaluations_;
        if (st.st_ino != inode_ || st.st_mtim.tv_sec != mtime_.tv_sec || st.st_mtim.tv_nsec != mtime_.tv_nsec ||
            st.st_size != size_) {
            inode_ = st.st_ino;
            mtime_ = st.st_mtim;
            size_ = st.st_size;
            evaluations_ = stride::Config::loadFile(path_)["run"].integer("evaluations");
        }
        return evaluations_;
    }

private:
    std::string path_;
    ino_t inode_ = 0;
    timespec mtime_ {};
    off_t size_ = -1;
    long evaluations_ = -1;
};

// A stretch of the uninterrupted run: from the moment its checkpoint first
// showed `after` evaluations (-1: from the start of the process) to the next
// such moment or the end, `ms` long.
struct Phase {
    long after;
    double ms;
};

// Waits for the job `pid` writing to `dir` and returns its phases; its exit
// status into `status`.
std::vector<Phase> phasesOf(pid_t pid, const std::string& dir, int& status) {
    CheckpointWatch watch(dir);
    std::vector<Phase> phases = {{-1, 0.0}};
    const auto start = Clock::now();
    double phaseStart = 0;
    for (bool done = false; !done;) {
        done = ended(pid, &status);  // the last look at the checkpoint comes after the end
        const long e = watch.evaluations();
        const double now = msSince(start);
        if (e != phases.back().after) {
            phases.back().ms = now - phaseStart;
            phases.push_back({e, 0.0});
            phaseStart = now;
        }
        if (done) {
            phases.back().ms = now - phaseStart;
        } else {
            std::this_thread::sleep_for(kPoll);
        }
    }
    return phases;
}

// Phase by phase the shorter of two runs' phases (a checkpoint only one run
// was seen to show keeps its phase): a load spike in one run does not stretch
// a kill window past the end of a job.
std::vector<Phase> shorterPhases(const std::vector<Phase>& a, const std::vector<Phase>& b) {
    std::map<long, double> ms;
    for (const auto* run : {&a, &b})
        for (const Phase& p : *run) {
            const auto [it, added] = ms.emplace(p.after, p.ms);
            if (!added) it->second = std::min(it->second, p.ms);
        }
    std::vector<Phase> out;
    for (const auto& [after, length] : ms) out.push_back({after, length});
    return out;
}

// Kills `pid` with SIGKILL once its checkpoint (`watch`) shows `after`
// evaluations (at once for -1) and then `delay` has passed. True if it was
// still running then.
bool killAt(pid_t pid, CheckpointWatch& watch, long after, std::chrono::microseconds delay) {
    while (after >= 0 && watch.evaluations() < after) {
        if (ended(pid)) return false;  // finished first
        std::this_thread::sleep_for(kPoll);
    }
    const auto until = Clock::now() + delay;
    while (Clock::now() < until) {
        if (ended(pid)) return false;
        std::this_thread::sleep_for(std::min<Clock::duration>(kPoll, until - Clock::now()));
    }
    if (ended(pid)) return false;
    ::kill(pid, SIGKILL);
    waitExitStatus(pid);
    return true;
}

// Every file a reader sees in `dir` is whole; hidden temporaries are allowed.
void expectOnlyWholeFiles(const std::string& dir) {
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        const std::string path = entry.path().string();
        if (name[0] == '.') {
            EXPECT_NE(name.find(".tmp."), std::string::npos) << "unexpected hidden file " << path;
            continue;
        }
        SCOPED_TRACE(path);
        try {
            if (name == "checkpoint") {
                const stride::Config c = stride::Config::loadFile(path);
                EXPECT_TRUE(c.has("run") && c.has("state")) << "checkpoint without its run or state";
            } else if (name == "best.yaml") {
                stride::Solution::loadFile(path);
            } else if (name == "summary.yaml" || name == "model.yaml") {
                stride::Config::loadFile(path);
            } else if (name == "history.csv" || name == "stride.csv") {
                EXPECT_GT(stride::readCsv(path).numColumns(), 0u);
            } else if (name == "states.sto" || name == "outputs.sto") {
                stride::readSto(path);  // nRows and nColumns must match the data
            } else if (name == "INCOMPLETE") {
                // The marker of a killed run (common/run_directory.h): not whole, and it says so.
            } else {
                ADD_FAILURE() << "unexpected file " << path;
            }
        } catch (const std::exception& e) {
            ADD_FAILURE() << "a reader saw a broken file: " << e.what();
        }
    }
}

}  // namespace

TEST(KillResume, KilledAtRandomMomentsAndResumedEndsBitForBitLikeAnUninterruptedRun) {
    const long seed = envOr("STRIDE_KILL_SEED", 11);
    const long trials = envOr("STRIDE_KILL_TRIALS", 6);
    std::printf("kill-resume: seed %ld, %ld trials (STRIDE_KILL_SEED, STRIDE_KILL_TRIALS)\n", seed, trials);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const std::string root = stride::testing::makeTempDir("kill");
    const std::string log = root + "/log.txt";

    // Two uninterrupted runs: the result to compare with, and the phases to
    // draw kill moments from.
    std::vector<Phase> runPhases[2];
    std::string whole;
    for (int run = 0; run < 2; ++run) {
        const std::string dir = root + "/whole" + std::to_string(run);
        const auto t0 = Clock::now();
        int status = -1;
        runPhases[run] = phasesOf(startOptimize(dir, false, log), dir, status);
        ASSERT_EQ(status, 0) << readText(log);
        const std::string best = readText(dir + "/best.yaml");
        ASSERT_FALSE(best.empty());
        if (run == 0) whole = best;
        EXPECT_EQ(best, whole) << "two uninterrupted runs differ";
        ASSERT_GE(runPhases[run].size(), 3u) << "an uninterrupted run showed fewer than two checkpoints";
        std::printf("uninterrupted run %d: %.0f ms; start-up to the first checkpoint %.0f ms, %zu checkpoints, "
                    "the last one to the end %.0f ms\n",
                    run + 1, msSince(t0), runPhases[run].front().ms, runPhases[run].size() - 1,
                    runPhases[run].back().ms);
    }
    const std::vector<Phase> phases = shorterPhases(runPhases[0], runPhases[1]);

    int killedRunning = 0, kills = 0, resumedFromCheckpoint = 0;
    std::uniform_real_distribution<double> within(0.0, 1.0);
    for (long trial = 0; trial < trials; ++trial) {
        const std::string dir = root + "/trial" + std::to_string(trial);
        // One or two kills (the second one kills a resumed run), then a resume to the end.
        const int killsThisTrial = 1 + static_cast<int>(rng() % 2);
        for (int k = 0; k < killsThisTrial; ++k) {
            CheckpointWatch watch(dir);
            // The phases the job has ahead: its start, and those after the
            // checkpoint it resumes from. A resumed job's start (start-up,
            // then the work after its checkpoint) lasts at least as long as the
            // phase that follows that checkpoint, so that phase bounds it.
            const long resumedAt = watch.evaluations();
            std::vector<Phase> ahead = {phases.front()};
            for (const Phase& p : phases) {
                if (resumedAt >= 0 && p.after == resumedAt) ahead.front().ms = p.ms;
                if (p.after > resumedAt && p.after >= 0) ahead.push_back(p);
            }
            const Phase phase = ahead[rng() % ahead.size()];
            const auto delay = std::chrono::microseconds(static_cast<long>(within(rng) * phase.ms * 1000));
            const bool wasRunning = killAt(startOptimize(dir, k > 0, log), watch, phase.after, delay);
            ++kills;
            killedRunning += wasRunning;
            const std::string at =
                phase.after < 0 ? "its start" : "its checkpoint at " + std::to_string(phase.after) + " evaluations";
            std::printf("  trial %ld: kill %d %ld ms after %s%s\n", trial, k + 1,
                        static_cast<long>(delay.count() / 1000), at.c_str(),
                        wasRunning ? "" : " (the run had already finished)");
            if (fs::exists(dir)) expectOnlyWholeFiles(dir);
            if (!wasRunning) break;  // the job is done: a resume would only redo its end
        }
        resumedFromCheckpoint += fs::exists(dir + "/checkpoint");
        ASSERT_EQ(waitExitStatus(startOptimize(dir, true, log)), 0) << readText(log);
        EXPECT_EQ(readText(dir + "/best.yaml"), whole) << "trial " << trial;
        expectOnlyWholeFiles(dir);
        EXPECT_FALSE(fs::exists(dir + "/INCOMPLETE")) << "a finished run still marked incomplete";
    }
    std::printf("kill-resume: %d kills (%d of a running job), %d resumes from a checkpoint\n", kills, killedRunning,
                resumedFromCheckpoint);
    // Most kills must hit a running job, or the test would not test anything
    // (only a kill late in a job may come after its end).
    EXPECT_GE(killedRunning, kills / 2);
    fs::remove_all(root);
}
