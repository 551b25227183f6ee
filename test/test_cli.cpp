// The `stride` command as a user runs it: exit status 0 on success and 2 on
// bad input, with a message that names the file, the line and the key
// (app/main.cpp). Bad inputs must be reported before any simulation runs.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test/cli_support.h"

namespace fs = std::filesystem;
using stride::testing::CliResult;
using stride::testing::lineOf;
using stride::testing::readText;
using stride::testing::replaced;
using stride::testing::writeText;

namespace {

const std::string kSource = STRIDE_SOURCE_DIR;

class Cli : public stride::testing::CliTest {
protected:
    // The shipped test solution with its model given by absolute path, so a
    // copy works from the temporary folder.
    std::string solutionText() const {
        return replaced(readText(kSource + "/test/data/run_solution.yaml"), "model: ../../models/runner2d.yaml",
                        "model: " + kSource + "/models/runner2d.yaml");
    }
    // A bad input: exit status 2, a message with "FILE:LINE:" (one of `lines`)
    // and "key 'KEY'", and no output files (nothing was simulated).
    void expectBadInput(const CliResult& r, const std::string& file, std::vector<int> lines, const std::string& key,
                        const std::string& alsoMentions = "") const {
        EXPECT_EQ(r.status, 2) << "stderr: " << r.err;
        bool found = false;
        for (int line : lines) found = found || r.err.find(file + ":" + std::to_string(line) + ":") != std::string::npos;
        EXPECT_TRUE(found) << "expected " << file << ":" << lines.front() << ": in stderr: " << r.err;
        EXPECT_NE(r.err.find("key '" + key + "'"), std::string::npos) << "expected key '" << key << "' in: " << r.err;
        if (!alsoMentions.empty())
            EXPECT_NE(r.err.find(alsoMentions), std::string::npos) << "expected '" << alsoMentions << "' in: " << r.err;
        EXPECT_FALSE(fs::exists(dir_ + "/out/states.sto"));
        EXPECT_FALSE(fs::exists(dir_ + "/out/best.yaml"));
    }
};

}  // namespace

// ------------------------------------------------------------ stride model check

TEST_F(Cli, ModelCheckOfTheShippedModel) {
    const CliResult r = stride("model check models/runner2d.yaml");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("continuous states: 58"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("total mass: 61.0 kg"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("model check: ok"), std::string::npos) << r.out;
}

TEST_F(Cli, UsageErrorsExitWithStatus2) {
    EXPECT_EQ(stride("").status, 2);
    EXPECT_EQ(stride("frobnicate").status, 2);
    EXPECT_EQ(stride("simulate").status, 2);
    EXPECT_EQ(stride("simulate test/data/run_solution.yaml").status, 2);  // no -o
    EXPECT_EQ(stride("simulate test/data/run_solution.yaml -o " + dir_ + "/out --bogus").status, 2);
    EXPECT_EQ(stride("simulate test/data/run_solution.yaml -o " + dir_ + "/out --integrator bogus").status, 2);
    EXPECT_EQ(stride("bench --bogus").status, 2);
    EXPECT_EQ(stride("help").status, 0);
}

// ------------------------------------------------------------ stride bench

// A short bench (one repeat, a looser reference): the table, then one JSON
// object as the last line with the keys the speed issue names, and ratios
// that say the default is faster than the RK-Merson baseline and accurate.
TEST_F(Cli, BenchPrintsATableThenOneJsonLine) {
    const CliResult r = stride("bench --repeat 1 --thread-runs 1 --thread-rounds 1 --reference-accuracy 1e-6 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto lastLine = r.out.substr(r.out.rfind('{'));
    for (const char* key : {"sim_seconds", "baseline_realtime_factor", "realtime_factor", "speedup_vs_baseline",
                            "threads2_throughput_ratio", "max_angle_rms_error_deg", "max_grf_rms_error_bw",
                            "speed_rel_error", "cot_rel_error"})
        EXPECT_NE(lastLine.find(std::string("\"") + key + "\": "), std::string::npos) << key << " in " << lastLine;
    EXPECT_EQ(lastLine.back(), '\n');
    EXPECT_NE(r.out.find("baseline"), std::string::npos);
    auto value = [&](const std::string& key) {
        const auto p = lastLine.find("\"" + key + "\": ");
        return std::stod(lastLine.substr(p + key.size() + 4));
    };
    EXPECT_GT(value("speedup_vs_baseline"), 3.0);
    EXPECT_LT(value("max_angle_rms_error_deg"), 0.5);
    EXPECT_LT(value("max_grf_rms_error_bw"), 0.02);
}

// ------------------------------------------------------------ stride simulate

TEST_F(Cli, SimulateWritesTheFourFiles) {
    const CliResult r = stride("simulate test/data/run_solution.yaml -o " + dir_ + "/out");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"states.sto", "outputs.sto", "stride.csv", "summary.yaml"})
        EXPECT_TRUE(fs::exists(dir_ + "/out/" + f)) << f;
    EXPECT_NE(readText(dir_ + "/out/summary.yaml").find("status: ok"), std::string::npos);
    EXPECT_NE(r.out.find("status ok"), std::string::npos) << r.out;
}

TEST_F(Cli, SimulateUnknownModelFileNamesTheSolutionLineAndKey) {
    const std::string text = replaced(solutionText(), "model: " + kSource + "/models/runner2d.yaml",
                                      "model: no_such_model.yaml");
    const std::string path = write("solution.yaml", text);
    const CliResult r = stride("simulate " + path + " -o " + dir_ + "/out");
    expectBadInput(r, path, {lineOf(text, "model:")}, "model", "no_such_model.yaml");
}

TEST_F(Cli, SimulateMissingExcitationForAMuscle) {
    const std::string full = solutionText();
    const auto from = full.find("  VAS:");
    const std::string text = full.substr(0, from) + full.substr(full.find('\n', from) + 1);
    const std::string path = write("solution.yaml", text);
    const CliResult r = stride("simulate " + path + " -o " + dir_ + "/out");
    // The key's line, or the first line of its block (where yaml-cpp marks a block map).
    expectBadInput(r, path, {lineOf(text, "excitations:"), lineOf(text, "excitations:") + 1}, "excitations", "VAS");
}

TEST_F(Cli, SimulateExcitationForAnUnknownMuscle) {
    const std::string text = solutionText() + "  XYZ: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, "
                                              "0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]\n";
    const std::string path = write("solution.yaml", text);
    const CliResult r = stride("simulate " + path + " -o " + dir_ + "/out");
    expectBadInput(r, path, {lineOf(text, "  XYZ:")}, "excitations.XYZ", "XYZ");
}

TEST_F(Cli, SimulateExcitationNodeOutsideZeroOne) {
    const std::string text = replaced(solutionText(), "VAS: [0.398, 0.398, 0.385, 0.358",
                                      "VAS: [0.398, 0.398, 0.385, 1.5");
    const std::string path = write("solution.yaml", text);
    const CliResult r = stride("simulate " + path + " -o " + dir_ + "/out");
    expectBadInput(r, path, {lineOf(text, "  VAS:")}, "excitations.VAS[3]", "1.5");
    const std::string neg = replaced(solutionText(), "TA: [0.3,", "TA: [-0.01,");
    const std::string p2 = write("solution2.yaml", neg);
    expectBadInput(stride("simulate " + p2 + " -o " + dir_ + "/out"), p2, {lineOf(neg, "  TA:")}, "excitations.TA[0]");
}

TEST_F(Cli, SimulateNonPositiveStrideDuration) {
    for (const char* value : {"0", "-0.7"}) {
        const std::string text = replaced(solutionText(), "stride_duration: 0.7", std::string("stride_duration: ") + value);
        const std::string path = write("solution.yaml", text);
        const CliResult r = stride("simulate " + path + " -o " + dir_ + "/out");
        expectBadInput(r, path, {lineOf(text, "stride_duration:")}, "stride_duration");
    }
}

// ------------------------------------------------------------ stride optimize

namespace {
std::string experimentText(const std::string& extra, const std::string& variables, const std::string& cost) {
    return "name: bad_input\n"
           "start: " + kSource + "/test/data/run_solution.yaml\n" + extra +
           "variables:\n" + variables +
           "cost:\n" + cost +
           "optimizer: {type: cmaes}\n"
           "budget: {evaluations: 2}\n";
}
const std::string kGoodVariables = "  initial_speeds: {hip_r: [-300, 100]}\n";
const std::string kGoodCost = "  - {type: MinAct}\n";
}  // namespace

TEST_F(Cli, OptimizeUnknownObjectiveType) {
    const std::string text = experimentText("", kGoodVariables, "  - {type: MinAct}\n  - {type: MinActt, weight: 0.1}\n");
    const std::string path = write("experiment.yaml", text);
    const CliResult r = stride("optimize " + path + " -o " + dir_ + "/out --threads 1 --budget 2");
    expectBadInput(r, path, {lineOf(text, "MinActt")}, "cost[1].type", "MinActt");
}

TEST_F(Cli, OptimizeBoundWithLowerAboveUpper) {
    const std::string text = experimentText("", "  initial_speeds: {hip_r: [100, -300]}\n", kGoodCost);
    const std::string path = write("experiment.yaml", text);
    const CliResult r = stride("optimize " + path + " -o " + dir_ + "/out --threads 1 --budget 2");
    expectBadInput(r, path, {lineOf(text, "hip_r")}, "variables.initial_speeds.hip_r");
}

TEST_F(Cli, OptimizeUnknownModelParameterInModelChanges) {
    const std::string text =
        experimentText("model_changes: [{muscles: all, set: {vmaxx: 10}}]\n", kGoodVariables, kGoodCost);
    const std::string path = write("experiment.yaml", text);
    const CliResult r = stride("optimize " + path + " -o " + dir_ + "/out --threads 1 --budget 2");
    expectBadInput(r, path, {lineOf(text, "model_changes:")}, "model_changes[0].set.vmaxx", "vmaxx");
}

// ------------------------------------------------------------ stride stability

TEST_F(Cli, StabilityUsageAndOptionErrorsExitWithStatus2BeforeAnySimulation) {
    const std::string out = dir_ + "/out";
    EXPECT_EQ(stride("stability").status, 2);
    EXPECT_EQ(stride("stability test/data/run_solution.yaml").status, 2);  // no -o
    struct Case {
        std::string options, key;
    };
    const std::vector<Case> cases = {
        {"--perturb 0.1,abc", "--perturb"},
        {"--perturb 0.1,", "--perturb"},
        {"--steps -1", "--steps"},
        {"--steps 2.5", "--steps"},
        {"--threads many", "--threads"},
        {"--states muscles", "--states"},
        {"--fd-step 0", "--fd-step"},
        {"--accuracy 2", "--accuracy"},
        {"--integrator rk_nope", "--integrator"},
        {"--perturb-variable q.trunk_x", "--perturb-variable"},  // not a section variable (excluded)
        {"--bogus", "--bogus"},
    };
    for (const auto& c : cases) {
        const CliResult r = stride("stability test/data/run_solution.yaml -o " + out + " " + c.options);
        EXPECT_EQ(r.status, 2) << c.options << ": " << r.err;
        EXPECT_NE(r.err.find("'" + c.key + "'"), std::string::npos) << c.options << ": " << r.err;
        EXPECT_FALSE(fs::exists(out + "/summary.yaml")) << c.options;
    }
}

TEST_F(Cli, StabilityBadSolutionNamesTheFileLineAndKey) {
    EXPECT_EQ(stride("stability no_such_solution.yaml -o " + dir_ + "/out").status, 2);
    const std::string text = replaced(solutionText(), "VAS: [0.398, 0.398, 0.385, 0.358",
                                      "VAS: [0.398, 0.398, 0.385, 1.5");
    const std::string path = write("solution.yaml", text);
    const CliResult r = stride("stability " + path + " -o " + dir_ + "/out");
    expectBadInput(r, path, {lineOf(text, "  VAS:")}, "excitations.VAS[3]", "1.5");
    EXPECT_FALSE(fs::exists(dir_ + "/out/summary.yaml"));
}

TEST_F(Cli, NumericOptionsMustBeNumbersInRange) {
    const std::string run = "optimize test/data/tiny_experiment.yaml -o " + dir_ + "/out ";
    for (const std::string bad : {"--threads abc", "--threads 2x", "--threads -1", "--budget 1.5", "--budget -3",
                                  "--seconds nan", "--seconds 0"}) {
        const CliResult r = stride(run + bad);
        EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
        const std::string option = bad.substr(0, bad.find(' '));
        EXPECT_NE(r.err.find("option '" + option + "'"), std::string::npos) << bad << ": " << r.err;
    }
    const CliResult r = stride("simulate test/data/run_solution.yaml -o " + dir_ + "/out --accuracy fast");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("option '--accuracy'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ + "/out/best.yaml"));
}

// ------------------------------------------------------------ output directories

namespace {
// A job that would run for hours, so that a check made only when the first
// result is written (rather than before any work) shows up as a timeout.
const std::string kLongJob = "optimize test/data/tiny_experiment.yaml --budget 1000000 --seconds 1000000 --threads 1";
}  // namespace

// An output directory that cannot be created or written is a failed write
// (exit 1) naming it, given before any evaluation. (CI runs as root, whom permission
// bits do not stop: these paths fail for root too.)
TEST_F(Cli, UnwritableOutputDirectoryIsReportedBeforeAnyWork) {
    const std::string file = write("a_file", "not a directory\n");
    for (const std::string out : {std::string("/proc/stride_out"), file + "/out", std::string("/sys/stride_out")}) {
        const auto t0 = std::chrono::steady_clock::now();
        const CliResult r = stride(kLongJob + " -o " + out);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(r.status, 1) << out << ": " << r.err;
        EXPECT_NE(r.err.find("stride: cannot write '"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(out.substr(0, out.rfind('/'))), std::string::npos) << r.err;
        EXPECT_LT(seconds, 30.0) << out;
    }
    const CliResult sim = stride("simulate test/data/run_solution.yaml -o /proc/stride_out");
    EXPECT_EQ(sim.status, 1) << sim.err;
    EXPECT_NE(sim.err.find("/proc/stride_out"), std::string::npos) << sim.err;
}

// A full file system: the directory can be created (tmpfs and ext4 allow that
// without free blocks) but not a file's bytes. The probe write finds it first.
// Needs a tmpfs mount, so it runs as root (as CI does) and is skipped otherwise.
TEST_F(Cli, FullOutputFileSystemIsReportedBeforeAnyWork) {
    const std::string mnt = dir_ + "/full";
    fs::create_directory(mnt);
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << ")";
    {
        std::ofstream fill(mnt + "/fill", std::ios::binary);
        const std::string block(4096, 'x');
        for (int i = 0; i < 64 && fill; ++i) fill << block;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const CliResult r = stride(kLongJob + " -o " + mnt + "/out");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const CliResult sim = stride("simulate test/data/run_solution.yaml -o " + mnt + "/sim");
    ::umount(mnt.c_str());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(mnt + "/out"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_LT(seconds, 30.0);
    EXPECT_EQ(sim.status, 1) << sim.err;
    EXPECT_NE(sim.err.find("No space left on device"), std::string::npos) << sim.err;
}
