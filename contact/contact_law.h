// The foot-ground contact law of model.md section 4, per point, without
// Simbody: penetration d = max(0, -y), F_y = A d^n exp(-B ydot),
// F_x = -mu F_y tanh(xdot / gamma). The ground is the plane y = 0.
#pragma once
#include <string>
#include <vector>

#include "common/config.h"

namespace stride {

struct ContactLawParameters {
    double stiffness = 0;           // A [N/m^n]
    double exponent = 3;            // n (>= 1, so the force starts from zero continuously)
    double damping = 0;             // B [s/m]
    double friction = 0;            // mu
    double frictionVelocity = 0.1;  // gamma [m/s]
};

// Numerical guard, not a model parameter: F_y saturates here. The law's
// factors overflow for finite but absurd input (d^n for huge d, exp(-B ydot)
// past ydot = -835 m/s at B = 0.85); an integrator's trial step may ask for such
// a state, and must get a finite force it can reject. 1e9 N is about 1.7e6
// body weights: no physical state of a runner comes near it.
constexpr double kMaxContactForce = 1.0e9;  // [N]

// Kinematics of one contact point in ground [m, m/s].
struct ContactPointKinematics {
    double x = 0, y = 0;
    double xdot = 0, ydot = 0;
};

// Force of the ground on one point [N] and its penetration [m].
struct ContactPointForce {
    double penetration = 0;
    double fx = 0, fy = 0;
};

// The law at one point. Finite for every finite input: F_y is computed as
// exp(min(ln A + n ln d - B ydot, ln kMaxContactForce)), which equals
// A d^n exp(-B ydot) wherever that is below kMaxContactForce.
ContactPointForce contactPointForce(const ContactLawParameters& law,
                                    const ContactPointKinematics& point);

// Partial derivatives of one point's force (fx, fy) with respect to its
// position (x, y) and velocity (xdot, ydot), exact for the law above (zero
// out of contact and where F_y saturates at kMaxContactForce). Row i is
// force component i (x, y), column j the variable j (x, y).
struct ContactPointJacobian {
    double dPosition[2][2] = {{0, 0}, {0, 0}};
    double dVelocity[2][2] = {{0, 0}, {0, 0}};
};
ContactPointJacobian contactPointJacobian(const ContactLawParameters& law,
                                          const ContactPointKinematics& point);

// Forces of all points of one foot, their sum and the centre of pressure.
struct FootContactForces {
    std::vector<ContactPointForce> points;
    double fx = 0, fy = 0;  // sum over the points [N]
    // x of the point on the ground plane y = 0 through which the resultant
    // acts (same moment about z as the point forces); NaN when fy == 0.
    double copX = 0;
};

void computeFootContact(const ContactLawParameters& law,
                        const std::vector<ContactPointKinematics>& points, FootContactForces& out);

// Centre of pressure on y = 0 of point forces (fx_i, fy_i) applied at
// (x_i, y_i): x = sum(x_i fy_i - y_i fx_i) / sum(fy_i); NaN if sum(fy_i) == 0.
double centerOfPressureX(const std::vector<ContactPointKinematics>& points,
                         const std::vector<ContactPointForce>& forces);

// A contact point as the model file names it: its body's base name ("foot";
// the element appends the side) and its station [m] in that body's frame.
struct ContactPointSpec {
    std::string name;
    std::string body;
    double stationX = 0, stationY = 0;
};

// What a FootContact element's YAML node says (keys: type, sides, stiffness,
// exponent, damping, friction, friction_velocity, points: [{name, body,
// station}]). Unknown keys, negative stiffness/damping/friction, gamma <= 0,
// n < 1, non-finite numbers, a station that is not 2 numbers, an empty point
// list or a repeated point name throw InputError. Body names are checked
// against the model by the element's factory.
struct FootContactSpec {
    ContactLawParameters law;
    std::vector<ContactPointSpec> points;
};
FootContactSpec readFootContactSpec(const Config& element);
ContactLawParameters readContactLawParameters(const Config& element);
std::vector<ContactPointSpec> readContactPoints(const Config& points);

}  // namespace stride
