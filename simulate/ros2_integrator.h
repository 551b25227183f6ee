// A linearly implicit integrator for the runner's stiff equations: a
// Rosenbrock W-method (simulate/w_method.h), by default the two-stage,
// second-order ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999, SIAM J Sci Comput
// 20:1456) with an embedded first-order solution for step-size control, or the
// four-stage, third-order, stiffly accurate ROS34PW2 (Rang & Angermann 2005).
//
// Why: the stiff modes of the model are local and cheap to describe. The
// largest eigenvalues of the Jacobian (1e4-3e4 1/s) are the MTP and contact
// damping on the small toe and the contact damping and friction on the feet
// (velocity terms), then the CC lengths of low-activation muscles (2e3-4e3 1/s).
// Each force element that owns such a term says so through ImplicitTermsSource
// (dQ/du, dQ/dq, the diagonal of dzdot/dz), and the method uses
//     J = [[0, I, 0], [M^-1 K, M^-1 C, 0], [0, 0, D]]
// (y = (q, u, z), C = dQ/du, K = dQ/dq, D diagonal) as its Jacobian. A
// W-method keeps its order for ANY matrix J, so leaving out the non-stiff
// couplings costs no accuracy; it only bounds the step where they are stiff.
// Per accepted step: one realization to Stage::Acceleration per stage after
// the first and one at the new state, one mass matrix, one nu x nu LU. Time
// enters through the excitations only (non-stiff), so it is treated explicitly.
#pragma once
#include <Simbody.h>

#include <algorithm>
#include <memory>

#include "model/runner_model.h"
#include "simulate/w_method.h"

namespace stride {

// The sum of every ImplicitTermsSource's terms at a State realized to
// Stage::Dynamics (what the integrator's J is built from).
void collectImplicitJacobians(const RunnerModel& model, const SimTK::State& s, ImplicitJacobians& j);

class Ros2Integrator {
public:
    struct Options {
        double accuracy = 1e-3;  // local error per step, in the weights below
        double maxStep = 1e-3;   // [s]
        double minStep = 1e-9;   // [s] below this the integration has failed
        // Error weights: |error_i| <= accuracy * weight_i, with weight 1 for
        // q (rad, m), speedScale for u (rad/s, m/s) and max(|z_i|, zFloor) for z.
        double speedScale = 10.0;
        double zFloor = 0.01;
        // false: J = [[0, I, 0], 0, 0] (for ROS2 an explicit two-stage
        // Runge-Kutta method, Heun's): for tests that show what the implicit terms buy.
        bool useJacobian = true;
        const WMethod* method = &ros2Method();
        // Accepted steps for which the smooth terms of J (every source but the
        // foot contacts: muscles, joint springs and dampers) are reused; 1
        // rebuilds them at every step. The contact terms, which switch as points
        // touch down and lift off, are rebuilt at every step, and a rejected
        // attempt refreshes the smooth terms for the next step.
        int smoothJacobianMaxAge = 1;
        // Passed to the elements' Jacobian terms (ImplicitJacobians::kinkHalfWidth):
        // > 0 blends them across kinks, for the fixed-step mode.
        double kinkHalfWidth = 0;
    };

    Ros2Integrator(const RunnerModel& model, Options options);
    ~Ros2Integrator();

    // Start from a copy of `initial` (its time, y and discrete variables).
    void initialize(const SimTK::State& initial);
    // Advance to exactly `t` in adaptive steps, or stop after `stepLimit` steps
    // (the caller checks its caps between calls). Throws std::runtime_error when
    // the step size falls below minStep (a non-finite or diverging state).
    void stepTo(double t, int stepLimit = 1000) { advance(t, stepLimit, false); }
    // One step to exactly `t`, without error control (the fixed-step mode:
    // the path is then the same arithmetic for every nearby input).
    void fixedStepTo(double t);
    // Take one accepted step, of at most maxStep and not beyond tMax.
    void step(double tMax) { stepTo(std::min(tMax, time() + 2 * opt_.maxStep), 1); }
    // Change the longest step from the next step on (the step-size
    // controller's h carries over, capped by the new bound).
    void setMaxStep(double h) { opt_.maxStep = h; }

    // The current state, realized to Stage::Acceleration.
    const SimTK::State& state() const { return state_; }
    double time() const { return state_.getTime(); }
    long stepsTaken() const { return steps_; }
    long stepsAttempted() const { return attempted_; }
    long realizations() const { return realizations_; }
    long smoothJacobianBuilds() const { return smoothBuilds_; }

private:
    struct Work;
    void advance(double t, int stepLimit, bool fixed);
    void realize();              // state_ to Acceleration, counts
    void buildJacobian();        // at state_: M, C, K, D
    void factor(double h);       // A = M - g h C - (g h)^2 K
    void solve(const double* r, double h, double* k);  // W k = r
    double controllerRoot(double norm) const;
    double errorNorm(const double* err, const double* y0, const double* y1) const;

    const RunnerModel& model_;
    Options opt_;
    SimTK::State state_;
    std::unique_ptr<Work> w_;
    double h_ = 0;
    long steps_ = 0, attempted_ = 0, realizations_ = 0, smoothBuilds_ = 0;
};

}  // namespace stride
