// The exit-code promise of `stride`, one test per class of defect: settings
// outside their bounds (the same for `model check`, `simulate`, experiments
// and options), malformed options, a step that never lands, run directories
// (refused, replaced, never half one run and half another), resume of a
// changed experiment, and `--help` in step with the README. Exit status 2 is
// bad input (the message names the file and key, or the option), 1 a failure
// while running, never a signal.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "simulate/setting_bounds.h"
#include "test/cli_support.h"

namespace fs = std::filesystem;
using stride::testing::CliResult;
using stride::testing::lineOf;
using stride::testing::readText;
using stride::testing::replaced;

namespace {

class ExitCodes : public stride::testing::CliTest {
protected:
    void expectBadInput(const CliResult& r, const std::string& mentions, const std::string& what) const {
        EXPECT_EQ(r.status, 2) << what << ": " << r.err;
        EXPECT_NE(r.err.find(mentions), std::string::npos) << what << ": expected '" << mentions << "' in: " << r.err;
    }
    // The tiny experiment of test/data, copied into the test folder with its
    // start given by absolute path, `from` replaced by `to`.
    std::string experiment(const std::string& name, const std::string& from = "", const std::string& to = "") const {
        std::string text = replaced(readText(source() + "/test/data/tiny_experiment.yaml"), "start: run_solution.yaml",
                                    "start: " + source() + "/test/data/run_solution.yaml");
        if (!from.empty()) text = replaced(text, from, to);
        return write(name, text);
    }
};

}  // namespace

// One checker: every bad setting of a model's simulation: block is refused by
// `model check` exactly as by `simulate` (same key, same line), before any
// output directory exists.
TEST_F(ExitCodes, SettingBoundsAreSharedByModelCheckAndSimulate) {
    const struct {
        const char* key;
        const char* value;
    } cases[] = {{"accuracy", "0"},          {"accuracy", "1"},           {"integrator", "ros9"},
                 {"max_cpu_seconds", "-1"},  {"max_step", "0"},           {"max_steps", "0"},
                 {"sample_interval", "0"},   {"sample_interval", "1e-10"}, {"sample_interval", "10"},
                 {"smooth_jacobian_steps", "0"}};
    for (const auto& c : cases) {
        const std::string model = modelWith(c.key, c.value);
        const int line = lineOf(readText(model), std::string("  ") + c.key + ": " + c.value);
        const std::string where = model + ":" + std::to_string(line) + ": key 'simulation." + c.key + "'";
        expectBadInput(stride("model check " + model), where, std::string("model check, ") + c.key + " " + c.value);
        const std::string solution = solutionFor(model);
        expectBadInput(stride("simulate " + solution + " -o " + dir_ + "/out"), where,
                       std::string("simulate, ") + c.key + " " + c.value);
        EXPECT_FALSE(fs::exists(dir_ + "/out")) << "bad input left an output directory";
    }
}

// The same bounds hold for the options and an experiment's simulation: block:
// nothing reaches Simbody that it would assert on (accuracy < 1).
TEST_F(ExitCodes, SettingBoundsHoldForOptionsAndExperiments) {
    const std::string sol = "test/data/run_solution.yaml";
    expectBadInput(stride("simulate " + sol + " -o " + dir_ + "/o --integrator rk_merson --accuracy 1"),
                   "option '--accuracy'", "simulate --accuracy 1");
    expectBadInput(stride("stability " + sol + " -o " + dir_ + "/o --accuracy 1"), "option '--accuracy'",
                   "stability --accuracy 1");
    expectBadInput(stride("bench " + sol + " --reference-accuracy 2"), "option '--reference-accuracy'",
                   "bench --reference-accuracy 2");
    expectBadInput(stride("bench " + sol + " --reference-accuracy 0"), "option '--reference-accuracy'",
                   "bench --reference-accuracy 0");
    const std::string e = experiment("accuracy.yaml", "seed: 3", "seed: 3\nsimulation: {accuracy: 1}");
    const std::string where = e + ":" + std::to_string(lineOf(readText(e), "simulation:")) + ": key 'simulation.accuracy'";
    expectBadInput(stride("optimize " + e + " -o " + dir_ + "/o"), where,
                   "experiment simulation.accuracy 1");
    // A solution's numbers, too: a vertical speed of 1000 m/s is no start of a step.
    const std::string fastSolution = solutionFor(source() + "/models/runner2d.yaml");
    const std::string bad = write("fast.yaml", replaced(readText(fastSolution), "trunk_velocity: [3.5, -0.3]",
                                                        "trunk_velocity: [3.3, 1000]"));
    expectBadInput(stride("simulate " + bad + " -o " + dir_ + "/o"), "key 'initial.trunk_velocity[1]'",
                   "trunk_velocity 1000");
    EXPECT_FALSE(fs::exists(dir_ + "/o"));
}

// A step that never lands is a reported failure, not `status: ok` with a
// stride length: thrown upwards at 9 m/s, the runner is still rising at the
// end of the step.
TEST_F(ExitCodes, AStepThatNeverLandsIsAFailureStatus) {
    const std::string sol = solutionFor(source() + "/models/runner2d.yaml");
    const std::string up = write("up.yaml", replaced(readText(sol), "trunk_velocity: [3.5, -0.3]", "trunk_velocity: [3.3, 9]"));
    const CliResult r = stride("simulate " + up + " -o " + dir_ + "/up");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string summary = readText(dir_ + "/up/summary.yaml");
    EXPECT_NE(summary.find("status: no_ground_contact"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("status: ok"), std::string::npos);
}

// One parser for every option: a number is whole (where counted), finite and
// in range, or exit 2 naming the option, before any work.
TEST_F(ExitCodes, MalformedOrOutOfRangeOptionsAreInputErrorsNamingTheOption) {
    const std::string sol = "test/data/run_solution.yaml";
    const std::string exp = experiment("tiny.yaml");
    const struct {
        std::string args, option;
    } cases[] = {
        {"bench " + sol + " --repeat abc", "--repeat"},
        {"bench " + sol + " --repeat 1x", "--repeat"},
        {"bench " + sol + " --repeat -5", "--repeat"},
        {"bench " + sol + " --repeat 99999999999", "--repeat"},
        {"bench " + sol + " --thread-runs abc", "--thread-runs"},
        {"bench " + sol + " --thread-rounds 0", "--thread-rounds"},
        {"bench " + sol + " --accuracy nan", "--accuracy"},
        {"bench " + sol + " --accuracy abc", "--accuracy"},
        {"bench " + sol + " --max-step 0", "--max-step"},
        {"bench " + sol + " --smooth-jacobian-steps -3", "--smooth-jacobian-steps"},
        {"optimize " + exp + " -o " + dir_ + "/o --rank-timeout abc", "--rank-timeout"},
        {"optimize " + exp + " -o " + dir_ + "/o --rank-timeout 1e400", "--rank-timeout"},
        {"optimize " + exp + " -o " + dir_ + "/o --rank-timeout -5", "--rank-timeout"},
        {"optimize " + exp + " -o " + dir_ + "/o --rank-timeout nan", "--rank-timeout"},
        {"optimize " + exp + " -o " + dir_ + "/o --budget 0", "--budget"},
        {"optimize " + exp + " -o " + dir_ + "/o --budget 1", "--budget"},  // below the first batch of 5
        {"optimize " + exp + " -o " + dir_ + "/o --threads 100000", "--threads"},
        {"optimize " + exp + " -o " + dir_ + "/o --threads", "--threads"},
        {"simulate " + sol + " -o " + dir_ + "/o --accuracy fast", "--accuracy"},
        {"simulate " + sol + " -o " + dir_ + "/o --bogus", "--bogus"},
        {"stability " + sol + " -o " + dir_ + "/o --threads x", "--threads"},
        {"stability " + sol + " -o " + dir_ + "/o --steps 2.5", "--steps"},
    };
    for (const auto& c : cases) {
        expectBadInput(stride(c.args), "option '" + c.option + "'", c.args);
        EXPECT_FALSE(fs::exists(dir_ + "/o")) << c.args << " left an output directory";
    }
    EXPECT_EQ(stride("simulate " + sol).status, 2);  // no -o
}

TEST_F(ExitCodes, EveryCommandHasHelpAndTheProgramAVersion) {
    for (const std::string c : {"model check", "simulate", "optimize", "stability", "bench"}) {
        const CliResult r = stride(c + " --help");
        EXPECT_EQ(r.status, 0) << c << ": " << r.err;
        EXPECT_EQ(r.out.rfind("usage: stride " + c, 0), 0u) << r.out;
        EXPECT_NE(r.out.find("--help"), std::string::npos);
    }
    const CliResult v = stride("--version");
    EXPECT_EQ(v.status, 0);
    for (const char* lib : {"stride ", "Simbody ", "NLopt ", "yaml-cpp "})
        EXPECT_NE(("\n" + v.out).find(std::string("\n") + lib), std::string::npos) << v.out;
}

// The README's synopsis block lists, for every command of `stride help`,
// exactly the synopsis its --help prints (options added to one and not the
// other fail here).
TEST_F(ExitCodes, HelpAndTheReadmeSynopsisListTheSameOptions) {
    const std::string readme = readText(source() + "/README.md");
    const auto section = readme.find("## The `stride` command");
    ASSERT_NE(section, std::string::npos);
    const auto begin = readme.find("```sh\n", section), end = readme.find("```\n", begin + 6);
    ASSERT_NE(begin, std::string::npos);
    std::istringstream block(readme.substr(begin + 6, end - begin - 6));
    std::vector<std::string> synopses;
    for (std::string line; std::getline(block, line);) {
        if (line.rfind("stride ", 0) != 0 || line.rfind("stride --", 0) == 0) continue;
        const auto comment = line.find("  #");
        if (comment != std::string::npos) line = line.substr(0, comment);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        synopses.push_back(line);
    }
    const CliResult help = stride("help");
    ASSERT_EQ(help.status, 0);
    std::istringstream commands(help.out.substr(help.out.find("commands:")));
    int checked = 0;
    for (std::string line; std::getline(commands, line);) {
        if (line.rfind("  stride ", 0) != 0) continue;
        // "  stride model check   summary": the command is the words before two spaces.
        const std::string command = line.substr(9, line.find("  ", 9) - 9);
        const CliResult r = stride(command + " --help");
        ASSERT_EQ(r.status, 0) << command;
        const std::string synopsis = r.out.substr(7, r.out.find('\n') - 7);  // after "usage: "
        EXPECT_NE(std::find(synopses.begin(), synopses.end(), synopsis), synopses.end())
            << "README.md's synopsis block lacks (or differs from):\n" << synopsis;
        ++checked;
    }
    EXPECT_GE(checked, 5);
    EXPECT_EQ(checked, static_cast<int>(synopses.size())) << "README lists a command `stride help` does not";
}

// A run directory is one whole run: an existing one is refused unless
// --force (which replaces its files) or --resume; bad input creates none.
TEST_F(ExitCodes, RunDirectoriesAreRefusedReplacedOrResumedNeverMixed) {
    const std::string sol = "test/data/run_solution.yaml";
    const std::string out = dir_ + "/run";
    ASSERT_EQ(stride("simulate " + sol + " -o " + out).status, 0);
    stride::testing::writeText(out + "/summary.yaml", "status: from an earlier run\n");
    const CliResult again = stride("simulate " + sol + " -o " + out);
    expectBadInput(again, "--force", "a second simulate into the same directory");
    EXPECT_EQ(readText(out + "/summary.yaml"), "status: from an earlier run\n") << "a refused run changed files";
    ASSERT_EQ(stride("simulate " + sol + " -o " + out + " --force").status, 0);
    EXPECT_NE(readText(out + "/summary.yaml").find("status: ok"), std::string::npos);
    EXPECT_FALSE(fs::exists(out + "/INCOMPLETE"));

    // Bad input leaves no directory; a missing parent is created only for a run.
    EXPECT_EQ(stride("simulate no_such_solution.yaml -o " + dir_ + "/a/b").status, 2);
    EXPECT_FALSE(fs::exists(dir_ + "/a/b"));
    // A failed write is a failure while running (1), naming the path.
    stride::testing::writeText(dir_ + "/file", "");
    const CliResult w = stride("simulate " + sol + " -o " + dir_ + "/file/sub");
    EXPECT_EQ(w.status, 1) << w.err;
    EXPECT_NE(w.err.find(dir_ + "/file"), std::string::npos) << w.err;

    // optimize: INCOMPLETE until done; --resume without a checkpoint says so.
    const std::string e = experiment("tiny.yaml");
    const CliResult fresh = stride("optimize " + e + " -o " + dir_ + "/opt --threads 1 --budget 5 --resume --quiet");
    ASSERT_EQ(fresh.status, 0) << fresh.err;
    EXPECT_NE(fresh.err.find("starting fresh"), std::string::npos) << fresh.err;
    EXPECT_FALSE(fs::exists(dir_ + "/opt/INCOMPLETE"));
    EXPECT_TRUE(fs::exists(dir_ + "/opt/best.yaml"));
    expectBadInput(stride("optimize " + e + " -o " + dir_ + "/opt --threads 1 --budget 5 --quiet"), "--force",
                   "a second optimize into the same directory");
}

// --resume continues only the problem the checkpoint was written for: a
// changed seed, weight, bound or model is an input error naming the change;
// the same experiment resumes, and stale temporaries of killed writes go.
TEST_F(ExitCodes, ResumeOfAChangedExperimentIsRefusedNamingTheChange) {
    const std::string out = dir_ + "/opt";
    const std::string e = experiment("tiny.yaml");
    ASSERT_EQ(stride("optimize " + e + " -o " + out + " --threads 1 --budget 5 --quiet").status, 0);
    ASSERT_NE(readText(out + "/checkpoint").find("problem:"), std::string::npos);
    const struct {
        std::string from, to, part;
    } changes[] = {
        {"seed: 3", "seed: 4", "section.seed"},
        {"{type: MinAct, weight: 1}", "{type: MinAct, weight: 2}", "section.cost"},
        {"excitations: {muscles: [VAS]}", "excitations: {muscles: [VAS], bounds: [0.1, 0.9]}", "variables"},
        {"seed: 3", "seed: 3\nmodel_changes:\n  - {muscles: all, scale: {vmax: 1.1}}", "model"},
    };
    for (const auto& c : changes) {
        const std::string changed = experiment("tiny.yaml", c.from, c.to);
        const CliResult r = stride("optimize " + changed + " -o " + out + " --threads 1 --budget 9 --resume --quiet");
        expectBadInput(r, c.part, c.from + " -> " + c.to);
        EXPECT_FALSE(fs::exists(out + "/INCOMPLETE")) << "a refused resume marked the finished run";
    }
    experiment("tiny.yaml");
    stride::testing::writeText(out + "/.checkpoint.tmp.AbC123", "half a write");
    stride::testing::writeText(out + "/.history.csv.tmp.XyZ789", "half a write");
    const CliResult same = stride("optimize " + e + " -o " + out + " --threads 1 --budget 9 --resume --quiet");
    EXPECT_EQ(same.status, 0) << same.err;
    EXPECT_FALSE(fs::exists(out + "/.checkpoint.tmp.AbC123"));
    EXPECT_FALSE(fs::exists(out + "/.history.csv.tmp.XyZ789"));
}

// Every bound of the table is documented with its interval (so the docs
// cannot drift from what the checker does).
TEST_F(ExitCodes, EverySettingBoundIsDocumented) {
    const std::string doc = readText(source() + "/docs/command_line.md");
    for (const auto& b : stride::settingBounds()) {
        const std::string row = std::string("| `") + b.key + "` | " + b.bound.text() + " |";
        EXPECT_NE(doc.find(row), std::string::npos) << "docs/command_line.md lacks the row " << row;
    }
}

// A model that only a change makes invalid is reported at the experiment's
// model_changes line (the changed value has no line in the model file).
TEST_F(ExitCodes, AnInvalidChangedModelNamesTheExperimentsLine) {
    const std::string e = experiment("changed.yaml", "seed: 3", "seed: 3\nmodel_changes:\n  - {muscles: all, set: {pcsa: -5}}");
    const int line = lineOf(readText(e), "  - {muscles: all, set: {pcsa: -5}}");  // the list, at its first entry
    expectBadInput(stride("optimize " + e + " -o " + dir_ + "/o"), e + ":" + std::to_string(line) + ": key 'model_changes'",
                   "pcsa -5 by a model change");
    EXPECT_FALSE(fs::exists(dir_ + "/o"));
}
