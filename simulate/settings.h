// How a step is simulated: the model file's `simulation:` block.
#pragma once
#include <string>

#include "common/config.h"

namespace stride {

// The integrators `integrator:` accepts, and the message listing them.
bool isKnownIntegrator(const std::string& name);
std::string knownIntegratorsText();
// The `fixed_steps` key of a block: 0 (adaptive) or a number of steps.
int readFixedSteps(const Config& block);

struct SimulationSettings {
    std::string integrator = "rk_merson";
    double accuracy = 1e-3;
    double maxStep = 0.01;          // [s]
    // [s] ros2 and ros34pw2 only: the longest step while both feet are clear of the ground
    // (no contact force, none within reach of the next step); 0: max_step.
    double maxStepFlight = 0;
    // ros2 and ros34pw2 only: accepted steps that the smooth Jacobian terms
    // (every element's but the foot contacts') serve before they are rebuilt;
    // 1: every step. The contact terms are rebuilt at every step.
    int smoothJacobianSteps = 1;
    long maxSteps = 200000;         // integrator steps per simulation
    double maxCpuSeconds = 20.0;    // CPU time per simulation (its thread's)
    double minHipHeight = 0.5;      // [m] fall criterion
    double maxTrunkTiltDeg = 45.0;  // fall criterion
    double contactThresholdBW = 0.01;
    double sampleInterval = 0.001;  // [s]
    bool fullStride = false;        // two steps instead of one step + symmetry
    // ros2 and ros34pw2 only; 0: adaptive steps (the default). N > 0: the step
    // is integrated in N equal steps without error control (length T/2/N, or
    // T/N in full-stride mode), and the integrator's Jacobian is blended
    // across the muscles' force-velocity kink (within +-5 % of the isometric
    // force). The result is then a smooth function of every input, the stride
    // duration included, as finite-difference gradients need
    // (docs/optimization.md); the adaptive arithmetic is not touched.
    int fixedSteps = 0;

    // Read the model file's `simulation:` block (all keys optional).
    static SimulationSettings fromConfig(const Config& block);
    // Apply a partial block on top (e.g. a solution's or an experiment's overrides).
    void override(const Config& block);
};

}  // namespace stride
