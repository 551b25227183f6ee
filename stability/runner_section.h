// The runner's Poincare section: the state at right heel-strike (the right
// foot's lowest contact point touching the ground, t = 0 of a step), in the
// independent variables that a return map acts on, and the left-right mirror
// that makes the state at the next (left) heel-strike comparable with it.
//
// Variables (Simbody coordinates, not the user convention):
//   q.<coordinate>         every coordinate except trunk_x and trunk_y [rad]
//   u.<coordinate>         every speed, trunk_x and trunk_y included [rad/s, m/s]
//   activation.<muscle>    (SectionStates::All) muscle activation [-]
//   fiber_length.<muscle>  (SectionStates::All) contractile-element length [m]
// trunk_x is left out because the dynamics do not depend on it (a return map
// is invariant to a shift of the whole runner along the ground: it would add
// a trivial multiplier 1 and no information). trunk_y is left out because the
// section fixes it: the right foot touches the ground, so trunk_y follows from
// the other coordinates (expand() places it as StepSimulator::initialState does).
// With SectionStates::Mechanical the muscle states are not variables: expand()
// sets them as initialState does (periodic activation of the excitation
// pattern, isometric fibre lengths at the pose).
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "model/runner_model.h"
#include "stability/return_map.h"

namespace stride::stability {

enum class SectionStates { All, Mechanical };

struct SectionVariable {
    enum class Kind { Q, U, Activation, FiberLength };
    Kind kind = Kind::Q;
    int index = 0;       // q or u index, or muscle index in model.muscles()
    std::string name;    // e.g. "q.hip_r", "u.trunk_y", "activation.VAS_r"
    std::string unit;    // "rad", "rad/s", "m/s", "1", "m"
    double scale = 1;    // a characteristic size: finite-difference steps and eigenvectors are in these units
};

class RunnerSection {
public:
    // `controls` are those of the solution; they are held in every state made here.
    RunnerSection(const RunnerModel& model, const ControlValues& controls, SectionStates states);

    const RunnerModel& model() const { return model_; }
    SectionStates states() const { return states_; }
    const std::vector<SectionVariable>& variables() const { return variables_; }
    int size() const { return static_cast<int>(variables_.size()); }
    std::vector<std::string> names() const;
    Vector scales() const;
    int find(const std::string& name) const;  // -1 if absent

    // The section variables of a state.
    Vector reduce(const SimTK::State& s) const;
    // The state on the section with these variables: time 0, trunk_x = 0,
    // trunk_y so that the right foot's lowest point is at height 0. Throws
    // MapFailure if x has the wrong size or gives a non-finite state (or, with
    // SectionStates::Mechanical, a muscle without isometric equilibrium).
    SimTK::State expand(const Vector& x) const;
    // Left and right swapped: every "_r" coordinate and speed with its "_l"
    // twin, every right muscle's states with its left twin's. An involution.
    SimTK::State mirrored(const SimTK::State& s) const;

    // Lowest contact point of a foot ("r" or "l") at a state (realized here on a copy if needed) [m].
    double footHeight(const SimTK::State& s, const std::string& side) const;

private:
    const RunnerModel& model_;
    SectionStates states_;
    SimTK::State template_;                 // default state with the solution's controls
    std::vector<SectionVariable> variables_;
    std::vector<int> coordinateTwin_;       // per coordinate: its mirror (itself for trunk ones)
    std::vector<int> muscleTwin_;           // per muscle: its mirror
    std::vector<double> periodicActivation_;  // SectionStates::Mechanical
};

}  // namespace stride::stability
