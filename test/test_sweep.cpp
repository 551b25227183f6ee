// Sweeps (optimize/sweep.h): one experiment file expands into one
// optimization per variant, each the experiment with its own model changes
// after the experiment's, written to DIR/<variant>/; and the ranks of an MPI
// job are shared out between them only when one optimization cannot use them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "model_fixture.h"
#include "optimize/experiment.h"
#include "optimize/optimize_job.h"
#include "optimize/sweep.h"

namespace fs = std::filesystem;
using stride::testing::readText;
using stride::testing::sourcePath;

namespace {

const std::string kSweep = "test/data/tiny_sweep.yaml";

double vmaxOf(const stride::Experiment& e, const std::string& muscle) {
    for (const auto& m : e.model.node()["muscles"])
        if (m["name"].Scalar() == muscle) {
            if (m["vmax"]) return m["vmax"].as<double>();
            return e.model.node()["muscle_defaults"]["vmax"].as<double>();
        }
    throw std::logic_error("no muscle " + muscle);
}

// An experiment file in a temp dir: the sweep fixture with its sweep block
// replaced (the start solution given by absolute path).
std::string sweepFile(const std::string& dir, const std::string& sweepBlock) {
    std::string text = readText(sourcePath(kSweep));
    text = text.substr(0, text.find("sweep:")) + sweepBlock;
    const auto start = text.find("start: run_solution.yaml");
    text.replace(start, std::string("start: run_solution.yaml").size(),
                 "start: " + sourcePath("test/data/run_solution.yaml"));
    const std::string path = dir + "/experiment.yaml";
    std::ofstream(path) << text;
    return path;
}

std::string errorOf(const std::string& path) {
    try {
        stride::readSweep(stride::Config::loadFile(path));
    } catch (const stride::InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(Sweep, ExpandsParameterListsAndNamedVariantsInFileOrder) {
    const std::string dir = stride::testing::makeTempDir("sweep");
    const std::string path =
        sweepFile(dir,
                  "sweep:\n"
                  "  - {parameter: vmax, set: [4, 6.5]}\n"
                  "  - name: slow_vas\n"
                  "    model_changes: [{muscles: [VAS], set: {vmax: 3}}]\n"
                  "  - {parameter: specific_tension, scale: [0.7], name: fo, muscles: [GLU]}\n");
    const auto variants = stride::readSweep(stride::Config::loadFile(path));
    std::vector<std::string> names;
    for (const auto& v : variants) names.push_back(v.name);
    EXPECT_EQ(names, (std::vector<std::string>{"vmax_4", "vmax_6.5", "slow_vas", "fo_x0.7"}));
    // The printed plan says which values are absolute and which relative.
    EXPECT_EQ(variants[0].description.rfind("set vmax = 4 on all muscles (absolute", 0), 0u) << variants[0].description;
    EXPECT_EQ(variants[3].description.rfind("scale specific_tension x 0.7 on GLU (relative", 0), 0u)
        << variants[3].description;
    EXPECT_EQ(variants[2].description, "1 model change(s)");

    // Each variant's change applies after the experiment's own (vmax: 10 for all).
    const auto e = stride::Experiment::loadFile(path, &variants[1]);
    EXPECT_EQ(vmaxOf(e, "VAS"), 6.5);
    EXPECT_EQ(vmaxOf(e, "SOL"), 6.5);
    EXPECT_EQ(e.variant, "vmax_6.5");
    EXPECT_TRUE(e.modelChanged);
    const auto slow = stride::Experiment::loadFile(path, &variants[2]);
    EXPECT_EQ(vmaxOf(slow, "VAS"), 3.0);
    EXPECT_EQ(vmaxOf(slow, "SOL"), 10.0);
    const auto nominal = stride::Experiment::loadFile(path);
    EXPECT_EQ(vmaxOf(nominal, "VAS"), 10.0);
    EXPECT_TRUE(nominal.variant.empty());
}

TEST(Sweep, ScaleMultipliesTheExperimentsValue) {
    const auto variants = stride::readSweep(stride::Config::loadFile(sourcePath(kSweep)));
    ASSERT_EQ(variants.size(), 2u);
    EXPECT_EQ(variants[0].name, "vmax_x1.4");
    const auto e = stride::Experiment::loadFile(sourcePath(kSweep), &variants[0]);
    EXPECT_DOUBLE_EQ(vmaxOf(e, "HAM"), 14.0);  // 10 from model_changes, then x1.4
}

TEST(Sweep, BadVariantsNameTheFileAndLine) {
    const std::string dir = stride::testing::makeTempDir("sweep_bad");
    std::string path =
        sweepFile(dir, "sweep:\n  - {parameter: vmax, set: [4]}\n  - {parameter: vmax, set: [4]}\n");
    std::string err = errorOf(path);
    EXPECT_NE(err.find("a second variant named 'vmax_4'"), std::string::npos) << err;
    EXPECT_NE(
        err.find("experiment.yaml:" + std::to_string(stride::testing::lineOf(readText(path), "sweep:") + 2)),
        std::string::npos)
        << err;

    path = sweepFile(dir, "sweep:\n  - name: a/b\n    model_changes: []\n");
    err = errorOf(path);
    EXPECT_NE(err.find("not a directory name"), std::string::npos) << err;

    path = sweepFile(dir, "sweep:\n  - {parameter: vmax, set: [4], scale: [2]}\n");
    EXPECT_NE(errorOf(path).find("either `set:` or `scale:`"), std::string::npos);

    // A parameter no muscle has is found when the variant's model is built.
    path = sweepFile(dir, "sweep:\n  - {parameter: vmaxx, set: [4]}\n");
    const auto variants = stride::readSweep(stride::Config::loadFile(path));
    try {
        stride::Experiment::loadFile(path, &variants[0]);
        FAIL() << "expected an InputError";
    } catch (const stride::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no numeric parameter 'vmaxx'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("experiment.yaml:"), std::string::npos) << e.what();
    }
}

// A named variant's `variables:` entries replace the experiment's entries of
// the same key (a slower model's lower speed bound) or add new ones; the other
// entries, and every other variant, keep the experiment's decision variables.
TEST(Sweep, AVariantsVariablesReplaceOrAddTheExperimentsEntries) {
    const std::string dir = stride::testing::makeTempDir("sweep_variables");
    const std::string path =
        sweepFile(dir,
                  "sweep:\n"
                  "  - name: wider\n"
                  "    model_changes: []\n"
                  "    variables:\n"
                  "      excitations: {muscles: [VAS, SOL], bounds: [0, 0.8]}\n"
                  "      stride_duration: [0.6, 0.8]\n"
                  "  - name: same\n"
                  "    model_changes: []\n");
    const auto variants = stride::readSweep(stride::Config::loadFile(path));
    ASSERT_EQ(variants.size(), 2u);
    const auto nominal = stride::Experiment::loadFile(path);
    const auto wider = stride::Experiment::loadFile(path, &variants[0]);
    const auto same = stride::Experiment::loadFile(path, &variants[1]);

    const auto& nv = nominal.variables;
    ASSERT_GT(nv.size(), 0u);
    EXPECT_EQ(nv.indexOf("stride_duration"), -1);
    EXPECT_EQ(nv.indexOf("excitation.SOL.0"), -1);
    EXPECT_EQ(nv.variables()[nv.indexOf("excitation.VAS.0")].upper, 1.0);
    // The replaced entry: two muscles' nodes, with the variant's bounds; the added one.
    const auto& wv = wider.variables;
    EXPECT_EQ(wv.size(), 2 * nv.size() + 1);
    ASSERT_GE(wv.indexOf("excitation.SOL.0"), 0);
    EXPECT_EQ(wv.variables()[wv.indexOf("excitation.SOL.0")].upper, 0.8);
    EXPECT_EQ(wv.variables()[wv.indexOf("excitation.VAS.0")].upper, 0.8);
    ASSERT_GE(wv.indexOf("stride_duration"), 0);
    EXPECT_EQ(wv.variables()[wv.indexOf("stride_duration")].lower, 0.6);
    EXPECT_EQ(wv.variables()[wv.indexOf("stride_duration")].upper, 0.8);
    // A variant without `variables:` has the experiment's.
    ASSERT_EQ(same.variables.size(), nv.size());
    for (std::size_t i = 0; i < nv.size(); ++i) {
        EXPECT_EQ(same.variables.variables()[i].name, nv.variables()[i].name);
        EXPECT_EQ(same.variables.variables()[i].upper, nv.variables()[i].upper);
    }

    // Errors in a variant's entries name the variant's line and key.
    const std::string bad =
        sweepFile(dir, "sweep:\n  - name: typo\n    model_changes: []\n    variables:\n      stride_durations: [0.6, 0.8]\n");
    const auto badVariants = stride::readSweep(stride::Config::loadFile(bad));
    try {
        stride::Experiment::loadFile(bad, &badVariants[0]);
        FAIL() << "expected an InputError";
    } catch (const stride::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("stride_durations"), std::string::npos) << what;
        EXPECT_NE(what.find("experiment.yaml:" +
                            std::to_string(stride::testing::lineOf(readText(bad), "stride_durations"))),
                  std::string::npos)
            << what;
    }
    const std::string notMap = sweepFile(dir, "sweep:\n  - name: list\n    model_changes: []\n    variables: [1]\n");
    EXPECT_NE(errorOf(notMap).find("expected a map of `variables:` entries"), std::string::npos) << errorOf(notMap);
}

// --variants: only the named variants run, in the file's order, each into its
// own folder; a name the sweep does not have stops the job before any run.
TEST(Sweep, TheVariantsOptionPicksNamedVariantsAndRejectsUnknownNames) {
    stride::OptimizeJobOptions o;
    o.experimentFile = sourcePath(kSweep);
    o.outDir = "/tmp/out";
    EXPECT_EQ(stride::loadJobParts(o).size(), 2u);

    o.variants = {"weak_vas"};
    auto parts = stride::loadJobParts(o);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].outDir, "/tmp/out/weak_vas");
    EXPECT_EQ(parts[0].experiment.variant, "weak_vas");

    o.variants = {"weak_vas", "vmax_x1.4"};  // the file's order, not the option's
    parts = stride::loadJobParts(o);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].experiment.variant, "vmax_x1.4");
    EXPECT_EQ(parts[1].experiment.variant, "weak_vas");

    o.variants = {"weak_vas", "vmax_12"};
    try {
        stride::loadJobParts(o);
        FAIL() << "expected an InputError";
    } catch (const stride::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no variant 'vmax_12'"), std::string::npos) << what;
        EXPECT_NE(what.find("vmax_x1.4, weak_vas"), std::string::npos) << what;
        EXPECT_EQ(e.key(), "--variants");
    }

    o.experimentFile = sourcePath("test/data/tiny_experiment.yaml");
    o.variants = {"weak_vas"};
    EXPECT_THROW(stride::loadJobParts(o), stride::InputError);
}

TEST(Sweep, RankGroupsOnlyWhenOneOptimizationCannotUseTheRanks) {
    using stride::planRankGroups;
    // Fewer ranks than candidates per batch: all on one optimization at a time.
    EXPECT_EQ(planRankGroups(4, 1, 14, 12).groups, 1);
    // One optimization only: one group whatever the ranks.
    EXPECT_EQ(planRankGroups(16, 1, 4, 1).groups, 1);
    // 4 ranks, batches of 2: two optimizations at once, consecutive ranks.
    EXPECT_EQ(planRankGroups(4, 1, 2, 2).groupOfRank, (std::vector<int>{0, 0, 1, 1}));
    // Threads count: 2 threads per rank fill a batch of 4 with 2 ranks.
    EXPECT_EQ(planRankGroups(4, 2, 4, 3).groups, 2);
    // Never more groups than optimizations.
    EXPECT_EQ(planRankGroups(64, 1, 2, 3).groups, 3);
    // Laws over many cases: every rank in one group, groups of consecutive
    // ranks, sizes within one of each other, no more groups than optimizations.
    for (int ranks = 1; ranks <= 20; ++ranks)
        for (std::size_t batch : {1u, 2u, 5u, 14u})
            for (std::size_t opts : {1u, 2u, 7u}) {
                const auto plan = planRankGroups(ranks, 1, batch, opts);
                ASSERT_EQ(plan.groupOfRank.size(), static_cast<std::size_t>(ranks));
                std::vector<int> sizes(static_cast<std::size_t>(plan.groups), 0);
                for (std::size_t r = 0; r < plan.groupOfRank.size(); ++r) {
                    ASSERT_GE(plan.groupOfRank[r], 0);
                    ASSERT_LT(plan.groupOfRank[r], plan.groups);
                    if (r > 0) ASSERT_GE(plan.groupOfRank[r], plan.groupOfRank[r - 1]);
                    ++sizes[static_cast<std::size_t>(plan.groupOfRank[r])];
                }
                const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
                EXPECT_LE(*hi - *lo, 1);
                EXPECT_LE(static_cast<std::size_t>(plan.groups), opts);
                // A group has at least as many ranks as a batch can use, unless the job has fewer.
                EXPECT_GE(static_cast<std::size_t>(*lo),
                          std::min<std::size_t>(batch, static_cast<std::size_t>(ranks)));
            }
}

TEST(Sweep, EachVariantRunsIntoItsOwnDirectoryLikeTheSameSingleExperiment) {
    const std::string dir = stride::testing::makeTempDir("sweep_job");
    stride::OptimizeJobOptions o;
    o.experimentFile = sourcePath(kSweep);
    o.outDir = dir + "/out";
    o.threads = 2;
    o.maxEvaluations = 3;  // CMA-ES population 2 and the start
    o.quiet = true;
    ASSERT_EQ(stride::runOptimizeJob(o), 0);
    for (const char* v : {"vmax_x1.4", "weak_vas"}) {
        EXPECT_TRUE(fs::exists(o.outDir + "/" + v + "/best.yaml")) << v;
        EXPECT_TRUE(fs::exists(o.outDir + "/" + v + "/model.yaml")) << v;
        EXPECT_NE(readText(o.outDir + "/" + v + "/summary.yaml").find(std::string("variant: \"") + v + "\""),
                  std::string::npos);
    }
    EXPECT_NE(readText(o.outDir + "/vmax_x1.4/best.yaml"), readText(o.outDir + "/weak_vas/best.yaml"));

    // The variant weak_vas is the experiment with its changes written out.
    std::string text = readText(sourcePath(kSweep));
    text = text.substr(0, text.find("sweep:"));
    text.replace(text.find("start: run_solution.yaml"), std::string("start: run_solution.yaml").size(),
                 "start: " + sourcePath("test/data/run_solution.yaml"));
    text.replace(
        text.find("  - {muscles: all, set: {vmax: 10}}\n"),
        std::string("  - {muscles: all, set: {vmax: 10}}\n").size(),
        "  - {muscles: all, set: {vmax: 10}}\n  - {muscles: [VAS], scale: {specific_tension: 0.5}}\n");
    std::ofstream(dir + "/single.yaml") << text;
    o.experimentFile = dir + "/single.yaml";
    o.outDir = dir + "/single";
    ASSERT_EQ(stride::runOptimizeJob(o), 0);
    EXPECT_EQ(readText(dir + "/single/best.yaml"), readText(dir + "/out/weak_vas/best.yaml"));
}
