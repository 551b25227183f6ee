// The simulation layer (docs/simulation.md, docs/analysis.md): the stride by symmetry,
// the left-right mirror of a whole simulated step, falls, reproducible output
// files, the measures of computeMeasures on synthetic steps with known answers,
// and exact solution-file round trips.
//
// Simulations are few and short (each ~0.5-1 s of wall time): the mirror test
// (2 steps), the fall (a fraction of a step) and the reproducibility test (2 steps).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "analysis/measures.h"
#include "common/config.h"
#include "common/reference_data.h"
#include "simulate/measures.h"
#include "simulate/momentum_balance.h"
#include "simulate/output_files.h"
#include "simulate/run.h"
#include "simulate/solution.h"
#include "simulate/step.h"
#include "simulate/stride.h"
#include "synthetic_step.h"

using namespace stride;
using namespace stride::testing;
namespace an = stride::analysis;

namespace {

const double kPi = 3.14159265358979323846;
const double kRad = kPi / 180.0;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string mirrorName(const std::string& n) {
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) return n.substr(0, n.size() - 1) + "l";
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0) return n.substr(0, n.size() - 1) + "r";
    return n;
}

}  // namespace

// ------------------------------------------------------------ the stride by symmetry

// Law (docs/simulation.md 4): X_right(t + T/2) = X_left(t) for t in [0, T/2]. For a
// periodic gait with right(t) = sin(2 pi t/T) and left(t) = right(t + T/2), the
// reconstructed right-leg curve is sin(2 pi tau/T) over the WHOLE stride, so it
// is continuous at 50 % (a wrong mapping, e.g. the right leg repeated, gives
// -sin there and a jump at 50 %).
TEST(StrideTable, PeriodicInputGivesAContinuousStrideAt50Percent) {
    const RunnerModel& m = sharedModel();
    const double T = 0.7, A = 30.0;  // [s], [deg]
    const int hipR = coordinateIndex(m, "hip_r"), hipL = coordinateIndex(m, "hip_l");
    const int kneeR = coordinateIndex(m, "knee_r"), kneeL = coordinateIndex(m, "knee_l");
    const int vasR = muscleIndex(m, "VAS_r"), vasL = muscleIndex(m, "VAS_l");
    const int footR = footIndex(m, "r"), footL = footIndex(m, "l");
    const double BW = m.bodyWeight();
    auto right = [&](double t) { return std::sin(2 * kPi * t / T); };
    auto left = [&](double t) { return std::sin(2 * kPi * (t + T / 2) / T); };
    // Samples every 1 ms over the step [0, T/2].
    const StepResult step = syntheticStep(m, T / 2, 350, [&](Sample& s) {
        s.q[hipR] = A * right(s.t) * kRad;
        s.q[hipL] = A * left(s.t) * kRad;
        s.q[kneeR] = -(40 + 20 * right(s.t)) * kRad;  // Simbody knee angle is minus flexion
        s.q[kneeL] = -(40 + 20 * left(s.t)) * kRad;
        s.activation[vasR] = 0.5 + 0.4 * right(s.t);
        s.activation[vasL] = 0.5 + 0.4 * left(s.t);
        s.footForce[footR] = SimTK::Vec2(0.2 * BW * right(s.t), BW * (1 + right(s.t)));
        s.footForce[footL] = SimTK::Vec2(0.2 * BW * left(s.t), BW * (1 + left(s.t)));
    });
    const StrideTable table = buildStrideTable(m, step, T, false);
    ASSERT_EQ(table.pct.size(), 101u);
    EXPECT_DOUBLE_EQ(table.pct.front(), 0.0);
    EXPECT_DOUBLE_EQ(table.pct.back(), 100.0);
    // Linear interpolation of a sine between 1 ms samples: error < 2e-5 of the amplitude.
    const double tol = 1e-4;
    const auto& hipRc = table.column("hip_flexion_r_deg");
    const auto& hipLc = table.column("hip_flexion_l_deg");
    const auto& kneeRc = table.column("knee_flexion_r_deg");
    const auto& vasRc = table.column("VAS_r_activation");
    const auto& grfyR = table.column("GRF_y_r_bw");
    const auto& grfxR = table.column("GRF_x_r_bw");
    for (int k = 0; k <= 100; ++k) {
        const double tau = T * k / 100.0;
        EXPECT_NEAR(hipRc[k], A * right(tau), A * tol) << "hip_r at " << k << " %";
        EXPECT_NEAR(hipLc[k], A * left(tau), A * tol) << "hip_l at " << k << " %";
        EXPECT_NEAR(kneeRc[k], 40 + 20 * right(tau), 20 * tol) << "knee_r at " << k << " %";
        EXPECT_NEAR(vasRc[k], 0.5 + 0.4 * right(tau), tol) << "VAS_r activation at " << k << " %";
        EXPECT_NEAR(grfyR[k], 1 + right(tau), tol) << "GRF_y_r at " << k << " %";
        EXPECT_NEAR(grfxR[k], 0.2 * right(tau), tol) << "GRF_x_r at " << k << " %";
    }
    // Continuity at 50 % on a fine grid through StrideMapper: no step between
    // neighbouring points larger than the sine's own change.
    StrideMapper map(step.samples, T, false);
    const auto hip = map.curve([&](const Sample& s, int side) { return s.q[side == 0 ? hipR : hipL]; }, 0, 2001);
    const double maxChange = A * kRad * 2 * kPi / 2000 * 1.01;
    for (std::size_t k = 1; k < hip.size(); ++k)
        ASSERT_LE(std::fabs(hip[k] - hip[k - 1]), maxChange) << "jump at point " << k << " of 2001";
    EXPECT_NEAR(map.at([&](const Sample& s, int side) { return s.q[side == 0 ? hipR : hipL]; }, 0, T / 2 + 1e-9),
                map.at([&](const Sample& s, int side) { return s.q[side == 0 ? hipR : hipL]; }, 0, T / 2 - 1e-9),
                1e-6);
}

// Full-stride mode: the samples cover [0, T] and are used as they are (no
// mirroring): a right leg that is not periodic with the left stays itself.
TEST(StrideTable, FullStrideModeUsesTheSamplesDirectly) {
    const RunnerModel& m = sharedModel();
    const double T = 0.7;
    const int hipR = coordinateIndex(m, "hip_r"), hipL = coordinateIndex(m, "hip_l");
    const StepResult step = syntheticStep(m, T, 700, [&](Sample& s) {
        s.q[hipR] = s.t;   // ramps, deliberately not mirror-symmetric
        s.q[hipL] = -3 * s.t;
    });
    const StrideTable table = buildStrideTable(m, step, T, true);
    const auto& r = table.column("hip_flexion_r_deg");
    const auto& l = table.column("hip_flexion_l_deg");
    for (int k = 0; k <= 100; ++k) {
        const double tau = T * k / 100.0;
        EXPECT_NEAR(r[k], tau / kRad, 1e-9) << k;
        EXPECT_NEAR(l[k], -3 * tau / kRad, 1e-9) << k;
    }
}

// ------------------------------------------------------------ mirrored inputs, mirrored outputs

// Law: the model is left-right symmetric, so a solution and its left-right
// swapped twin (initial angles and speeds swapped between the sides, every
// excitation pattern shifted by half a stride = 10 nodes, which swaps the
// left and right muscles' signals exactly) give mirrored steps: the twin's
// left leg does what the original's right leg did, sample by sample.
//
// What holds exactly: the initial state is mirrored only if both feet are at
// the same height (the right foot is placed on the ground, the left must not
// be below it). The pose has straight knees, hips at +-20 deg and the ankles at
// -+20 deg, so both feet are flat on the ground at the same height and the
// twin's initial state is the exact mirror (checked at sample 0 to 1e-12). The
// trajectories then agree up to the integrator's sensitivity to round-off
// (the legs are summed in a different order), far below any physical effect.
// Compared: every coordinate and speed, both feet's GRF, every muscle's
// excitation, activation and tendon force, and the CoM, sample by sample.
TEST(Simulate, LeftRightSwappedTwinGivesTheMirroredStep) {
    Solution s = Solution::loadFile(fixtureSolutionPath());
    s.initialAnglesDeg = {{"trunk", 0},   {"hip_r", 20},   {"knee_r", 0}, {"ankle_r", -20},
                          {"hip_l", -20}, {"knee_l", 0},   {"ankle_l", 20}};
    s.initialSpeedsDegPerS = {{"trunk", 20},  {"hip_r", -150}, {"knee_r", 100}, {"ankle_r", 50},
                              {"hip_l", 250}, {"knee_l", 300}, {"ankle_l", -80}};
    s.initialVx = 3.5;
    s.initialVy = -0.2;
    Solution twin = s;
    twin.initialAnglesDeg.clear();
    twin.initialSpeedsDegPerS.clear();
    for (const auto& kv : s.initialAnglesDeg) twin.initialAnglesDeg[mirrorName(kv.first)] = kv.second;
    for (const auto& kv : s.initialSpeedsDegPerS) twin.initialSpeedsDegPerS[mirrorName(kv.first)] = kv.second;
    for (auto& kv : twin.excitations) {
        const auto& orig = s.excitations.at(kv.first);
        for (int k = 0; k < ControlValues::kNodes; ++k)
            kv.second[k] = orig[(k + ControlValues::kNodes / 2) % ControlValues::kNodes];
    }
    const RunnerModel& m = sharedModel();
    // RK-Merson at 1e-3, whose tiny stability-limited steps make its error far
    // smaller than these tolerances: the law is the model's symmetry. (With an
    // adaptive integrator at a loose accuracy, round-off can make the twin take
    // a different step sequence, and the two then differ by the integration
    // error, about 6 N of GRF with ros2 at 2e-2.)
    SimulateOptions merson;
    merson.integrator = "rk_merson";
    merson.accuracy = 1e-3;
    StepSimulator sim(m, settingsFor(m, merson));
    const StepResult a = sim.simulate(s);
    const StepResult b = sim.simulate(twin);
    ASSERT_EQ(a.status, StepStatus::Ok) << a.reason;
    ASSERT_EQ(b.status, StepStatus::Ok) << b.reason;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    // Something must happen on both legs for the law to mean anything.
    const int footR = footIndex(m, "r"), footL = footIndex(m, "l");
    double peakR = 0;
    for (const auto& smp : a.samples) peakR = std::max(peakR, smp.footForce[footR][1]);
    ASSERT_GT(peakR, 0.5 * m.bodyWeight());

    std::vector<std::pair<int, int>> coords;  // (original index, twin index)
    for (const auto& c : m.coordinates()) coords.push_back({int(c.q), int(m.coordinate(mirrorName(c.name)).q)});
    std::vector<std::pair<int, int>> muscles;
    for (std::size_t i = 0; i < m.muscles().size(); ++i)
        muscles.push_back({int(i), muscleIndex(m, mirrorName(m.muscles()[i]->name()))});

    // Tolerances: q [rad], u [rad/s] (the light toes, driven by the stiff
    // contact, get 10 times more), forces [N], activations.
    struct Tol { double q, u, force, act; };
    auto compare = [&](std::size_t k, const Tol& tol) {
        const Sample& x = a.samples[k];
        const Sample& y = b.samples[k];
        ASSERT_DOUBLE_EQ(x.t, y.t);
        for (const auto& [i, j] : coords) {
            const auto& c = m.coordinates()[i];
            const double tolU = c.name.rfind("mtp", 0) == 0 ? 10 * tol.u : tol.u;
            EXPECT_NEAR(y.q[j], x.q[i], tol.q) << "q " << c.name << " at t = " << x.t;
            EXPECT_NEAR(y.u[j], x.u[i], tolU) << "u " << c.name << " at t = " << x.t;
        }
        for (int comp = 0; comp < 2; ++comp) {
            EXPECT_NEAR(y.footForce[footL][comp], x.footForce[footR][comp], tol.force) << "GRF at t = " << x.t;
            EXPECT_NEAR(y.footForce[footR][comp], x.footForce[footL][comp], tol.force) << "GRF at t = " << x.t;
        }
        for (const auto& [i, j] : muscles) {
            const std::string& n = m.muscles()[i]->name();
            EXPECT_NEAR(y.excitation[j], x.excitation[i], 1e-12) << n << " at t = " << x.t;
            EXPECT_NEAR(y.activation[j], x.activation[i], tol.act) << n << " at t = " << x.t;
            EXPECT_NEAR(y.tendonForce[j], x.tendonForce[i], 0.05 * tol.force) << n << " at t = " << x.t;
        }
        EXPECT_NEAR(y.comX, x.comX, tol.q);
        EXPECT_NEAR(y.comY, x.comY, tol.q);
    };
    // The initial state: exactly mirrored.
    compare(0, {1e-12, 1e-12, 1e-8, 1e-12});
    // The whole step, at the model's accuracy (1e-3). Measured on this pose:
    // max |dq| 1.3e-6 rad, |du| 1.6e-3 rad/s (1.5e-2 at the MTP), |dGRF| 0.15 N,
    // |da| 3e-8, |dF_SE| 3e-3 N, shrinking with a tighter accuracy (integrator
    // sensitivity, not asymmetry). A twin shifted by 9 nodes instead of 10
    // differs by 0.07 rad and 100 N, so these tolerances keep a wide margin.
    for (std::size_t k = 1; k < a.samples.size(); ++k) {
        compare(k, {1e-5, 1e-2, 1.0, 1e-6});
        if (::testing::Test::HasFailure()) return;  // one sample's report is enough
    }
    // The same law on the stride tables: the twin's left-leg curves are the
    // original's right-leg curves over the whole stride, and its right-side
    // muscles run the original's right-side curves half a stride (50 points)
    // later. (Not at 0 %: the twin's 0 % is the original's left muscle at the
    // step's start, while the original's 50 % point is its right muscle at the
    // step's end; they agree only for a periodic step, which this is not.)
    const StrideTable ta = buildStrideTable(m, a, s.strideDuration, false);
    const StrideTable tb = buildStrideTable(m, b, s.strideDuration, false);
    for (const char* base : {"hip_flexion", "knee_flexion", "ankle_dorsiflexion", "mtp_extension"}) {
        const auto& orig = ta.column(std::string(base) + "_r_deg");
        const auto& mirrored = tb.column(std::string(base) + "_l_deg");
        for (int k = 0; k <= 100; ++k) EXPECT_NEAR(mirrored[k], orig[k], 1e-3) << base << " at " << k << " %";
    }
    for (const char* base : {"GRF_x", "GRF_y"}) {
        const auto& orig = ta.column(std::string(base) + "_r_bw");
        const auto& mirrored = tb.column(std::string(base) + "_l_bw");
        for (int k = 0; k <= 100; ++k) EXPECT_NEAR(mirrored[k], orig[k], 1e-3) << base << " at " << k << " %";
    }
    for (const char* col : {"VAS_r_activation", "SOL_r_force_fo", "HAM_r_excitation"}) {
        const auto& orig = ta.column(col);
        const auto& shifted = tb.column(col);
        for (int k = 1; k <= 100; ++k)
            EXPECT_NEAR(shifted[k], orig[k <= 50 ? k + 50 : k - 50], 1e-5) << col << " at " << k << " %";
    }
}

// ------------------------------------------------------------ falls

// Law (docs/simulation.md 3): a model that falls stops early and reports it; an
// early stop is a normal result with the time reached. Zero excitation and a
// trunk already tilted 35 deg and rotating at 400 deg/s: the trunk passes the
// 45 deg fall limit after about 25 ms.
TEST(Simulate, AFallStopsEarlyWithStatusFellAndItsTime) {
    Solution s = Solution::loadFile(fixtureSolutionPath());
    for (auto& kv : s.excitations) kv.second.assign(ControlValues::kNodes, 0.0);
    s.initialAnglesDeg["trunk"] = -35;
    s.initialSpeedsDegPerS["trunk"] = -400;
    const RunnerModel& m = sharedModel();
    StepSimulator sim(m, settingsFor(m, {}));
    const StepResult r = sim.simulate(s);
    ASSERT_EQ(r.status, StepStatus::Fell) << statusName(r.status) << ": " << r.reason;
    EXPECT_STREQ(statusName(r.status), "fell");
    EXPECT_NE(r.reason.find("trunk tilt"), std::string::npos) << r.reason;
    EXPECT_DOUBLE_EQ(r.targetTime, s.strideDuration / 2);
    EXPECT_GT(r.endTime, 0.005);
    EXPECT_LT(r.endTime, 0.1);  // 10 deg at >= 400 deg/s, give or take gravity
    const double tiltEnd = std::fabs(r.finalState.getQ()[m.coordinates()[0].q]) / kRad;
    EXPECT_GT(tiltEnd, 45.0);
    EXPECT_DOUBLE_EQ(r.finalState.getTime(), r.endTime);
    ASSERT_FALSE(r.samples.empty());
    EXPECT_LE(r.samples.back().t, r.endTime);
    for (const auto& smp : r.samples) EXPECT_LE(std::fabs(smp.q[m.coordinates()[0].q]) / kRad, 45.0) << smp.t;
    // The measures of a fallen step keep the status and the time reached.
    const StrideTable table = buildStrideTable(m, r, s.strideDuration, false);
    const Measures meas = computeMeasures(m, r, s.strideDuration, false, table, {});
    EXPECT_EQ(meas.status, "fell");
    EXPECT_DOUBLE_EQ(meas.endTime, r.endTime);
    EXPECT_TRUE(std::isnan(meas.stanceFraction));  // no gait events for an incomplete step
    // Its summary says so first and measures no gait: a partial step's speed
    // or CoT is not the runner's.
    const std::string yaml = summaryYaml(meas);
    const auto first = yaml.find('\n') + 1;
    EXPECT_EQ(yaml.compare(first, 13, "# NOT A GAIT:"), 0) << yaml.substr(0, 300);
    EXPECT_NE(yaml.find("\nstatus: fell\nfailed: true\n"), std::string::npos);
    for (const char* key : {"speed_m_per_s", "stride_length_m", "cot_j_per_m_kg", "peak_vgrf_bw",
                            "knee_flexion_stance_max_deg", "metabolic_power_w_per_kg"})
        EXPECT_NE(yaml.find(std::string("\n") + key + ": .nan\n"), std::string::npos) << key;
    EXPECT_EQ(yaml.find("\nend_time_s: .nan"), std::string::npos);  // the time reached stays
}

// ------------------------------------------------------------ reproducible files

// Law: the same solution simulated twice (each time from its file, with a
// model built anew) gives byte-identical output files.
// summary.yaml records the simulation's wall time (sim_wall_time_s), which no
// two runs share; that one line is masked before comparing (see the report).
TEST(Simulate, SameSolutionTwiceGivesByteIdenticalFiles) {
    const Solution s = Solution::loadFile(fixtureSolutionPath());
    std::string dirs[2];
    for (auto& dir : dirs) {
        dir = makeTempDir("sim");
        SimulationRun run = simulateSolution(s, {}, Detail::Full);
        ASSERT_EQ(run.step.status, StepStatus::Ok) << run.step.reason;
        writeSimulationFiles(dir, *run.model, *run.simulator, run.step, run.stride, run.measures,
                             "solution: " + fixtureSolutionPath());
    }
    auto maskWallTime = [](std::string text) {
        const auto pos = text.find("sim_wall_time_s:");
        if (pos != std::string::npos) text.erase(pos, text.find('\n', pos) - pos);
        return text;
    };
    for (const char* f : {"states.sto", "outputs.sto", "stride.csv", "summary.yaml"}) {
        std::string x = slurp(dirs[0] + "/" + f), y = slurp(dirs[1] + "/" + f);
        ASSERT_FALSE(x.empty()) << f;
        if (std::string(f) == "summary.yaml") {
            x = maskWallTime(x);
            y = maskWallTime(y);
        }
        EXPECT_TRUE(x == y) << f << " differs between two runs of the same solution";
    }
    for (const auto& d : dirs) std::filesystem::remove_all(d);
}

// The output files are the model at their rows (docs/simulation.md, "Outputs
// and states"): a row of states.sto, set into the model at that row's time and
// realized, gives that row of outputs.sto (every force-element output and the
// centre of mass) to 1e-9, with the default integrator, whose steps do not
// fall on the grid. The tables are the files' numbers before printing.
TEST(Simulate, EveryOutputsRowIsTheModelsOutputsAtThatRowsState) {
    const Solution sol = Solution::loadFile(fixtureSolutionPath());
    SimulationRun run = simulateSolution(sol, {}, Detail::Full);
    ASSERT_EQ(run.step.status, StepStatus::Ok) << run.step.reason;
    ASSERT_EQ(run.simulator->settings().integrator, "ros2");
    ASSERT_FALSE(run.step.realized.empty()) << "the default integrator must realize its rows";
    const RunnerModel& m = *run.model;
    const Table states = statesTable(m, run.step);
    const Table outputs = outputsTable(m, *run.simulator, run.step);
    ASSERT_EQ(states.rows.size(), outputs.rows.size());
    const std::size_t nq = m.coordinates().size(), nm = m.muscles().size();
    ASSERT_EQ(static_cast<int>(2 * nq + 2 * nm), m.defaultState().getNY())
        << "states.sto must hold the whole state";
    const std::size_t n = states.rows.size();
    std::size_t checked = 0;
    for (std::size_t k : {n / 7, n / 3, n / 2, (2 * n) / 3, n - 2}) {
        const std::vector<double>& row = states.rows[k];
        SimTK::State st = m.defaultState();
        m.controls().upd(st) = sol.controlsFor(m);
        st.setTime(row[0]);
        for (std::size_t i = 0; i < nq; ++i) {
            st.updQ()[m.coordinates()[i].q] = row[1 + i];
            st.updU()[m.coordinates()[i].u] = row[1 + nq + i];
        }
        for (std::size_t i = 0; i < nm; ++i) {
            m.muscles()[i]->setActivation(st, row[1 + 2 * nq + 2 * i]);
            m.muscles()[i]->setFiberLength(st, row[2 + 2 * nq + 2 * i]);
        }
        m.system().realize(st, SimTK::Stage::Dynamics);
        std::vector<double> expected = {row[0]};
        const SimTK::Vec3 com = m.matter().calcSystemMassCenterLocationInGround(st);
        const SimTK::Vec3 vcom = m.matter().calcSystemMassCenterVelocityInGround(st);
        expected.insert(expected.end(), {com[0], com[1], vcom[0], vcom[1]});
        for (const auto* o : m.outputs()) o->outputValues(st, expected);
        const std::vector<double>& got = outputs.rows[k];
        ASSERT_GE(got.size(), expected.size());
        for (std::size_t c = 0; c < expected.size(); ++c) {
            EXPECT_NEAR(got[c], expected[c], 1e-9 * std::max(1.0, std::fabs(expected[c])))
                << outputs.columns[c] << " at t = " << row[0];
        }
        ++checked;
    }
    EXPECT_EQ(checked, 5u);
}

// The cheap path's error (docs/simulation.md, "Outputs and states"): the
// measures come from rows recorded at the integrator's steps and interpolated
// linearly onto the grid, not from the realized rows. On study 1's MinAct
// result (a steady, periodic step) the measures of the two differ by less
// than the bounds the documentation states; the rows themselves differ a lot
// at the heel-strike transients (the test could not fail otherwise).
TEST(Simulate, CheapPathMeasuresStayWithinTheirDocumentedErrors) {
    const Solution sol = Solution::loadFile(sourcePath("studies/study1/results/minact/best.yaml"));
    SimulateOptions o;
    o.referenceFile = sourcePath("data/reference/running_3.5ms_4subjects_mean_sd.csv");
    SimulationRun run = simulateSolution(sol, o, Detail::Full);
    ASSERT_EQ(run.step.status, StepStatus::Ok) << run.step.reason;
    ASSERT_EQ(run.step.realized.size(), run.step.samples.size());
    const bool full = run.simulator->settings().fullStride;
    StepResult realized = run.step;
    realized.samples = run.step.realized;
    const StrideTable stride = buildStrideTable(*run.model, realized, sol.strideDuration, full);
    const ReferenceData ref = ReferenceData::load(o.referenceFile);
    MeasureOptions mo;
    mo.reference = &ref;
    const Measures exact = computeMeasures(*run.model, realized, sol.strideDuration, full, stride, mo);
    const Measures& cheap = run.measures;
    auto rel = [](double a, double b) { return std::fabs(a - b) / std::max(1e-12, std::fabs(b)); };
    std::printf("cheap path vs realized rows: CoT %.2e, MinAct %.2e, MinStress %.2e, peak vGRF %.2e (relative); "
                "eps_grf %.4f vs %.4f, RMSE mean %.3f vs %.3f SD, stance %.4f vs %.4f\n",
                rel(cheap.costOfTransport, exact.costOfTransport), rel(cheap.minAct, exact.minAct),
                rel(cheap.minStress, exact.minStress), rel(cheap.peakVgrfBW, exact.peakVgrfBW),
                cheap.grfImpulseImbalance, exact.grfImpulseImbalance, cheap.rmseMeanSd, exact.rmseMeanSd,
                cheap.stanceFraction, exact.stanceFraction);
    EXPECT_EQ(cheap.speed, exact.speed);  // the first and last rows are steps of the integrator
    EXPECT_LT(rel(cheap.costOfTransport, exact.costOfTransport), 1e-3);
    EXPECT_LT(rel(cheap.minAct, exact.minAct), 1e-3);
    EXPECT_LT(rel(cheap.minStress, exact.minStress), 2e-3);
    EXPECT_LT(rel(cheap.peakVgrfBW, exact.peakVgrfBW), 1e-2);
    EXPECT_LT(std::fabs(cheap.grfImpulseImbalance - exact.grfImpulseImbalance), 0.03);
    EXPECT_LT(std::fabs(cheap.rmseMeanSd - exact.rmseMeanSd), 0.15);
    EXPECT_LT(std::fabs(cheap.stanceFraction - exact.stanceFraction), 2e-3);
    double worst = 0;
    for (std::size_t k = 0; k < run.step.samples.size(); ++k)
        for (std::size_t f = 0; f < run.step.samples[k].footForce.size(); ++f)
            worst = std::max(worst, (run.step.samples[k].footForce[f] - run.step.realized[k].footForce[f]).norm());
    std::printf("largest foot-force difference between the rows: %.3g BW\n", worst / run.model->bodyWeight());
    EXPECT_GT(worst, 0.05 * run.model->bodyWeight());
}

// Newton's second law for the whole body over the step, both directions: the
// GRF impulse (trapezoid rule over the grid rows, as the measures take it)
// plus the arm-swing impulse minus m g t equals m times the change of the
// CoM velocity. What is left is integration and quadrature error
// (docs/simulation.md "Momentum balance"):
// - RK-Merson at 1e-6: the quadrature of the 1 ms rows only, so rows four
//   times closer leave at most a quarter of it (the trapezoid rule is second
//   order; measured 0.19 -> 0.024 N s);
// - both integrators stay below the band of the impulse-balance penalty,
//   3 % of the braking impulse (the default integrator: 1.5 % here).
TEST(Simulate, MomentumBalanceOfAStepIsWithinTheImpulseBand) {
    const Solution sol = Solution::loadFile(fixtureSolutionPath());
    const RunnerModel& m = sharedModel();
    SimulateOptions merson;
    merson.integrator = "rk_merson";
    merson.accuracy = 1e-6;
    auto balance = [&](const SimulateOptions& o, double sampleInterval) {
        SimulationSettings set = settingsFor(m, o);
        if (sampleInterval > 0) set.sampleInterval = sampleInterval;
        const StepResult step = StepSimulator(m, set).simulate(sol, Detail::Cost);
        EXPECT_EQ(step.status, StepStatus::Ok) << step.reason;
        const MomentumBalance b = momentumBalance(m, step);
        std::printf("%s, rows every %g ms: error x %.4f N s (%.2f %% of braking %.2f N s), y %.4f N s "
                    "(%.2f %% of %.1f N s)\n", set.integrator.c_str(), 1e3 * set.sampleInterval, b.errorX,
                    100 * b.relativeX, b.brakingImpulse, b.errorY, 100 * b.relativeY, b.grfImpulseY);
        return b;
    };
    const MomentumBalance tight = balance(merson, 0);
    const MomentumBalance fine = balance(merson, 2.5e-4);
    const MomentumBalance fast = balance({}, 0);
    ASSERT_GT(tight.brakingImpulse, 1.0) << "the step must brake for the law to mean anything";
    ASSERT_GT(tight.grfImpulseY, 0.5 * tight.gravityImpulse);
    EXPECT_GT(std::fabs(tight.momentumChangeY), 1.0) << "a momentum change the law had to account for";
    EXPECT_LT(std::fabs(fine.errorX), 0.25 * std::fabs(tight.errorX) + 0.01);
    EXPECT_LT(std::fabs(fine.errorY), 0.25 * std::fabs(tight.errorY) + 0.01);
    for (const MomentumBalance* b : {&tight, &fast}) {
        EXPECT_LT(b->relativeX, 0.03);
        EXPECT_LT(b->relativeY, 0.03);
    }
}

// Newton's second law for the whole body, vertically: the CoM's vertical
// velocity changes by the ground's vertical impulse minus gravity's, over the
// body mass (every other force is internal; the arm-swing force is set to 0).
// The impulse is the trapezoid rule over the 1 ms samples of RK-Merson (its
// samples are states at their times; the default integrator's are
// interpolated between 2 ms steps, 0.03 m/s off here), 0.002 m/s off of the
// fixture's 0.96 m/s change.
TEST(StepMeasures, CoMVerticalVelocityChangeIsTheNetVerticalImpulseOverTheMass) {
    Solution s = Solution::loadFile(fixtureSolutionPath());
    s.armAmplitudeBW = 0;
    SimulateOptions o;  // samples at their own times (not interpolated between larger steps)
    o.integrator = "rk_merson";
    o.accuracy = 1e-6;
    const SimulationRun run = simulateSolution(s, o, Detail::Cost);
    ASSERT_EQ(run.step.status, StepStatus::Ok) << run.step.reason;
    const auto& S = run.step.samples;
    auto fy = [](const Sample& x) {
        double f = 0;
        for (const auto& v : x.footForce) f += v[1];
        return f;
    };
    double impulse = 0;
    for (std::size_t k = 1; k < S.size(); ++k) impulse += 0.5 * (fy(S[k - 1]) + fy(S[k])) * (S[k].t - S[k - 1].t);
    ASSERT_GT(impulse, 0);  // the step has a stance
    const double mass = run.model->bodyMass(), g = run.model->bodyWeight() / mass;
    const double expected = impulse / mass - g * (S.back().t - S.front().t);
    EXPECT_NEAR(run.measures.comVyChange, expected, 0.01);  // measured: 0.002
    EXPECT_DOUBLE_EQ(run.measures.comVyChange, S.back().comVy - S.front().comVy);
    EXPECT_DOUBLE_EQ(run.measures.comHeightChange, S.back().comY - S.front().comY);
    EXPECT_GT(std::fabs(run.measures.comVyChange), 0.02);  // a change the law had to account for
}

// ------------------------------------------------------------ computeMeasures on synthetic steps

namespace {

// A synthetic step with known answers (T = 0.7 s, samples every 1 ms over the
// step): the CoM moves at 3.2 m/s; the right foot's vertical GRF rises linearly
// to an impact plateau of 1.6 BW at 25-30 ms (loading rate 1.6/0.025 = 64 BW/s),
// dips to 1.2 BW at 45 ms, peaks at 2.5 BW at 120-125 ms and is unloaded from
// 220 ms; the left foot is unloaded during the step. Every muscle has a
// constant activation, tendon force and metabolic rate.
struct KnownStep {
    static constexpr double T = 0.7, v = 3.2;
    const RunnerModel& m = sharedModel();
    StepResult step;
    std::vector<double> act, force, rate;
    // SEC strain: a half sine over the step, peaking at t = 0.175 s (a sample).
    static constexpr double kPiStep = 3.14159265358979323846;
    static double strainAmplitude(std::size_t i) { return 0.01 * (1 + i % 5); }
    KnownStep() {
        const int footR = footIndex(m, "r");
        const double BW = m.bodyWeight();
        const std::size_t nm = m.muscles().size();
        for (std::size_t i = 0; i < nm; ++i) {
            act.push_back(0.05 + 0.01 * i);
            force.push_back(100.0 + 10.0 * i);
            rate.push_back(5.0 + i);
        }
        const an::Curve tv = {0, 0.025, 0.030, 0.045, 0.120, 0.125, 0.220, 0.350};
        const an::Curve fy = {0, 1.6, 1.6, 1.2, 2.5, 2.5, 0, 0};
        step = syntheticStep(m, T / 2, 350, [&](Sample& s) {
            s.comX = v * s.t;
            s.comY = 0.95;
            s.comVx = v;
            s.footForce[footR] = SimTK::Vec2(0.0, BW * an::interpolate(tv, fy, std::min(s.t, 0.35)));
            for (std::size_t i = 0; i < nm; ++i) {
                s.excitation[i] = s.activation[i] = act[i];
                s.tendonForce[i] = force[i];
                s.tendonStrain[i] = strainAmplitude(i) * std::sin(kPiStep * s.t / 0.35);
                s.metabolicRate[i] = rate[i];
                s.fiberLength[i] = m.muscles()[i]->optimalFiberLength();
            }
        });
    }
};

}  // namespace

// Speed, stride length and frequency, muscle energy, metabolic power and CoT
// (docs/analysis.md): v = dx/t_step, SL = 2 dx, SF = 1/T, P = (E + (1.13 + 0.76)
// m t_step) / t_step / m, CoT = P / v.
TEST(StepMeasures, SpeedEnergyAndCostOfTransportOfAKnownStep) {
    KnownStep k;
    const StrideTable table = buildStrideTable(k.m, k.step, k.T, false);
    const Measures r = computeMeasures(k.m, k.step, k.T, false, table, {});
    const double tStep = 0.35, dx = k.v * tStep, mass = k.m.bodyMass();
    EXPECT_EQ(r.status, "ok");
    EXPECT_NEAR(r.speed, 3.2, 1e-12);
    EXPECT_NEAR(r.strideLength, 2 * dx, 1e-12);
    EXPECT_NEAR(r.strideFrequency, 1 / 0.7, 1e-12);
    double E = 0;
    for (double x : k.rate) E += x * tStep;
    EXPECT_NEAR(r.muscleEnergyStepJ, E, 1e-9);
    const double P = (E + (1.13 + 0.76) * mass * tStep) / tStep / mass;
    EXPECT_NEAR(r.metabolicPowerWPerKg, P, 1e-9);
    EXPECT_NEAR(r.costOfTransport, P / k.v, 1e-9);
    // Energy per muscle over the stride: the r and l muscles over the step.
    const int vasR = muscleIndex(k.m, "VAS_r"), vasL = muscleIndex(k.m, "VAS_l");
    EXPECT_NEAR(r.muscles.at("VAS").energyJ, (k.rate[vasR] + k.rate[vasL]) * tStep, 1e-9);
    // Peak stress: max F / PCSA over both sides [N/cm^2].
    const double pcsa = k.m.muscles()[vasR]->pcsa() * 1e4;
    EXPECT_NEAR(r.muscles.at("VAS").peakStressNPerCm2, std::max(k.force[vasR], k.force[vasL]) / pcsa, 1e-9);
    // Peak SEC strain: max over the stride and both sides of (L_SE - Ls)/Ls.
    for (const char* g : {"VAS", "HAM", "SOL"}) {
        const int ir = muscleIndex(k.m, std::string(g) + "_r"), il = muscleIndex(k.m, std::string(g) + "_l");
        EXPECT_NEAR(r.muscles.at(g).peakSecStrain,
                    std::max(KnownStep::strainAmplitude(ir), KnownStep::strainAmplitude(il)), 1e-9)
            << g;
    }
}

// Impact peak and loading rate (docs/analysis.md: mean slope from 20 % to 80 % of
// the impact peak), peak vGRF, toe-off, stance and flight fractions.
TEST(StepMeasures, ImpactPeakAndLoadingRateOfAKnownVerticalGrf) {
    KnownStep k;
    const StrideTable table = buildStrideTable(k.m, k.step, k.T, false);
    const Measures r = computeMeasures(k.m, k.step, k.T, false, table, {});
    EXPECT_TRUE(r.impactPeakDistinct);
    EXPECT_NEAR(r.impactPeakBW, 1.6, 1e-9);
    EXPECT_NEAR(r.loadingRateBWPerS, 64.0, 1e-6);
    EXPECT_NEAR(r.peakVgrfBW, 2.5, 1e-9);
    // Loaded above 1 % BW: from 0.01/64 s to 0.22 - 0.01 / (2.5/0.095) s.
    const double on = 0.01 / 64, off = 0.22 - 0.01 * 0.095 / 2.5;
    EXPECT_NEAR(r.toeOffFraction, off / k.T, 2e-3);
    EXPECT_NEAR(r.stanceFraction, (off - on) / k.T, 2e-3);
    // The left foot takes the same stance half a stride later: flight = 1 - 2 stance.
    EXPECT_NEAR(r.flightFraction, 1 - 2 * (off - on) / k.T, 4e-3);
}

// RMSE in SD units against a reference, with each variable off by a known
// number of its stride-averaged SDs (and the knee in the reference's sign:
// knee angle - = flexion), and ZLCC against EMG envelopes with known
// correlations (+1, -1 and 0).
TEST(StepMeasures, RmseInSdUnitsAndZlccOfKnownCurves) {
    KnownStep k;
    const ReferenceData ref = ReferenceData::load(sourcePath("data/reference/running_3.5ms_4subjects_mean_sd.csv"));
    auto sdBar = [&](const char* v) {
        double sum = 0;
        for (double x : ref.sd(v)) sum += x;
        return sum / ref.sd(v).size();
    };
    StrideTable table;
    for (int i = 0; i <= 100; ++i) table.pct.push_back(i);
    auto shifted = [&](const char* v, double nSd, double sign) {
        std::vector<double> c = ref.mean(v);
        for (double& x : c) x = sign * (x + nSd * sdBar(v));
        return c;
    };
    table.add("hip_flexion_r_deg", shifted(refvar::kHipFlexion, 1.0, 1));
    table.add("knee_flexion_r_deg", shifted(refvar::kKneeAngle, 2.0, -1));
    table.add("ankle_dorsiflexion_r_deg", shifted(refvar::kAnkleAngle, -0.5, 1));
    table.add("GRF_x_r_bw", shifted(refvar::kGrfX, 3.0, 1));
    table.add("GRF_y_r_bw", shifted(refvar::kGrfY, 0.25, 1));
    std::vector<double> x(101), sinc(101), cosc(101);
    for (int i = 0; i <= 100; ++i) {
        x[i] = 0.5 + 0.4 * std::sin(2 * kPi * i / 100.0) + 0.05 * std::sin(6 * kPi * i / 100.0);
        sinc[i] = 1 + std::sin(2 * kPi * i / 100.0);
        cosc[i] = 1 + std::cos(2 * kPi * i / 100.0);
    }
    table.add("VAS_r_activation", x);
    table.add("SOL_r_activation", x);
    table.add("TA_r_activation", sinc);
    table.add("GLU_r_activation", x);  // no EMG for GLU: not compared
    const std::string dir = makeTempDir("sim");
    {
        std::ofstream out(dir + "/emg.csv");
        out << "# synthetic envelopes\npct_stride,VAS,SOL,TA\n";
        out.precision(17);
        for (int i = 0; i <= 100; ++i) out << i << "," << 3 * x[i] + 2 << "," << 1 - x[i] << "," << cosc[i] << "\n";
    }
    const EmgData emg = EmgData::loadEnvelopes(dir + "/emg.csv");
    MeasureOptions opt;
    opt.reference = &ref;
    opt.emg = &emg;
    const Measures r = computeMeasures(k.m, k.step, k.T, false, table, opt);
    ASSERT_TRUE(r.hasReference);
    ASSERT_EQ(r.rmse.size(), 5u);
    EXPECT_NEAR(r.rmse.at("hip").in_sd, 1.0, 1e-9);
    EXPECT_NEAR(r.rmse.at("knee").in_sd, 2.0, 1e-9);
    EXPECT_NEAR(r.rmse.at("ankle").in_sd, 0.5, 1e-9);
    EXPECT_NEAR(r.rmse.at("grf_x").in_sd, 3.0, 1e-9);
    EXPECT_NEAR(r.rmse.at("grf_y").in_sd, 0.25, 1e-9);
    EXPECT_NEAR(r.rmse.at("knee").absolute, 2.0 * sdBar(refvar::kKneeAngle), 1e-9);
    EXPECT_NEAR(r.rmseMeanSd, (1 + 2 + 0.5 + 3 + 0.25) / 5, 1e-9);
    EXPECT_NEAR(r.muscles.at("VAS").zlcc, 1.0, 1e-12);
    EXPECT_NEAR(r.muscles.at("SOL").zlcc, -1.0, 1e-12);
    EXPECT_NEAR(r.muscles.at("TA").zlcc, 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(r.muscles.at("GLU").zlcc));
    std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------ solution files

// Law: Solution::toYaml writes every number so that loading it gives the same
// double, bit for bit (and writing again gives the same text).
TEST(SolutionFile, RoundTripsEveryNumberExactly) {
    std::mt19937_64 rng(20240607);
    std::uniform_real_distribution<double> uni(0, 1);
    Solution s;
    s.modelFile = "../../models/runner2d.yaml";  // relative to test/data/ (the file must exist)
    s.strideDuration = 0.6 + 0.2 * uni(rng);
    s.armAmplitudeBW = 0.25 * uni(rng);
    s.armPhase = -3 + 6 * uni(rng);
    s.mtpStiffness = 300 * uni(rng);
    for (const char* n : {"trunk", "hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"}) {
        s.initialAnglesDeg[n] = -60 + 120 * uni(rng);
        s.initialSpeedsDegPerS[n] = -1000 + 2000 * uni(rng);
    }
    s.initialAnglesDeg["hip_l"] = 1.0 / 3.0;
    s.initialSpeedsDegPerS["knee_l"] = 1e-300;  // tiny but normal
    s.initialVx = 3.5 + uni(rng);
    s.initialVy = -uni(rng);
    for (const char* g : {"ILP", "GLU", "VAS", "BF", "TA", "SOL", "RF", "HAM", "GAS"}) {
        std::vector<double> v(ControlValues::kNodes);
        for (double& x : v) x = uni(rng);
        s.excitations[g] = v;
    }
    s.excitations["VAS"][0] = 0.0;
    s.excitations["VAS"][1] = 1.0;
    s.excitations["VAS"][2] = 0.1;
    s.excitations["VAS"][3] = std::nextafter(1.0, 0.0);

    const std::string text = s.toYaml();
    const std::string where = std::string(STRIDE_SOURCE_DIR) + "/test/data/solution.yaml";
    const Solution t = Solution::load(Config::loadString(text, where));
    EXPECT_EQ(t.modelFile, s.modelFile);
    EXPECT_EQ(t.modelPath, std::string(STRIDE_SOURCE_DIR) + "/test/data/../../models/runner2d.yaml");
    EXPECT_EQ(t.strideDuration, s.strideDuration);
    EXPECT_EQ(t.armAmplitudeBW, s.armAmplitudeBW);
    EXPECT_EQ(t.armPhase, s.armPhase);
    EXPECT_EQ(t.mtpStiffness, s.mtpStiffness);
    EXPECT_EQ(t.initialAnglesDeg, s.initialAnglesDeg);
    EXPECT_EQ(t.initialSpeedsDegPerS, s.initialSpeedsDegPerS);
    EXPECT_EQ(t.initialVx, s.initialVx);
    EXPECT_EQ(t.initialVy, s.initialVy);
    EXPECT_EQ(t.excitations, s.excitations);
    EXPECT_EQ(t.toYaml(), text);

    // The shipped fixture too: load -> write -> load gives the same numbers.
    const Solution f = Solution::loadFile(fixtureSolutionPath());
    const Solution g = Solution::load(Config::loadString(f.toYaml(), fixtureSolutionPath()));
    EXPECT_EQ(g.excitations, f.excitations);
    EXPECT_EQ(g.initialAnglesDeg, f.initialAnglesDeg);
    EXPECT_EQ(g.initialSpeedsDegPerS, f.initialSpeedsDegPerS);
    EXPECT_EQ(g.modelPath, f.modelPath);
    EXPECT_EQ(g.armAmplitudeBW, f.armAmplitudeBW);
    EXPECT_EQ(g.armPhase, f.armPhase);
}

// ------------------------------------------------------------ numerical faults
//
// Law (docs/simulation.md 3): a step that cannot start or cannot go on is a result
// with a status and its reason, never a crash or a hang; a step cap and a
// wall-time cap bound every simulation.

// In a file, a non-finite number is bad input at its line and key.
TEST(SimulateFaults, NonFiniteNumbersInASolutionFileAreInputErrors) {
    const std::string text = readText(fixtureSolutionPath());
    struct Case { std::string from, to, key; };
    const std::vector<Case> cases = {
        {"hip_r: -100", "hip_r: .nan", "initial.speeds_deg_per_s.hip_r"},
        {"knee_r: 10", "knee_r: -.inf", "initial.angles_deg.knee_r"},
        {"trunk_velocity: [3.5, -0.3]", "trunk_velocity: [.Inf, -0.3]", "initial.trunk_velocity[0]"},
        {"stride_duration: 0.7", "stride_duration: 1e999", "stride_duration"},
    };
    for (const auto& c : cases) {
        std::string bad = text;
        ASSERT_NE(bad.find(c.from), std::string::npos) << c.from;
        bad.replace(bad.find(c.from), c.from.size(), c.to);
        try {
            Solution::load(Config::loadString(bad, fixtureSolutionPath()));
            ADD_FAILURE() << c.to << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.key(), c.key) << e.what();
            EXPECT_EQ(e.line(), lineOf(bad, c.to)) << e.what();
        }
    }
}

// Made in code (an optimizer's candidate, a script): a NaN initial speed is an
// invalid initial state, reported before any integration.
TEST(SimulateFaults, NonFiniteInitialStateIsReportedAndNotIntegrated) {
    Solution s = Solution::loadFile(fixtureSolutionPath());
    s.initialSpeedsDegPerS["hip_r"] = std::nan("");
    const RunnerModel& m = sharedModel();
    const StepResult r = StepSimulator(m, settingsFor(m, {})).simulate(s);
    EXPECT_EQ(r.status, StepStatus::InvalidInitialState) << statusName(r.status);
    EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.samples.empty());
    EXPECT_EQ(r.endTime, 0.0);
}

// A tendon slack length longer than the whole muscle-tendon path leaves the
// fibre no length at which it is isometric: invalid_initial_state, naming the
// muscle. (The model itself is valid: another pose could be reachable.)
TEST(SimulateFaults, AMuscleWithoutIsometricEquilibriumIsAnInvalidInitialState) {
    const auto model = buildText(modelTextWith("slack_length: 0.1070", "slack_length: 5.0"));  // VAS
    const Solution s = Solution::loadFile(fixtureSolutionPath());
    const StepResult r = StepSimulator(*model, settingsFor(*model, {})).simulate(s);
    EXPECT_EQ(r.status, StepStatus::InvalidInitialState) << statusName(r.status) << ": " << r.reason;
    EXPECT_STREQ(statusName(r.status), "invalid_initial_state");
    EXPECT_NE(r.reason.find("VAS"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("isometric equilibrium"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.samples.empty());
    // The measures keep the status and reason, so summary.yaml reports them.
    const StrideTable table = buildStrideTable(*model, r, s.strideDuration, false);
    const Measures meas = computeMeasures(*model, r, s.strideDuration, false, table, {});
    EXPECT_EQ(meas.status, "invalid_initial_state");
    EXPECT_EQ(meas.reason, r.reason);
}

// Absurd initial speeds (a million deg/s at every leg joint): the step ends
// early with a failure status and its reason, within the caps. With the fall
// checks switched off, what stops it is the divergence itself: a non-finite
// state, the integrator giving up, or a cap.
TEST(SimulateFaults, ADivergingStepEndsEarlyWithAStatusAndItsReason) {
    Solution s = Solution::loadFile(fixtureSolutionPath());
    for (auto& kv : s.initialSpeedsDegPerS)
        if (kv.first != "trunk") kv.second = (kv.first.back() == 'l' ? -1 : 1) * 1e6;
    s.initialVx = 1e4;
    const RunnerModel& m = sharedModel();
    SimulationSettings settings = settingsFor(m, {});
    for (const bool fallChecks : {true, false}) {
        if (!fallChecks) {
            settings.minHipHeight = -1e300;
            settings.maxTrunkTiltDeg = 1e300;
            settings.maxSteps = 1000;  // the integrator crawls (steps of ~1e-7 s): let the cap stop it soon
        }
        const StepResult r = StepSimulator(m, settings).simulate(s);
        std::printf("diverging step, fall checks %s: %s (%s) at t = %g s after %ld steps, %.3f s\n",
                    fallChecks ? "on" : "off", statusName(r.status), r.reason.c_str(), r.endTime,
                    r.integratorSteps, r.wallSeconds);
        EXPECT_NE(r.status, StepStatus::Ok);
        EXPECT_NE(r.status, StepStatus::InvalidInitialState) << r.reason;  // it starts, then diverges
        if (!fallChecks) EXPECT_NE(r.status, StepStatus::Fell) << r.reason;
        EXPECT_FALSE(r.reason.empty());
        EXPECT_LT(r.endTime, r.targetTime);
        EXPECT_LE(r.integratorSteps, settings.maxSteps + 50);  // caps are checked every <= 50 steps
        EXPECT_LT(r.wallSeconds, settings.maxCpuSeconds + 30);
    }
}

// The two caps: a step cap and a CPU-time cap each stop a normal step early
// with status step_limit and say which cap it was.
TEST(SimulateFaults, StepAndTimeCapsStopAStepWithStatusStepLimit) {
    const Solution s = Solution::loadFile(fixtureSolutionPath());
    const RunnerModel& m = sharedModel();
    SimulationSettings few = settingsFor(m, {});
    few.maxSteps = 30;
    const StepResult bySteps = StepSimulator(m, few).simulate(s);
    EXPECT_EQ(bySteps.status, StepStatus::StepLimit) << statusName(bySteps.status);
    EXPECT_STREQ(statusName(bySteps.status), "step_limit");
    EXPECT_NE(bySteps.reason.find("more than 30 integrator steps"), std::string::npos) << bySteps.reason;
    EXPECT_LT(bySteps.endTime, bySteps.targetTime);

    SimulationSettings brief = settingsFor(m, {});
    brief.maxCpuSeconds = 0.002;  // a whole step takes about 30 ms with ros2
    const StepResult byTime = StepSimulator(m, brief).simulate(s);
    EXPECT_EQ(byTime.status, StepStatus::StepLimit) << statusName(byTime.status);
    EXPECT_NE(byTime.reason.find("CPU-time cap of 0.002 s"), std::string::npos) << byTime.reason;
    EXPECT_LT(byTime.endTime, byTime.targetTime);
    EXPECT_LT(byTime.wallSeconds, 2.0);  // stops at the first check past the cap, not at the end
}
