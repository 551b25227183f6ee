// The controls of one candidate: piecewise-linear excitations, arm swing, MTP
// stiffness and stride duration. They live in the State as one discrete
// variable (Stage::Instance), so one System serves many candidates.
#pragma once
#include "model/simbody_build_check.h"
#include <Simbody.h>

#include <vector>

namespace stride {

struct ControlValues {
    static constexpr int kNodes = 20;  // free nodes per channel; node 21 = node 1
    double strideDuration = 0.7;       // T [s]
    int channels = 0;                  // excitation channels (right-side muscles)
    std::vector<double> nodes;         // channels x kNodes, row-major, each in [0, 1]
    double armAmplitude = 0.0;         // A_arm [N]
    double armPhase = 0.0;             // phi_arm [rad]
    double mtpStiffness = 30.0;        // k_mtp [N m/rad]
    // A feedback controller's excitations (the Python module's Stepper): when
    // not empty, channels x 2 values (right, left side), held constant in
    // place of the pattern until changed.
    std::vector<double> held;

    // Excitation of `channel` at time t, with the pattern shifted by
    // `phaseShift` strides (0 right side, 0.5 left side): u(t + phaseShift T).
    double excitation(int channel, double t, double phaseShift) const;
};

// A force element that applies no force: it owns the ControlValues variable.
class ControlsElement : public SimTK::Force::Custom::Implementation {
public:
    // `forces` is the index of the GeneralForceSubsystem that owns the element.
    ControlsElement(SimTK::SubsystemIndex forces, ControlValues defaults)
        : forces_(forces), defaults_(std::move(defaults)) {}

    // The values a new State starts with (set by the builder before realizeTopology).
    void setDefaults(ControlValues v) { defaults_ = std::move(v); }
    const ControlValues& defaults() const { return defaults_; }

    const ControlValues& get(const SimTK::State& s) const;
    ControlValues& upd(SimTK::State& s) const;  // invalidates Instance stage
    double excitation(const SimTK::State& s, int channel, double phaseShift) const {
        return get(s).excitation(channel, s.getTime(), phaseShift);
    }

    void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    SimTK::SubsystemIndex forces_;
    ControlValues defaults_;
    mutable SimTK::DiscreteVariableIndex index_;
};

}  // namespace stride
