#include "musclemodel/joint_torque_actuator.h"

#include <algorithm>

#include "model/build_context.h"
#include "model/controls.h"
#include "model/runner_model.h"

namespace stride {

double JointTorqueActuators::excitation(const SimTK::State& s, std::size_t i) const {
    const JointTorqueActuator& a = actuators_[i];
    return std::min(1.0, std::max(0.0, controls_.excitation(s, a.channel, a.phaseShift)));
}

double JointTorqueActuators::torque(const SimTK::State& s, std::size_t i) const {
    const JointTorqueActuator& a = actuators_[i];
    return a.direction * excitation(s, i) * a.maxTorque;
}

void JointTorqueActuators::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                     SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    // A user-convention moment M acts on q = user angle / userSign as userSign M.
    for (std::size_t i = 0; i < actuators_.size(); ++i)
        mobilityForces[actuators_[i].u] += actuators_[i].userSign * torque(s, i);
}

void JointTorqueActuators::outputNames(std::vector<std::string>& names) const {
    for (const auto& a : actuators_) {
        names.push_back(a.name + ".excitation");
        names.push_back(a.name + ".torque");
    }
}

void JointTorqueActuators::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
        values.push_back(excitation(s, i));
        values.push_back(torque(s, i));
    }
}

namespace {

void buildJointTorqueActuators(const Config& element, BuildContext& ctx) {
    element.allowOnly({"type", "sides", "actuators"});
    const Config list = element["actuators"];
    if (!list.isSequence() || list.size() == 0) list.fail("expected a list of actuators");
    std::vector<JointTorqueActuator> actuators;
    for (const std::string& side : ctx.sides(element)) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            const Config a = list.at(i);
            a.allowOnly({"name", "joint", "direction", "max_torque"});
            JointTorqueActuator act;
            const std::string group = a.string("name");
            act.name = group + "_" + side;
            const double direction = a.number("direction");
            if (direction != 1.0 && direction != -1.0) a["direction"].fail("must be 1 or -1");
            act.direction = direction;
            act.maxTorque = a.positive("max_torque");
            const Coordinate& c = ctx.coordinate(a["joint"], a.string("joint") + "_" + side);
            if (!c.isAngle) a["joint"].fail("an actuator acts on a joint angle; '" + c.name + "' is not one");
            act.userSign = c.userSign;
            act.u = c.u;
            act.channel = ctx.model.channelFor(group);
            act.phaseShift = side == "l" ? 0.5 : 0.0;  // as the muscles (docs/simulation.md 1)
            actuators.push_back(act);
        }
    }
    auto* element_ = new JointTorqueActuators(std::move(actuators), ctx.controls);
    SimTK::Force::Custom(ctx.forces, element_);  // the subsystem owns it now
    ctx.model.addOutput(element_);
}

}  // namespace

void registerJointTorqueActuators() { registerForceElement("JointTorqueActuators", &buildJointTorqueActuators); }

}  // namespace stride
