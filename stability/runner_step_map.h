// The runner's step-to-step map: from a state on the heel-strike section
// (right foot touching down, t = 0) simulate with the solution's controls (open-
// loop functions of the time since heel-strike) until the left foot touches
// down, then mirror left and right so the result is again a state at right
// heel-strike, with the time reset to 0: the controls restart at every
// heel-strike. A step that falls, or has no left heel-strike within one
// stride, has no image.
//
// The left heel-strike is the first moment, after the right foot has left the
// ground (a flight phase), at which the lowest contact point of the left foot
// reaches height 0, i.e. contact onset (the contact force is zero above the
// ground and grows from 0 below it, contact_law.h). It is found in the 1 ms
// samples and refined by regula falsi on the time, re-integrating from the
// last sample before it, to |height| < 1e-10 m.
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "simulate/step.h"
#include "stability/return_map.h"
#include "stability/runner_section.h"

namespace stride::stability {

struct StepOutcome {
    bool ok = false;
    std::string reason;                    // why there is no image
    double heelStrikeTime = 0;             // time of the left heel-strike since the start [s]
    SimTK::State start;                    // on the section, t = 0
    SimTK::State heelStrike;               // at the left heel-strike, as simulated
    SimTK::State next;                     // heelStrike mirrored, t = 0: the next step's start
    std::vector<double> time, comHeight;   // CoM height [m] from 0 to heelStrikeTime
    long integratorSteps = 0;
    double wallSeconds = 0;
};

class RunnerStepMap {
public:
    // `strideDuration`: the solution's T; a step longer than T has no image.
    RunnerStepMap(const RunnerSection& section, const StepSimulator& simulator, double strideDuration);

    // First integration span [s]: the time of the heel-strike expected, plus a
    // margin (a longer step continues in spans of 0.1 T). Default 0.6 T.
    void setFirstSpan(double seconds) { firstSpan_ = seconds; }

    StepOutcome step(const SimTK::State& start) const;
    // The map on the section variables (throws MapFailure where undefined).
    Vector operator()(const Vector& x) const;

    const RunnerSection& section() const { return section_; }

private:
    SimTK::State stateAt(const SimTK::State& like, const Sample& sample) const;
    bool refine(const SimTK::State& before, double tAfter, StepOutcome& out) const;
    const RunnerSection& section_;
    const StepSimulator& simulator_;
    double strideDuration_;
    double firstSpan_;
};

}  // namespace stride::stability
