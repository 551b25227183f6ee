// A solution file: the controls and initial state of one simulated step,
// and the model file they belong to, so a run can be re-simulated exactly.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "common/config.h"
#include "model/controls.h"

namespace stride {

class RunnerModel;

// How the step was simulated when the solution was made (an optimizer's
// settings), so that re-simulating it repeats the same arithmetic; unset
// fields take the model file's settings. Written as the `simulation:` block.
struct RecordedSimulation {
    std::string integrator;  // empty: unset
    double accuracy = 0;     // 0: unset
    int fixedSteps = -1;     // -1: unset; 0 adaptive; N steps
    int fullStride = -1;     // -1: unset; 0 or 1
    bool empty() const { return integrator.empty() && accuracy == 0 && fixedSteps < 0 && fullStride < 0; }
};

struct Solution {
    std::string modelFile;   // as written in the file (relative to the solution's folder)
    std::string modelPath;   // resolved path
    double strideDuration = 0.7;          // T [s]
    double armAmplitudeBW = 0.0;          // A_arm [body weights]
    double armPhase = 0.0;                // phi_arm [rad]
    double mtpStiffness = 30.0;           // k_mtp [N m/rad]
    // Excitation nodes per muscle group (20 values each, at t_k = k T/20).
    std::map<std::string, std::vector<double>> excitations;
    // Initial state at right heel-strike, user convention, by coordinate name
    // ("trunk", "hip_r", "knee_r", ... for angles in deg and speeds in deg/s).
    std::map<std::string, double> initialAnglesDeg;
    std::map<std::string, double> initialSpeedsDegPerS;
    double initialVx = 0.0, initialVy = 0.0;  // trunk (hip) velocity [m/s]
    RecordedSimulation simulation;

    // Read and check a solution file (InputError on bad input). The model's
    // muscle groups are checked against the excitations by controlsFor().
    static Solution load(const Config& c);
    static Solution loadFile(const std::string& path) { return load(Config::loadFile(path)); }
    // Write as YAML with every number in full precision (exact round trip).
    std::string toYaml() const;
    void save(const std::string& path) const;  // atomic

    // The ControlValues of this solution for a model (channel order, arm
    // amplitude in N). Throws InputError (at `where`) if the excitations do
    // not match the model's muscle groups.
    ControlValues controlsFor(const RunnerModel& model) const;

private:
    Config source_;  // for error positions in controlsFor
};

// Model path resolution: relative to the directory of `relativeTo` (a file).
std::string resolvePath(const std::string& path, const std::string& relativeTo);

}  // namespace stride
