// The runner's heel-strike section and step-to-step map (stability/
// runner_section.h, runner_step_map.h): the mirror is a left-right swap and an
// involution, the section's variables round-trip and keep the right foot on the
// ground, and a step ends at the left foot's contact onset with the mirrored
// state as the next start. On the shipped running solution (a step with a
// flight phase). Step simulations: three (about 1 s each) and one that stops
// at once.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "simulate/run.h"
#include "simulate/step.h"
#include "stability/runner_section.h"
#include "stability/runner_step_map.h"
#include "synthetic_step.h"

using namespace stride;
using namespace stride::stability;
using namespace stride::testing;

namespace {

std::string twinName(const std::string& n) {
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) return n.substr(0, n.size() - 1) + "l";
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0) return n.substr(0, n.size() - 1) + "r";
    return n;
}

struct Fixture {
    Solution solution = Solution::loadFile(sourcePath("models/runner2d_running.yaml"));
    const RunnerModel& model = sharedModel();
    StepSimulator simulator{model, settingsFor(model, {})};
    SimTK::State initial;
    Fixture() {
        std::string reason;
        if (simulator.initialState(solution, initial, reason) != StepStatus::Ok) throw std::runtime_error(reason);
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

}  // namespace

TEST(RunnerSection, VariablesLeaveOutTheHorizontalPositionAndTheSectionsHeight) {
    Fixture& f = fixture();
    const RunnerSection all(f.model, f.solution.controlsFor(f.model), SectionStates::All);
    const RunnerSection mech(f.model, f.solution.controlsFor(f.model), SectionStates::Mechanical);
    const int nq = static_cast<int>(f.model.coordinates().size());
    const int nm = static_cast<int>(f.model.muscles().size());
    EXPECT_EQ(mech.size(), (nq - 2) + nq);
    EXPECT_EQ(all.size(), (nq - 2) + nq + 2 * nm);
    EXPECT_EQ(all.size(), f.initial.getNY() - 2);  // every continuous state but trunk_x and trunk_y
    EXPECT_EQ(all.find("q.trunk_x"), -1);
    EXPECT_EQ(all.find("q.trunk_y"), -1);
    EXPECT_GE(all.find("u.trunk_x"), 0);
    EXPECT_GE(all.find("u.trunk_y"), 0);
    EXPECT_GE(all.find("fiber_length.VAS_l"), 0);
    EXPECT_EQ(mech.find("activation.VAS_r"), -1);
}

TEST(RunnerSection, MirrorSwapsLeftAndRightAndIsAnInvolution) {
    Fixture& f = fixture();
    const RunnerSection section(f.model, f.solution.controlsFor(f.model), SectionStates::All);
    const SimTK::State& s = f.initial;
    const SimTK::State m = section.mirrored(s);
    for (const auto& c : f.model.coordinates()) {
        const auto& twin = f.model.coordinate(twinName(c.name));
        EXPECT_EQ(m.getQ()[c.q], s.getQ()[twin.q]) << c.name;
        EXPECT_EQ(m.getU()[c.u], s.getU()[twin.u]) << c.name;
    }
    for (std::size_t i = 0; i < f.model.muscles().size(); ++i) {
        const Muscle* mu = f.model.muscles()[i];
        const Muscle* twin = f.model.muscles()[muscleIndex(f.model, twinName(mu->name()))];
        EXPECT_EQ(mu->activation(m), twin->activation(s)) << mu->name();
        EXPECT_EQ(mu->fiberLength(m), twin->fiberLength(s)) << mu->name();
    }
    // The legs differ at this heel-strike, so the mirror is not the identity...
    EXPECT_NE(m.getQ()[f.model.coordinate("hip_r").q], s.getQ()[f.model.coordinate("hip_r").q]);
    // ...but mirroring twice is.
    const SimTK::State mm = section.mirrored(m);
    ASSERT_EQ(mm.getNY(), s.getNY());
    for (int i = 0; i < s.getNY(); ++i) EXPECT_EQ(mm.getY()[i], s.getY()[i]) << "state " << i;
}

TEST(RunnerSection, ExpandPlacesTheRightFootOnTheGroundAndRoundTrips) {
    Fixture& f = fixture();
    for (SectionStates which : {SectionStates::All, SectionStates::Mechanical}) {
        const RunnerSection section(f.model, f.solution.controlsFor(f.model), which);
        const Vector x = section.reduce(f.initial);
        const SimTK::State s = section.expand(x);
        // The solution's own heel-strike state is on the section: expand
        // rebuilds it exactly as StepSimulator::initialState does (including the
        // equilibrated muscle states in the mechanical variant).
        ASSERT_EQ(s.getNY(), f.initial.getNY());
        for (int i = 0; i < s.getNY(); ++i) EXPECT_NEAR(s.getY()[i], f.initial.getY()[i], 1e-12) << "state " << i;
        EXPECT_EQ(section.reduce(s), x);
        // A perturbed pose: still on the section, with trunk_y moved to keep it there.
        Vector y = x;
        y[section.find("q.knee_r")] -= 0.05;
        const SimTK::State p = section.expand(y);
        EXPECT_NEAR(section.footHeight(p, "r"), 0.0, 1e-12);
        EXPECT_NE(p.getQ()[f.model.coordinate("trunk_y").q], s.getQ()[f.model.coordinate("trunk_y").q]);
        EXPECT_EQ(section.reduce(p), y);
        EXPECT_EQ(p.getTime(), 0.0);
    }
    const RunnerSection section(f.model, f.solution.controlsFor(f.model), SectionStates::All);
    EXPECT_THROW(section.expand(Vector(3, 0.0)), MapFailure);
}

TEST(RunnerStepMap, AStepEndsAtTheLeftFootsContactOnsetAndMirrorsIt) {
    Fixture& f = fixture();
    const RunnerSection section(f.model, f.solution.controlsFor(f.model), SectionStates::All);
    const RunnerStepMap map(section, f.simulator, f.solution.strideDuration);
    const Vector x = section.reduce(f.initial);
    const StepOutcome o = map.step(section.expand(x));
    ASSERT_TRUE(o.ok) << o.reason;
    EXPECT_GT(o.heelStrikeTime, 0.1 * f.solution.strideDuration);
    EXPECT_LT(o.heelStrikeTime, f.solution.strideDuration);
    EXPECT_NEAR(o.heelStrike.getTime(), o.heelStrikeTime, 1e-12);
    // Contact onset: the left foot's lowest point at the ground, no force yet.
    EXPECT_NEAR(section.footHeight(o.heelStrike, "l"), 0.0, 1e-9);
    f.model.system().realize(o.heelStrike, SimTK::Stage::Dynamics);
    EXPECT_LT(f.model.foot("l")->force(o.heelStrike)[1], 1e-6 * f.model.bodyWeight());
    // 1 ms before, the left foot was in the air (a real touchdown, not a graze).
    const StepResult before = f.simulator.simulateFrom(section.expand(x), o.heelStrikeTime - 1e-3);
    ASSERT_TRUE(before.ok()) << before.reason;
    EXPECT_GT(section.footHeight(before.finalState, "l"), 0.0);
    // and the right foot had left the ground (a flight phase before the touchdown).
    EXPECT_GT(section.footHeight(before.finalState, "r"), 0.0);
    // The CoM trajectory runs from the start to the heel-strike.
    ASSERT_EQ(o.time.size(), o.comHeight.size());
    EXPECT_EQ(o.time.front(), 0.0);
    EXPECT_EQ(o.time.back(), o.heelStrikeTime);
    // The next start is the mirrored heel-strike state, on the section at t = 0.
    EXPECT_EQ(o.next.getTime(), 0.0);
    EXPECT_NEAR(section.footHeight(o.next, "r"), 0.0, 1e-12);
    const Vector mirroredState = section.reduce(section.mirrored(o.heelStrike));
    EXPECT_EQ(section.reduce(o.next), mirroredState);
    EXPECT_EQ(o.next.getQ()[f.model.coordinate("hip_r").q], o.heelStrike.getQ()[f.model.coordinate("hip_l").q]);
    // The map on the variables is that state (a re-run is bitwise reproducible);
    // its fixed-point residual is the mirrored end minus the start.
    const Vector image = map(x);
    EXPECT_EQ(image, mirroredState);
}

TEST(RunnerStepMap, AFallHasNoImage) {
    Fixture& f = fixture();
    const RunnerSection section(f.model, f.solution.controlsFor(f.model), SectionStates::All);
    // A fall limit above the hip: the step falls at its first integrator step.
    SimulationSettings settings = f.simulator.settings();
    settings.minHipHeight = 5.0;
    const StepSimulator falling(f.model, settings);
    const RunnerStepMap map(section, falling, f.solution.strideDuration);
    const Vector x = section.reduce(f.initial);
    const StepOutcome o = map.step(section.expand(x));
    EXPECT_FALSE(o.ok);
    EXPECT_NE(o.reason.find("fell"), std::string::npos) << o.reason;
    EXPECT_THROW(map(x), MapFailure);
}
