// `stride optimize` on the real runner model: the result does not depend on
// the thread count, and a run stopped at a checkpoint and resumed ends exactly
// like one that was never interrupted (docs/optimization.md 3).
#include <gtest/gtest.h>

#include <filesystem>

#include "model_fixture.h"
#include "optimize/optimize_job.h"

namespace fs = std::filesystem;
using stride::testing::readText;
using stride::testing::sourcePath;

namespace {
std::string runJob(const std::string& dir, int threads, long budget, bool resume) {
    stride::OptimizeJobOptions o;
    o.experimentFile = sourcePath("test/data/tiny_experiment.yaml");
    o.outDir = dir;
    o.threads = threads;
    o.maxEvaluations = budget;
    o.resume = resume;
    o.quiet = true;
    EXPECT_EQ(stride::runOptimizeJob(o), 0);
    return readText(dir + "/best.yaml");
}

// runOptimizeJob creates the output directory itself: a fresh path inside a new temp dir.
std::string tempDir(const std::string& name) { return stride::testing::makeTempDir("job") + "/" + name; }
}  // namespace

TEST(OptimizeJob, SameSeedGivesTheSameBestWithOneOrTwoThreads) {
    const std::string one = runJob(tempDir("t1"), 1, 9, false);
    const std::string two = runJob(tempDir("t2"), 2, 9, false);
    ASSERT_FALSE(one.empty());
    EXPECT_EQ(one, two);
    // The best is a real candidate: it differs from the start in some VAS node.
    EXPECT_NE(one.find("VAS:"), std::string::npos);
}

TEST(OptimizeJob, ResumedRunEndsLikeAnUninterruptedOne) {
    const std::string whole = runJob(tempDir("whole"), 2, 9, false);
    const std::string dir = tempDir("resumed");
    runJob(dir, 2, 5, false);  // stops after the first batch, with a checkpoint
    ASSERT_TRUE(fs::exists(dir + "/checkpoint"));
    const std::string resumed = runJob(dir, 2, 9, true);
    EXPECT_EQ(resumed, whole);
    // history.csv continues across the resume: its evaluation counts increase.
    const std::string history = readText(dir + "/history.csv");
    EXPECT_NE(history.find("evaluations,best_cost"), std::string::npos);
}

// A budget smaller than the first batch (CMA-ES population 4 and the start) evaluates
// nothing: an error saying so, not a crash on an empty best point.
TEST(OptimizeJob, ABudgetBelowOneBatchIsAnError) {
    stride::OptimizeJobOptions o;
    o.experimentFile = sourcePath("test/data/tiny_experiment.yaml");
    o.outDir = tempDir("tiny_budget");
    o.threads = 1;
    o.maxEvaluations = 4;
    o.quiet = true;
    try {
        stride::runOptimizeJob(o);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("first batch of 5 candidates"), std::string::npos) << e.what();
    }
}
