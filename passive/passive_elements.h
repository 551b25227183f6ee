// Simbody force elements for the passive joint moments (RienerEdrichPassive,
// JointDamping, MtpSpring; one element per side) and the arm swing (ArmSwing).
// Each is a small Force::Custom::Implementation around a law of
// riener_edrich.h / passive_laws.h.
#pragma once
#include <Simbody.h>

#include <array>
#include <string>
#include <vector>

#include "model/build_context.h"
#include "model/controls.h"
#include "model/implicit_terms.h"
#include "model/outputs.h"
#include "passive/passive_laws.h"
#include "passive/riener_edrich.h"

namespace stride {

// Riener & Edrich moments of one side. Reports, as passive moments and as
// outputs "passive_<side>.hip_moment", ".knee_moment", ".ankle_moment", the
// formulas' moments M_H (+ flexion), M_K (+ flexion), M_A (+ PLANTARflexion)
// in N m, for the joints the element has.
class RienerEdrichElement : public SimTK::Force::Custom::Implementation,
                            public PassiveMomentSource,
                            public OutputSource {
public:
    // `joints` are the side's hip, knee and ankle coordinates, by PassiveJoint
    // (all three: every moment may depend on every angle).
    RienerEdrichElement(SimTK::SubsystemIndex forceSubsystem, const std::string& side,
                        RienerEdrichParameters parameters,
                        std::array<Coordinate, kPassiveJointCount> joints);

    const std::string& name() const { return name_; }
    // (M_H, M_K, M_A) [N m] at a State realized to at least Position; zero for
    // a joint without a moment.
    const std::array<double, kPassiveJointCount>& moments(const SimTK::State& s) const;
    // (phi_H, phi_K, phi_A) [deg] of the formulas at a State's q.
    RienerEdrichAngles angles(const SimTK::State& s) const;

    void passiveMomentNames(std::vector<std::string>& names) const override;
    void passiveMoments(const SimTK::State& s, std::vector<double>& moments) const override;
    void outputNames(std::vector<std::string>& names) const override { passiveMomentNames(names); }
    // Outputs: the generalized forces along the Simbody (= OpenSim) coordinates
    // (hip flexion +, knee extension +, ankle dorsiflexion +), the one sign of
    // outputs.sto; passiveMoments keeps Riener & Edrich's own signs.
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // The moment field is not a gradient (cross-joint terms differ): no potential.
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    SimTK::SubsystemIndex forceSubsystem_;
    std::string name_;
    RienerEdrichParameters parameters_;
    std::array<Coordinate, kPassiveJointCount> joints_;
    mutable SimTK::CacheEntryIndex cacheIndex_;  // lazy, valid from Stage::Position
};

// Viscous damping M = -c qdot on the joints of one side. Outputs
// "damping_<side>.<joint>_moment" [N m], + in the direction of the joint's user
// angle (hip flexion, knee flexion, ankle dorsiflexion, MTP extension).
class JointDampingElement : public SimTK::Force::Custom::Implementation,
                            public OutputSource,
                            public ImplicitTermsSource {
public:
    struct DampedJoint {
        std::string name;  // base name, "knee"
        Coordinate coordinate;
        double damping;  // c [N m s/rad]
    };
    JointDampingElement(const std::string& side, std::vector<DampedJoint> joints);

    const std::string& name() const { return name_; }
    // The generalized force on the joint's u [N m] at a State realized to Velocity.
    double generalizedForce(const SimTK::State& s, std::size_t joint) const;

    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    // ImplicitTermsSource: dQ/du = -c on each damped joint.
    void addImplicitJacobians(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter,
                              ImplicitJacobians& j) const override;

private:
    std::string name_;
    std::vector<DampedJoint> joints_;
};

// The MTP spring M = -k_mtp theta of one side, k_mtp = the control
// mtpStiffness of the State. Output "mtp_spring_<side>.moment" [N m], + in MTP
// extension.
class MtpSpringElement : public SimTK::Force::Custom::Implementation,
                         public OutputSource,
                         public ImplicitTermsSource {
public:
    MtpSpringElement(const std::string& side, Coordinate mtp, const ControlsElement& controls);

    const std::string& name() const { return name_; }
    // Moment in the user convention (MTP extension +) at a State realized to Position.
    double moment(const SimTK::State& s) const;

    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;  // k q^2 / 2

    // ImplicitTermsSource: dQ/dq = -k_mtp.
    void addImplicitJacobians(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter,
                              ImplicitJacobians& j) const override;

private:
    std::string name_;
    Coordinate mtp_;
    const ControlsElement& controls_;
};

// The arm-swing force: vertical, at a station of one body (the shoulder on the
// trunk), F(t) = A_arm sin(4 pi t / T + phi_arm) with A_arm, phi_arm and T from
// the State's controls. Output "arm_swing.force" [N], + up.
class ArmSwingElement : public SimTK::Force::Custom::Implementation, public OutputSource {
public:
    ArmSwingElement(SimTK::MobilizedBody body, SimTK::Vec3 station,
                    const ControlsElement& controls);

    double force(const SimTK::State& s) const;  // at a State realized to Time

    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody body_;
    SimTK::Vec3 station_;
    const ControlsElement& controls_;
};

}  // namespace stride
