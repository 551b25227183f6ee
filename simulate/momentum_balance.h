// Newton's second law for the whole body over a simulated step, as a check of
// the integration: the ground's impulse minus gravity's (and the arm-swing
// force's) must equal the change of the body's linear momentum. The integrator
// propagates the momentum with its own steps, while the impulse here is the
// trapezoid rule over the step's grid rows (the same quadrature the measures,
// eps_grf among them, use), so the difference is the error those measures see
// (docs/simulation.md, "Momentum balance").
#pragma once
#include "model/runner_model.h"
#include "simulate/step.h"

namespace stride {

struct MomentumBalance {
    double grfImpulseX = 0, grfImpulseY = 0;  // integral of both feet's GRF [N s]
    double brakingImpulse = 0;                // integral of max(0, -GRF_x) [N s]
    double gravityImpulse = 0;                // m g (t_end - t_start) [N s]
    double armImpulse = 0;                    // integral of the arm-swing force (vertical) [N s]
    double momentumChangeX = 0, momentumChangeY = 0;  // m (v_CoM end - start) [N s]
    // Impulse minus momentum change [N s]: zero for an exact integration and quadrature.
    double errorX = 0, errorY = 0;
    // |errorX| / braking impulse (the scale eps_grf's band is a fraction of),
    // |errorY| / vertical GRF impulse.
    double relativeX = 0, relativeY = 0;
};

// Over the step's rows (StepResult::samples); the controls (arm swing) are
// read from step.initialState.
MomentumBalance momentumBalance(const RunnerModel& model, const StepResult& step);

}  // namespace stride
