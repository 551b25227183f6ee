// The interfaces through which the simulation, the measures and the
// objectives read the model's muscles and feet, whatever element type
// implements them (model/ does not depend on musclemodel/ or contact/).
#pragma once
#include "model/simbody_build_check.h"
#include <Simbody.h>

#include <string>
#include <vector>

namespace stride {

// Everything the simulation records of a muscle at one sample (SI).
struct MuscleSample {
    double excitation = 0, activation = 0, fiberLength = 0, fiberVelocity = 0, tendonForce = 0,
           tendonStrain = 0, metabolicRate = 0;
};

class Muscle {
public:
    virtual ~Muscle() = default;
    virtual const std::string& name() const = 0;   // e.g. "VAS_r"
    virtual const std::string& group() const = 0;  // e.g. "VAS" (same for both sides)
    virtual const std::string& side() const = 0;   // "r" or "l"
    virtual int channel() const = 0;               // excitation channel of its group
    virtual double phaseShift() const = 0;         // 0 (right) or 0.5 (left), in strides

    // Parameters (SI): PCSA [m^2], Fo [N], Lo [m], Ls [m], muscle mass [kg].
    virtual double pcsa() const = 0;
    virtual double maxIsometricForce() const = 0;
    virtual double optimalFiberLength() const = 0;
    virtual double tendonSlackLength() const = 0;
    virtual double mass() const = 0;

    // Values at a State realized to Stage::Dynamics.
    virtual double excitation(const SimTK::State& s) const = 0;
    virtual double activation(const SimTK::State& s) const = 0;
    virtual double fiberLength(const SimTK::State& s) const = 0;     // L_CE [m]
    virtual double fiberVelocity(const SimTK::State& s) const = 0;   // dL_CE/dt [m/s], + lengthening
    virtual double tendonForce(const SimTK::State& s) const = 0;     // F_SE [N]
    virtual double tendonStrain(const SimTK::State& s) const = 0;    // (L_MT - L_CE - Ls)/Ls
    virtual double metabolicRate(const SimTK::State& s) const = 0;   // [W]
    virtual double mtLength(const SimTK::State& s) const = 0;        // L_MT [m] (Position)
    // All the sampled values at once (an element can read its cache once).
    virtual MuscleSample sample(const SimTK::State& s) const {
        return {excitation(s), activation(s), fiberLength(s), fiberVelocity(s), tendonForce(s),
                tendonStrain(s), metabolicRate(s)};
    }

    // Initial-state helpers.
    // Activation rate da/dt of the activation ODE alone (no State needed).
    virtual double activationRate(double u, double a) const = 0;
    virtual void setActivation(SimTK::State& s, double a) const = 0;
    virtual void setFiberLength(SimTK::State& s, double lce) const = 0;
    // The L_CE at which the CC is isometric (F_SE = a Fo F_iso) at this
    // State's pose (realized to Position). Returns NaN if none exists.
    virtual double isometricFiberLength(const SimTK::State& s, double a) const = 0;

    // Names of this muscle's two states, for states.sto.
    virtual std::string activationStateName() const { return name() + ".activation"; }
    virtual std::string fiberLengthStateName() const { return name() + ".fiber_length"; }
};

// Motion of one contact point in the ground plane [m, m/s].
struct ContactPointMotion {
    SimTK::Vec2 position, velocity;
};

// One foot's contact with the ground.
class FootGroundContact {
public:
    virtual ~FootGroundContact() = default;
    virtual const std::string& side() const = 0;  // "r" or "l"
    virtual int numPoints() const = 0;
    virtual const std::string& pointName(int i) const = 0;   // "heel", "mtp", "toe"
    // Ground reaction force on the foot at a State realized to Stage::Dynamics [N].
    virtual SimTK::Vec2 force(const SimTK::State& s) const = 0;            // (F_x, F_y)
    virtual SimTK::Vec2 pointForce(const SimTK::State& s, int i) const = 0;
    virtual double centerOfPressureX(const SimTK::State& s) const = 0;      // NaN if no load
    // Lowest height of the foot's contact points at a State realized to Position [m].
    virtual double lowestPointHeight(const SimTK::State& s) const = 0;

    // The ground-plane position and velocity of every point at a State
    // realized to Stage::Velocity (numPoints() entries; none from a foot that
    // does not implement it). The ros2 sampler reads them to tell when both
    // feet are clear of the ground (simulation: max_step_flight).
    virtual void pointMotions(const SimTK::State&, std::vector<ContactPointMotion>& out) const { out.clear(); }
};

}  // namespace stride
