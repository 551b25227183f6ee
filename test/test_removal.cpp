// Study 2's removal models and the bound rule:
// - each muscle property can be switched off, and what is left obeys its law:
//   no force-velocity: the CC force is the isometric force at any velocity;
//   a = u: the activation is the excitation; no force-length: F_iso = 1 at
//   any length; rigid SEC: the tendon stays at its slack length, L_CE follows
//   the path, and the moment-arm law tau = -F dL/dq still holds;
// - the torque-driven runner (muscles replaced by JointTorqueActuators):
//   torque = direction u max_torque on its joint, and it simulates a step;
// - model_changes can switch options (true/false), replace lists and append;
// - the bound rule fires and widens when the optimum sits above 98 % of the
//   upper bound, and does not when the optimum is interior.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <map>
#include <tuple>

#include "model/runner_model.h"
#include "model_fixture.h"
#include "musclemodel/hill_muscle.h"
#include "musclemodel/hill_physics.h"
#include "musclemodel/joint_torque_actuator.h"
#include "optimize/experiment.h"
#include "optimize/optimize_job.h"
#include "optimize/sweep.h"
#include "simulate/run.h"
#include "simulate/step.h"
#include "test_muscle_support.h"

using namespace stride;
using stride::testing::readText;
using stride::testing::sourcePath;
namespace fs = std::filesystem;

namespace {

hill::HillParameters vasti() { return stride::testing::shippedMuscle("VAS").parameters; }

// The shipped model with `changes` (YAML text of a model_changes list).
// A model_changes list from its YAML text.
Config changeList(const std::string& text) { return Config::loadString("changes:\n" + text, "changes.yaml")["changes"]; }

std::unique_ptr<RunnerModel> changedModel(const std::string& changes) {
    const Config model = Config::loadFile(stride::testing::shippedModelPath());
    const Config list = changeList(changes);
    return RunnerModel::build(model.derived(applyModelChanges(model, list), ""));
}

// The default running solution's initial state, with the controls set.
SimTK::State runningState(const RunnerModel& m, double t = 0) {
    StepSimulator sim(m, settingsFor(m, {}));
    SimTK::State s;
    std::string why;
    const Solution sol = Solution::loadFile(sourcePath("models/runner2d_running.yaml"));
    EXPECT_EQ(sim.initialState(sol, s, why), StepStatus::Ok) << why;
    s.setTime(t);
    m.system().realize(s, SimTK::Stage::Dynamics);
    return s;
}

const HillMuscle& hillMuscle(const Muscle* m) { return *dynamic_cast<const HillMuscle*>(m); }

}  // namespace

// --- the laws of the switched-off properties (plain functions) ---

TEST(RemovalPhysics, WithoutForceVelocityTheForceIsIsometricAtAnyVelocity) {
    hill::HillParameters p = vasti();
    p.forceVelocity = false;
    const double Lo = p.optimalFiberLength;
    for (double a : {0.05, 0.5, 1.0})
        for (double lce : {0.7, 1.0, 1.3})
            for (double vbar : {-12.0, -5.0, -0.5, 0.0, 0.5, 5.0}) {
                const double F = hill::fiberForce(p, vbar * Lo, a, lce * Lo);
                EXPECT_NEAR(F, a * p.maxIsometricForce * hill::forceLength(p, lce), 1e-9 * p.maxIsometricForce);
            }
    // The full model's force does depend on velocity.
    const hill::HillParameters full = vasti();
    EXPECT_LT(hill::fiberForce(full, -3 * Lo, 1, Lo), 0.5 * full.maxIsometricForce);
}

TEST(RemovalPhysics, FiberForceInvertsFiberVelocityOnEveryBranch) {
    const hill::HillParameters p = vasti();
    const double Lo = p.optimalFiberLength;
    int branches[3] = {0, 0, 0};
    for (double a : {0.1, 0.6, 1.0})
        for (double lce : {0.8, 0.97, 1.2})  // not 1: a_R -> a_R F_iso beyond it, a kink
            for (double vbar : {-8.0, -2.0, -0.2, 0.05, 0.3, 1.0, 4.0}) {
                const double v = vbar * Lo, L = lce * Lo;
                const double F = hill::fiberForce(p, v, a, L);
                if (F == 0) continue;  // beyond the unloaded speed (lower at low a: b_R min(1, 3.33 a))
                EXPECT_NEAR(hill::fiberVelocity(p, F, a, L), v, 1e-9 * Lo * (1 + std::fabs(vbar)));
                const double f = F / (a * p.maxIsometricForce), Fiso = hill::forceLength(p, lce);
                ++branches[f <= Fiso ? 0 : (f <= p.eccBreak * p.eccPlateau * Fiso ? 1 : 2)];
                // Exact partials against central differences.
                const hill::FiberForcePartials d = hill::fiberForcePartials(p, v, a, L);
                const double h = 1e-7 * Lo;
                const double dv = (hill::fiberForce(p, v + h, a, L) - hill::fiberForce(p, v - h, a, L)) / (2 * h);
                const double dl = (hill::fiberForce(p, v, a, L + h) - hill::fiberForce(p, v, a, L - h)) / (2 * h);
                EXPECT_NEAR(d.dVelocity, dv, 1e-5 * std::fabs(dv) + 1e-3);
                EXPECT_NEAR(d.dFiberLength, dl, 1e-5 * std::fabs(dl) + 1e-3);
            }
    EXPECT_GT(branches[0], 0);
    EXPECT_GT(branches[1], 0);
    EXPECT_GT(branches[2], 0);
    // Faster than the unloaded CC can shorten: no force, not a push.
    EXPECT_EQ(hill::fiberForce(p, -20 * Lo, 1, Lo), 0.0);
}

TEST(RemovalPhysics, WithoutForceLengthTheIsometricForceIsIndependentOfLength) {
    hill::HillParameters p = vasti();
    p.forceLength = false;
    for (double lce = 0.2; lce < 2.0; lce += 0.05) EXPECT_EQ(hill::forceLength(p, lce), 1.0);
    EXPECT_EQ(hill::forceLengthSlope(p, 1.4), 0.0);
    const double Lo = p.optimalFiberLength;
    EXPECT_NEAR(hill::fiberForce(p, 0, 0.7, 0.6 * Lo), hill::fiberForce(p, 0, 0.7, 1.5 * Lo), 1e-9);
    EXPECT_NEAR(hill::fiberVelocity(p, 1000, 0.5, 0.6 * Lo), hill::fiberVelocity(p, 1000, 0.5, 1.5 * Lo), 1e-12);
}

TEST(RemovalPhysics, WithoutActivationDynamicsTheActivationOdeIsOff) {
    hill::HillParameters p = vasti();
    p.activationDynamics = false;
    EXPECT_EQ(hill::activationRate(p, 1.0, 0.1), 0.0);
    EXPECT_EQ(hill::activationRateSlope(p, 0.5), 0.0);
}

// The no-force-velocity CC length is the isometric root at every instant; its
// velocity is the root's rate, its force partials those of the root.
TEST(RemovalPhysics, IsometricFiberMotionIsTheRateOfTheIsometricRoot) {
    hill::HillParameters p = vasti();
    p.forceVelocity = false;
    const double Lmt = p.optimalFiberLength + p.tendonSlackLength * 1.02, Ldot = -0.3, a = 0.4;
    const double adot = 2.0, dt = 1e-6;
    const hill::IsometricFiberMotion m = hill::isometricFiberMotion(p, Lmt, Ldot, a, adot);
    ASSERT_TRUE(m.found);
    auto root = [&](double L, double act) { return hill::isometricFiberLength(p, L, act).fiberLength; };
    const double fd = (root(Lmt + Ldot * dt, a + adot * dt) - root(Lmt - Ldot * dt, a - adot * dt)) / (2 * dt);
    EXPECT_NEAR(m.fiberVelocity, fd, 1e-5 * std::fabs(fd) + 1e-9);
    EXPECT_NEAR(m.force, a * p.maxIsometricForce * hill::forceLength(p, m.fiberLength / p.optimalFiberLength),
                1e-6 * p.maxIsometricForce);
    const double h = 1e-7;
    auto force = [&](double L, double act) { return hill::tendonForce(p, L, root(L, act)); };
    EXPECT_NEAR(m.dForceDmtLength, (force(Lmt + h, a) - force(Lmt - h, a)) / (2 * h), 1e-4 * std::fabs(m.dForceDmtLength));
    EXPECT_NEAR(m.dForceDactivation, (force(Lmt, a + h) - force(Lmt, a - h)) / (2 * h), 1e-4 * std::fabs(m.dForceDactivation));
}

TEST(RemovalPhysics, ModelFileSwitchesAreReadAndCombinationsChecked) {
    using stride::testing::shippedMuscleEntry;
    Config entry = shippedMuscleEntry("VAS");
    EXPECT_TRUE(hill::readHillMuscle(entry).parameters.forceVelocity);
    YAML::Node n = YAML::Clone(entry.node());
    n["elastic_sec"] = false;
    n["force_length"] = false;
    const hill::HillParameters p = hill::readHillMuscle(entry.derived(n, entry.path())).parameters;
    EXPECT_FALSE(p.elasticTendon);
    EXPECT_FALSE(p.forceLength);
    EXPECT_TRUE(p.activationDynamics);
    n = YAML::Clone(entry.node());
    n["force_velocity"] = false;
    n["activation_dynamics"] = false;
    EXPECT_THROW(hill::readHillMuscle(entry.derived(n, entry.path())), InputError);
    n = YAML::Clone(entry.node());
    n["force_velocity"] = 0.5;
    EXPECT_THROW(hill::readHillMuscle(entry.derived(n, entry.path())), InputError);
}

// --- the options in the runner model ---

TEST(RemovalModel, WithoutForceVelocityEveryMuscleCarriesItsIsometricForce) {
    const auto m = changedModel("- {muscles: all, set: {force_velocity: false}}");
    SimTK::State s = runningState(*m, 0.05);
    // Different joint speeds: the same forces (no velocity dependence through the CC).
    SimTK::State fast = s;
    for (int i = 3; i < fast.getNU(); ++i) fast.updU()[i] += 3.0;
    m->system().realize(fast, SimTK::Stage::Dynamics);
    int loaded = 0;
    for (const Muscle* mu : m->muscles()) {
        const auto& p = hillMuscle(mu).parameters();
        ASSERT_FALSE(p.forceVelocity);
        for (const SimTK::State* st : {&s, &fast}) {
            const auto& d = hillMuscle(mu).dynamics(*st);
            const double a = std::max(d.activation, p.activationMin);
            EXPECT_NEAR(d.tendonForce, a * p.maxIsometricForce * d.forceLength, 1e-6 * p.maxIsometricForce) << mu->name();
            EXPECT_NEAR(mu->fiberLength(*st), d.fiberLength, 1e-12);
        }
        if (hillMuscle(mu).dynamics(s).tendonForce > 10) ++loaded;
        EXPECT_NEAR(hillMuscle(mu).dynamics(s).tendonForce, hillMuscle(mu).dynamics(fast).tendonForce,
                    1e-6 * p.maxIsometricForce) << mu->name();
    }
    EXPECT_GT(loaded, 4);
}

TEST(RemovalModel, WithoutActivationDynamicsTheActivationIsTheExcitation) {
    const auto m = changedModel("- {muscles: all, set: {activation_dynamics: false}}");
    for (double t : {0.0, 0.07, 0.21}) {
        const SimTK::State s = runningState(*m, t);
        for (const Muscle* mu : m->muscles()) {
            EXPECT_EQ(mu->activation(s), mu->excitation(s)) << mu->name() << " at " << t;
            EXPECT_EQ(hillMuscle(mu).dynamics(s).activation, mu->excitation(s));
        }
    }
    // A whole step runs, and the recorded activation equals the excitation.
    Solution sol = Solution::loadFile(sourcePath("models/runner2d_running.yaml"));
    const Config model = Config::loadFile(stride::testing::shippedModelPath());
    const std::string dir = stride::testing::makeTempDir("noact");
    std::ofstream(dir + "/model.yaml") << [&] {
        YAML::Emitter e;
        e << applyModelChanges(model, changeList("- {muscles: all, set: {activation_dynamics: false}}"));
        return std::string(e.c_str());
    }();
    sol.modelPath = dir + "/model.yaml";
    SimulationRun run = simulateSolution(sol, {}, Detail::Full);
    ASSERT_GT(run.step.samples.size(), 10u);
    for (const auto& sample : run.step.samples)
        for (std::size_t i = 0; i < sample.activation.size(); ++i)
            EXPECT_NEAR(sample.activation[i], sample.excitation[i], 1e-12);
}

TEST(RemovalModel, RigidTendonStaysAtSlackLengthAndTheMomentArmLawHolds) {
    const auto m = changedModel("- {muscles: all, set: {elastic_sec: false}}");
    const SimTK::State s = runningState(*m, 0.05);
    int checked = 0;
    for (const Muscle* mu : m->muscles()) {
        const HillMuscle& hm = hillMuscle(mu);
        EXPECT_EQ(mu->tendonStrain(s), 0.0);
        EXPECT_NEAR(mu->fiberLength(s), mu->mtLength(s) - mu->tendonSlackLength(), 1e-15);
        const double F = mu->tendonForce(s);
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(m->matter().getNumBodies(),
                                                     SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        SimTK::Vector_<SimTK::Vec3> particleForces(0);
        SimTK::Vector tau(s.getNU(), 0.0);
        m->forces().getForce(hm.forceIndex()).calcForceContribution(s, bodyForces, particleForces, tau);
        double pathVelocity = 0;
        for (const Coordinate& c : m->coordinates()) {
            SimTK::State p = s;
            const double q0 = p.getQ()[c.q], h = 1e-6;
            p.updQ()[c.q] = q0 + h;
            m->system().realize(p, SimTK::Stage::Position);
            const double Lp = mu->mtLength(p);
            p.updQ()[c.q] = q0 - h;
            m->system().realize(p, SimTK::Stage::Position);
            const double slope = (Lp - mu->mtLength(p)) / (2 * h);
            EXPECT_NEAR(tau[c.u], -F * slope, 1e-6 * F + 1e-9) << mu->name() << " on " << c.name;
            pathVelocity += slope * s.getU()[c.u];
            if (std::fabs(slope) > 1e-3 && F > 1) ++checked;
        }
        EXPECT_NEAR(mu->fiberVelocity(s), pathVelocity, 1e-6);
        EXPECT_NEAR(F, hill::fiberForce(hm.parameters(), pathVelocity, mu->activation(s), mu->fiberLength(s)),
                    1e-6 * (1 + F));
    }
    EXPECT_GT(checked, 6);
}

// --- the torque-driven runner ---

namespace {
// The torque_driven variant of studies/study2/removal.yaml.
const SweepVariant& torqueVariant(const std::vector<SweepVariant>& variants) {
    for (const auto& v : variants)
        if (v.name == "torque_driven") return v;
    throw std::logic_error("removal.yaml has no torque_driven variant");
}
}  // namespace

TEST(TorqueDriven, TorqueIsDirectionTimesExcitationTimesMaxTorque) {
    const Config study = Config::loadFile(sourcePath("studies/study2/removal.yaml"));
    const std::vector<SweepVariant> variants = readSweep(study);
    const Config model = Config::loadFile(stride::testing::shippedModelPath());
    const auto m = RunnerModel::build(model.derived(applyModelChanges(model, torqueVariant(variants).modelChanges), ""));
    EXPECT_EQ(m->muscles().size(), 0u);
    ASSERT_EQ(m->channelNames().size(), 6u);  // flexor and extensor of hip, knee, ankle
    const JointTorqueActuators* act = nullptr;
    for (const auto* o : m->outputs())
        if ((act = dynamic_cast<const JointTorqueActuators*>(o))) break;
    ASSERT_NE(act, nullptr);
    ASSERT_EQ(act->actuators().size(), 12u);

    SimTK::State s = m->defaultState();
    ControlValues& cv = m->controls().upd(s);
    for (std::size_t i = 0; i < cv.nodes.size(); ++i) cv.nodes[i] = 0.1 + 0.8 * std::fmod(0.37 * i, 1.0);
    s.setTime(0.123);
    m->system().realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(m->matter().getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particleForces(0);
    // The element's own contribution, on q = user angle / userSign.
    SimTK::Vector tauAct(s.getNU(), 0.0);
    std::map<int, double> expected;
    for (std::size_t i = 0; i < act->actuators().size(); ++i) {
        const JointTorqueActuator& a = act->actuators()[i];
        const double u = m->controls().get(s).excitation(a.channel, s.getTime(), a.phaseShift);
        EXPECT_NEAR(act->torque(s, i), a.direction * u * a.maxTorque, 1e-12);
        expected[a.u] += a.userSign * a.direction * u * a.maxTorque;
    }
    act->calcForce(s, bodyForces, particleForces, tauAct);
    for (const auto& kv : expected) EXPECT_NEAR(tauAct[kv.first], kv.second, 1e-9);
    // Sign convention: a hip flexor's torque flexes the hip (user angle +).
    for (std::size_t i = 0; i < act->actuators().size(); ++i) {
        const JointTorqueActuator& a = act->actuators()[i];
        if (a.name == "HIP_FLEX_r") EXPECT_GT(act->torque(s, i), 0);
        if (a.name == "ANKLE_PF_r") EXPECT_LT(act->torque(s, i), 0);  // plantarflexion: dorsiflexion -
    }
}

TEST(TorqueDriven, TheRemovalExperimentLoadsAndTheTorqueRunnerSimulatesAStep) {
    const std::string file = sourcePath("studies/study2/removal.yaml");
    const std::vector<SweepVariant> variants = readSweep(Config::loadFile(file));
    const Experiment e = Experiment::loadFile(file, &torqueVariant(variants));
    EXPECT_EQ(e.dimension(), 6u * 20 + 20);  // 6 torque channels plus the 20 other sprint variables
    Solution start = e.start;
    const std::string dir = stride::testing::makeTempDir("torque");
    std::ofstream(dir + "/model.yaml") << e.modelYaml();
    start.modelPath = dir + "/model.yaml";
    SimulationRun run = simulateSolution(start, {}, Detail::Full);
    EXPECT_GT(run.step.samples.size(), 10u);
    EXPECT_GT(run.measures.speed, 0.5);
}

// --- model_changes: switches, lists, appending ---

TEST(ModelChanges, SwitchesListsAndAppend) {
    const Config model = Config::loadFile(stride::testing::shippedModelPath());
    auto apply = [&](const std::string& text) {
        return applyModelChanges(model, changeList(text));
    };
    const YAML::Node a = apply("- {muscles: [VAS], set: {force_velocity: false}}");
    EXPECT_FALSE(a["muscles"][2]["force_velocity"].as<bool>());
    EXPECT_FALSE(a["muscles"][0]["force_velocity"].IsDefined());
    const YAML::Node b = apply("- {path: muscle_defaults.elastic_sec, value: false}\n"
                               "- {path: muscles, value: []}\n"
                               "- {path: forces, append: {type: ArmSwing, body: trunk, station: [0, 0.5]}}");
    EXPECT_FALSE(b["muscle_defaults"]["elastic_sec"].as<bool>());
    EXPECT_EQ(b["muscles"].size(), 0u);
    EXPECT_EQ(b["forces"].size(), model["forces"].size() + 1);
    auto errorOf = [&](const std::string& text) {
        try {
            apply(text);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(errorOf("- {muscles: all, set: {force_velocity: 2}}").find("switch"), std::string::npos);
    EXPECT_NE(errorOf("- {muscles: all, set: {vmax: true}}").find("not a switch"), std::string::npos);
    EXPECT_NE(errorOf("- {path: body.mass, value: [1]}").find("single value"), std::string::npos);
    EXPECT_NE(errorOf("- {path: body.mass, append: 3}").find("not a list"), std::string::npos);
    EXPECT_NE(errorOf("- {muscles: all, scale: {force_velocity: false}}").find("force_velocity"), std::string::npos);
}

// --- the bound rule ---

namespace {
std::string boundRuleJob(const std::string& name, const std::string& fromText, const std::string& toText) {
    std::string text = readText(sourcePath("test/data/bound_rule_experiment.yaml"));
    const auto pos = text.find(fromText);
    EXPECT_NE(pos, std::string::npos);
    text.replace(pos, fromText.size(), toText);
    const std::string dir = stride::testing::makeTempDir("bound");
    text.replace(text.find("start: run_solution.yaml"), 24, "start: " + sourcePath("test/data/run_solution.yaml"));
    std::ofstream(dir + "/experiment.yaml") << text;
    OptimizeJobOptions o;
    o.experimentFile = dir + "/experiment.yaml";
    o.outDir = dir + "/" + name;
    o.threads = 2;
    o.quiet = true;
    EXPECT_EQ(runOptimizeJob(o), 0);
    return o.outDir;
}
}  // namespace

TEST(BoundRule, FiresWidensAndRepeatsFromTheOptimumWhenTheOptimumSitsAtTheBound) {
    const std::string dir = boundRuleJob("fires", "x: [3.0, 3.51]", "x: [3.0, 3.51]");
    const Config summary = Config::loadFile(dir + "/summary.yaml");
    const Config rule = summary["bound_rule"];
    EXPECT_EQ(rule.integer("repeats"), 1);
    EXPECT_EQ(rule.string("final"), "attempt_1");
    const Config first = rule["attempts"].at(0), second = rule["attempts"].at(1);
    EXPECT_TRUE(first.boolean("fired"));
    EXPECT_GT(first.number("optimum"), 0.98 * 3.51);
    // +-1 SD more on each side: [3.0 - 0.2, 3.51 + 0.2].
    EXPECT_NEAR(second.number("lower"), 2.8, 1e-12);
    EXPECT_NEAR(second.number("upper"), 3.71, 1e-12);
    // The repeat starts from the first optimum: its first best is no worse
    // than the first attempt's best (same problem, the old optimum is inside).
    EXPECT_TRUE(fs::exists(dir + "/attempt_0/best.yaml"));
    EXPECT_TRUE(fs::exists(dir + "/attempt_1/best.yaml"));
    const double cost0 = Config::loadFile(dir + "/attempt_0/summary.yaml")["optimization"].number("best_cost");
    const double cost1 = Config::loadFile(dir + "/attempt_1/summary.yaml")["optimization"].number("best_cost");
    EXPECT_LE(cost1, cost0 + 1e-12);
    // DIR holds the final attempt's best.
    const Solution last = Solution::loadFile(dir + "/attempt_1/best.yaml");
    const Solution final = Solution::loadFile(dir + "/best.yaml");
    EXPECT_EQ(final.initialVx, last.initialVx);
    EXPECT_EQ(final.excitations.at("VAS"), last.excitations.at("VAS"));
    EXPECT_TRUE(fs::exists(dir + "/outputs.sto"));
}

TEST(BoundRule, DoesNotFireWhenTheOptimumIsInterior) {
    const std::string dir = boundRuleJob("interior", "x: [3.0, 3.51]", "x: [3.0, 4.5]");
    const Config rule = Config::loadFile(dir + "/summary.yaml")["bound_rule"];
    EXPECT_EQ(rule.integer("repeats"), 0);
    EXPECT_FALSE(rule["attempts"].at(0).boolean("fired"));
    EXPECT_LT(rule["attempts"].at(0).number("optimum"), 0.98 * 4.5);
    EXPECT_FALSE(fs::exists(dir + "/attempt_1"));
}

TEST(BoundRule, BadRuleNamesTheKey) {
    const std::string dir = stride::testing::makeTempDir("badrule");
    std::string text = readText(sourcePath("test/data/bound_rule_experiment.yaml"));
    text.replace(text.find("variable: trunk_velocity.x"), 26, "variable: trunk_velocity.z");
    text.replace(text.find("start: run_solution.yaml"), 24, "start: " + sourcePath("test/data/run_solution.yaml"));
    std::ofstream(dir + "/e.yaml") << text;
    try {
        Experiment::loadFile(dir + "/e.yaml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bound_rule.variable"), std::string::npos) << e.what();
    }
}

// --- the force-velocity figure of study 2 ---

// studies/study2/plot_study2.py draws the curves from its own copy of the
// documented equation; here it must equal the model's (a = 1, L_CE = Lo).
TEST(ForceVelocityFigure, PythonCurveEqualsTheModelsCurve) {
    if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
    const std::string script = sourcePath("studies/study2/plot_study2.py");
    int compared = 0;
    for (const auto& [vmax, aR, cEcc] : std::vector<std::tuple<double, double, double>>{
             {4, 0.3, 1.45}, {14, 0.3, 1.45}, {12, 0.1, 1.45}, {12, 0.5, 1.25}, {12, 0.3, 1.65}}) {
        const std::string command = "/usr/bin/python3 " + script + " --fv-points " + std::to_string(vmax) + " " +
                                    std::to_string(aR) + " " + std::to_string(cEcc) + " 2>&1";
        FILE* pipe = ::popen(command.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        hill::HillParameters p = vasti();
        p.vmax = vmax;
        p.aRel = aR;
        p.bRel = aR * vmax;
        p.eccPlateau = cEcc;
        const double Lo = p.optimalFiberLength;
        double v = 0, f = 0;
        int rows = 0;
        char line[256];
        while (std::fgets(line, sizeof line, pipe)) {
            if (std::sscanf(line, "%lf %lf", &v, &f) != 2) {
                if (std::string(line).find("No module named") != std::string::npos) {
                    ::pclose(pipe);
                    GTEST_SKIP() << line;
                }
                ADD_FAILURE() << line;
                continue;
            }
            EXPECT_NEAR(f, hill::fiberForce(p, v * Lo, 1.0, Lo) / p.maxIsometricForce, 1e-9)
                << "vmax " << vmax << " a_R " << aR << " C_ecc " << cEcc << " at v/Lo " << v;
            ++rows;
        }
        EXPECT_EQ(::pclose(pipe), 0);
        EXPECT_GT(rows, 200);
        compared += rows;
    }
    EXPECT_GT(compared, 1000);
}
