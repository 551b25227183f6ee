// `stride simulate` as a function: solution -> model -> step -> stride -> measures.
#pragma once
#include <memory>
#include <string>

#include "simulate/measures.h"
#include "simulate/output_files.h"

namespace stride {

struct SimulateOptions {
    std::string referenceFile;  // optional: RMSE in SD units
    std::string emgFile;        // optional: ZLCC against EMG envelopes
    int fullStride = -1;        // -1: the model file's setting, 0 or 1 to override
    std::string integrator;     // empty: the model file's setting
    double accuracy = 0;        // 0: the model file's setting
    double maxStep = 0;         // [s] 0: the model file's setting
    double maxStepFlight = 0;   // [s] 0: the model file's setting
    int smoothJacobianSteps = 0;  // 0: the model file's setting
    int fixedSteps = -1;          // -1: the model file's setting; 0 adaptive; N fixed steps
};

// The options with a solution's recorded `simulation:` block filling the
// fields the options leave unset (options first, then the solution's record,
// then the model file).
SimulateOptions withRecordedSimulation(SimulateOptions opt, const Solution& s);
// The record an optimizer writes into its best.yaml for these options.
RecordedSimulation recordOf(const SimulateOptions& opt);

struct SimulationRun {
    Solution solution;
    std::unique_ptr<RunnerModel> model;
    std::unique_ptr<StepSimulator> simulator;
    StepResult step;
    StrideTable stride;
    Measures measures;
};

// Settings from the model file's `simulation:` block plus the options.
SimulationSettings settingsFor(const RunnerModel& model, const SimulateOptions& opt);

SimulationRun simulateSolution(const Solution& solution, const SimulateOptions& opt,
                               Detail detail = Detail::Full);
// The same with a model already built (e.g. with model changes) in place of
// the solution's model file.
SimulationRun simulateSolution(const Solution& solution, std::unique_ptr<RunnerModel> model,
                               const SimulateOptions& opt, Detail detail = Detail::Full);

// Create `dir` (and parents) if needed and check that files can be written
// into it (a probe file is written and removed), before any work is spent.
// Throws FileWriteError naming the directory and the system's reason, e.g.
// "No space left on device" or "Read-only file system".
void prepareOutputDirectory(const std::string& dir);

}  // namespace stride
