#include "contact/contact_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace stride {

ContactPointForce contactPointForce(const ContactLawParameters& law,
                                    const ContactPointKinematics& point) {
    ContactPointForce f;
    f.penetration = point.y < 0 ? -point.y : 0.0;
    if (f.penetration <= 0 || law.stiffness <= 0) return f;
    // In logarithms so that neither d^n nor exp(-B ydot) can overflow on its own.
    static const double logMax = std::log(kMaxContactForce);
    const double logForce =
        std::log(law.stiffness) + law.exponent * std::log(f.penetration) - law.damping * point.ydot;
    f.fy = std::exp(std::min(logForce, logMax));
    f.fx = -law.friction * f.fy * std::tanh(point.xdot / law.frictionVelocity);
    return f;
}

ContactPointJacobian contactPointJacobian(const ContactLawParameters& law,
                                          const ContactPointKinematics& point) {
    ContactPointJacobian j;
    const ContactPointForce f = contactPointForce(law, point);
    if (f.fy <= 0 || f.fy >= kMaxContactForce) return j;
    // F_y = A d^n exp(-B ydot), d = -y: dF_y/dy = -n F_y / d, dF_y/dydot = -B F_y.
    const double dFyDy = -law.exponent * f.fy / f.penetration;
    const double dFyDydot = -law.damping * f.fy;
    // F_x = -mu F_y tanh(xdot / gamma).
    const double th = std::tanh(point.xdot / law.frictionVelocity);
    j.dPosition[1][1] = dFyDy;
    j.dVelocity[1][1] = dFyDydot;
    j.dPosition[0][1] = -law.friction * th * dFyDy;
    j.dVelocity[0][1] = -law.friction * th * dFyDydot;
    j.dVelocity[0][0] = -law.friction * f.fy * (1 - th * th) / law.frictionVelocity;
    return j;
}

double centerOfPressureX(const std::vector<ContactPointKinematics>& points,
                         const std::vector<ContactPointForce>& forces) {
    double moment = 0, fy = 0;
    for (std::size_t i = 0; i < points.size() && i < forces.size(); ++i) {
        moment += points[i].x * forces[i].fy - points[i].y * forces[i].fx;
        fy += forces[i].fy;
    }
    return fy > 0 ? moment / fy : std::numeric_limits<double>::quiet_NaN();
}

void computeFootContact(const ContactLawParameters& law,
                        const std::vector<ContactPointKinematics>& points, FootContactForces& out) {
    out.points.resize(points.size());
    out.fx = out.fy = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        out.points[i] = contactPointForce(law, points[i]);
        out.fx += out.points[i].fx;
        out.fy += out.points[i].fy;
    }
    out.copX = centerOfPressureX(points, out.points);
}

FootContactSpec readFootContactSpec(const Config& element) {
    element.allowOnly({"type", "sides", "stiffness", "exponent", "damping", "friction",
                       "friction_velocity", "points"});
    FootContactSpec spec;
    spec.law = readContactLawParameters(element);
    spec.points = readContactPoints(element["points"]);
    return spec;
}

ContactLawParameters readContactLawParameters(const Config& element) {
    ContactLawParameters law;
    law.stiffness = element.nonNegative("stiffness");
    law.exponent = element.number("exponent");
    if (law.exponent < 1)
        element["exponent"].fail(
            "must be at least 1 (the force must start from zero at touch-down)");
    law.damping = element.nonNegative("damping");
    law.friction = element.nonNegative("friction");
    law.frictionVelocity = element.positive("friction_velocity");
    return law;
}

std::vector<ContactPointSpec> readContactPoints(const Config& points) {
    if (!points.isSequence() || points.size() == 0)
        points.fail("expected a list of contact points {name, body, station}");
    std::vector<ContactPointSpec> out;
    std::set<std::string> names;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Config p = points.at(i);
        if (!p.isMap()) p.fail("expected a contact point {name, body, station}");
        p.allowOnly({"name", "body", "station"});
        ContactPointSpec spec;
        spec.name = p.string("name");
        if (spec.name.empty()) p.failAt("name", "must not be empty");
        if (!names.insert(spec.name).second)
            p.failAt("name", "contact point '" + spec.name + "' appears twice");
        spec.body = p.string("body");
        const std::vector<double> station = p.numbers("station", 2);
        spec.stationX = station[0];
        spec.stationY = station[1];
        out.push_back(spec);
    }
    return out;
}

}  // namespace stride
