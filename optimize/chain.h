// A chain of optimizers in one run: `optimizer:` as a list of stages, e.g.
//   optimizer:
//     - {type: cmaes, sigma0: 0.01, budget: {evaluations: 20000}}
//     - {type: nlopt, algorithm: LD_SLSQP, ftol_rel: 1e-4}
// Each stage starts from the best point of the stage before (the first from
// the run's start) and ends by its own stop rules, its own `budget:`
// (evaluations of that stage) or the run's budget, whichever comes first.
// The stages share the run's evaluator, so history.csv is one table over the
// whole chain. The result is the last stage's (a constrained stage's
// feasible point), with the evaluations of all stages.
//
// Checkpoint: the stage under way, the start it got, and that stage's own
// checkpoint text inside; a resume continues inside the stage.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/optimizer.h"

namespace stride {

struct ChainStage {
    std::unique_ptr<Optimizer> optimizer;
    std::int64_t maxEvaluations = 0;  // 0: no stage limit
};

class ChainOptimizer : public Optimizer {
public:
    explicit ChainOptimizer(std::vector<ChainStage> stages);
    std::string name() const override { return "chain"; }
    std::string optionsText() const override;
    std::size_t candidatesPerBatch(std::size_t n) const override;
    std::size_t firstBatchSize(std::size_t n) const override { return stages_.front().optimizer->firstBatchSize(n); }
    OptimizationResult minimize(BatchEvaluator& evaluator, const RunSettings& settings) override;

private:
    std::vector<ChainStage> stages_;
};

}  // namespace stride
