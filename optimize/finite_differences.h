// Finite-difference gradients over the unit box, computed as ONE batch
// through a BatchEvaluator (so the n + 1 or 2n + 1 simulations of a gradient
// run on every thread and MPI rank at once).
//
// The step: h (default 1e-6) in the unit box for every variable, i.e.
// h (upper - lower) in the variable's own units (the experiment's bounds:
// 1e-6 of an excitation, 2.5e-7 s of a stride duration over [0.60, 0.85]).
// Forward: x + h e_i, or x - h e_i where x_i + h would leave the box (the
// step goes backward). Central: x +- h e_i; where one side leaves the box,
// the one-sided second-order formula (-3 f0 + 4 f1 - f2) / 2h on the inner
// side (x, x +- h, x +- 2h), so still 2n + 1 points and second order.
// A point whose simulation failed (status != 0): its variable's derivative
// falls back on the other side (central), or, forward, on x - h e_i
// evaluated in a second batch (or, failing that too, is 0).
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "optimize/evaluator.h"

namespace stride {

struct FiniteDifferenceOptions {
    double step = 1e-6;   // in the unit box
    bool central = false;
};

// Values of one evaluated point that a gradient is taken of: the objective
// (cost - penalty for a constrained optimizer, else the cost) and each
// constraint component.
struct PointValues {
    double objective = 0;
    std::vector<double> equalities, inequalities;
    int status = 0;
    Evaluation evaluation;  // the full result (parts, for reports)
};

struct GradientResult {
    PointValues at;                              // the values at x
    std::vector<double> objectiveGradient;       // n
    std::vector<std::vector<double>> equalityJacobian, inequalityJacobian;  // m x n
    std::size_t evaluations = 0;                 // simulations spent
    std::size_t failedPoints = 0;                // stencil points whose simulation failed
};

// An Evaluation's values: constrained, the objective is cost - penalty (the
// constraints are held separately); otherwise the cost, penalty included.
PointValues pointValuesOf(const Evaluation& e, bool constrained);

// The stencil's points: x first, then per variable one (forward) or two
// (central) points, variable by variable.
struct Stencil {
    std::vector<std::vector<double>> points;
    std::vector<int> direction;  // per variable: +1 forward step, -1 backward (box)
    std::vector<int> scheme;     // per variable: 0 one-sided first order, 1 central, 2 one-sided second order
};
Stencil makeStencil(const std::vector<double>& x, const FiniteDifferenceOptions& o);

// Evaluate x and its stencil (one batch, plus at most one batch of retries)
// and difference every value.
GradientResult finiteDifferenceGradient(BatchEvaluator& evaluator, const std::vector<double>& x,
                                        const FiniteDifferenceOptions& o, bool constrained);

// The same from already evaluated stencil results (the resume replay and the
// tests use it); `retry` evaluates points a failed side needs.
GradientResult differenceStencil(const Stencil& s, const std::vector<Evaluation>& results,
                                 const FiniteDifferenceOptions& o, bool constrained,
                                 const std::function<std::vector<Evaluation>(const std::vector<std::vector<double>>&)>& retry);

}  // namespace stride
