// An experiment file: the model (and its changes), the start solution, the
// decision variables, the cost terms, the optimizer and its budget.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/design_variables.h"
#include "optimize/model_changes.h"  // applyModelChanges
#include "optimize/optimizer.h"
#include "optimize/sweep.h"
#include "simulate/run.h"

namespace stride {

// A failed step costs more than any completed one. Penalties of a bad but
// completed step reach 1e5 and beyond (periodicity in deg^2 and (deg/s)^2,
// divided by its scale), and a failure costing less (the old default, 100)
// drew CMA-ES toward falls (study 3's aged model). So failures start at 1e9,
// and completed totals are kept below that by belowFailures().
struct FailureCost {
    double base = 1e9;                // cost of any failed step
    double perMissingFraction = 1e9;  // plus this times the fraction of the step not reached
};

// A completed step's total as the optimizer sees it: unchanged up to
// base / 100; above, T + k ln(1 + (c - T) / k) with T = base / 100 and
// k = base / 1000. Monotone with slope 1 at T, so every ranking among
// completed steps is kept, and below 0.72 base for any finite c, so below
// every failure.
double belowFailures(double completedCost, const FailureCost& f);

// The bound rule (docs/optimization.md 1): when the optimum of a variable that
// stands for a physical choice sits above `threshold` times its upper bound,
// widen its bounds and optimize again from that optimum, at most `maxRepeats`
// times. Repeat k bounds the variable to centre +- (half + k widenSd sd),
// centre and half the midpoint and half-width of the experiment's bounds
// (Miller: the initial forward speed of a sprint, +-1 SD, then +-2 SD).
struct BoundRule {
    bool enabled = false;
    std::string variable;    // a decision variable's name, e.g. "trunk_velocity.x"
    std::size_t index = 0;   // its index in the decision vector
    double threshold = 0.98;
    double sd = 0;           // the variable's SD (same units)
    double widenSd = 1;      // each repeat widens each side by this many SD
    int maxRepeats = 3;
};

struct Experiment {
    std::string file;
    std::string name;             // with "/<variant>" for a variant of a sweep
    std::string variant;          // the sweep variant's name; empty: not a sweep
    std::string modelPath;        // the model file named by the experiment (or its start)
    Config model;                 // the model tree after model_changes
    bool modelChanged = false;
    Solution start;               // initial guess, and the values of fixed quantities
    DesignVariables variables;
    std::vector<Config> costTerms;
    std::vector<Config> constraints;  // the `constraints:` list (optimize/constraint.h)
    std::vector<double> costScales;  // filled by the job (scale "initial"), one per term
    FailureCost failure;
    std::string referencePath;    // empty: none
    SimulateOptions simulation;   // overrides of the model's `simulation:` block
    Config optimizer;
    Budget budget;
    std::uint64_t seed = 1;
    std::int64_t checkpointEveryEvaluations = 0;
    double checkpointEverySeconds = 60;
    BoundRule boundRule;

    // The experiment of a file; with `variant`, that variant of its sweep
    // (its model changes follow the experiment's own).
    static Experiment loadFile(const std::string& path, const SweepVariant* variant = nullptr);
    std::size_t dimension() const { return variables.size(); }
    // YAML text of the changed model (for DIR/model.yaml).
    std::string modelYaml() const;
};

}  // namespace stride
