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
// and during the final simulation. The kill times are drawn from a seeded
// generator; the seed and the trial count are printed and can be set with
// STRIDE_KILL_SEED and STRIDE_KILL_TRIALS to repeat or extend a run.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

// Kills `pid` with SIGKILL after `delay`. True if it was still running then.
bool killAfter(pid_t pid, std::chrono::milliseconds delay) {
    const auto until = Clock::now() + delay;
    int raw = 0;
    while (Clock::now() < until) {
        if (::waitpid(pid, &raw, WNOHANG) == pid) return false;  // finished first
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (::waitpid(pid, &raw, WNOHANG) == pid) return false;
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

    const auto t0 = Clock::now();
    ASSERT_EQ(waitExitStatus(startOptimize(root + "/whole", false, log)), 0) << readText(log);
    const double wholeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    const std::string whole = readText(root + "/whole/best.yaml");
    ASSERT_FALSE(whole.empty());

    int killedRunning = 0, kills = 0, resumedFromCheckpoint = 0;
    std::uniform_real_distribution<double> fraction(0.0, 1.1);
    for (long trial = 0; trial < trials; ++trial) {
        const std::string dir = root + "/trial" + std::to_string(trial);
        // One or two kills (the second one kills a resumed run), then a resume to the end.
        const int killsThisTrial = 1 + static_cast<int>(rng() % 2);
        for (int k = 0; k < killsThisTrial; ++k) {
            const auto delay = std::chrono::milliseconds(static_cast<long>(fraction(rng) * wholeMs));
            const bool wasRunning = killAfter(startOptimize(dir, k > 0, log), delay);
            ++kills;
            killedRunning += wasRunning;
            std::printf("  trial %ld: kill %d after %ld ms%s\n", trial, k + 1, static_cast<long>(delay.count()),
                        wasRunning ? "" : " (the run had already finished)");
            if (fs::exists(dir)) expectOnlyWholeFiles(dir);
        }
        resumedFromCheckpoint += fs::exists(dir + "/checkpoint");
        ASSERT_EQ(waitExitStatus(startOptimize(dir, true, log)), 0) << readText(log);
        EXPECT_EQ(readText(dir + "/best.yaml"), whole) << "trial " << trial;
        expectOnlyWholeFiles(dir);
    }
    std::printf("kill-resume: %d kills (%d of a running job), %d resumes from a checkpoint, "
                "uninterrupted run %.0f ms\n",
                kills, killedRunning, resumedFromCheckpoint, wholeMs);
    // Most kills must hit a running job, or the test would not test anything.
    EXPECT_GE(killedRunning, kills / 2);
    fs::remove_all(root);
}
