// Passive joint moments of Riener & Edrich 1999 (J Biomech 32:539), model.md
// section 3, without Simbody, in a general form: each joint's moment is a sum
// of signed exponentials of linear combinations of the three joint angles, in
// DEGREES, plus a constant:
//
//   M = constant + sum_k sign_k exp(c0_k + sum_j c_kj (phi_j - shift_kj))
//
// with phi_H = hip flexion, phi_K = knee flexion, phi_A = ankle PLANTARflexion
// (= -dorsiflexion). M_H is + in hip flexion, M_K + in knee flexion, M_A + in
// plantarflexion [N m].
//
// A term's shift moves its curve along an angle: shift_kj = s makes the term
// reach at phi_j + s what it reached at phi_j before. The virtual-aging study
// reduces the hip's passive range by 8 deg in flexion and 13 deg in extension:
// the flexion-resisting hip term (the one growing with phi_H, c > 0) gets
// `shift: {hip: -8}`, the extension-resisting one (c < 0) `shift: {hip: 13}`
// (the `passive_range` model change does this, finding the terms by rangeLimitOf).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "common/config.h"

namespace stride {

enum class PassiveJoint { Hip = 0, Knee = 1, Ankle = 2 };
constexpr int kPassiveJointCount = 3;
// "hip", "knee", "ankle": the YAML keys and the coordinates' base names.
const std::string& passiveJointName(PassiveJoint j);

// (phi_H, phi_K, phi_A) in degrees, in the convention of the formulas.
using RienerEdrichAngles = std::array<double, kPassiveJointCount>;

// Numerical guard, not a model parameter: each term's exponent is capped here
// (e^200 = 7e86) so a term stays finite for any finite angle, e.g. in an
// integrator's trial step. Physical angles give exponents below 30.
constexpr double kMaxTermExponent = 200.0;

struct ExponentialTerm {
    double sign = 1;  // +1 or -1
    double c0 = 0;
    std::array<double, kPassiveJointCount> coefficient{};  // [1/deg], by PassiveJoint
    std::array<double, kPassiveJointCount> shift{};        // [deg], by PassiveJoint
    double value(const RienerEdrichAngles& phi) const;
};

struct ExponentialMoment {
    double constant = 0;  // [N m]
    std::vector<ExponentialTerm> terms;
    double value(const RienerEdrichAngles& phi) const;  // [N m]
};

// The moment of each joint that has one (hasMoment), by PassiveJoint.
struct RienerEdrichParameters {
    std::array<bool, kPassiveJointCount> hasMoment{};
    std::array<ExponentialMoment, kPassiveJointCount> moment;
    double value(PassiveJoint j, const RienerEdrichAngles& phi) const {
        return moment[static_cast<int>(j)].value(phi);
    }
};

// Which end of phi_j's range a term limits. It resists motion towards +phi_j
// (hip or knee flexion, ankle plantarflexion) when its moment is negative
// (sign -1) and grows with phi_j (c_j > 0), towards -phi_j when sign +1 and
// c_j < 0. A term without phi_j limits neither; one whose moment grows in the
// direction it pushes (sign * c_j > 0) is no range limit.
enum class RangeLimit { None, Positive, Negative, NotALimit };
RangeLimit rangeLimitOf(const ExponentialTerm& t, PassiveJoint j);

// Reads a RienerEdrichPassive element's node: keys type, sides and any of hip,
// knee, ankle, each {constant (default 0), terms: [{sign: 1 | -1, c0, hip,
// knee, ankle (coefficients per degree, default 0), shift: {hip, knee, ankle}
// (degrees, default 0, optional)}]}. Unknown keys, a sign other than +-1 or
// non-finite numbers throw InputError; at least one joint must be given.
RienerEdrichParameters readRienerEdrichParameters(const Config& element);
ExponentialMoment readExponentialMoment(const Config& node);

// Sign conventions. The formulas' angle of a joint in terms of its user angle
// (userSign * q: hip flexion, knee flexion, ankle dorsiflexion): +1 for hip
// and knee, -1 for the ankle (phi_A is plantarflexion).
double formulaSignOfUserAngle(PassiveJoint j);
// phi_j [deg] from the Simbody coordinate q [rad] and its userSign.
double rienerEdrichAngleDeg(PassiveJoint j, double q, double userSign);
// The generalized force on q [N m] of the formula moment M_j: the moment is
// + along phi_j, and phi_j = formulaSign * userSign * q, so tau_q =
// formulaSign * userSign * M_j (hip: +M_H; knee, userSign -1: -M_K on q_knee;
// ankle: -M_A on q_ankle).
double rienerEdrichGeneralizedForce(PassiveJoint j, double moment, double userSign);

}  // namespace stride
