#include "passive/passive_elements.h"

#include <set>

#include "model/runner_model.h"
#include "model/state_values.h"

namespace stride {

namespace {
const std::array<PassiveJoint, kPassiveJointCount> kJoints = {PassiveJoint::Hip, PassiveJoint::Knee,
                                                              PassiveJoint::Ankle};

double coordinateValue(const SimTK::State& s, const Coordinate& c) { return s.getQ()[c.q]; }
double coordinateSpeed(const SimTK::State& s, const Coordinate& c) { return s.getU()[c.u]; }
}  // namespace

// --- RienerEdrichElement ---

RienerEdrichElement::RienerEdrichElement(SimTK::SubsystemIndex forceSubsystem,
                                         const std::string& side, RienerEdrichParameters parameters,
                                         std::array<Coordinate, kPassiveJointCount> joints)
    : forceSubsystem_(forceSubsystem),
      name_("passive_" + side),
      parameters_(std::move(parameters)),
      joints_(std::move(joints)) {}

void RienerEdrichElement::realizeTopology(SimTK::State& s) const {
    cacheIndex_ = s.allocateLazyCacheEntry(
        forceSubsystem_, SimTK::Stage::Position,
        new SimTK::Value<std::array<double, kPassiveJointCount>>(std::array<double, 3>{}));
}

RienerEdrichAngles RienerEdrichElement::angles(const SimTK::State& s) const {
    RienerEdrichAngles phi;
    for (PassiveJoint j : kJoints) {
        const Coordinate& c = joints_[static_cast<int>(j)];
        phi[static_cast<int>(j)] = rienerEdrichAngleDeg(j, coordinateValue(s, c), c.userSign);
    }
    return phi;
}

const std::array<double, kPassiveJointCount>& RienerEdrichElement::moments(
    const SimTK::State& s) const {
    using Moments = std::array<double, kPassiveJointCount>;
    if (!s.isCacheValueRealized(forceSubsystem_, cacheIndex_)) {
        Moments& m =
            updStateValue<Moments>(s.updCacheEntry(forceSubsystem_, cacheIndex_));
        const RienerEdrichAngles phi = angles(s);
        for (PassiveJoint j : kJoints) {
            const int i = static_cast<int>(j);
            m[i] = parameters_.hasMoment[i] ? parameters_.value(j, phi) : 0.0;
        }
        s.markCacheValueRealized(forceSubsystem_, cacheIndex_);
    }
    return stateValue<Moments>(s.getCacheEntry(forceSubsystem_, cacheIndex_));
}

void RienerEdrichElement::passiveMomentNames(std::vector<std::string>& names) const {
    for (PassiveJoint j : kJoints)
        if (parameters_.hasMoment[static_cast<int>(j)])
            names.push_back(name_ + "." + passiveJointName(j) + "_moment");
}

void RienerEdrichElement::passiveMoments(const SimTK::State& s, std::vector<double>& out) const {
    const auto& m = moments(s);
    for (PassiveJoint j : kJoints)
        if (parameters_.hasMoment[static_cast<int>(j)]) out.push_back(m[static_cast<int>(j)]);
}

void RienerEdrichElement::outputValues(const SimTK::State& s, std::vector<double>& out) const {
    const auto& m = moments(s);
    for (PassiveJoint j : kJoints) {
        const int i = static_cast<int>(j);
        if (parameters_.hasMoment[i]) out.push_back(rienerEdrichGeneralizedForce(j, m[i], joints_[i].userSign));
    }
}

void RienerEdrichElement::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                    SimTK::Vector_<SimTK::Vec3>&,
                                    SimTK::Vector& mobilityForces) const {
    const auto& m = moments(s);
    for (PassiveJoint j : kJoints) {
        const int i = static_cast<int>(j);
        if (!parameters_.hasMoment[i]) continue;
        const Coordinate& c = joints_[i];
        mobilityForces[c.u] += rienerEdrichGeneralizedForce(j, m[i], c.userSign);
    }
}

// --- JointDampingElement ---

JointDampingElement::JointDampingElement(const std::string& side, std::vector<DampedJoint> joints)
    : name_("damping_" + side), joints_(std::move(joints)) {}

double JointDampingElement::generalizedForce(const SimTK::State& s, std::size_t joint) const {
    const DampedJoint& j = joints_.at(joint);
    return springDamperMoment(0.0, j.damping, 0.0, coordinateSpeed(s, j.coordinate));
}

void JointDampingElement::outputNames(std::vector<std::string>& names) const {
    for (const DampedJoint& j : joints_) names.push_back(name_ + "." + j.name + "_moment");
}

void JointDampingElement::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    // The generalized force along the coordinate (outputs.sto's one sign).
    for (std::size_t i = 0; i < joints_.size(); ++i) values.push_back(generalizedForce(s, i));
}

void JointDampingElement::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                    SimTK::Vector_<SimTK::Vec3>&,
                                    SimTK::Vector& mobilityForces) const {
    for (std::size_t i = 0; i < joints_.size(); ++i)
        mobilityForces[joints_[i].coordinate.u] += generalizedForce(s, i);
}

void JointDampingElement::addImplicitJacobians(const SimTK::State&,
                                               const SimTK::SimbodyMatterSubsystem&,
                                               ImplicitJacobians& jac) const {
    for (const DampedJoint& j : joints_) jac.dQdu(j.coordinate.u, j.coordinate.u) -= j.damping;
}

// --- MtpSpringElement ---

MtpSpringElement::MtpSpringElement(const std::string& side, Coordinate mtp,
                                   const ControlsElement& controls)
    : name_("mtp_spring_" + side), mtp_(std::move(mtp)), controls_(controls) {}

double MtpSpringElement::moment(const SimTK::State& s) const {
    const double angle = mtp_.userSign * coordinateValue(s, mtp_);
    return springDamperMoment(controls_.get(s).mtpStiffness, 0.0, angle, 0.0);
}

void MtpSpringElement::outputNames(std::vector<std::string>& names) const {
    names.push_back(name_ + ".moment");
}

void MtpSpringElement::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    values.push_back(mtp_.userSign * moment(s));  // along the coordinate, as calcForce applies it
}

void MtpSpringElement::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                 SimTK::Vector_<SimTK::Vec3>&,
                                 SimTK::Vector& mobilityForces) const {
    mobilityForces[mtp_.u] += mtp_.userSign * moment(s);
}

SimTK::Real MtpSpringElement::calcPotentialEnergy(const SimTK::State& s) const {
    const double q = coordinateValue(s, mtp_);
    return 0.5 * controls_.get(s).mtpStiffness * q * q;
}

void MtpSpringElement::addImplicitJacobians(const SimTK::State& s,
                                            const SimTK::SimbodyMatterSubsystem&,
                                            ImplicitJacobians& jac) const {
    // Q = userSign * (-k * userSign * q) = -k q.
    jac.dQdq(mtp_.u, mtp_.q) -= controls_.get(s).mtpStiffness;
}

// --- ArmSwingElement ---

ArmSwingElement::ArmSwingElement(SimTK::MobilizedBody body, SimTK::Vec3 station,
                                 const ControlsElement& controls)
    : body_(std::move(body)), station_(station), controls_(controls) {}

double ArmSwingElement::force(const SimTK::State& s) const {
    const ControlValues& c = controls_.get(s);
    return armSwingForce(c.armAmplitude, c.armPhase, c.strideDuration, s.getTime());
}

void ArmSwingElement::outputNames(std::vector<std::string>& names) const {
    names.push_back("arm_swing.force");
}

void ArmSwingElement::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    values.push_back(force(s));
}

void ArmSwingElement::calcForce(const SimTK::State& s,
                                SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    body_.applyForceToBodyPoint(s, station_, SimTK::Vec3(0, force(s), 0), bodyForces);
}

// --- factories ---

namespace {

// Adds `impl` to the force subsystem, which then owns it.
template <class Element>
Element* addForce(BuildContext& ctx, Element* impl) {
    SimTK::Force::Custom handle(ctx.forces, impl);
    (void)handle;
    return impl;
}

// A side's coordinate "<base>_<side>"; an unknown one is an InputError at
// `where` (the key that asked for it).
const Coordinate& sideCoordinate(const BuildContext& ctx, const Config& where,
                                 const std::string& base, const std::string& side) {
    return ctx.coordinate(where, base + "_" + side);
}

void buildRienerEdrich(const Config& element, BuildContext& ctx) {
    const RienerEdrichParameters parameters = readRienerEdrichParameters(element);
    for (const std::string& side : ctx.sides(element)) {
        std::array<Coordinate, kPassiveJointCount> joints;
        for (PassiveJoint j : kJoints) {
            const std::string& base = passiveJointName(j);
            const Config where = element.has(base) ? element[base] : element;
            joints[static_cast<int>(j)] = sideCoordinate(ctx, where, base, side);
        }
        auto* e = addForce(ctx, new RienerEdrichElement(ctx.forces.getMySubsystemIndex(), side,
                                                        parameters, joints));
        ctx.model.addPassive(e);
        ctx.model.addOutput(e);
    }
}

void buildJointDamping(const Config& element, BuildContext& ctx) {
    // The joints one may name: base names of the model's sided coordinates.
    std::set<std::string> bases;
    for (const auto& kv : ctx.coordinates) {
        const std::string& n = kv.first;
        if (n.size() > 2 &&
            (n.compare(n.size() - 2, 2, "_r") == 0 || n.compare(n.size() - 2, 2, "_l") == 0))
            bases.insert(n.substr(0, n.size() - 2));
    }
    const auto coefficients =
        readJointDampingCoefficients(element, std::vector<std::string>(bases.begin(), bases.end()));
    for (const std::string& side : ctx.sides(element)) {
        std::vector<JointDampingElement::DampedJoint> joints;
        // In file order, so the outputs follow the file.
        for (const std::string& key : element.keys()) {
            auto it = coefficients.find(key);
            if (it == coefficients.end()) continue;
            joints.push_back({key, sideCoordinate(ctx, element[key], key, side), it->second});
        }
        auto* damping = addForce(ctx, new JointDampingElement(side, std::move(joints)));
        ctx.model.addOutput(damping);
        ctx.model.addImplicitTerms(damping);
    }
}

void buildMtpSpring(const Config& element, BuildContext& ctx) {
    checkMtpSpringKeys(element);
    for (const std::string& side : ctx.sides(element)) {
        const Coordinate& mtp = sideCoordinate(ctx, element, "mtp", side);
        auto* spring = addForce(ctx, new MtpSpringElement(side, mtp, ctx.controls));
        ctx.model.addOutput(spring);
        ctx.model.addImplicitTerms(spring);
    }
}

void buildArmSwing(const Config& element, BuildContext& ctx) {
    const ArmSwingSpec spec = readArmSwingSpec(element);
    const SimTK::MobilizedBody& body = ctx.body(element["body"], spec.body);
    ctx.model.addOutput(addForce(
        ctx,
        new ArmSwingElement(body, SimTK::Vec3(spec.stationX, spec.stationY, 0), ctx.controls)));
}

}  // namespace

namespace {
// This module's element types, registered when the library that holds it is
// loaded (before main, or when a plugin is opened), as a plugin registers its
// own: the model builder finds them by type name and calls no module.
const bool kRegistered = [] {
    registerForceElement("RienerEdrichPassive", buildRienerEdrich);
    registerForceElement("JointDamping", buildJointDamping);
    registerForceElement("MtpSpring", buildMtpSpring);
    registerForceElement("ArmSwing", buildArmSwing);
    return true;
}();
}  // namespace

}  // namespace stride
