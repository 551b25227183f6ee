// The committed study results are reproducible: `stride simulate DIR/best.yaml`
// gives today what DIR/summary.yaml says, for every result folder under
// studies/ (the READMEs' tables are built from those summaries). A change of
// the model, an element or the integrator default that moves any committed
// result fails here, and the results must then be re-simulated
// (studies/resimulate_result.sh) or re-optimized. A superseded run's folder
// keeps the experiment that made it (experiment.yaml), which must still load
// from there: its start and reference paths resolve from that folder. And
// every experiment file the studies ship (a YAML file with `cost:`) loads,
// with each variant of its sweep: a run's command in a README must not fail
// on a start, a model change or a bound the code no longer accepts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/experiment.h"
#include "optimize/sweep.h"
#include "simulate/run.h"
#include "simulate/solution.h"

namespace fs = std::filesystem;
using namespace stride;

namespace {
std::vector<fs::path> resultFolders() {
    std::vector<fs::path> dirs;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(STRIDE_SOURCE_DIR) / "studies"))
        if (e.is_regular_file() && e.path().filename() == "best.yaml" &&
            fs::exists(e.path().parent_path() / "summary.yaml"))
            dirs.push_back(e.path().parent_path());
    std::sort(dirs.begin(), dirs.end());
    return dirs;
}

// Relative agreement: the summaries print 10 significant digits, and a
// re-simulation with the same settings repeats the same arithmetic.
void expectSame(double committed, double now, const std::string& what, const fs::path& dir) {
    EXPECT_NEAR(now, committed, 1e-6 * std::max(1.0, std::fabs(committed)))
        << what << " of " << dir.string() << " differs from its summary.yaml";
}
}  // namespace

TEST(CommittedResults, EveryResultReSimulatesToItsSummary) {
    const auto dirs = resultFolders();
    ASSERT_GE(dirs.size(), 10u) << "the study results are missing";
    for (const auto& dir : dirs) {
        SCOPED_TRACE(dir.string());
        const Config summary = Config::loadFile((dir / "summary.yaml").string());
        SimulationRun run = simulateSolution(Solution::loadFile((dir / "best.yaml").string()), SimulateOptions{});
        ASSERT_EQ(run.measures.status, summary["status"].asString());
        const Measures& m = run.measures;
        expectSame(summary.number("speed_m_per_s"), m.speed, "speed", dir);
        expectSame(summary.number("stride_length_m"), m.strideLength, "stride length", dir);
        expectSame(summary.number("cot_j_per_m_kg"), m.costOfTransport, "CoT", dir);
        expectSame(summary.number("peak_vgrf_bw"), m.peakVgrfBW, "peak vertical GRF", dir);
        expectSame(summary.number("knee_flexion_swing_max_deg"), m.kneeFlexionSwingMaxDeg, "knee flexion", dir);
        EXPECT_EQ(m.periodicity.result.ok, summary["periodicity"]["ok"].asBool()) << "periodicity of " << dir.string();
    }
}

TEST(CommittedResults, EveryKeptExperimentFileLoadsFromItsFolder) {
    int found = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(STRIDE_SOURCE_DIR) / "studies")) {
        if (!e.is_regular_file() || e.path().filename() != "experiment.yaml") continue;
        ++found;
        EXPECT_NO_THROW(Experiment::loadFile(e.path().string())) << e.path().string();
    }
    EXPECT_GE(found, 5) << "the superseded runs' experiment files are missing";
}

TEST(CommittedResults, EveryShippedExperimentFileLoadsWithEachSweepVariant) {
    int experiments = 0, variants = 0;
    const fs::path studies = fs::path(STRIDE_SOURCE_DIR) / "studies";
    for (auto it = fs::recursive_directory_iterator(studies); it != fs::recursive_directory_iterator(); ++it) {
        const fs::path& path = it->path();
        if (it->is_directory() && (path.filename() == "results" || path.filename() == "figures")) {
            it.disable_recursion_pending();  // results keep their own experiment.yaml (the test above)
            continue;
        }
        if (!it->is_regular_file() || path.extension() != ".yaml") continue;
        const Config file = Config::loadFile(path.string());
        if (!file.has("cost")) continue;  // a solution (a start) or a model file
        ++experiments;
        SCOPED_TRACE(path.string());
        EXPECT_NO_THROW(Experiment::loadFile(path.string()));
        for (const SweepVariant& variant : readSweep(file)) {
            ++variants;
            EXPECT_NO_THROW(Experiment::loadFile(path.string(), &variant)) << "variant " << variant.name;
        }
    }
    EXPECT_GE(experiments, 20) << "the studies' experiment files are missing";
    EXPECT_GE(variants, 30) << "the sweeps of study 2 are missing";
}
