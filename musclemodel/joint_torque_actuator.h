// Ideal joint torque actuators, the torque-driven model of the removal study
// (study 2): each actuator applies M = direction * u * max_torque about one
// joint, in the user convention (hip/knee flexion +, ankle dorsiflexion +), u
// its excitation in [0, 1] with no dynamics. Each actuator name is an
// excitation channel, as a muscle group is, so the same decision variables
// and optimizers drive it; the left side runs the pattern half a stride later.
//
//   - type: JointTorqueActuators
//     sides: [r, l]
//     actuators:
//       - {name: HIP_FLEX, joint: hip, direction: 1, max_torque: 120}    # [N m]
//       - {name: HIP_EXT,  joint: hip, direction: -1, max_torque: 220}
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "model/outputs.h"

namespace stride {

class ControlsElement;

struct JointTorqueActuator {
    std::string name;  // e.g. "HIP_FLEX_r"
    int channel = 0;
    double phaseShift = 0;  // 0 (right) or 0.5 (left), in strides
    double direction = 1;   // +1: torque in the user's + direction of the joint
    double maxTorque = 0;   // [N m]
    double userSign = 1;    // user angle = userSign * q
    SimTK::UIndex u;
};

class JointTorqueActuators : public SimTK::Force::Custom::Implementation, public OutputSource {
public:
    JointTorqueActuators(std::vector<JointTorqueActuator> actuators, const ControlsElement& controls)
        : actuators_(std::move(actuators)), controls_(controls) {}

    // u in [0, 1] (clamped) of actuator i at State s (time and controls).
    double excitation(const SimTK::State& s, std::size_t i) const;
    // Torque of actuator i in the user convention [N m]: direction u max_torque.
    double torque(const SimTK::State& s, std::size_t i) const;
    const std::vector<JointTorqueActuator>& actuators() const { return actuators_; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    // <name>.excitation and <name>.torque [N m, user convention] per actuator.
    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

private:
    std::vector<JointTorqueActuator> actuators_;
    const ControlsElement& controls_;
};

void registerJointTorqueActuators();

}  // namespace stride
