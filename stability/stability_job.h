// `stride stability SOLUTION.yaml -o DIR`: the Floquet multipliers of the
// step-to-step map at a solution's heel-strike state, and the return map of
// the CoM height from perturbed starts (docs/stability.md).
#pragma once
#include <string>
#include <vector>

#include "stability/runner_section.h"

namespace stride::stability {

struct StabilityOptions {
    std::string solutionFile;
    std::string outDir;
    int threads = 0;                          // <= 0: one per hardware thread
    SectionStates states = SectionStates::All;
    double fdStep = 1e-3;                     // finite-difference step, in units of each variable's scale
    // RK-Merson at 1e-5 by default: its tiny, stability-limited steps make the
    // step map smooth in the perturbations (an adaptive ros2 run at a loose
    // accuracy changes its step sequence with them, which shows as noise).
    std::string integrator = "rk_merson";     // empty: the model file's
    double accuracy = 1e-5;                   // 0: the model file's (finite differences need a tight one)
    std::vector<double> perturbations = {-0.1, -0.05, 0.05, 0.1};  // sizes, in the perturbed variable's unit
    std::string perturbVariable = "u.trunk_y";
    int steps = 5;                            // steps per perturbed run (0: none)
    bool figures = true;
    bool quiet = false;
    bool force = false;                       // replace an existing run in outDir
};

// Parse the command's arguments (after "stability") into `o`. Bad or missing
// values throw InputError naming the option. false: --help was printed.
bool parseStabilityArguments(const std::vector<std::string>& args, StabilityOptions& o);

// Runs the analysis and writes DIR/{summary.yaml, multipliers.csv,
// jacobian.csv, return_map.csv, com_height.csv, plot_stability.py,
// return_map.png, com_height.png}. Input errors (the solution, the model, an
// unknown perturbed variable) are thrown as InputError before any simulation;
// a nominal step without heel-strike is a runtime error (std::runtime_error).
// Returns the exit status (0).
int runStability(const StabilityOptions& options);

}  // namespace stride::stability
