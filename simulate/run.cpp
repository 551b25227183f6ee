#include "simulate/run.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "simulate/w_method.h"
#include "common/run_directory.h"

namespace stride {

SimulationSettings settingsFor(const RunnerModel& model, const SimulateOptions& opt) {
    SimulationSettings s;
    if (model.config().has("simulation")) s = SimulationSettings::fromConfig(model.config()["simulation"]);
    if (opt.fullStride >= 0) s.fullStride = opt.fullStride == 1;
    if (!opt.integrator.empty()) {
        if (!isKnownIntegrator(opt.integrator))
            throw InputError("", 0, "--integrator",
                             "unknown integrator '" + opt.integrator + "' (" + knownIntegratorsText() + ")");
        s.integrator = opt.integrator;
    }
    if (opt.accuracy > 0) s.accuracy = opt.accuracy;
    if (opt.maxStep > 0) s.maxStep = opt.maxStep;
    if (opt.maxStepFlight > 0) s.maxStepFlight = opt.maxStepFlight;
    if (opt.smoothJacobianSteps > 0) s.smoothJacobianSteps = opt.smoothJacobianSteps;
    if (opt.fixedSteps >= 0) s.fixedSteps = opt.fixedSteps;
    if (s.fixedSteps > 0 && !wMethodNamed(s.integrator))
        throw InputError("", 0, "fixed_steps",
                         "fixed steps need the ros2 or ros34pw2 integrator, not " + s.integrator);
    return s;
}

SimulateOptions withRecordedSimulation(SimulateOptions opt, const Solution& s) {
    const RecordedSimulation& r = s.simulation;
    if (opt.integrator.empty()) opt.integrator = r.integrator;
    if (opt.accuracy <= 0) opt.accuracy = r.accuracy;
    if (opt.fixedSteps < 0) opt.fixedSteps = r.fixedSteps;
    if (opt.fullStride < 0) opt.fullStride = r.fullStride;
    return opt;
}

RecordedSimulation recordOf(const SimulateOptions& opt) {
    RecordedSimulation r;
    r.integrator = opt.integrator;
    r.accuracy = opt.accuracy;
    r.fixedSteps = opt.fixedSteps;
    r.fullStride = opt.fullStride;
    return r;
}

SimulationRun simulateSolution(const Solution& solution, const SimulateOptions& opt, Detail detail) {
    return simulateSolution(solution, RunnerModel::buildFromFile(solution.modelPath), opt, detail);
}

SimulationRun simulateSolution(const Solution& solution, std::unique_ptr<RunnerModel> model,
                               const SimulateOptions& given, Detail detail) {
    const SimulateOptions opt = withRecordedSimulation(given, solution);
    SimulationRun run;
    run.solution = solution;
    run.model = std::move(model);
    run.simulator = std::make_unique<StepSimulator>(*run.model, settingsFor(*run.model, opt));
    const bool full = run.simulator->settings().fullStride;
    ReferenceData ref;
    EmgData emg;
    MeasureOptions mo;
    if (!opt.referenceFile.empty()) {
        ref = ReferenceData::load(opt.referenceFile);
        mo.reference = &ref;
    }
    if (!opt.emgFile.empty()) {
        emg = EmgData::loadEnvelopes(opt.emgFile);
        mo.emg = &emg;
    }
    solution.controlsFor(*run.model);  // bad excitations are input errors, reported before simulating
    run.step = run.simulator->simulate(solution, detail);
    run.stride = buildStrideTable(*run.model, run.step, solution.strideDuration, full);
    run.measures = computeMeasures(*run.model, run.step, solution.strideDuration, full, run.stride, mo);
    return run;
}

void prepareOutputDirectory(const std::string& dir) { makeWritableDirectory(dir); }

}  // namespace stride
