// One step of running: right heel-strike to left heel-strike (or a whole
// stride in full-stride mode), from a solution's controls and initial state.
// A fall, an integrator failure or a non-finite state is a normal result.
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "model/runner_model.h"
#include "simulate/settings.h"
#include "simulate/solution.h"

namespace stride {

// NoGroundContact: the step ran to its end but no foot ever carried the
// contact threshold (simulation.contact_threshold_bw): a step that never
// lands is a failure, not a gait with a stride length.
enum class StepStatus { Ok, Fell, IntegratorFailed, NonFinite, StepLimit, InvalidInitialState, NoGroundContact };
const char* statusName(StepStatus s);  // "ok", "fell", "integrator_failed", ...

// What is recorded at each sample of the output grid.
struct Sample {
    double t = 0;
    std::vector<double> q, u;                 // Simbody coordinates and speeds
    double comX = 0, comY = 0, comVx = 0, comVy = 0;
    std::vector<SimTK::Vec2> footForce;       // per foot in model.feet() order [N]
    std::vector<double> excitation, activation, fiberLength, fiberVelocity, tendonForce,
        tendonStrain, metabolicRate;          // per muscle, model.muscles() order (SI)
    std::vector<double> passive;              // passive joint moments [N m]
    std::vector<double> kneeContact;          // per side (r, l), compressive [N] (full detail)
    std::vector<double> outputs;              // every OutputSource value (full detail)
};

struct StepResult {
    StepStatus status = StepStatus::Ok;
    std::string reason;                       // why it stopped early, if it did
    double endTime = 0;                       // time reached [s]
    double targetTime = 0;                    // T/2 (or T in full-stride mode)
    // The grid rows the measures are computed from: recorded at the
    // integrator's steps and interpolated linearly onto the grid (the cheap
    // path, docs/simulation.md "Outputs and states").
    std::vector<Sample> samples;
    // Detail::Full with the ros2 integrators: the same grid rows, each the
    // model realized at the state interpolated there (cubic Hermite in y from
    // the steps' y and ydot), so every output is the model's at that row's
    // state and time. Empty otherwise (Simbody's integrators already stop at
    // each grid time and samples are realized there).
    std::vector<Sample> realized;
    // The rows the output files hold: realized if there are any, else samples.
    const std::vector<Sample>& fileRows() const { return realized.empty() ? samples : realized; }
    SimTK::State initialState, finalState;
    long integratorSteps = 0;
    long stepsAttempted = 0;
    long realizations = 0;    // derivative evaluations (realize to Acceleration)
    double wallSeconds = 0;
    bool ok() const { return status == StepStatus::Ok; }
};

enum class Detail { Cost, Full };
struct StepPoint;  // an accepted integrator step (t, y, ydot), step.cpp  // Full adds knee contact forces and every output

// Simulates steps of one model; owns no System (the model does). Use one per
// thread, each with its own RunnerModel (docs/simbody-notes.md: Systems are not
// shareable across threads).
class StepSimulator {
public:
    StepSimulator(const RunnerModel& model, SimulationSettings settings);

    const RunnerModel& model() const { return model_; }
    const SimulationSettings& settings() const { return settings_; }

    // The initial state at right heel-strike, or a status explaining why not.
    StepStatus initialState(const Solution& s, SimTK::State& state, std::string& reason) const;
    StepResult simulate(const Solution& s, Detail detail = Detail::Cost) const;
    // Integrates `duration` seconds from any state of this model's System (its
    // controls are the ControlValues held in the state), with the same caps,
    // fall checks and sampling as simulate(). Used for perturbed initial states.
    StepResult simulateFrom(const SimTK::State& initial, double duration,
                            Detail detail = Detail::Cost) const;

    // Names of the OutputSource values in Sample::outputs.
    const std::vector<std::string>& outputNames() const { return outputNames_; }
    // What simulate() records of a State realized to Stage::Dynamics.
    Sample sample(const SimTK::State& s, Detail detail = Detail::Full) const {
        Sample out;
        record(s, detail, out);
        return out;
    }

private:
    void record(const SimTK::State& s, Detail detail, Sample& out) const;
    // Fills r.realized from r.samples' times and the accepted steps' points.
    void realizeRows(const std::vector<StepPoint>& points, StepResult& r) const;
    const RunnerModel& model_;
    SimulationSettings settings_;
    std::vector<std::string> outputNames_;
    std::vector<std::vector<int>> kneeMuscles_;  // per side: muscles that cross the knee
    std::vector<SimTK::MobilizedBodyIndex> shank_;  // per side
};

// Periodic solution of the activation ODE alone under the excitation pattern,
// evaluated at t = 0 (integrated over strides until it repeats).
double periodicInitialActivation(const Muscle& m, const ControlValues& c);

}  // namespace stride
