// The full stride as a motion: the simulated step followed by its mirror
// image (the left leg doing what the right did, half a stride later, shifted
// forward by the step's advance), as stride.csv assumes the stride; a run
// simulated over the full stride is taken as it is. For the OpenSim export and
// the animation.
#pragma once
#include <vector>

#include "simulate/step.h"

namespace stride {

struct MotionFrame {
    double t = 0;
    std::vector<double> q, u;             // Simbody coordinates and speeds
    std::vector<SimTK::Vec2> footForce;   // per foot in model.feet() order [N]
    std::vector<double> copX;             // per foot [m]; NaN while unloaded
};

// `strideDuration` T: a step that reached T/2 (and not T) is mirrored onto
// [T/2, T); one that stopped early is returned as far as it got.
std::vector<MotionFrame> fullStrideMotion(const RunnerModel& model, const StepSimulator& sim,
                                          const StepResult& step, double strideDuration);

}  // namespace stride
