// The HillMuscle Simbody element on a hand-built two-pin System (no model
// file builder): Z states, stage-correct caches, generalized forces, outputs.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <memory>

#include "model/controls.h"
#include "musclemodel/hill_muscle.h"
#include "test_muscle_support.h"

using namespace stride;
using SimTK::State;

namespace {

// Ground -> "knee" pin -> "ankle" pin. The knee's user angle is -q (flexion +),
// the ankle's +q, as in the runner model. VAS crosses the knee; GAS crosses
// knee and ankle; a left-side VAS runs the pattern half a stride later.
struct TwoPinRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Pin knee, ankle;
    ControlsElement* controls = nullptr;
    HillMuscle* vas = nullptr;
    HillMuscle* gas = nullptr;
    HillMuscle* vasLeft = nullptr;
    State state;

    TwoPinRig() {
        const SimTK::Body::Rigid body(
            SimTK::MassProperties(2.0, SimTK::Vec3(0, -0.2, 0), SimTK::Inertia(0.1, 0.02, 0.1)));
        knee = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
        ankle = SimTK::MobilizedBody::Pin(knee, SimTK::Transform(SimTK::Vec3(0, -0.4, 0)), body,
                                          SimTK::Transform());
        ControlValues cv;
        cv.channels = 2;
        cv.strideDuration = 0.7;
        cv.nodes.resize(2 * ControlValues::kNodes);
        for (int k = 0; k < ControlValues::kNodes; ++k) {
            cv.nodes[k] = 0.05 * k;  // VAS: a ramp, so the phase shift shows
            cv.nodes[ControlValues::kNodes + k] = 0.3;  // GAS: constant
        }
        const SimTK::SubsystemIndex fx = forces.getMySubsystemIndex();
        controls = new ControlsElement(fx, cv);
        SimTK::Force::Custom(forces, controls);

        const auto vasDef = stride::testing::shippedMuscle("VAS");
        const auto gasDef = stride::testing::shippedMuscle("GAS");
        // Two pins in tree order: the knee owns q0/u0, the ankle q1/u1.
        const HillPathCoordinate kneeC{"knee_r", knee.getMobilizedBodyIndex(), 0, -1.0,
                                       SimTK::QIndex(0), SimTK::UIndex(0)};
        const HillPathCoordinate ankleC{"ankle_r", ankle.getMobilizedBodyIndex(), 0, 1.0,
                                        SimTK::QIndex(1), SimTK::UIndex(1)};
        vas = add(new HillMuscle("VAS", "r", vasDef.pcsa, vasDef.parameters, vasDef.path, {kneeC},
                                 matter, fx, *controls, 0, 0.0));
        gas = add(new HillMuscle("GAS", "r", gasDef.pcsa, gasDef.parameters, gasDef.path,
                                 {kneeC, ankleC}, matter, fx, *controls, 1, 0.0));
        vasLeft = add(new HillMuscle("VAS", "l", vasDef.pcsa, vasDef.parameters, vasDef.path,
                                     {kneeC}, matter, fx, *controls, 0, 0.5));
        state = system.realizeTopology();
        system.realizeModel(state);
        knee.setOneQ(state, 0, -0.6);  // 0.6 rad knee flexion
        ankle.setOneQ(state, 0, 0.2);  // 0.2 rad dorsiflexion
        state.setTime(0.123);
    }
    HillMuscle* add(HillMuscle* m) {
        SimTK::Force::Custom f(forces, m);
        m->setForceIndex(f.getForceIndex());
        return m;
    }
    // Mobility forces of one muscle alone.
    SimTK::Vector mobilityForcesOf(const HillMuscle& m, const State& s) const {
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        SimTK::Vector_<SimTK::Vec3> particleForces(0);
        SimTK::Vector mobility(s.getNU(), 0.0);
        forces.getForce(m.forceIndex()).calcForceContribution(s, bodyForces, particleForces, mobility);
        return mobility;
    }
    // Load the SEC: L_CE such that the tendon is at `strain`.
    void stretchTendon(HillMuscle& m, double strain) {
        system.realize(state, SimTK::Stage::Position);
        const auto& p = m.parameters();
        m.setFiberLength(state, m.mtLength(state) - (1 + strain) * p.tendonSlackLength);
    }
};

}  // namespace

// Each muscle owns two Z states with the placeholder values (a_min, Lo).
TEST(HillMuscleElement, OwnsTwoStates) {
    TwoPinRig rig;
    EXPECT_EQ(rig.state.getNZ(), 6);
    EXPECT_DOUBLE_EQ(rig.vas->activation(rig.state), rig.vas->parameters().activationMin);
    EXPECT_DOUBLE_EQ(rig.vas->fiberLength(rig.state), rig.vas->parameters().optimalFiberLength);
    rig.gas->setActivation(rig.state, 0.4);
    rig.gas->setFiberLength(rig.state, 0.07);
    EXPECT_DOUBLE_EQ(rig.gas->activation(rig.state), 0.4);
    EXPECT_DOUBLE_EQ(rig.gas->fiberLength(rig.state), 0.07);
    EXPECT_DOUBLE_EQ(rig.vas->activation(rig.state), rig.vas->parameters().activationMin);
    EXPECT_EQ(rig.vas->name(), "VAS_r");
    EXPECT_EQ(rig.vasLeft->name(), "VAS_l");
    EXPECT_EQ(rig.vas->group(), "VAS");
    EXPECT_EQ(rig.vas->activationStateName(), "VAS_r.activation");
}

// Law: after realize(Dynamics), zdot = (da/dt, dL_CE/dt) of the physics
// functions at the State's u, a, L_MT, L_CE.
TEST(HillMuscleElement, WritesStateDerivativesAtDynamics) {
    TwoPinRig rig;
    rig.gas->setActivation(rig.state, 0.2);
    rig.stretchTendon(*rig.gas, 0.01);
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    const auto& p = rig.gas->parameters();
    const double L = rig.gas->fiberLength(rig.state), mt = rig.gas->mtLength(rig.state);
    const double F = hill::tendonForce(p, mt, L);
    const SimTK::Vector& zdot = rig.state.getZDot();
    EXPECT_DOUBLE_EQ(zdot[2], hill::activationRate(p, 0.3, 0.2));  // GAS: u = 0.3
    EXPECT_DOUBLE_EQ(zdot[3], hill::fiberVelocity(p, F, 0.2, L));
    EXPECT_NEAR(rig.gas->tendonForce(rig.state), 0.01 * 0.01 * p.tendonStiffness *
                                                      p.tendonSlackLength * p.tendonSlackLength,
                1e-9 * p.maxIsometricForce);
    EXPECT_NEAR(rig.gas->tendonStrain(rig.state), 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(rig.gas->excitation(rig.state), 0.3);
    EXPECT_DOUBLE_EQ(rig.gas->fiberVelocity(rig.state), zdot[3]);
    EXPECT_DOUBLE_EQ(rig.gas->metabolicRate(rig.state),
                     hill::metabolicRates(p, 0.3, 0.2, L, zdot[3], F).total);
}

// Law: the left side's excitation is the right side's pattern at t + T/2.
TEST(HillMuscleElement, LeftSideRunsHalfAStrideLater) {
    TwoPinRig rig;
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    const ControlValues& cv = rig.controls->get(rig.state);
    const double t = rig.state.getTime();
    EXPECT_DOUBLE_EQ(rig.vas->excitation(rig.state), cv.excitation(0, t, 0.0));
    EXPECT_DOUBLE_EQ(rig.vasLeft->excitation(rig.state), cv.excitation(0, t + 0.5 * cv.strideDuration, 0.0));
    EXPECT_GT(std::abs(rig.vas->excitation(rig.state) - rig.vasLeft->excitation(rig.state)), 0.1);
    EXPECT_DOUBLE_EQ(rig.vasLeft->phaseShift(), 0.5);
}

// Law (virtual work): the muscle's generalized force on q_j is
// -F_SE dL_MT/dq_j, checked against central differences of mtLength in q.
TEST(HillMuscleElement, GeneralizedForceIsMinusTendonForceTimesPathSlope) {
    TwoPinRig rig;
    for (HillMuscle* m : {rig.vas, rig.gas}) {
        rig.stretchTendon(*m, 0.02);
        rig.system.realize(rig.state, SimTK::Stage::Dynamics);
        const double F = m->tendonForce(rig.state);
        ASSERT_GT(F, 100.0);
        const SimTK::Vector tau = rig.mobilityForcesOf(*m, rig.state);
        for (const SimTK::MobilizedBody* mb : {&rig.knee, &rig.ankle}) {
            State s = rig.state;
            const double q0 = mb->getOneQ(s, 0), h = 1e-6;
            mb->setOneQ(s, 0, q0 + h);
            rig.system.realize(s, SimTK::Stage::Position);
            const double Lp = m->mtLength(s);
            mb->setOneQ(s, 0, q0 - h);
            rig.system.realize(s, SimTK::Stage::Position);
            const double Lm = m->mtLength(s);
            const double dLdq = (Lp - Lm) / (2 * h);
            const int u = mb->getFirstUIndex(rig.state);
            EXPECT_NEAR(tau[u], -F * dLdq, 1e-6 * F) << m->name() << " u" << u;
            // (the rig's u order is the path's coordinate order; VAS's second slot is 0)
            EXPECT_DOUBLE_EQ(tau[u], -F * m->position(rig.state).lengthGradient[u]);
        }
    }
    // VAS does not cross the ankle.
    EXPECT_DOUBLE_EQ(rig.mobilityForcesOf(*rig.vas, rig.state)[1], 0.0);
}

// Simbody stage contract: changing a Z invalidates Dynamics; the cached
// values are recomputed after the next realize.
TEST(HillMuscleElement, ZChangeInvalidatesDynamicsCache) {
    TwoPinRig rig;
    rig.stretchTendon(*rig.vas, 0.02);
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    const double before = rig.vas->fiberVelocity(rig.state);
    rig.vas->setActivation(rig.state, 0.9);
    EXPECT_LT(rig.state.getSystemStage(), SimTK::Stage::Dynamics);
    EXPECT_GE(rig.state.getSystemStage(), SimTK::Stage::Position);  // q-only caches survive
    EXPECT_ANY_THROW(rig.vas->fiberVelocity(rig.state));
    EXPECT_NO_THROW(rig.vas->mtLength(rig.state));
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    EXPECT_NE(rig.vas->fiberVelocity(rig.state), before);
    EXPECT_DOUBLE_EQ(rig.vas->activation(rig.state), 0.9);
}

// The isometric L_CE at the State's pose gives zero CC velocity.
TEST(HillMuscleElement, IsometricFiberLengthAtPose) {
    TwoPinRig rig;
    rig.system.realize(rig.state, SimTK::Stage::Position);
    for (HillMuscle* m : {rig.vas, rig.gas}) {
        const double L = m->isometricFiberLength(rig.state, 0.3);
        ASSERT_TRUE(std::isfinite(L)) << m->name();
        m->setActivation(rig.state, 0.3);
        m->setFiberLength(rig.state, L);
    }
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    for (HillMuscle* m : {rig.vas, rig.gas}) {
        EXPECT_NEAR(m->fiberVelocity(rig.state), 0.0, 1e-9) << m->name();
        EXPECT_GT(m->tendonForce(rig.state), 0.0);
    }
}

TEST(HillMuscleElement, OutputsNameAndValueEveryQuantity) {
    TwoPinRig rig;
    rig.stretchTendon(*rig.gas, 0.01);
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    std::vector<std::string> names;
    std::vector<double> values;
    rig.gas->outputNames(names);
    rig.gas->outputValues(rig.state, values);
    const std::vector<std::string> expected = {
        "GAS_r.excitation",   "GAS_r.activation",   "GAS_r.fiber_length", "GAS_r.fiber_velocity",
        "GAS_r.tendon_force", "GAS_r.tendon_strain", "GAS_r.metabolic_rate"};
    EXPECT_EQ(names, expected);
    ASSERT_EQ(values.size(), expected.size());
    EXPECT_DOUBLE_EQ(values[0], rig.gas->excitation(rig.state));
    EXPECT_DOUBLE_EQ(values[2], rig.gas->fiberLength(rig.state));
    EXPECT_DOUBLE_EQ(values[4], rig.gas->tendonForce(rig.state));
    EXPECT_DOUBLE_EQ(values[5], rig.gas->tendonStrain(rig.state));
    EXPECT_DOUBLE_EQ(values[6], rig.gas->metabolicRate(rig.state));
}

// An integrator sees the Z derivatives: with u constant the activation follows
// a(t) = u + (a0 - u) exp(-(c1 u + c2) t) (GAS, u = 0.3).
TEST(HillMuscleElement, IntegratesActivationOde) {
    TwoPinRig rig;
    rig.system.realize(rig.state, SimTK::Stage::Position);
    for (HillMuscle* m : {rig.vas, rig.gas, rig.vasLeft})
        m->setFiberLength(rig.state, m->isometricFiberLength(rig.state, m->activation(rig.state)));
    rig.state.setTime(0);
    SimTK::RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-6);
    SimTK::TimeStepper ts(rig.system, integ);
    ts.initialize(rig.state);
    const double tEnd = 0.05;
    ts.stepTo(tEnd);
    const State& s = integ.getState();
    const auto& p = rig.gas->parameters();
    const double u = 0.3, a0 = p.activationMin;
    const double c2 = 1 / p.tauDeact, c1 = 1 / p.tauAct - c2;
    EXPECT_NEAR(rig.gas->activation(s), u + (a0 - u) * std::exp(-(c1 * u + c2) * tEnd), 1e-5);
    EXPECT_TRUE(std::isfinite(rig.gas->fiberLength(s)));
}
