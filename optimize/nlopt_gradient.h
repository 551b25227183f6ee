// NLopt's derivative-based algorithms (LD_SLSQP, LD_MMA, LD_CCSAQ, LD_LBFGS,
// LD_AUGLAG, LD_AUGLAG_EQ, and the other LD_ names) over the unit box, with
// finite-difference gradients (optimize/finite_differences.h): every gradient
// NLopt asks for is one batch of n + 1 (forward) or 2n + 1 (central)
// candidates through the BatchEvaluator, so it uses every thread and rank.
//
// Constraints: the problem's equalities and inequalities (Evaluation's
// `equalities` and `inequalities`, normalized) go to NLopt as vector
// constraints for the algorithms that hold them (SLSQP and AUGLAG: both;
// MMA and CCSAQ: inequalities only, an equality is an error); with the other
// algorithms (LBFGS, ...) the objective is the cost with its smooth penalty.
// Constrained, the objective is cost - penalty.
//
// The result is the best point NLopt asked for (not a stencil point): the
// lowest objective among the feasible ones (largest violation <=
// 10 x constraint_tolerance), or, if none is, the one of lowest merit (the
// cost with the penalty), reported as `infeasible`. Its evaluation (with its
// parts) is recorded, so the result is the same after a resume.
//
// Checkpoint and resume: NLopt has no state to save, so every batch's
// results (the values and, for gradients, the derivatives NLopt received)
// are recorded as hex doubles with a fingerprint of x; a resume restarts
// NLopt from the start and answers its calls from the record until the
// record ends, then evaluates on: bitwise the path of an uninterrupted run.
//
// Options (beside `type: nlopt`): algorithm, local_algorithm (AUGLAG: an LD_
// or LN_ algorithm), ftol_rel (default 1e-6), ftol_abs, xtol_rel (default 0),
// xtol_abs, fd_step (default 1e-6, in the unit box), fd_scheme (forward or
// central), constraint_tolerance (default 1e-3, in the constraints' normalized
// units: tolerances, 1 cm/s, ...), max_gradients (0: no limit).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/finite_differences.h"
#include "optimize/optimizer.h"

namespace stride {

struct NloptGradientOptions {
    std::string algorithm;
    std::string localAlgorithm;
    double ftolRel = 1e-6;
    double ftolAbs = 0;
    double xtolRel = 0;
    double xtolAbs = 0;
    FiniteDifferenceOptions fd;
    double constraintTolerance = 1e-3;
    long maxGradients = 0;

    static bool handles(const std::string& algorithm);  // LD_*
    static NloptGradientOptions fromConfig(const Config& c);
};

class NloptGradientOptimizer : public Optimizer {
public:
    explicit NloptGradientOptimizer(NloptGradientOptions options, std::optional<Config> origin = std::nullopt);
    std::string name() const override { return "nlopt"; }
    std::string optionsText() const override;
    std::size_t candidatesPerBatch(std::size_t n) const override { return options_.fd.central ? 2 * n + 1 : n + 1; }
    OptimizationResult minimize(BatchEvaluator& evaluator, const RunSettings& settings) override;
    const NloptGradientOptions& options() const { return options_; }

private:
    struct Run;
    NloptGradientOptions options_;
    std::optional<Config> origin_;
};

}  // namespace stride
