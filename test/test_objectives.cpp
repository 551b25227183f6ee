// The optimization problem (docs/optimization.md 1-2): objectives and penalties on
// synthetic cases with known answers, the criteria of computeMeasures on
// synthetic samples, the decision-vector scaling, and the failure cost of the
// runner evaluator.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>

#include "analysis/measures.h"
#include "common/config.h"
#include "common/reference_data.h"
#include "optimize/cost_term.h"
#include "optimize/design_variables.h"
#include "optimize/experiment.h"
#include "optimize/runner_evaluator.h"
#include "simulate/measures.h"
#include "simulate/stride.h"
#include "synthetic_step.h"

using namespace stride;
using namespace stride::testing;
namespace an = stride::analysis;

namespace {

const double kPi = 3.14159265358979323846;
const double kRad = kPi / 180.0;

std::unique_ptr<CostTerm> term(const std::string& yaml) {
    return makeCostTerm(Config::loadString(yaml, "experiment.yaml"));
}

// A CostContext over hand-made Measures (the terms read only what they need).
struct Context {
    const RunnerModel& model = sharedModel();
    Solution solution;
    StepResult step;
    StrideTable stride;
    Measures measures;
    CostContext ctx() const { return CostContext{model, solution, step, stride, measures, nullptr}; }
};

// A synthetic step, T = 0.7 s, samples every 1 ms over [0, 0.35]: CoM at
// 3.2 m/s; muscle i at constant activation a_i, tendon force F_i and
// metabolic rate r_i; passive moments constant (2, 3) N m; horizontal GRF
// -100 N (braking) on samples 1..99, +150 N (propelling) on samples 101..299,
// zero at samples 0, 100 and from 300 on (so the sign changes at samples).
struct KnownStep {
    static constexpr double T = 0.7, v = 3.2, tf = 0.35;
    const RunnerModel& m = sharedModel();
    StepResult step;
    std::vector<double> act, force, rate;
    explicit KnownStep(bool linearActivation = false) {
        const std::size_t nm = m.muscles().size();
        for (std::size_t i = 0; i < nm; ++i) {
            act.push_back(0.05 + 0.01 * i);
            force.push_back(100.0 + 10.0 * i);
            rate.push_back(5.0 + i);
        }
        const int footR = footIndex(m, "r");
        const double BW = m.bodyWeight();
        int k = 0;
        step = syntheticStep(m, tf, 350, [&](Sample& s) {
            s.comX = v * s.t;
            s.comY = 0.95;
            s.comVx = v;
            const double fx = (k >= 1 && k <= 99) ? -100.0 : (k >= 101 && k <= 299) ? 150.0 : 0.0;
            s.footForce[footR] = SimTK::Vec2(fx, k < 300 ? BW : 0.0);
            for (std::size_t i = 0; i < nm; ++i) {
                s.activation[i] = s.excitation[i] = linearActivation ? act[i] * s.t / tf : act[i];
                s.tendonForce[i] = force[i];
                s.metabolicRate[i] = rate[i];
                s.fiberLength[i] = m.muscles()[i]->optimalFiberLength();
            }
            s.passive = {2.0, 3.0};
            ++k;
        });
    }
    Measures measures(const MeasureOptions& opt = {}) const {
        const StrideTable table = buildStrideTable(m, step, T, false);
        return computeMeasures(m, step, T, false, table, opt);
    }
};

}  // namespace

// ------------------------------------------------------------ the criteria in computeMeasures

// MinAct = (1/t_f) sum_i integral a_i^2 dt: with constant activations, sum a_i^2.
TEST(Criteria, MinActOfConstantActivationsIsTheSumOfSquares) {
    KnownStep k;
    const Measures r = k.measures();
    double expected = 0;
    for (double a : k.act) expected += a * a;
    EXPECT_NEAR(r.minAct, expected, 1e-12 * expected);
}

// With a_i(t) = c_i t / t_f the integral is c_i^2 t_f / 3, so MinAct = sum c_i^2 / 3
// (the trapezoid rule on 1 ms samples is within 1e-5 of it).
TEST(Criteria, MinActOfLinearActivationsIsAThirdOfTheSumOfSquares) {
    KnownStep k(true);
    const Measures r = k.measures();
    double expected = 0;
    for (double a : k.act) expected += a * a / 3;
    EXPECT_NEAR(r.minAct, expected, 1e-5 * expected);
}

// MinStress = (1/t_f) sum_i integral (F_i / PCSA_i)^2 dt with PCSA in cm^2;
// MinCoT = E_mus / (m dx); MaxSpeed = -dx / t_f.
TEST(Criteria, MinStressMinCotAndMaxSpeedOfAKnownStep) {
    KnownStep k;
    const Measures r = k.measures();
    double stress = 0, energy = 0;
    for (std::size_t i = 0; i < k.m.muscles().size(); ++i) {
        const double s = k.force[i] / (k.m.muscles()[i]->pcsa() * 1e4);
        stress += s * s;
        energy += k.rate[i] * k.tf;
    }
    EXPECT_NEAR(r.minStress, stress, 1e-12 * stress);
    EXPECT_NEAR(r.minCot, energy / (k.m.bodyMass() * k.v * k.tf), 1e-12);
    EXPECT_NEAR(r.maxSpeed, -k.v, 1e-12);
}

// eps_pas = sum over joints of integral M^2 dt: (2^2 + 3^2) t_f.
// eps_grf = larger over smaller horizontal impulse minus one.
TEST(Criteria, PassiveMomentIntegralAndGrfImpulseImbalanceOfAKnownStep) {
    KnownStep k;
    const Measures r = k.measures();
    EXPECT_NEAR(r.passiveMomentIntegral, 13.0 * k.tf, 1e-12);
    // Trapezoids: 99 full 1 ms intervals of each value plus two half-intervals of ramps.
    const double braking = 100.0 * 0.099, propelling = 150.0 * 0.199;
    EXPECT_NEAR(r.grfImpulseImbalance, propelling / braking - 1, 1e-9);
}

// Periodicity through computeMeasures: a final state that is the exact mirror
// of the initial one has no error; turning the final left knee by 4 deg turns
// the left shank, foot and toes by 4 deg (errors of the right shank, foot and
// toes segments), and 25 deg/s more at the final left hip turns the whole left
// leg 25 deg/s faster: Periodicity = 3 x 4^2 + 4 x 25^2 = 2548.
TEST(Criteria, PeriodicityComparesTheMirroredFinalStateWithTheInitialState) {
    KnownStep k;
    const RunnerModel& m = k.m;
    SimTK::State s0 = m.defaultState();
    const std::map<std::string, double> pose = {{"hip_r", 25}, {"knee_r", -15}, {"ankle_r", 5},
                                                {"hip_l", -10}, {"knee_l", -70}, {"ankle_l", -15}};
    const std::map<std::string, double> speed = {{"trunk_rotation", 10}, {"hip_r", -200}, {"knee_r", 300},
                                                 {"ankle_r", 40},       {"hip_l", 150},   {"knee_l", -250}};
    for (const auto& kv : pose) s0.updQ()[m.coordinate(kv.first).q] = kv.second * kRad;
    for (const auto& kv : speed) s0.updU()[m.coordinate(kv.first).u] = kv.second * kRad;
    s0.updU()[m.coordinate("trunk_x").u] = 3.5;
    auto mirror = [&](const SimTK::State& s) {
        SimTK::State out = s;
        for (const auto& c : m.coordinates()) {
            std::string n = c.name;
            if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) n.back() = 'l';
            else if (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0) n.back() = 'r';
            out.updQ()[m.coordinate(n).q] = s.getQ()[c.q];
            out.updU()[m.coordinate(n).u] = s.getU()[c.u];
        }
        out.updQ()[m.coordinate("trunk_x").q] = 1.1;  // it ran forward
        return out;
    };
    k.step.initialState = s0;
    k.step.finalState = mirror(s0);
    const Measures exact = k.measures();
    ASSERT_EQ(exact.periodicity.segments.size(), 9u);
    for (std::size_t i = 0; i < 9; ++i) {
        EXPECT_NEAR(exact.periodicity.result.angle_errors_deg[i], 0.0, 1e-9) << exact.periodicity.segments[i];
        EXPECT_NEAR(exact.periodicity.result.velocity_errors_deg_s[i], 0.0, 1e-9) << exact.periodicity.segments[i];
    }
    EXPECT_TRUE(exact.periodicity.result.ok);

    k.step.finalState.updQ()[m.coordinate("knee_l").q] += 4 * kRad;
    k.step.finalState.updU()[m.coordinate("hip_l").u] += 25 * kRad;
    const Measures off = k.measures();
    std::map<std::string, double> angleErr, velErr;
    for (std::size_t i = 0; i < 9; ++i) {
        angleErr[off.periodicity.segments[i]] = off.periodicity.result.angle_errors_deg[i];
        velErr[off.periodicity.segments[i]] = off.periodicity.result.velocity_errors_deg_s[i];
    }
    for (const char* seg : {"shank_r", "foot_r", "toes_r"}) EXPECT_NEAR(std::fabs(angleErr[seg]), 4.0, 1e-9) << seg;
    for (const char* seg : {"trunk", "thigh_r", "thigh_l", "shank_l"}) EXPECT_NEAR(angleErr[seg], 0.0, 1e-9) << seg;
    for (const char* seg : {"thigh_r", "shank_r", "foot_r", "toes_r"})
        EXPECT_NEAR(std::fabs(velErr[seg]), 25.0, 1e-9) << seg;
    EXPECT_NEAR(velErr["trunk"], 0.0, 1e-9);
    Context c;
    c.measures = off;
    EXPECT_NEAR(term("{type: Periodicity}")->value(c.ctx()), 3 * 16.0 + 4 * 625.0, 1e-6);
}

// ------------------------------------------------------------ each term on hand-made Measures

// Tracking = sum_i sum_j ((X_sim - X_ref)/SD_i)^2 / (n_var n) = the mean over
// the five variables of the squared RMSE in SD units.
TEST(CostTerms, TrackingIsTheMeanSquaredRmseInSdUnits) {
    Context c;
    auto set = [&](const char* k, double v) { c.measures.rmse[k].in_sd = v; };
    set("hip", 1.0);
    set("knee", 2.0);
    set("ankle", 0.5);
    set("grf_x", 3.0);
    set("grf_y", 0.25);
    const auto t = term("{type: Tracking}");
    EXPECT_TRUE(t->needsReference());
    EXPECT_EQ(t->name(), "tracking");
    EXPECT_NEAR(t->value(c.ctx()), (1 + 4 + 0.25 + 9 + 0.0625) / 5, 1e-12);
}

// Tracking end to end: computeMeasures against the shipped reference, with
// deviations that vary over the stride, equals the spec's double sum computed
// here point by point.
TEST(CostTerms, TrackingThroughComputeMeasuresEqualsTheSpecFormula) {
    KnownStep k;
    const ReferenceData ref = ReferenceData::load(sourcePath("data/reference/running_3.5ms_4subjects_mean_sd.csv"));
    struct V { const char* sim; const char* ref; double sign, amp; };
    const V vars[] = {{"hip_flexion_r_deg", refvar::kHipFlexion, 1, 1.3},
                      {"knee_flexion_r_deg", refvar::kKneeAngle, -1, 0.7},
                      {"ankle_dorsiflexion_r_deg", refvar::kAnkleAngle, 1, 2.1},
                      {"GRF_x_r_bw", refvar::kGrfX, 1, 0.4},
                      {"GRF_y_r_bw", refvar::kGrfY, 1, 1.7}};
    StrideTable table;
    for (int i = 0; i <= 100; ++i) table.pct.push_back(i);
    double oc = 0;
    int vi = 0;
    for (const auto& v : vars) {
        const auto& mean = ref.mean(v.ref);
        double sdBar = 0;
        for (double x : ref.sd(v.ref)) sdBar += x / 101;
        std::vector<double> sim(101);
        for (int j = 0; j <= 100; ++j) {
            const double d = v.amp * sdBar * (std::cos(2 * kPi * j / 100.0 + vi) + 0.3);
            sim[j] = v.sign * (mean[j] + d);
            oc += (d / sdBar) * (d / sdBar);
        }
        table.add(v.sim, sim);
        ++vi;
    }
    oc /= 5 * 101;
    MeasureOptions opt;
    opt.reference = &ref;
    Context c;
    c.measures = computeMeasures(k.m, k.step, k.T, false, table, opt);
    EXPECT_NEAR(term("{type: Tracking}")->value(c.ctx()), oc, 1e-9 * oc);
}

TEST(CostTerms, MinActMinStressMinCotMaxSpeedReadTheirCriteria) {
    Context c;
    c.measures.minAct = 0.31;
    c.measures.minStress = 42.0;
    c.measures.minCot = 3.9;
    c.measures.maxSpeed = -4.5;
    EXPECT_DOUBLE_EQ(term("{type: MinAct}")->value(c.ctx()), 0.31);
    EXPECT_DOUBLE_EQ(term("{type: MinStress}")->value(c.ctx()), 42.0);
    EXPECT_DOUBLE_EQ(term("{type: MinCoT}")->value(c.ctx()), 3.9);
    EXPECT_DOUBLE_EQ(term("{type: MaxSpeed}")->value(c.ctx()), -4.5);
    // Through computeMeasures on the known step: MinAct = sum a_i^2.
    KnownStep k;
    c.measures = k.measures();
    double sumA2 = 0;
    for (double a : k.act) sumA2 += a * a;
    EXPECT_NEAR(term("{type: MinAct}")->value(c.ctx()), sumA2, 1e-12);
    EXPECT_NEAR(term("{type: MaxSpeed}")->value(c.ctx()), -k.v, 1e-12);
}

// f = weight * value / scale; the criteria default to "scale at the initial
// guess" (|value|, or 1 for 0 or a non-finite value), the penalties to 1.
TEST(CostTerms, WeightAndScale) {
    Context c;
    c.measures.minAct = 3.0;
    EXPECT_DOUBLE_EQ(term("{type: MinAct, weight: 2, scale: 4}")->weighted(c.ctx()), 1.5);
    auto t = term("{type: MinAct}");
    EXPECT_TRUE(t->scaleFromInitial());
    EXPECT_DOUBLE_EQ(t->weight(), 1.0);
    t->setScaleFromInitial(-0.5);
    EXPECT_DOUBLE_EQ(t->scale(), 0.5);
    EXPECT_DOUBLE_EQ(t->weighted(c.ctx()), 6.0);
    t->setScaleFromInitial(0.0);
    EXPECT_DOUBLE_EQ(t->scale(), 1.0);
    t->setScaleFromInitial(std::nan(""));
    EXPECT_DOUBLE_EQ(t->scale(), 1.0);
    EXPECT_TRUE(term("{type: MaxSpeed, scale: initial}")->scaleFromInitial());
    EXPECT_FALSE(term("{type: MinAct, scale: 2}")->scaleFromInitial());
    EXPECT_FALSE(term("{type: Periodicity, weight: 0.1}")->scaleFromInitial());
    EXPECT_DOUBLE_EQ(term("{type: Periodicity, weight: 0.1}")->scale(), 1.0);
}

// eps_theta + eps_omega: only segments outside the tolerance count, each with
// its whole squared error (3 deg and 20 deg/s by default).
TEST(CostTerms, PeriodicityCountsOnlySegmentsOutsideTheTolerance) {
    Context c;
    c.measures.periodicity.result.angle_errors_deg = {1.0, -4.0, 2.9, 3.5, -3.0};
    c.measures.periodicity.result.velocity_errors_deg_s = {10.0, -25.0, 19.9, 20.0, 0.0};
    EXPECT_NEAR(term("{type: Periodicity}")->value(c.ctx()), 16.0 + 12.25 + 625.0, 1e-12);
    EXPECT_NEAR(term("{type: Periodicity, angle_tolerance_deg: 5, velocity_tolerance_deg_per_s: 30}")->value(c.ctx()),
                0.0, 1e-12);
    EXPECT_NEAR(term("{type: Periodicity, angle_tolerance_deg: 0, velocity_tolerance_deg_per_s: 0}")->value(c.ctx()),
                1 + 16 + 2.9 * 2.9 + 12.25 + 9 + 100 + 625 + 19.9 * 19.9 + 400, 1e-9);
    // A non-finite error is never "within tolerance".
    c.measures.periodicity.result.angle_errors_deg[0] = std::nan("");
    EXPECT_TRUE(std::isnan(term("{type: Periodicity}")->value(c.ctx())));
}

// Vertical periodicity: (|dvy| - tolerance)^2 beyond the tolerance (0.05 m/s
// by default), zero within it, in either direction.
TEST(CostTerms, VerticalPeriodicityCountsOnlyTheChangeBeyondItsTolerance) {
    Context c;
    c.measures.comVyChange = -0.35;
    EXPECT_NEAR(term("{type: VerticalPeriodicity}")->value(c.ctx()), 0.3 * 0.3, 1e-12);
    EXPECT_NEAR(term("{type: VerticalPeriodicity, tolerance_m_per_s: 0.1}")->value(c.ctx()), 0.25 * 0.25, 1e-12);
    EXPECT_EQ(term("{type: VerticalPeriodicity, tolerance_m_per_s: 0.4}")->value(c.ctx()), 0.0);
    c.measures.comVyChange = 0.35;  // rising as much costs the same
    EXPECT_NEAR(term("{type: VerticalPeriodicity}")->value(c.ctx()), 0.3 * 0.3, 1e-12);
    EXPECT_FALSE(term("{type: VerticalPeriodicity}")->scaleFromInitial());
    c.measures.comVyChange = std::nan("");
    EXPECT_TRUE(std::isnan(term("{type: VerticalPeriodicity}")->value(c.ctx())));
    EXPECT_THROW(term("{type: VerticalPeriodicity, tolerance_m_per_s: -1}"), InputError);
    EXPECT_THROW(term("{type: VerticalPeriodicity, tolerance: 0.1}"), InputError);
}

TEST(CostTerms, PassiveMomentsAndGrfImpulseReadTheirPenalties) {
    Context c;
    c.measures.passiveMomentIntegral = 12.5;
    c.measures.grfImpulseImbalance = 0.2;
    EXPECT_DOUBLE_EQ(term("{type: PassiveMoments}")->value(c.ctx()), 12.5);
    EXPECT_DOUBLE_EQ(term("{type: GrfImpulse}")->value(c.ctx()), 0.2);
    // With a tolerance only the excess counts, and an imbalance inside it is free.
    EXPECT_NEAR(term("{type: GrfImpulse, tolerance: 0.05}")->value(c.ctx()), 0.15, 1e-15);
    EXPECT_DOUBLE_EQ(term("{type: GrfImpulse, tolerance: 0.25}")->value(c.ctx()), 0.0);
    EXPECT_THROW(term("{type: GrfImpulse, tolerance: -0.1}"), InputError);
    c.measures.grfImpulseImbalance = std::nan("");
    EXPECT_TRUE(std::isnan(term("{type: GrfImpulse, tolerance: 0.05}")->value(c.ctx())));
    // Through computeMeasures on the known step.
    KnownStep k;
    c.measures = k.measures();
    EXPECT_NEAR(term("{type: PassiveMoments}")->value(c.ctx()), 13.0 * k.tf, 1e-12);
    EXPECT_NEAR(term("{type: GrfImpulse}")->value(c.ctx()), (150.0 * 0.199) / (100.0 * 0.099) - 1, 1e-9);
}

// eps_speed = (v - v_target)^2, the target a number or another run's summary.
TEST(CostTerms, TargetSpeedIsTheSquaredSpeedError) {
    Context c;
    c.measures.speed = 3.2;
    EXPECT_NEAR(term("{type: TargetSpeed, target_m_per_s: 3.5}")->value(c.ctx()), 0.09, 1e-12);
    const std::string dir = makeTempDir("obj");
    {
        std::ofstream out(dir + "/summary.yaml");
        out << "status: ok\nspeed_m_per_s: 3.0\n";
    }
    EXPECT_NEAR(term("{type: TargetSpeed, from_summary: " + dir + "/summary.yaml}")->value(c.ctx()), 0.04, 1e-12);
    // Relative to the experiment file's folder.
    const auto rel = makeCostTerm(Config::loadString("{type: TargetSpeed, from_summary: summary.yaml}",
                                                     dir + "/experiment.yaml"));
    EXPECT_NEAR(rel->value(c.ctx()), 0.04, 1e-12);
    EXPECT_THROW(term("{type: TargetSpeed}"), InputError);
    EXPECT_THROW(term("{type: TargetSpeed, target_m_per_s: 3, from_summary: x.yaml}"), InputError);
    std::filesystem::remove_all(dir);
}

// The band version of eps_speed: free inside [min, max], squared distance to
// the nearer edge outside, either edge optional.
TEST(CostTerms, SpeedRangeCostsOnlyTheSquaredDistanceOutsideTheBand) {
    Context c;
    const auto floor = term("{type: SpeedRange, min_m_per_s: 3.05}");
    const auto band = term("{type: SpeedRange, min_m_per_s: 3.0, max_m_per_s: 3.5}");
    c.measures.speed = 2.95;
    EXPECT_NEAR(floor->value(c.ctx()), 0.01, 1e-12);
    EXPECT_NEAR(band->value(c.ctx()), 0.0025, 1e-12);
    c.measures.speed = 3.2;
    EXPECT_EQ(floor->value(c.ctx()), 0.0);
    EXPECT_EQ(band->value(c.ctx()), 0.0);
    c.measures.speed = 3.9;
    EXPECT_EQ(floor->value(c.ctx()), 0.0);
    EXPECT_NEAR(band->value(c.ctx()), 0.16, 1e-12);
    c.measures.speed = std::nan("");
    EXPECT_TRUE(std::isnan(floor->value(c.ctx())));
    EXPECT_THROW(term("{type: SpeedRange}"), InputError);
    EXPECT_THROW(term("{type: SpeedRange, min_m_per_s: 3.5, max_m_per_s: 3.0}"), InputError);
    EXPECT_THROW(term("{type: SpeedRange, min_m_per_s: -1}"), InputError);
}

TEST(CostTerms, UnknownTypeOrKeyIsAnInputErrorAtItsKey) {
    try {
        makeCostTerm(Config::loadString("cost:\n  - {type: MinAct}\n  - {type: MinActt, weight: 1}\n", "e.yaml")["cost"].at(1));
        FAIL() << "no error for an unknown type";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "e.yaml");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "cost[1].type");
        EXPECT_NE(e.reason().find("MinActt"), std::string::npos) << e.what();
    }
    EXPECT_THROW(term("{type: MinAct, wieght: 1}"), InputError);
    EXPECT_THROW(term("{type: MinAct, weight: -1}"), InputError);
    EXPECT_THROW(term("{type: MinAct, scale: 0}"), InputError);
}

// ------------------------------------------------------------ design variables

namespace {
const char* kVariables = R"(variables:
  excitations: {bounds: [0.05, 0.95]}
  initial_speeds: {hip_r: [-300, 100], knee_r: 50}
  trunk_velocity: {x: [3, 4]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [-3.2, 3.2]}
  mtp_stiffness: [0, 300]
  stride_duration: 0.05
)";

DesignVariables parseVariables(const Solution& start, const char* text = kVariables) {
    return DesignVariables::parse(Config::loadString(text, "experiment.yaml")["variables"], start,
                                  sharedModel().channelNames());
}
}  // namespace

// decode(encode(s)) gives back every start value that lies inside its bounds.
TEST(DesignVariables, DecodeOfEncodeReproducesTheStartValues) {
    const Solution start = Solution::loadFile(fixtureSolutionPath());
    const DesignVariables dv = parseVariables(start);
    ASSERT_EQ(dv.size(), 9u * 20 + 2 + 1 + 2 + 1 + 1);
    const std::vector<double> x = dv.encode(start);
    ASSERT_EQ(x.size(), dv.size());
    for (double xi : x) {
        EXPECT_GE(xi, 0.0);
        EXPECT_LE(xi, 1.0);
    }
    const Solution back = dv.decode(x, start);
    for (const auto& kv : start.excitations)
        for (int k = 0; k < 20; ++k)
            EXPECT_NEAR(back.excitations.at(kv.first)[k], kv.second[k], 1e-15) << kv.first << " " << k;
    EXPECT_NEAR(back.initialSpeedsDegPerS.at("hip_r"), start.initialSpeedsDegPerS.at("hip_r"), 1e-12);
    EXPECT_NEAR(back.initialSpeedsDegPerS.at("knee_r"), start.initialSpeedsDegPerS.at("knee_r"), 1e-12);
    EXPECT_NEAR(back.initialVx, start.initialVx, 1e-15);
    EXPECT_NEAR(back.armAmplitudeBW, start.armAmplitudeBW, 1e-15);
    EXPECT_NEAR(back.armPhase, start.armPhase, 1e-15);
    EXPECT_NEAR(back.mtpStiffness, start.mtpStiffness, 1e-12);
    EXPECT_NEAR(back.strideDuration, start.strideDuration, 1e-15);
    // What is not a variable is left as it was.
    EXPECT_EQ(back.initialAnglesDeg, start.initialAnglesDeg);
    EXPECT_EQ(back.initialSpeedsDegPerS.at("knee_l"), start.initialSpeedsDegPerS.at("knee_l"));
    EXPECT_EQ(back.initialVy, start.initialVy);
}

// `excitations: {bounds: w}` is a half-width around each node's start value,
// cut to the physical range [0, 1] (the README's promise for every variable).
TEST(DesignVariables, AnExcitationHalfWidthIsAroundEachNodesStartValue) {
    Solution start = Solution::loadFile(fixtureSolutionPath());
    start.excitations.at("VAS")[0] = 0.5;
    start.excitations.at("VAS")[1] = 0.02;
    start.excitations.at("VAS")[2] = 0.97;
    const DesignVariables dv = parseVariables(start, "variables:\n  excitations: {bounds: 0.1, muscles: [VAS]}\n");
    ASSERT_EQ(dv.size(), 20u);
    std::map<std::string, const DesignVariable*> byName;
    for (const auto& v : dv.variables()) byName[v.name] = &v;
    EXPECT_NEAR(byName["excitation.VAS.0"]->lower, 0.4, 1e-15);
    EXPECT_NEAR(byName["excitation.VAS.0"]->upper, 0.6, 1e-15);
    EXPECT_DOUBLE_EQ(byName["excitation.VAS.1"]->lower, 0.0);
    EXPECT_NEAR(byName["excitation.VAS.1"]->upper, 0.12, 1e-15);
    EXPECT_NEAR(byName["excitation.VAS.2"]->lower, 0.87, 1e-15);
    EXPECT_DOUBLE_EQ(byName["excitation.VAS.2"]->upper, 1.0);
    // The start encodes inside its bounds and decodes back.
    const Solution back = dv.decode(dv.encode(start), start);
    for (int k = 0; k < 20; ++k) EXPECT_NEAR(back.excitations.at("VAS")[k], start.excitations.at("VAS")[k], 1e-12);
    EXPECT_THROW(parseVariables(start, "variables:\n  excitations: {bounds: -0.1}\n"), InputError);
}

// x_i in [0, 1] maps linearly onto [lower, upper]: lower + x (upper - lower);
// a half-width w gives start +- w; x outside [0, 1] is clamped.
TEST(DesignVariables, AValueMapsLinearlyBetweenItsBounds) {
    const Solution start = Solution::loadFile(fixtureSolutionPath());
    const DesignVariables dv = parseVariables(start);
    std::map<std::string, const DesignVariable*> byName;
    for (const auto& v : dv.variables()) byName[v.name] = &v;
    ASSERT_TRUE(byName.count("excitation.VAS.3"));
    ASSERT_TRUE(byName.count("initial_speed.knee_r"));
    ASSERT_TRUE(byName.count("stride_duration"));
    EXPECT_DOUBLE_EQ(byName["initial_speed.knee_r"]->lower, 150.0);
    EXPECT_DOUBLE_EQ(byName["initial_speed.knee_r"]->upper, 250.0);
    EXPECT_NEAR(byName["stride_duration"]->lower, 0.65, 1e-15);
    EXPECT_NEAR(byName["stride_duration"]->upper, 0.75, 1e-15);
    for (double xv : {0.0, 0.25, 0.5, 1.0}) {
        const Solution s = dv.decode(std::vector<double>(dv.size(), xv), start);
        EXPECT_NEAR(s.excitations.at("VAS")[3], 0.05 + xv * 0.9, 1e-15) << xv;
        EXPECT_NEAR(s.initialSpeedsDegPerS.at("hip_r"), -300 + xv * 400, 1e-12) << xv;
        EXPECT_NEAR(s.initialSpeedsDegPerS.at("knee_r"), 150 + xv * 100, 1e-12) << xv;
        EXPECT_NEAR(s.initialVx, 3 + xv, 1e-15) << xv;
        EXPECT_NEAR(s.armAmplitudeBW, 0.25 * xv, 1e-15) << xv;
        EXPECT_NEAR(s.armPhase, -3.2 + 6.4 * xv, 1e-15) << xv;
        EXPECT_NEAR(s.mtpStiffness, 300 * xv, 1e-12) << xv;
        EXPECT_NEAR(s.strideDuration, 0.65 + 0.1 * xv, 1e-15) << xv;
    }
    const Solution lo = dv.decode(std::vector<double>(dv.size(), -0.5), start);
    const Solution hi = dv.decode(std::vector<double>(dv.size(), 1.5), start);
    EXPECT_DOUBLE_EQ(lo.mtpStiffness, 0.0);
    EXPECT_DOUBLE_EQ(hi.mtpStiffness, 300.0);
    // A start value outside its bounds encodes to the nearest bound.
    Solution out = start;
    out.initialSpeedsDegPerS["hip_r"] = -500;
    const auto x = dv.encode(out);
    for (std::size_t i = 0; i < dv.size(); ++i)
        if (dv.variables()[i].name == "initial_speed.hip_r") EXPECT_DOUBLE_EQ(x[i], 0.0);
}

// A gain g and an offset c of a muscle act on the start's whole pattern:
// e_k = clamp(g e0_k + c, 0, 1) at every node; the start encodes to g = 1,
// c = 0, which decode maps back to the start's pattern exactly.
TEST(DesignVariables, GainsAndOffsetsScaleAndShiftAMusclesWholePattern) {
    const Solution start = Solution::loadFile(fixtureSolutionPath());
    const DesignVariables dv = parseVariables(
        start,
        "variables:\n  excitation_gains: [0, 2]\n"
        "  excitation_offsets: {bounds: [-0.5, 0.5], muscles: [VAS]}\n  mtp_stiffness: [0, 300]\n");
    ASSERT_EQ(dv.size(), 9u + 1 + 1);
    const std::vector<double> x0 = dv.encode(start);
    const Solution same = dv.decode(x0, start);
    EXPECT_EQ(same.excitations, start.excitations);
    std::vector<double> x = x0;
    const long gVas = dv.indexOf("excitation_gain.VAS"), cVas = dv.indexOf("excitation_offset.VAS");
    const long gTa = dv.indexOf("excitation_gain.TA");
    ASSERT_GE(gVas, 0);
    ASSERT_GE(cVas, 0);
    ASSERT_GE(gTa, 0);
    EXPECT_EQ(dv.indexOf("excitation_offset.TA"), -1);  // offsets only for VAS
    x[gVas] = 0.25;  // g = 0.5
    x[cVas] = 0.6;   // c = +0.1
    x[gTa] = 1.0;    // g = 2: large nodes clamp at 1
    const Solution s = dv.decode(x, start);
    for (int k = 0; k < 20; ++k) {
        EXPECT_NEAR(s.excitations.at("VAS")[k], std::min(1.0, 0.5 * start.excitations.at("VAS")[k] + 0.1),
                    1e-15) << k;
        EXPECT_NEAR(s.excitations.at("TA")[k], std::min(1.0, 2 * start.excitations.at("TA")[k]), 1e-15) << k;
        EXPECT_EQ(s.excitations.at("SOL")[k], start.excitations.at("SOL")[k]) << k;
    }
    // Free nodes and a gain for the same muscle would set the same values.
    EXPECT_THROW(parseVariables(start, "variables:\n  excitations: true\n  excitation_gains: [0, 2]\n"),
                 InputError);
    EXPECT_THROW(parseVariables(start, "variables:\n  excitation_offsets: {muscles: [VAS]}\n"), InputError);
}

TEST(DesignVariables, BadBoundsAreInputErrorsAtTheirKey) {
    const Solution start = Solution::loadFile(fixtureSolutionPath());
    try {
        parseVariables(start, "variables:\n  initial_speeds:\n    hip_r: [100, -100]\n");
        FAIL() << "no error for lower > upper";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "variables.initial_speeds.hip_r");
    }
    EXPECT_THROW(parseVariables(start, "variables:\n  excitations: {bounds: [0, 1.5]}\n"), InputError);
    EXPECT_THROW(parseVariables(start, "variables:\n  initial_speeds: {hip_x: 10}\n"), InputError);
    EXPECT_THROW(parseVariables(start, "variables:\n  stride_duration: [0, 1]\n"), InputError);
    EXPECT_THROW(parseVariables(start, "variables:\n  excitations: {muscles: [VAS, XYZ]}\n"), InputError);
}

// ------------------------------------------------------------ the runner evaluator

// A failed step costs base + per_missing_fraction x (fraction of the step not
// reached): finite, above any normal cost, and higher the earlier it failed.
// The start pose falls forward within some 30 ms (zero excitation, trunk tilted
// and rotating), so these evaluations are cheap.
// The fixture solution on the default model, saved as `dir`/start.yaml, and
// the experiment `body` (what follows `start:`) beside it, loaded.
static Experiment experimentFromFixture(const std::string& dir, Solution start, const std::string& body) {
    start.modelFile = defaultModelPath();
    start.save(dir + "/start.yaml");
    {
        std::ofstream out(dir + "/experiment.yaml");
        out << "name: falls\nstart: start.yaml\n" << body;
    }
    return Experiment::loadFile(dir + "/experiment.yaml");
}

// start_excitation_scale multiplies every node of the start's pattern and
// clamps it to [0, 1] (a continuation onto a weaker model); the decision
// variables' start values are the scaled nodes. Not with start_excitations,
// and positive.
TEST(ExperimentFile, StartExcitationScaleScalesAndClampsEveryNode) {
    const std::string dir = makeTempDir("obj");
    const Solution s = Solution::loadFile(fixtureSolutionPath());
    const std::string body = "variables:\n  excitations: {muscles: [VAS]}\n"
                             "cost:\n  - {type: MinAct, scale: 1}\noptimizer: {type: cmaes}\n";
    const Experiment e = experimentFromFixture(dir, s, "start_excitation_scale: 3\n" + body);
    std::size_t clamped = 0;
    for (const auto& [channel, nodes] : s.excitations) {
        const auto& scaled = e.start.excitations.at(channel);
        ASSERT_EQ(scaled.size(), nodes.size()) << channel;
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            EXPECT_DOUBLE_EQ(scaled[k], std::min(1.0, 3 * nodes[k])) << channel << " node " << k;
            clamped += 3 * nodes[k] > 1.0;
        }
    }
    EXPECT_GT(clamped, 0u);  // the clamp was exercised
    const std::vector<double> x = e.variables.encode(e.start);
    EXPECT_EQ(e.variables.decode(x, e.start).excitations.at("VAS"), e.start.excitations.at("VAS"));
    // A map scales the muscles it names and no other.
    const Experiment some = experimentFromFixture(dir, s, "start_excitation_scale: {SOL: 0.5, GAS: 3}\n" + body);
    for (const auto& [channel, nodes] : s.excitations) {
        const double f = channel == "SOL" ? 0.5 : channel == "GAS" ? 3.0 : 1.0;
        for (std::size_t k = 0; k < nodes.size(); ++k)
            EXPECT_DOUBLE_EQ(some.start.excitations.at(channel)[k], std::min(1.0, f * nodes[k])) << channel;
    }
    EXPECT_THROW(experimentFromFixture(dir, s, "start_excitation_scale: {SOLEUS: 0.5}\n" + body), InputError);
    EXPECT_THROW(experimentFromFixture(dir, s, "start_excitation_scale: 0\n" + body), InputError);
    EXPECT_THROW(experimentFromFixture(dir, s, "start_excitation_scale: 1.2\nstart_excitations: 0.1\n" + body),
                 InputError);
    std::filesystem::remove_all(dir);
}

// Every key that names muscles (the variables' `muscles:`, a model change's
// `muscles:`, start_excitation_scale's map) rejects a name the model does not
// have at the node that names it, and lists the model's muscles.
TEST(ExperimentFile, AnUnknownMuscleNameIsReportedAtItsNodeWithTheModelsMuscles) {
    const std::string dir = makeTempDir("obj");
    const Solution s = Solution::loadFile(fixtureSolutionPath());
    const std::string tail = "cost:\n  - {type: MinAct, scale: 1}\noptimizer: {type: cmaes}\n";
    auto errorOf = [&](const std::string& head, const std::string& variables) -> InputError {
        try {
            experimentFromFixture(dir, s, head + "variables:\n  excitations: " + variables + "\n" + tail);
        } catch (const InputError& e) {
            return e;
        }
        ADD_FAILURE() << head << variables << " was accepted";
        return InputError("", 0, "", "");
    };
    const std::vector<InputError> errors = {
        errorOf("", "{muscles: [VAS, SOLEUS]}"),
        errorOf("model_changes:\n  - {muscles: [SOLEUS], set: {pcsa: 3}}\n", "{muscles: [VAS]}"),
        errorOf("start_excitation_scale: {SOLEUS: 0.5}\n", "{muscles: [VAS]}")};
    const std::vector<std::string> keys = {"variables.excitations.muscles[1]", "model_changes[0].muscles[0]",
                                           "start_excitation_scale.SOLEUS"};
    for (std::size_t i = 0; i < errors.size(); ++i) {
        const std::string what = errors[i].what();
        EXPECT_EQ(errors[i].key(), keys[i]) << what;
        EXPECT_GT(errors[i].line(), 0) << what;
        EXPECT_NE(what.find("no muscle 'SOLEUS'"), std::string::npos) << what;
        EXPECT_NE(what.find("ILP"), std::string::npos) << what;  // the model's muscles are listed
        EXPECT_NE(what.find("GAS"), std::string::npos) << what;
    }
    std::filesystem::remove_all(dir);
}

TEST(RunnerEvaluator, FailuresRankByHowEarlyTheyFailed) {
    const std::string dir = makeTempDir("obj");
    Solution s = Solution::loadFile(fixtureSolutionPath());
    s.initialSpeedsDegPerS["trunk"] = -300;
    const Experiment e = experimentFromFixture(dir, s,
                                               "start_excitations: 0\n"
                                               "variables:\n  initial_angles: {trunk: [-44, -20]}\n"
                                               "cost:\n  - {type: MinAct, scale: 1}\n"
                                               "failure: {cost: 1000, per_missing_fraction: 500}\n"
                                               "optimizer: {type: cmaes}\n");
    RunnerEvaluator ev(e);
    ASSERT_EQ(ev.partNames(), (std::vector<std::string>{"min_act", "failure"}));
    const Evaluation early = ev.evaluate({0.0});  // trunk -44 deg: falls almost at once
    const Evaluation late = ev.evaluate({1.0});   // trunk -20 deg: falls later
    EXPECT_EQ(early.status, static_cast<int>(StepStatus::Fell));
    EXPECT_EQ(late.status, static_cast<int>(StepStatus::Fell));
    EXPECT_TRUE(std::isfinite(early.cost));
    EXPECT_GT(late.cost, 1000.0);
    EXPECT_LT(early.cost, 1500.0);
    EXPECT_GT(early.cost, late.cost);
    EXPECT_DOUBLE_EQ(early.parts.back(), early.cost);
    // The same x gives bitwise the same evaluation.
    EXPECT_EQ(ev.evaluate({0.0}).cost, early.cost);
    std::filesystem::remove_all(dir);
}

// With the default failure cost, a fall ranks behind a completed step even
// when that step's penalties are large (here periodicity at scale 1e-4, far
// above the old default of 100): an optimizer must never prefer falling.
TEST(RunnerEvaluator, ByDefaultAFallCostsMoreThanAnyBadCompletedStep) {
    const std::string dir = makeTempDir("obj");
    const Experiment e = experimentFromFixture(dir, Solution::loadFile(fixtureSolutionPath()),
                                               "variables:\n  initial_speeds: {trunk: [-300, 0]}\n"
                                               "cost:\n  - {type: MinAct, scale: 1}\n"
                                               "  - {type: Periodicity, scale: 1.0e-4}\n"
                                               "optimizer: {type: cmaes}\n");
    RunnerEvaluator ev(e);
    const Evaluation completed = ev.evaluate({1.0});  // trunk at 0 deg/s: the step completes
    const Evaluation fell = ev.evaluate({0.0});       // trunk pitching at -300 deg/s: falls
    ASSERT_EQ(completed.status, 0);
    ASSERT_EQ(fell.status, static_cast<int>(StepStatus::Fell));
    EXPECT_GT(completed.cost, 100.0);  // the old default would have ranked the fall first
    EXPECT_GT(fell.cost, completed.cost);
    EXPECT_TRUE(std::isfinite(fell.cost));
    // The parts stay as computed (this step's periodicity alone is above 1e9).
    EXPECT_GT(completed.parts[1], 1e9);
    std::filesystem::remove_all(dir);
}

// belowFailures keeps every completed total under the failure cost and keeps
// their order: identity up to base/100, then monotone, continuous, slope 1.
TEST(RunnerEvaluator, CompletedTotalsStayBelowFailuresInTheSameOrder) {
    const FailureCost f;  // base 1e9
    EXPECT_EQ(belowFailures(-2.5, f), -2.5);
    EXPECT_EQ(belowFailures(1e7, f), 1e7);
    const double t = f.base / 100, h = 1.0;
    EXPECT_NEAR((belowFailures(t + h, f) - belowFailures(t, f)) / h, 1.0, 1e-5);
    double previous = belowFailures(t, f);
    for (double c = 2 * t; c < 1e300; c *= 10) {
        const double v = belowFailures(c, f);
        EXPECT_GT(v, previous) << c;
        EXPECT_LT(v, f.base) << c;
        previous = v;
    }
    EXPECT_LT(belowFailures(std::numeric_limits<double>::max(), f), 0.72 * f.base);
}

// model_changes: an experiment changes any muscle parameter (for all or some
// muscles) or any single model value, and the built model carries the change.
TEST(ModelChanges, SetAndScaleReachTheBuiltModel) {
    const Config model = Config::loadFile(defaultModelPath());
    const Config changes = Config::loadString(
        "changes:\n"
        "  - {muscles: [VAS], scale: {pcsa: 0.8}}\n"
        "  - {muscles: all, set: {specific_tension: 35}}\n"
        "  - {path: segments.trunk.mass, value: 36.52}\n",
        "experiment.yaml")["changes"];
    auto changed = RunnerModel::build(model.derived(applyModelChanges(model, changes), ""));
    auto original = RunnerModel::buildFromFile(defaultModelPath());
    for (std::size_t i = 0; i < original->muscles().size(); ++i) {
        const Muscle* a = original->muscles()[i];
        const Muscle* b = changed->muscles()[i];
        const double pcsaFactor = a->group() == "VAS" ? 0.8 : 1.0;
        EXPECT_NEAR(b->pcsa(), pcsaFactor * a->pcsa(), 1e-15) << a->name();
        // Fo = PCSA sigma: sigma 40 -> 35 N/cm^2.
        EXPECT_NEAR(b->maxIsometricForce(), pcsaFactor * a->maxIsometricForce() * 35.0 / 40.0, 1e-9)
            << a->name();
    }
    EXPECT_NEAR(changed->segments().front().mass - original->segments().front().mass, 1.0, 1e-12);
    // The model file itself is untouched.
    EXPECT_NEAR(Config::loadFile(defaultModelPath())["segments"]["trunk"].number("mass"), 35.52, 0);
}

// A model whose muscle list is malformed (an entry that is not a map, a
// parameter that is not a number) and changes that touch non-numeric keys are
// input errors, never yaml-cpp exceptions (these escaped as exit status 1).
TEST(ModelChanges, OnMalformedMusclesOrNonNumericKeysAreInputErrors) {
    const std::string modelText = modelTextWith("  - name: GLU ", "  - XYZ\n  - name: GLU ");
    const Config model = Config::loadString(
        modelText.substr(0, modelText.find("vmax: 12.0")) + "vmax: fast" +
            modelText.substr(modelText.find("vmax: 12.0") + std::string("vmax: 12.0").size()),
        "model.yaml");
    auto errorOf = [&](const std::string& changes) -> InputError {
        try {
            applyModelChanges(model, Config::loadString("changes: " + changes + "\n", "experiment.yaml")["changes"]);
        } catch (const InputError& e) {
            return e;
        }
        ADD_FAILURE() << changes << " was accepted";
        return InputError("", 0, "", "");
    };
    EXPECT_EQ(errorOf("[{muscles: all, scale: {vmax: 2}}]").key(), "changes[0].scale.vmax");
    EXPECT_EQ(errorOf("[{muscles: [GLU], set: {name: 3}}]").key(), "changes[0].set.name");
    EXPECT_EQ(errorOf("[{muscles: [XYZ], set: {pcsa: 3}}]").key(), "changes[0].muscles[0]");  // not a muscle entry
    // A numeric parameter of the well-formed entries still changes.
    const YAML::Node changed = applyModelChanges(
        model, Config::loadString("changes: [{muscles: all, set: {pcsa: 3}}]\n", "experiment.yaml")["changes"]);
    EXPECT_EQ(changed["muscles"][0]["pcsa"].as<double>(), 3.0);  // ILP
    EXPECT_EQ(changed["muscles"][2]["pcsa"].as<double>(), 3.0);  // GLU, after the entry XYZ
}
