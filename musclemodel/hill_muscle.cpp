#include "musclemodel/hill_muscle.h"

#include <algorithm>
#include <cmath>

#include "model/build_context.h"
#include "model/controls.h"
#include "model/runner_model.h"
#include "model/state_values.h"
#include "musclemodel/hill_config.h"
#include "musclemodel/joint_torque_actuator.h"

namespace stride {

using SimTK::Stage;
using SimTK::Value;

HillMuscle::HillMuscle(std::string group, std::string side, double pcsa,
                       hill::HillParameters parameters, hill::MusclePathPolynomial path,
                       std::vector<HillPathCoordinate> coordinates,
                       const SimTK::SimbodyMatterSubsystem& matter, SimTK::SubsystemIndex forces,
                       const ControlsElement& controls, int channel, double phaseShift)
    : group_(std::move(group)),
      side_(std::move(side)),
      name_(group_ + "_" + side_),
      pcsa_(pcsa),
      p_(parameters),
      path_(path),
      coordinates_(std::move(coordinates)),
      matter_(matter),
      forces_(forces),
      controls_(controls),
      channel_(channel),
      phaseShift_(phaseShift) {}

void HillMuscle::realizeTopology(SimTK::State& s) const {
    // Placeholder initial values; the simulation sets the real ones
    // (periodic activation, isometric L_CE) before it integrates.
    SimTK::Vector z0(2);
    z0[0] = p_.activationMin;
    z0[1] = p_.optimalFiberLength;
    zStart_ = s.allocateZ(forces_, z0);
    positionCache_ = s.allocateCacheEntry(forces_, Stage::Position, new Value<PositionValues>());
    dynamicsCache_ = s.allocateCacheEntry(forces_, Stage::Dynamics, new Value<DynamicsValues>());
}

void HillMuscle::realizePosition(const SimTK::State& s) const {
    PositionValues& pos = updStateValue<PositionValues>(s.updCacheEntry(forces_, positionCache_));
    double t[hill::MusclePathPolynomial::kMaxCoordinates] = {0, 0};
    for (std::size_t j = 0; j < coordinates_.size(); ++j) {
        const HillPathCoordinate& c = coordinates_[j];
        t[j] = c.userSign * s.getQ()[c.q];
    }
    double dLdt[hill::MusclePathPolynomial::kMaxCoordinates] = {0, 0};
    pos.mtLength = path_.lengthAndGradient(t, dLdt);
    // Chain rule through t_j = userSign_j q_j.
    for (std::size_t j = 0; j < coordinates_.size(); ++j)
        pos.lengthGradient[j] = dLdt[j] * coordinates_[j].userSign;
}

double HillMuscle::pathVelocity(const SimTK::State& s) const {
    const PositionValues& pos = position(s);
    double v = 0;
    for (std::size_t j = 0; j < coordinates_.size(); ++j) v += pos.lengthGradient[j] * s.getU()[coordinates_[j].u];
    return v;
}

void HillMuscle::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                           SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    const PositionValues& pos = position(s);
    const SimTK::Vector& z = s.getZ(forces_);
    const double aState = z[zStart_];
    // The controls keep u in [0, 1]; the clamp guards the activation ODE and
    // the energetics against an out-of-range node value.
    const double u = std::min(1.0, std::max(0.0, controls_.excitation(s, channel_, phaseShift_)));
    // Without activation dynamics a = u, and the activation state is unused.
    const double a = p_.activationDynamics ? aState : u;

    DynamicsValues& d = updStateValue<DynamicsValues>(s.updCacheEntry(forces_, dynamicsCache_));
    d.excitation = u;
    d.activation = a;
    d.activationRate = hill::activationRate(p_, u, aState);
    if (!p_.elasticTendon) {
        // Rigid SEC: L_CE follows the path, the force follows from the CC's
        // length and velocity. The L_CE state tracks the path (its rate is the
        // path velocity) but the force never reads it, so it cannot drift.
        d.fiberLength = pos.mtLength - p_.tendonSlackLength;
        d.fiberVelocity = pathVelocity(s);
        d.tendonForce = hill::fiberForce(p_, d.fiberVelocity, a, d.fiberLength);
        d.tendonStrain = 0;
    } else if (!p_.forceVelocity) {
        // No force-velocity: the CC carries a Fo F_iso whatever its velocity,
        // so L_CE is the isometric root at every instant; the state tracks it.
        const hill::IsometricFiberMotion iso =
            hill::isometricFiberMotion(p_, pos.mtLength, pathVelocity(s), a, d.activationRate);
        d.fiberLength = iso.fiberLength;
        d.fiberVelocity = iso.fiberVelocity;
        d.tendonForce = iso.force;
        d.tendonStrain = hill::tendonStrain(p_, pos.mtLength, iso.fiberLength);
    } else {
        const double L = z[zStart_ + 1];
        d.fiberLength = L;
        d.tendonForce = hill::tendonForce(p_, pos.mtLength, L);
        d.tendonStrain = hill::tendonStrain(p_, pos.mtLength, L);
        d.fiberVelocity = hill::fiberVelocity(p_, d.tendonForce, a, L);
    }
    d.forceLength = hill::forceLength(p_, d.fiberLength / p_.optimalFiberLength);

    SimTK::Vector& zdot = s.updZDot(forces_);
    zdot[zStart_] = d.activationRate;
    zdot[zStart_ + 1] = d.fiberVelocity;

    // Virtual work: the tendon pulls to shorten the path, tau_q = -F_SE dL/dq.
    for (std::size_t j = 0; j < coordinates_.size(); ++j)
        mobilityForces[coordinates_[j].u] -= d.tendonForce * pos.lengthGradient[j];
}

hill::MetabolicRates HillMuscle::metabolic(const SimTK::State& s) const {
    const DynamicsValues& d = dynamics(s);
    return hill::metabolicRates(p_, d.excitation, d.activation, d.fiberLength, d.fiberVelocity,
                                d.tendonForce);
}

MuscleSample HillMuscle::sample(const SimTK::State& s) const {
    const DynamicsValues& d = dynamics(s);
    MuscleSample m;
    m.excitation = d.excitation;
    m.activation = d.activation;
    m.fiberLength = d.fiberLength;
    m.fiberVelocity = d.fiberVelocity;
    m.tendonForce = d.tendonForce;
    m.tendonStrain = d.tendonStrain;
    m.metabolicRate = hill::metabolicRates(p_, d.excitation, d.activation, d.fiberLength,
                                           d.fiberVelocity, d.tendonForce)
                          .total;
    return m;
}

void HillMuscle::addImplicitJacobians(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem&,
                                      ImplicitJacobians& jac) const {
    const DynamicsValues& d = dynamics(s);
    const PositionValues& pos = position(s);
    const int za = s.getZStart(forces_) + zStart_;
    const int zl = za + 1;
    jac.dzdotDz[za] += hill::activationRateSlope(p_, d.excitation);
    double hessian[hill::MusclePathPolynomial::kMaxCoordinates][hill::MusclePathPolynomial::kMaxCoordinates];
    path_.hessian(hessian);
    const std::size_t n = coordinates_.size();
    auto curvature = [&](std::size_t j, std::size_t k) {
        return hessian[j][k] * coordinates_[j].userSign * coordinates_[k].userSign;
    };
    // d(dL_MT/dt)/dq_k = sum_i d2L/dq_i dq_k u_i.
    double pathVelocityDq[hill::MusclePathPolynomial::kMaxCoordinates] = {0, 0};
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i = 0; i < n; ++i) pathVelocityDq[k] += curvature(i, k) * s.getU()[coordinates_[i].u];

    if (!p_.elasticTendon || !p_.forceVelocity) {
        // The force is a function of (L_MT, dL_MT/dt, a); the L_CE state only
        // tracks the CC length (its rate does not depend on it).
        double dFdL = 0, dFdv = 0, dFda = 0, dvdL = 0, dvdv = 0;
        if (!p_.elasticTendon) {
            const hill::FiberForcePartials f =
                hill::fiberForcePartials(p_, d.fiberVelocity, d.activation, d.fiberLength);
            dFdL = f.dFiberLength;  // dL_CE/dL_MT = 1
            dFdv = f.dVelocity;
            if (p_.activationDynamics) {
                const double h = 1e-7;
                dFda = (hill::fiberForce(p_, d.fiberVelocity, d.activation + h, d.fiberLength) -
                        hill::fiberForce(p_, d.fiberVelocity, d.activation - h, d.fiberLength)) / (2 * h);
            }
            dvdv = 1;  // v_CE = dL_MT/dt
        } else {
            const hill::IsometricFiberMotion iso =
                hill::isometricFiberMotion(p_, pos.mtLength, pathVelocity(s), d.activation, d.activationRate);
            dFdL = iso.dForceDmtLength;
            dFda = p_.activationDynamics ? iso.dForceDactivation : 0.0;
            dvdL = iso.dVelocityDmtLength;
            dvdv = iso.dVelocityDmtVelocity;
        }
        for (std::size_t j = 0; j < n; ++j) {
            const HillPathCoordinate& cj = coordinates_[j];
            const double Gj = pos.lengthGradient[j];
            jac.dQdz(cj.u, za) -= Gj * dFda;
            jac.dzdotDq(zl, cj.q) += dvdL * Gj + dvdv * pathVelocityDq[j];
            for (std::size_t k = 0; k < n; ++k) {
                const HillPathCoordinate& ck = coordinates_[k];
                const double Gk = pos.lengthGradient[k];
                jac.dQdu(cj.u, ck.u) -= Gj * dFdv * Gk;
                jac.dQdq(cj.u, ck.q) -= Gj * (dFdL * Gk + dFdv * pathVelocityDq[k]) + d.tendonForce * curvature(j, k);
            }
        }
        return;
    }

    jac.dzdotDz[zl] += hill::fiberVelocityLengthJacobianAcrossKink(p_, pos.mtLength, d.activation, d.fiberLength,
                                                                   jac.kinkHalfWidth);
    // F_SE(L_MT - L_CE): dF/dL_MT = -dF/dL_CE = kT.
    const double kT = -hill::tendonForceFiberSlope(p_, pos.mtLength, d.fiberLength);
    const hill::FiberVelocityPartials v =
        hill::fiberVelocityPartialsAcrossKink(p_, d.tendonForce, d.activation, d.fiberLength, jac.kinkHalfWidth);
    for (std::size_t j = 0; j < n; ++j) {
        const HillPathCoordinate& cj = coordinates_[j];
        // Q_j = -F_SE G_j, G_j = dL_MT/dq_j.
        jac.dQdz(cj.u, zl) += kT * pos.lengthGradient[j];
        jac.dzdotDq(zl, cj.q) += v.dForce * kT * pos.lengthGradient[j];
        for (std::size_t k = 0; k < n; ++k) {
            const HillPathCoordinate& ck = coordinates_[k];
            jac.dQdq(cj.u, ck.q) -= kT * pos.lengthGradient[j] * pos.lengthGradient[k] +
                                    d.tendonForce * curvature(j, k);
        }
    }
}

SimTK::Real HillMuscle::calcPotentialEnergy(const SimTK::State& s) const {
    if (!p_.elasticTendon) return 0.0;  // a rigid SEC stores nothing
    const double stretch =
        position(s).mtLength - fiberLength(s) - p_.tendonSlackLength;
    return stretch > 0 ? p_.tendonStiffness * stretch * stretch * stretch / 3.0 : 0.0;
}

double HillMuscle::activation(const SimTK::State& s) const {
    if (!p_.activationDynamics)
        return std::min(1.0, std::max(0.0, controls_.excitation(s, channel_, phaseShift_)));
    return s.getZ(forces_)[zStart_];
}

double HillMuscle::fiberLength(const SimTK::State& s) const {
    // Where L_CE is algebraic the state only tracks it; the value is the algebraic one.
    if (!p_.elasticTendon) return position(s).mtLength - p_.tendonSlackLength;
    if (!p_.forceVelocity) return hill::isometricFiberLength(p_, position(s).mtLength, activation(s)).fiberLength;
    return s.getZ(forces_)[zStart_ + 1];
}

void HillMuscle::setActivation(SimTK::State& s, double a) const { s.updZ(forces_)[zStart_] = a; }

void HillMuscle::setFiberLength(SimTK::State& s, double lce) const {
    s.updZ(forces_)[zStart_ + 1] = lce;
}

double HillMuscle::isometricFiberLength(const SimTK::State& s, double a) const {
    if (!p_.elasticTendon) return position(s).mtLength - p_.tendonSlackLength;
    return hill::isometricFiberLength(p_, position(s).mtLength, a).fiberLength;
}

const HillMuscle::DynamicsValues& HillMuscle::dynamics(const SimTK::State& s) const {
    return stateValue<DynamicsValues>(s.getCacheEntry(forces_, dynamicsCache_));
}

const HillMuscle::PositionValues& HillMuscle::position(const SimTK::State& s) const {
    return stateValue<PositionValues>(s.getCacheEntry(forces_, positionCache_));
}

void HillMuscle::outputNames(std::vector<std::string>& names) const {
    for (const char* q : {"excitation", "activation", "fiber_length", "fiber_velocity",
                          "tendon_force", "tendon_strain", "metabolic_rate"})
        names.push_back(name_ + "." + q);
}

void HillMuscle::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    const DynamicsValues& d = dynamics(s);
    values.push_back(d.excitation);
    values.push_back(d.activation);
    values.push_back(d.fiberLength);
    values.push_back(d.fiberVelocity);
    values.push_back(d.tendonForce);
    values.push_back(d.tendonStrain);
    values.push_back(metabolic(s).total);
}

namespace {

// `element` is the muscle's entry merged with muscle_defaults. One element per side.
void buildHillMuscles(const Config& element, BuildContext& ctx) {
    const hill::HillMuscleDefinition def = hill::readHillMuscle(element);
    const Config coordinateNames = element["path"]["coordinates"];
    const std::vector<std::string> sides = ctx.sides(element);
    const int channel = ctx.model.channelFor(def.name);
    const SimTK::SubsystemIndex forces = ctx.forces.getMySubsystemIndex();

    for (const std::string& side : sides) {
        std::vector<HillPathCoordinate> coords;
        for (std::size_t i = 0; i < def.pathCoordinates.size(); ++i) {
            const Config where = coordinateNames.at(i);
            const Coordinate& c = ctx.coordinate(where, def.pathCoordinates[i] + "_" + side);
            if (!c.isAngle) where.fail("a muscle path crosses joint angles; '" + c.name + "' is not one");
            coords.push_back({c.name, c.body, c.mobilizerQ, c.userSign, c.q, c.u});
        }
        // The left side runs the right side's pattern half a stride later (docs/simulation.md 1).
        const double phaseShift = side == "l" ? 0.5 : 0.0;
        auto* muscle = new HillMuscle(def.name, side, def.pcsa, def.parameters, def.path,
                                      std::move(coords), ctx.matter, forces, ctx.controls,
                                      channel, phaseShift);
        SimTK::Force::Custom force(ctx.forces, muscle);  // the subsystem owns `muscle` now
        muscle->setForceIndex(force.getForceIndex());
        ctx.model.addMuscle(muscle);
        ctx.model.addOutput(muscle);
        ctx.model.addImplicitTerms(muscle);
    }
}

// This module's element types, registered when the library that holds it is
// loaded (before main, or when a plugin is opened), as a plugin registers its
// own: the model builder finds them by type name and calls no module.
const bool kRegistered = [] {
    registerForceElement("HillMuscle", &buildHillMuscles);
    registerJointTorqueActuators();
    return true;
}();

}  // namespace

}  // namespace stride
