// Direct collocation (collocation/):
// - the constraint Jacobian and the objective gradient the transcription
//   hands IPOPT are the derivatives of its constraints and objective
//   (central differences of the whole constraint vector), on a small problem:
//   three muscle groups, a 4-interval mesh;
// - the trapezoidal defects of an accurate forward trajectory shrink with the
//   mesh (a second-order rule: halving h cuts each interval's local error);
// - experiments collocation cannot represent, and bad options, are input
//   errors naming the file and key, and leave no output directory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "collocation/collocation_job.h"
#include "collocation/transcription.h"
#include "common/input_error.h"
#include "model/runner_model.h"
#include "model_fixture.h"

using namespace stride;
namespace fs = std::filesystem;
using stride::testing::sourcePath;

namespace {

// Three muscle groups of the shipped model (both sides each), the running
// solution's controls for them, and an experiment over its excitations,
// initial speeds, MTP stiffness and stride duration.
std::string smallExperiment(const std::string& dir, const std::string& cost, const std::string& optimizer) {
    Solution s = Solution::loadFile(sourcePath("models/runner2d_running.yaml"));
    for (auto it = s.excitations.begin(); it != s.excitations.end();)
        it = (it->first == "VAS" || it->first == "SOL" || it->first == "ILP") ? std::next(it) : s.excitations.erase(it);
    s.modelFile = sourcePath("models/runner2d.yaml");
    s.save(dir + "/start.yaml");
    const std::string path = dir + "/experiment.yaml";
    std::ofstream out(path);
    out << "name: small\n"
           "start: start.yaml\n"
           "model_changes:\n"
           "  - path: muscles\n"
           "    value:\n"
           "      - {name: ILP, pcsa: 50.9, optimal_length: 0.0922, slack_length: 0.1476, ft: 0.50,\n"
           "         path: {coordinates: [hip], coefficients: [0.2597989, -0.03885124, -0.00114798]}}\n"
           "      - {name: VAS, pcsa: 108.8, optimal_length: 0.0987, slack_length: 0.1070, ft: 0.50,\n"
           "         path: {coordinates: [knee], coefficients: [0.1812388, 0.05184006, -0.007432425]}}\n"
           "      - {name: SOL, pcsa: 111.7, optimal_length: 0.0461, slack_length: 0.2306, ft: 0.20,\n"
           "         path: {coordinates: [ankle], coefficients: [0.2910326, 0.04498508, -0.004580077]}}\n"
           "variables:\n"
           "  excitations: true\n"
           "  initial_speeds: {knee_r: 100, hip_l: 50}\n"
           "  mtp_stiffness: [0, 300]\n"
           "  stride_duration: [0.6, 0.85]\n"
           "cost:\n"
        << cost << "optimizer: " << optimizer << "\n";
    return path;
}

const std::string kCost =
    "  - {type: MinAct, weight: 1, scale: 1}\n"
    "  - {type: PassiveMoments, weight: 0.01, scale: 100}\n"
    "  - {type: Periodicity, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}\n"
    "  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}\n"
    "  - {type: SpeedRange, weight: 1, scale: 0.001, min_m_per_s: 3.0}\n";

}  // namespace

TEST(Collocation, ConstraintJacobianIsTheDerivativeOfTheConstraints) {
    const std::string dir = stride::testing::makeTempDir("colloc_jac");
    Experiment e = Experiment::loadFile(smallExperiment(dir, kCost, "{type: collocation}"));
    e.costScales.assign(e.costTerms.size(), 1.0);
    TranscriptionOptions o;
    o.intervals = 4;
    o.threads = 2;
    o.centralDifferences = true;
    Transcription t(e, o);
    ASSERT_EQ(static_cast<int>(t.model().muscles().size()), 6);
    std::vector<double> x = t.guessFrom(e.start);
    const int n = t.numVariables(), m = t.numConstraints();
    // Off the guess's bounds-clamped corners: a point inside the box.
    for (int i = 0; i < n; ++i)
        if (t.lowerBounds()[i] < t.upperBounds()[i] && std::isfinite(t.upperBounds()[i]))
            x[i] = 0.9 * x[i] + 0.1 * 0.5 * (t.lowerBounds()[i] + t.upperBounds()[i]);

    std::vector<double> values;
    t.jacobianValues(x, values);
    std::vector<double> J(static_cast<std::size_t>(n) * m, 0.0);
    std::vector<char> inStructure(static_cast<std::size_t>(n) * m, 0);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto& en = t.jacobianStructure()[i];
        J[static_cast<std::size_t>(en.row) * n + en.col] = values[i];
        inStructure[static_cast<std::size_t>(en.row) * n + en.col] = 1;
    }
    std::vector<double> grad;
    t.objectiveGradient(x, grad);

    // Central differences of the whole constraint vector, column by column.
    std::vector<double> D(static_cast<std::size_t>(n) * m, 0.0), gp, gm, gradFd(n, 0.0);
    for (int c = 0; c < n; ++c) {
        const double h = 1e-6 * t.variableScales()[c];
        std::vector<double> xp = x, xm = x;
        xp[c] += h;
        xm[c] -= h;
        t.constraints(xp, gp);
        t.constraints(xm, gm);
        for (int r = 0; r < m; ++r) D[static_cast<std::size_t>(r) * n + c] = (gp[r] - gm[r]) / (2 * h);
        gradFd[c] = (t.objective(xp) - t.objective(xm)) / (2 * h);
    }
    int bad = 0, missing = 0;
    for (int r = 0; r < m; ++r) {
        double rowMax = 0;
        for (int c = 0; c < n; ++c) rowMax = std::max(rowMax, std::fabs(D[static_cast<std::size_t>(r) * n + c]) * t.variableScales()[c]);
        for (int c = 0; c < n; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * n + c;
            const double err = std::fabs(J[i] - D[i]) * t.variableScales()[c];
            if (!inStructure[i] && std::fabs(D[i]) * t.variableScales()[c] > 1e-6 * (rowMax + 1e-12)) {
                if (++missing <= 5)
                    ADD_FAILURE() << "no structural entry for " << t.constraintName(r) << ", column " << c
                                  << " (difference quotient " << D[i] << ")";
            } else if (err > 2e-3 * rowMax + 1e-9) {
                if (++bad <= 5)
                    ADD_FAILURE() << t.constraintName(r) << ", column " << c << ": Jacobian " << J[i]
                                  << ", difference quotient " << D[i];
            }
        }
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(missing, 0);
    double gmax = 0;
    for (int c = 0; c < n; ++c) gmax = std::max(gmax, std::fabs(gradFd[c]) * t.variableScales()[c]);
    for (int c = 0; c < n; ++c)
        EXPECT_NEAR(grad[c] * t.variableScales()[c], gradFd[c] * t.variableScales()[c], 2e-3 * gmax) << "column " << c;
    fs::remove_all(dir);
}

// The local error of the trapezoidal rule is O(h^3) on a smooth trajectory;
// on the step (contact switches, the stiff MTP and tendon modes) the largest
// scaled defect still has to fall as the mesh is refined. Also prints the
// Hermite-Simpson defects of the same trajectory, the measurement
// docs/collocation.md cites for the choice of the rule.
TEST(Collocation, DefectsOfAnAccurateTrajectoryShrinkWithTheMesh) {
    const std::string dir = stride::testing::makeTempDir("colloc_mesh");
    Experiment e = Experiment::loadFile(smallExperiment(dir, kCost, "{type: collocation}"));
    e.costScales.assign(e.costTerms.size(), 1.0);
    std::vector<double> trap;
    for (int N : {10, 20, 40, 80}) {
        TranscriptionOptions o;
        o.intervals = N;
        o.threads = 2;
        Transcription t(e, o);
        const std::vector<double> x = t.guessFrom(e.start);
        std::string where;
        trap.push_back(t.maxScaledDefect(x, &where));
        // Hermite-Simpson on N/2 intervals from the same points: the odd
        // points are the midpoints.
        const int ny = t.stateSize();
        double hs = 0;
        std::string hsWhere;
        const double h2 = 2 * (t.meshTime(x, 1) - t.meshTime(x, 0));
        for (int k = 0; k + 2 <= N; k += 2) {
            const auto y0 = t.meshState(x, k), ym = t.meshState(x, k + 1), y1 = t.meshState(x, k + 2);
            const auto f0 = t.meshDerivatives(x, k), fm = t.meshDerivatives(x, k + 1), f1 = t.meshDerivatives(x, k + 2);
            for (int i = 0; i < ny; ++i) {
                const double scale = t.variableScales()[i];
                const double simpson = y1[i] - y0[i] - h2 / 6 * (f0[i] + 4 * fm[i] + f1[i]);
                const double hermite = ym[i] - (0.5 * (y0[i] + y1[i]) + h2 / 8 * (f0[i] - f1[i]));
                const double d = std::max(std::fabs(simpson), std::fabs(hermite)) / scale;
                if (d > hs) {
                    hs = d;
                    hsWhere = t.stateName(i);
                }
            }
        }
        std::printf("N = %d: trapezoidal max scaled defect %.4g (%s); Hermite-Simpson on %d intervals %.4g (%s)\n", N,
                    trap.back(), where.c_str(), N / 2, hs, hsWhere.c_str());
    }
    for (std::size_t i = 1; i < trap.size(); ++i) EXPECT_LT(trap[i], 0.6 * trap[i - 1]) << "mesh " << i;
    fs::remove_all(dir);
}

TEST(Collocation, UnsupportedTermsAndBadOptionsAreInputErrors) {
    registerCollocation();
    const std::string dir = stride::testing::makeTempDir("colloc_input");
    auto expectInputError = [&](const std::string& cost, const std::string& optimizer, const std::string& key) {
        const std::string file = smallExperiment(dir, cost, optimizer);
        OptimizeJobOptions o;
        o.experimentFile = file;
        o.outDir = dir + "/out";
        o.quiet = true;
        o.threads = 1;
        try {
            runOptimizeJob(o);
            ADD_FAILURE() << "no input error for " << key;
        } catch (const InputError& err) {
            EXPECT_EQ(err.file(), file);
            EXPECT_NE(std::string(err.what()).find(key), std::string::npos) << err.what();
            EXPECT_GT(err.line(), 0) << err.what();
        }
        EXPECT_FALSE(fs::exists(dir + "/out")) << key;
    };
    expectInputError(kCost + "  - {type: MaxSpeed, weight: 1}\n", "{type: collocation}", "type");
    expectInputError(kCost, "{type: collocation, mesh_intervals: 1}", "mesh_intervals");
    expectInputError(kCost, "{type: collocation, differences: sideways}", "differences");
    expectInputError(kCost, "{type: collocation, initial_guess: nowhere.yaml}", "initial_guess");
    expectInputError(kCost, "{type: collocation, polish: {optimizer: {type: cmaes}}}", "polish");
    expectInputError(kCost, "{type: collocation, ipopt: {no_such_option: 3}}", "no_such_option");
    fs::remove_all(dir);
}

// The `constraints:` block (optimize/constraints/) and the cost list's
// penalties state the same conditions: collocation makes the same constraint
// rows with the same bounds from either form.
TEST(Collocation, TheConstraintsBlockGivesTheRowsOfTheSamePenalties) {
    const std::string dirA = stride::testing::makeTempDir("colloc_pen");
    const std::string dirB = stride::testing::makeTempDir("colloc_con");
    Experiment a = Experiment::loadFile(smallExperiment(dirA, kCost, "{type: collocation}"));
    Experiment b = Experiment::loadFile(smallExperiment(
        dirB,
        "  - {type: MinAct, weight: 1, scale: 1}\n"
        "  - {type: PassiveMoments, weight: 0.01, scale: 100}\n"
        "constraints:\n"
        "  - {type: Periodicity, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}\n"
        "  - {type: GrfImpulse, tolerance: 0.03}\n"
        "  - {type: Speed, min_m_per_s: 3.0}\n",
        "{type: collocation}"));
    a.costScales.assign(a.costTerms.size(), 1.0);
    b.costScales.assign(b.costTerms.size(), 1.0);
    TranscriptionOptions o;
    o.intervals = 4;
    o.threads = 1;
    Transcription ta(a, o), tb(b, o);
    ASSERT_EQ(ta.numConstraints(), tb.numConstraints());
    for (int i = 0; i < ta.numConstraints(); ++i) {
        EXPECT_EQ(ta.constraintName(i), tb.constraintName(i));
        EXPECT_EQ(ta.constraintLower()[i], tb.constraintLower()[i]) << ta.constraintName(i);
        EXPECT_EQ(ta.constraintUpper()[i], tb.constraintUpper()[i]) << ta.constraintName(i);
    }
    // Without them there are fewer rows: the block is read, not ignored.
    Experiment c = Experiment::loadFile(smallExperiment(
        stride::testing::makeTempDir("colloc_none"), "  - {type: MinAct, weight: 1, scale: 1}\n", "{type: collocation}"));
    c.costScales.assign(c.costTerms.size(), 1.0);
    Transcription tc(c, o);
    EXPECT_LT(tc.numConstraints(), tb.numConstraints());
}
