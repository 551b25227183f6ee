// The runner problem as a CandidateEvaluator: x -> solution -> one simulated
// step -> measures -> weighted cost terms. Each worker thread owns one, with
// its own Simbody System (docs/simbody-notes.md).
#pragma once
#include <memory>

#include "optimize/constraint.h"
#include "optimize/cost_term.h"
#include "optimize/evaluator.h"
#include "optimize/experiment.h"

namespace stride {

class RunnerEvaluator : public CandidateEvaluator {
public:
    explicit RunnerEvaluator(const Experiment& e);
    Evaluation evaluate(const std::vector<double>& x) override;
    std::vector<std::string> partNames() const override;

    // Unweighted, unscaled term values of a solution (NaN for a failed step):
    // the job sets the "initial" scales from these at the start point.
    std::vector<double> rawValues(const Solution& s);
    const std::vector<std::unique_ptr<CostTerm>>& terms() const { return terms_; }

private:
    const Experiment& e_;
    std::unique_ptr<RunnerModel> model_;
    std::unique_ptr<StepSimulator> sim_;
    std::unique_ptr<ReferenceData> reference_;
    std::vector<std::unique_ptr<CostTerm>> terms_;
    ConstraintSet constraints_;
    MeasureOptions measureOptions_;
};

}  // namespace stride
