// Passive joint moments (model.md 3: Riener & Edrich 1999, joint damping, MTP
// spring) and arm swing (model.md 5): the laws, the reading of their elements,
// and the Simbody elements on a small hand-built leg.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "common/config.h"
#include "model/controls.h"
#include "passive/passive_elements.h"
#include "passive/passive_laws.h"
#include "passive/riener_edrich.h"

using namespace stride;

namespace {

const std::string kModelFile = std::string(STRIDE_SOURCE_DIR) + "/models/runner2d.yaml";
const double kPi = 3.14159265358979323846;
const double kRadPerDeg = kPi / 180.0;

Config forceElementOfType(const Config& model, const std::string& type) {
    const Config forces = model["forces"];
    for (std::size_t i = 0; i < forces.size(); ++i)
        if (forces.at(i).string("type") == type) return forces.at(i);
    ADD_FAILURE() << "no force element of type " << type;
    return forces.at(0);
}

// The Riener & Edrich coefficients as the shipped model file gives them.
RienerEdrichParameters modelFileRienerEdrich() {
    return readRienerEdrichParameters(
        forceElementOfType(Config::loadFile(kModelFile), "RienerEdrichPassive"));
}

// user_sign of a joint in the model file.
double modelFileUserSign(const std::string& joint) {
    const Config joints = Config::loadFile(kModelFile)["joints"];
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints.at(i).string("name") == joint) return joints.at(i).number("user_sign");
    ADD_FAILURE() << "no joint " << joint;
    return 0;
}

double M(const RienerEdrichParameters& p, PassiveJoint j, double hip, double knee, double ankle) {
    return p.value(j, RienerEdrichAngles{hip, knee, ankle});
}

InputError errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", 0, "", "");
}

}  // namespace

// --- Riener & Edrich ---

// model.md 3 checks, from the coefficients of the model file:
// M_H(phi_H = 90, phi_K = 0) = -51.38, M_K(phi_K = 130) = -16.51 (hip = ankle = 0),
// M_A(phi_A = -30) = +100.78 N m.
TEST(RienerEdrich, ReproducesTheCheckValuesOfTheModelFile) {
    const RienerEdrichParameters p = modelFileRienerEdrich();
    EXPECT_NEAR(M(p, PassiveJoint::Hip, 90, 0, 0), -51.0, 0.5);
    EXPECT_NEAR(M(p, PassiveJoint::Knee, 0, 130, 0), -16.5, 0.05);
    EXPECT_NEAR(M(p, PassiveJoint::Ankle, 0, 0, -30), 100.0, 1.0);
    // The same to four digits, so a changed coefficient shows.
    EXPECT_NEAR(M(p, PassiveJoint::Hip, 90, 0, 0), -51.3827, 1e-4);
    EXPECT_NEAR(M(p, PassiveJoint::Knee, 0, 130, 0), -16.5094, 1e-4);
    EXPECT_NEAR(M(p, PassiveJoint::Ankle, 0, 0, -30), 100.7836, 1e-4);
}

// Each moment pushes back into the range at both ends: hip at 120 deg
// flexion an extension moment, at 30 deg extension a flexion moment; knee at
// 130 deg flexion an extension moment, at 5 deg hyperextension a flexion
// moment; ankle at 30 deg dorsiflexion a plantarflexion moment, at 50 deg
// plantarflexion a dorsiflexion moment.
TEST(RienerEdrich, EachMomentResistsBothExtremes) {
    const RienerEdrichParameters p = modelFileRienerEdrich();
    EXPECT_LT(M(p, PassiveJoint::Hip, 120, 0, 0), 0);
    EXPECT_GT(M(p, PassiveJoint::Hip, -30, 0, 0), 0);
    EXPECT_LT(M(p, PassiveJoint::Knee, 0, 130, 0), 0);
    EXPECT_GT(M(p, PassiveJoint::Knee, 0, -5, 0), 0);
    EXPECT_GT(M(p, PassiveJoint::Ankle, 0, 0, -30), 0);  // phi_A = -30: dorsiflexed
    EXPECT_LT(M(p, PassiveJoint::Ankle, 0, 0, 50), 0);
}

// q -> phi and M -> tau_q: phi_H = q_hip, phi_K = -q_knee (userSign -1),
// phi_A = -q_ankle (plantarflexion = -dorsiflexion); M_H acts on q_hip, M_K on
// -q_knee, M_A on -q_ankle.
TEST(RienerEdrich, SignMappingFollowsTheModelConventions) {
    const double hipSign = modelFileUserSign("hip"), kneeSign = modelFileUserSign("knee"),
                 ankleSign = modelFileUserSign("ankle");
    ASSERT_EQ(kneeSign, -1.0);
    const double q = 0.5;
    EXPECT_NEAR(rienerEdrichAngleDeg(PassiveJoint::Hip, q, hipSign), 0.5 / kRadPerDeg, 1e-12);
    EXPECT_NEAR(rienerEdrichAngleDeg(PassiveJoint::Knee, q, kneeSign), -0.5 / kRadPerDeg, 1e-12);
    EXPECT_NEAR(rienerEdrichAngleDeg(PassiveJoint::Ankle, q, ankleSign), -0.5 / kRadPerDeg, 1e-12);
    EXPECT_EQ(rienerEdrichGeneralizedForce(PassiveJoint::Hip, 7.0, hipSign), 7.0);
    EXPECT_EQ(rienerEdrichGeneralizedForce(PassiveJoint::Knee, 7.0, kneeSign), -7.0);
    EXPECT_EQ(rienerEdrichGeneralizedForce(PassiveJoint::Ankle, 7.0, ankleSign), -7.0);
}

// shift s on an angle: the term reaches at phi + s what it had at phi. The
// virtual-aging hip (flexion range -8 deg, extension range -13 deg) resists
// at 82 deg flexion as the young hip at 90, and at 17 deg extension as at 30.
TEST(RienerEdrich, ShiftMovesATermAlongItsAngle) {
    RienerEdrichParameters young = modelFileRienerEdrich();
    RienerEdrichParameters older = young;
    auto& terms = older.moment[static_cast<int>(PassiveJoint::Hip)].terms;
    ASSERT_EQ(terms.size(), 2u);
    ASSERT_LT(terms[0].coefficient[0], 0);  // extension-resisting term
    ASSERT_GT(terms[1].coefficient[0], 0);  // flexion-resisting term
    terms[0].shift[0] = 13;
    terms[1].shift[0] = -8;
    const RienerEdrichAngles flexed{90, 0, 0}, flexedOlder{82, 0, 0};
    EXPECT_NEAR(older.moment[0].terms[1].value(flexedOlder), young.moment[0].terms[1].value(flexed),
                1e-12);
    const RienerEdrichAngles extended{-30, 0, 0}, extendedOlder{-17, 0, 0};
    EXPECT_NEAR(older.moment[0].terms[0].value(extendedOlder),
                young.moment[0].terms[0].value(extended), 1e-12);
    EXPECT_LT(older.value(PassiveJoint::Hip, flexedOlder),
              young.value(PassiveJoint::Hip, flexedOlder));

    // The same shifts read from YAML.
    const Config c = Config::loadString(
        "e:\n  type: RienerEdrichPassive\n  hip:\n    constant: 8.072\n    terms:\n"
        "      - {sign: 1,  c0: 1.4655, hip: -0.0750, knee: -0.0034, shift: {hip: 13}}\n"
        "      - {sign: -1, c0: 1.3403, hip: 0.0305,  knee: -0.0226, shift: {hip: -8}}\n",
        "aging.yaml");
    const RienerEdrichParameters read = readRienerEdrichParameters(c["e"]);
    EXPECT_TRUE(read.hasMoment[0]);
    EXPECT_FALSE(read.hasMoment[1]);
    EXPECT_DOUBLE_EQ(read.value(PassiveJoint::Hip, flexedOlder),
                     older.value(PassiveJoint::Hip, flexedOlder));
}

TEST(RienerEdrich, FiniteAtAbsurdAngles) {
    const RienerEdrichParameters p = modelFileRienerEdrich();
    for (double a : {-1e6, -1e3, 1e3, 1e6})
        for (PassiveJoint j : {PassiveJoint::Hip, PassiveJoint::Knee, PassiveJoint::Ankle}) {
            EXPECT_TRUE(std::isfinite(M(p, j, a, 0, 0)));
            EXPECT_TRUE(std::isfinite(M(p, j, 0, a, 0)));
            EXPECT_TRUE(std::isfinite(M(p, j, 0, 0, a)));
            EXPECT_TRUE(std::isfinite(M(p, j, a, a, a)));
        }
}

TEST(RienerEdrichSpec, RejectsBadInput) {
    const std::string good =
        "e:\n  type: RienerEdrichPassive\n  sides: [r]\n  knee:\n    constant: -4.82\n    terms:\n"
        "      - {sign: 1, c0: 2.22, knee: -0.15}\n";
    EXPECT_NO_THROW(readRienerEdrichParameters(Config::loadString(good, "re.yaml")["e"]));
    auto errorWith = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return errorOf(
            [&] { readRienerEdrichParameters(Config::loadString(text, "re.yaml")["e"]); });
    };
    EXPECT_EQ(errorWith("  knee:\n", "  kne:\n").key(), "e.kne");
    EXPECT_EQ(errorWith("constant:", "konstant:").key(), "e.knee.konstant");
    EXPECT_EQ(errorWith("knee: -0.15", "knee: -0.15, elbow: 0.1").key(), "e.knee.terms[0].elbow");
    EXPECT_EQ(errorWith("sign: 1", "sign: 2").key(), "e.knee.terms[0].sign");
    EXPECT_EQ(errorWith("c0: 2.22", "c0: .inf").key(), "e.knee.terms[0].c0");
    EXPECT_EQ(errorWith("c0: 2.22, ", "").key(), "e.knee.terms[0].c0");
    EXPECT_EQ(errorWith("knee: -0.15", "knee: -0.15, shift: {hip: .nan}").key(),
              "e.knee.terms[0].shift.hip");
    EXPECT_EQ(errorWith("knee: -0.15", "knee: -0.15, shift: {hipp: 3}").key(),
              "e.knee.terms[0].shift.hipp");
    const InputError none = errorOf([] {
        readRienerEdrichParameters(
            Config::loadString("e:\n  type: RienerEdrichPassive\n", "re.yaml")["e"]);
    });
    EXPECT_EQ(none.key(), "e");
}

// --- other laws and readers ---

// F(t) = A sin(4 pi t / T + phi): period T/2, amplitude A.
TEST(ArmSwing, PeriodIsHalfTheStrideAndAmplitudeIsA) {
    const double A = 80.0, phi = 1.1, T = 0.72;
    double largest = 0;
    for (int i = 0; i <= 1000; ++i) {
        const double t = T * i / 1000.0;
        EXPECT_NEAR(armSwingForce(A, phi, T, t + T / 2), armSwingForce(A, phi, T, t), 1e-9);
        largest = std::max(largest, std::fabs(armSwingForce(A, phi, T, t)));
    }
    EXPECT_NEAR(largest, A, 1e-3 * A);
    EXPECT_NEAR(armSwingForce(A, phi, T, 0), A * std::sin(phi), 1e-12);
    // Not periodic over T/4: sign flips there.
    EXPECT_NEAR(armSwingForce(A, phi, T, T / 4), -A * std::sin(phi), 1e-9);
    EXPECT_NEAR(armSwingForce(A, 0.0, T, T / 8), A, 1e-9);
}

TEST(JointDampingSpec, ReadsTheModelFileAndRejectsBadInput) {
    const std::vector<std::string> joints = {"hip", "knee", "ankle", "mtp"};
    const auto c = readJointDampingCoefficients(
        forceElementOfType(Config::loadFile(kModelFile), "JointDamping"), joints);
    ASSERT_EQ(c.size(), 4u);
    EXPECT_DOUBLE_EQ(c.at("hip"), 0.1);
    EXPECT_DOUBLE_EQ(c.at("knee"), 0.1);
    EXPECT_DOUBLE_EQ(c.at("ankle"), 0.5);
    EXPECT_DOUBLE_EQ(c.at("mtp"), 1.0);
    auto read = [&](const std::string& text) {
        return errorOf(
            [&] { readJointDampingCoefficients(Config::loadString(text, "d.yaml")["e"], joints); });
    };
    EXPECT_EQ(read("e:\n  type: JointDamping\n  hip: -0.1\n").key(), "e.hip");
    EXPECT_EQ(read("e:\n  type: JointDamping\n  hip: 0.1\n  elbow: 0.1\n").key(), "e.elbow");
    EXPECT_EQ(read("e:\n  type: JointDamping\n  knee: .inf\n").key(), "e.knee");
    EXPECT_EQ(read("e:\n  type: JointDamping\n").key(), "e");
}

TEST(ArmSwingSpec, ReadsTheModelFileAndRejectsBadInput) {
    const ArmSwingSpec spec =
        readArmSwingSpec(forceElementOfType(Config::loadFile(kModelFile), "ArmSwing"));
    EXPECT_EQ(spec.body, "trunk");
    EXPECT_DOUBLE_EQ(spec.stationX, 0.0);
    EXPECT_DOUBLE_EQ(spec.stationY, 0.506);
    auto read = [&](const std::string& text) {
        return errorOf([&] { readArmSwingSpec(Config::loadString(text, "a.yaml")["e"]); });
    };
    EXPECT_EQ(read("e:\n  type: ArmSwing\n  body: trunk\n  station: [0, 0.5, 0]\n").key(),
              "e.station");
    EXPECT_EQ(read("e:\n  type: ArmSwing\n  body: trunk\n  station: [0, .nan]\n").key(),
              "e.station[1]");
    EXPECT_EQ(
        read("e:\n  type: ArmSwing\n  body: trunk\n  station: [0, 0.5]\n  sides: [r]\n").key(),
        "e.sides");
    EXPECT_EQ(read("e:\n  type: ArmSwing\n  station: [0, 0.5]\n").key(), "e.body");
    EXPECT_EQ(errorOf([] {
                  checkMtpSpringKeys(
                      Config::loadString("e:\n  type: MtpSpring\n  k: 30\n", "m.yaml")["e"]);
              }).key(),
              "e.k");
}

// --- the Simbody elements on one leg: trunk on a planar joint to ground, hip,
// knee, ankle and MTP pins with the model file's user signs; no gravity, so a
// System's mobility and body forces are the element's alone ---

namespace {
enum class Under { RienerEdrich, Damping, MtpSpring, ArmSwing };

struct LegRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Planar trunk;
    std::array<Coordinate, 4> joint;  // hip, knee, ankle, mtp
    ControlsElement* controls = nullptr;
    RienerEdrichElement* rienerEdrich = nullptr;
    JointDampingElement* damping = nullptr;
    MtpSpringElement* mtpSpring = nullptr;
    ArmSwingElement* armSwing = nullptr;
    SimTK::State state;

    explicit LegRig(Under under) {
        // Only forces are checked, so any valid mass distribution will do.
        const SimTK::Body::Rigid segment(
            SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(0.01)));
        trunk = SimTK::MobilizedBody::Planar(matter.updGround(), SimTK::Transform(), segment,
                                             SimTK::Transform());
        const char* names[4] = {"hip", "knee", "ankle", "mtp"};
        const SimTK::Vec3 locations[4] = {SimTK::Vec3(0), SimTK::Vec3(0, -0.3526, 0),
                                          SimTK::Vec3(0, -0.4196, 0),
                                          SimTK::Vec3(0.110, -0.065, 0)};
        SimTK::MobilizedBody parent = trunk;
        for (int j = 0; j < 4; ++j) {
            SimTK::MobilizedBody::Pin pin(parent, SimTK::Transform(locations[j]), segment,
                                          SimTK::Transform());
            joint[j].name = std::string(names[j]) + "_r";
            joint[j].body = pin.getMobilizedBodyIndex();
            joint[j].q = SimTK::QIndex(3 + j);  // after the planar joint's (angle, x, y)
            joint[j].u = SimTK::UIndex(3 + j);
            joint[j].userSign = modelFileUserSign(names[j]);
            parent = pin;
        }
        const SimTK::SubsystemIndex fs = forces.getMySubsystemIndex();
        controls = new ControlsElement(fs, ControlValues{});
        SimTK::Force::Custom(forces, controls);
        const Config file = Config::loadFile(kModelFile);
        switch (under) {
            case Under::RienerEdrich:
                rienerEdrich = new RienerEdrichElement(fs, "r", modelFileRienerEdrich(),
                                                       {joint[0], joint[1], joint[2]});
                SimTK::Force::Custom(forces, rienerEdrich);
                break;
            case Under::Damping: {
                const auto c = readJointDampingCoefficients(
                    forceElementOfType(file, "JointDamping"), {"hip", "knee", "ankle", "mtp"});
                std::vector<JointDampingElement::DampedJoint> damped;
                for (int j = 0; j < 4; ++j) damped.push_back({names[j], joint[j], c.at(names[j])});
                damping = new JointDampingElement("r", damped);
                SimTK::Force::Custom(forces, damping);
                break;
            }
            case Under::MtpSpring:
                mtpSpring = new MtpSpringElement("r", joint[3], *controls);
                SimTK::Force::Custom(forces, mtpSpring);
                break;
            case Under::ArmSwing: {
                const ArmSwingSpec spec = readArmSwingSpec(forceElementOfType(file, "ArmSwing"));
                armSwing = new ArmSwingElement(trunk, SimTK::Vec3(spec.stationX, spec.stationY, 0),
                                               *controls);
                SimTK::Force::Custom(forces, armSwing);
                break;
            }
        }
        state = system.realizeTopology();
        system.realizeModel(state);
        for (int j = 0; j < 4; ++j)
            EXPECT_EQ(matter.getMobilizedBody(joint[j].body).getFirstQIndex(state), joint[j].q);
    }
    // Joint user angles [deg] (hip flexion, knee flexion, ankle dorsiflexion, MTP extension).
    void setUserAngles(double hip, double knee, double ankle, double mtp = 0) {
        const double deg[4] = {hip, knee, ankle, mtp};
        for (int j = 0; j < 4; ++j)
            state.updQ()[joint[j].q] = joint[j].userSign * deg[j] * kRadPerDeg;
        system.realize(state, SimTK::Stage::Dynamics);
    }
    double mobilityForce(int j) const {
        return system.getMobilityForces(state, SimTK::Stage::Dynamics)[joint[j].u];
    }
};
}  // namespace

// Through the element: at each end of a joint's range the generalized force
// on its q points back into the range (hip 120 / -30 deg flexion, knee
// 130 / -5 deg flexion, ankle 30 / -50 deg dorsiflexion), and equals
// tau_q = formulaSign * userSign * M.
TEST(RienerEdrichElement, GeneralizedForceResistsBothExtremes) {
    LegRig rig(Under::RienerEdrich);
    const RienerEdrichParameters p = modelFileRienerEdrich();
    struct Range {
        int joint;
        double high, low;  // user angles [deg] at the two ends
    };
    for (const Range& r : {Range{0, 120, -30}, Range{1, 130, -5}, Range{2, 30, -50}}) {
        double tau[2];
        for (int end = 0; end < 2; ++end) {
            double user[3] = {0, 0, 0};
            user[r.joint] = end == 0 ? r.high : r.low;
            rig.setUserAngles(user[0], user[1], user[2]);
            tau[end] = rig.mobilityForce(r.joint);
            // The element's reported moment is the formula's.
            const PassiveJoint j = static_cast<PassiveJoint>(r.joint);
            const RienerEdrichAngles phi{user[0], user[1], -user[2]};
            EXPECT_NEAR(rig.rienerEdrich->moments(rig.state)[r.joint], p.value(j, phi), 1e-9);
            EXPECT_NEAR(
                tau[end],
                rienerEdrichGeneralizedForce(j, p.value(j, phi), rig.joint[r.joint].userSign),
                1e-9);
        }
        // q at the high end minus q at the low end has the sign of userSign.
        const double qHighMinusLow = rig.joint[r.joint].userSign;
        EXPECT_LT(tau[0] * qHighMinusLow, 0) << "joint " << r.joint << " at its high end";
        EXPECT_GT(tau[1] * qHighMinusLow, 0) << "joint " << r.joint << " at its low end";
    }
    EXPECT_EQ(rig.mobilityForce(3), 0.0);  // the MTP gets no R&E moment

    std::vector<std::string> names;
    std::vector<double> values;
    rig.rienerEdrich->passiveMomentNames(names);
    rig.rienerEdrich->passiveMoments(rig.state, values);
    ASSERT_EQ(names.size(), 3u);
    ASSERT_EQ(values.size(), 3u);
    EXPECT_EQ(names[0], "passive_r.hip_moment");
    EXPECT_EQ(names[2], "passive_r.ankle_moment");
    EXPECT_NEAR(values[2], p.value(PassiveJoint::Ankle, RienerEdrichAngles{0, 0, 50}), 1e-9);
    // outputs.sto's values are the generalized forces the element applies (one
    // sign for the file), not Riener & Edrich's plantarflexion-positive moments.
    std::vector<double> outputs;
    rig.rienerEdrich->outputValues(rig.state, outputs);
    ASSERT_EQ(outputs.size(), 3u);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(outputs[j], rig.mobilityForce(j), 1e-9) << j;
}

// M = -c qdot with the file's coefficients (hip, knee 0.1, ankle 0.5, MTP 1.0).
TEST(JointDampingElement, OpposesJointSpeed) {
    LegRig rig(Under::Damping);
    const double u[4] = {2.0, -1.0, 0.5, 3.0};
    const double c[4] = {0.1, 0.1, 0.5, 1.0};
    for (int j = 0; j < 4; ++j) rig.state.updU()[rig.joint[j].u] = u[j];
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    std::vector<std::string> names;
    std::vector<double> values;
    rig.damping->outputNames(names);
    rig.damping->outputValues(rig.state, values);
    ASSERT_EQ(values.size(), 4u);
    for (int j = 0; j < 4; ++j) {
        EXPECT_NEAR(rig.mobilityForce(j), -c[j] * u[j], 1e-12);
        // Output: the generalized force along the coordinate (outputs.sto's one
        // sign, docs/output_files.md): what the element applies.
        EXPECT_NEAR(values[j], rig.mobilityForce(j), 1e-12);
    }
    EXPECT_EQ(names[1], "damping_r.knee_moment");
    EXPECT_NEAR(values[1], 0.1, 1e-12);  // knee flexing (u = -1, knee_angle falling) is resisted: +0.1 along q
}

// M = -k_mtp q_mtp with k_mtp from the State's controls; energy k q^2 / 2.
TEST(MtpSpringElement, StiffnessComesFromTheControls) {
    LegRig rig(Under::MtpSpring);
    rig.setUserAngles(0, 0, 0, 0.2 / kRadPerDeg);
    EXPECT_NEAR(rig.mobilityForce(3), -30.0 * 0.2, 1e-12);  // ControlValues' default 30
    rig.controls->upd(rig.state).mtpStiffness = 50.0;
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    EXPECT_NEAR(rig.mobilityForce(3), -10.0, 1e-12);
    EXPECT_NEAR(rig.mtpSpring->moment(rig.state), -10.0, 1e-12);
    EXPECT_NEAR(rig.system.calcPotentialEnergy(rig.state), 0.5 * 50.0 * 0.04, 1e-12);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(rig.mobilityForce(j), 0.0);
}

// A vertical force A sin(4 pi t / T + phi) at the shoulder station of the
// trunk, with A, phi, T from the controls; its moment about the hip is x F.
TEST(ArmSwingElement, AppliesTheVerticalForceAtTheShoulder) {
    LegRig rig(Under::ArmSwing);
    ControlValues& c = rig.controls->upd(rig.state);
    c.armAmplitude = 120.0;
    c.armPhase = 0.4;
    c.strideDuration = 0.7;
    rig.state.setTime(0.13);
    rig.trunk.setOneQ(rig.state, 0, 0.2);  // trunk leaning back by 0.2 rad
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    const double F = 120.0 * std::sin(4 * kPi * 0.13 / 0.7 + 0.4);
    EXPECT_NEAR(rig.armSwing->force(rig.state), F, 1e-9);
    const SimTK::SpatialVec onTrunk = rig.system.getRigidBodyForces(
        rig.state, SimTK::Stage::Dynamics)[rig.trunk.getMobilizedBodyIndex()];
    EXPECT_NEAR(onTrunk[1][0], 0.0, 1e-12);
    EXPECT_NEAR(onTrunk[1][1], F, 1e-9);
    EXPECT_NEAR(onTrunk[0][2], -0.506 * std::sin(0.2) * F, 1e-9);
    std::vector<std::string> names;
    rig.armSwing->outputNames(names);
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0], "arm_swing.force");
}
