// The Simbody element of one Hill muscle on one side ("VAS_r"): a
// Force::Custom::Implementation that owns two Z states (activation, L_CE),
// caches the path length and its q-derivatives at Stage::Position, and in
// calcForce writes the Z derivatives, a Stage::Dynamics cache of everything
// it reports, and the generalized forces tau_q = -F_SE dL_MT/dq.
// The removal-study options (HillParameters: no force-velocity, a = u, no
// force-length, rigid SEC) keep both states: where a quantity is algebraic
// (a = u; L_CE of a rigid SEC or of a CC without force-velocity) the element
// computes it from the path and the controls, and the state only tracks it.
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "model/elements.h"
#include "model/implicit_terms.h"
#include "model/outputs.h"
#include "musclemodel/hill_physics.h"
#include "musclemodel/muscle_path.h"

namespace stride {

class ControlsElement;

// A coordinate the path crosses. The polynomial is in the user angle
// t = userSign q, with q the mobilizer's coordinate `mobilizerQ`.
struct HillPathCoordinate {
    std::string name;  // Simbody-side name, e.g. "knee_r"
    SimTK::MobilizedBodyIndex body;
    int mobilizerQ = 0;
    double userSign = 1.0;
    SimTK::QIndex q;  // global indices of the coordinate and its speed
    SimTK::UIndex u;
};

class HillMuscle : public SimTK::Force::Custom::Implementation,
                   public Muscle,
                   public OutputSource,
                   public ImplicitTermsSource {
public:
    // The values a HillMuscle reports, computed in calcForce.
    struct DynamicsValues {
        double excitation = 0;      // u, clamped to [0, 1]
        double activation = 0;      // a (the state)
        double activationRate = 0;  // da/dt [1/s]
        double fiberLength = 0;     // L_CE [m]
        double forceLength = 0;     // F_iso
        double fiberVelocity = 0;   // dL_CE/dt [m/s], + lengthening
        double tendonForce = 0;     // F_SE = F_CE [N]
        double tendonStrain = 0;    // (L_MT - L_CE - Ls)/Ls
    };
    // q-only values, cached at Stage::Position.
    struct PositionValues {
        double mtLength = 0;                                              // L_MT [m]
        double lengthGradient[hill::MusclePathPolynomial::kMaxCoordinates] = {0, 0};  // dL/dq_j
    };

    // `forces` is the GeneralForceSubsystem the Force::Custom handle is added
    // to; `matter` and `controls` must outlive the element.
    HillMuscle(std::string group, std::string side, double pcsa, hill::HillParameters parameters,
               hill::MusclePathPolynomial path, std::vector<HillPathCoordinate> coordinates,
               const SimTK::SimbodyMatterSubsystem& matter, SimTK::SubsystemIndex forces,
               const ControlsElement& controls, int channel, double phaseShift);

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // Elastic energy of the SEC, k_SE (L_SE - Ls)^3 / 3: its q-gradient is the
    // generalized force this element applies.
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    void realizeTopology(SimTK::State& s) const override;
    void realizePosition(const SimTK::State& s) const override;

    // Muscle
    const std::string& name() const override { return name_; }
    const std::string& group() const override { return group_; }
    const std::string& side() const override { return side_; }
    int channel() const override { return channel_; }
    double phaseShift() const override { return phaseShift_; }
    double pcsa() const override { return pcsa_; }
    double maxIsometricForce() const override { return p_.maxIsometricForce; }
    double optimalFiberLength() const override { return p_.optimalFiberLength; }
    double tendonSlackLength() const override { return p_.tendonSlackLength; }
    double mass() const override { return p_.mass; }
    double excitation(const SimTK::State& s) const override { return dynamics(s).excitation; }
    double activation(const SimTK::State& s) const override;
    double fiberLength(const SimTK::State& s) const override;
    double fiberVelocity(const SimTK::State& s) const override { return dynamics(s).fiberVelocity; }
    double tendonForce(const SimTK::State& s) const override { return dynamics(s).tendonForce; }
    double tendonStrain(const SimTK::State& s) const override { return dynamics(s).tendonStrain; }
    // Computed on request from the Dynamics cache: the equations of motion
    // do not need it, so calcForce does not pay for it.
    double metabolicRate(const SimTK::State& s) const override { return metabolic(s).total; }
    hill::MetabolicRates metabolic(const SimTK::State& s) const;
    MuscleSample sample(const SimTK::State& s) const override;
    double mtLength(const SimTK::State& s) const override { return position(s).mtLength; }
    double activationRate(double u, double a) const override {
        return hill::activationRate(p_, u, a);
    }
    void setActivation(SimTK::State& s, double a) const override;
    void setFiberLength(SimTK::State& s, double lce) const override;
    double isometricFiberLength(const SimTK::State& s, double a) const override;

    // OutputSource: <name>.excitation, .activation, .fiber_length,
    // .fiber_velocity, .tendon_force, .tendon_strain, .metabolic_rate
    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    // ImplicitTermsSource: d(da/dt)/da, d(dL_CE/dt)/dL_CE, and the tendon's
    // coupling of L_CE with the skeleton: dQ/dq (SEC stiffness along the path
    // gradient, plus F_SE times the path's curvature), dQ/dL_CE and
    // d(dL_CE/dt)/dq.
    void addImplicitJacobians(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter,
                              ImplicitJacobians& j) const override;

    // More than the interfaces give.
    const hill::HillParameters& parameters() const { return p_; }
    const hill::MusclePathPolynomial& path() const { return path_; }
    const std::vector<HillPathCoordinate>& pathCoordinates() const { return coordinates_; }
    const DynamicsValues& dynamics(const SimTK::State& s) const;  // realized to Dynamics
    const PositionValues& position(const SimTK::State& s) const;  // realized to Position
    // Index of this element's Force in its subsystem (set by the factory).
    SimTK::ForceIndex forceIndex() const { return forceIndex_; }
    void setForceIndex(SimTK::ForceIndex i) { forceIndex_ = i; }

private:
    // dL_MT/dt = sum_j dL/dq_j u_j at a State realized to Velocity.
    double pathVelocity(const SimTK::State& s) const;
    std::string group_, side_, name_;
    double pcsa_;
    hill::HillParameters p_;
    hill::MusclePathPolynomial path_;
    std::vector<HillPathCoordinate> coordinates_;
    const SimTK::SimbodyMatterSubsystem& matter_;
    SimTK::SubsystemIndex forces_;
    const ControlsElement& controls_;
    int channel_;
    double phaseShift_;
    SimTK::ForceIndex forceIndex_;

    // Z layout: [activation, L_CE] from zStart_.
    mutable SimTK::ZIndex zStart_;
    mutable SimTK::CacheEntryIndex positionCache_, dynamicsCache_;
};

}  // namespace stride
