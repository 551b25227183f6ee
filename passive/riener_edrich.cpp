#include "passive/riener_edrich.h"

#include <algorithm>
#include <cmath>

namespace stride {

namespace {
constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

const std::array<PassiveJoint, kPassiveJointCount> kJoints = {PassiveJoint::Hip, PassiveJoint::Knee,
                                                              PassiveJoint::Ankle};

int index(PassiveJoint j) { return static_cast<int>(j); }

ExponentialTerm readTerm(const Config& t) {
    if (!t.isMap()) t.fail("expected a term {sign, c0, hip, knee, ankle, shift}");
    t.allowOnly({"sign", "c0", "hip", "knee", "ankle", "shift"});
    ExponentialTerm term;
    term.sign = t.number("sign");
    if (term.sign != 1 && term.sign != -1) t.failAt("sign", "must be 1 or -1");
    term.c0 = t.number("c0");
    for (PassiveJoint j : kJoints) term.coefficient[index(j)] = t.number(passiveJointName(j), 0.0);
    if (t.has("shift")) {
        const Config shift = t["shift"];
        if (!shift.isMap()) shift.fail("expected angle shifts in degrees, e.g. {hip: -8}");
        shift.allowOnly({"hip", "knee", "ankle"});
        for (PassiveJoint j : kJoints)
            term.shift[index(j)] = shift.number(passiveJointName(j), 0.0);
    }
    return term;
}
}  // namespace

const std::string& passiveJointName(PassiveJoint j) {
    static const std::array<std::string, kPassiveJointCount> names = {"hip", "knee", "ankle"};
    return names[index(j)];
}

double ExponentialTerm::value(const RienerEdrichAngles& phi) const {
    double exponent = c0;
    for (int j = 0; j < kPassiveJointCount; ++j) exponent += coefficient[j] * (phi[j] - shift[j]);
    return sign * std::exp(std::min(exponent, kMaxTermExponent));
}

RangeLimit rangeLimitOf(const ExponentialTerm& t, PassiveJoint j) {
    const double c = t.coefficient[index(j)];
    if (c == 0) return RangeLimit::None;
    if (t.sign < 0 && c > 0) return RangeLimit::Positive;
    if (t.sign > 0 && c < 0) return RangeLimit::Negative;
    return RangeLimit::NotALimit;
}

double ExponentialMoment::value(const RienerEdrichAngles& phi) const {
    double m = constant;
    for (const ExponentialTerm& t : terms) m += t.value(phi);
    return m;
}

ExponentialMoment readExponentialMoment(const Config& node) {
    if (!node.isMap()) node.fail("expected {constant, terms}");
    node.allowOnly({"constant", "terms"});
    ExponentialMoment m;
    m.constant = node.number("constant", 0.0);
    const Config terms = node["terms"];
    if (!terms.isSequence()) terms.fail("expected a list of terms");
    for (std::size_t i = 0; i < terms.size(); ++i) m.terms.push_back(readTerm(terms.at(i)));
    return m;
}

RienerEdrichParameters readRienerEdrichParameters(const Config& element) {
    element.allowOnly({"type", "sides", "hip", "knee", "ankle"});
    RienerEdrichParameters p;
    bool any = false;
    for (PassiveJoint j : kJoints) {
        const std::string& key = passiveJointName(j);
        if (!element.has(key)) continue;
        p.hasMoment[index(j)] = true;
        p.moment[index(j)] = readExponentialMoment(element[key]);
        any = true;
    }
    if (!any) element.fail("a RienerEdrichPassive element needs at least one of hip, knee, ankle");
    return p;
}

double formulaSignOfUserAngle(PassiveJoint j) { return j == PassiveJoint::Ankle ? -1.0 : 1.0; }

double rienerEdrichAngleDeg(PassiveJoint j, double q, double userSign) {
    return formulaSignOfUserAngle(j) * userSign * q * kDegreesPerRadian;
}

double rienerEdrichGeneralizedForce(PassiveJoint j, double moment, double userSign) {
    return formulaSignOfUserAngle(j) * userSign * moment;
}

}  // namespace stride
