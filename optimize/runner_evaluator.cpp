#include "optimize/runner_evaluator.h"

#include <cmath>

namespace stride {

RunnerEvaluator::RunnerEvaluator(const Experiment& e) : e_(e), constraints_(e.constraints) {
    model_ = RunnerModel::build(e.model);
    sim_ = std::make_unique<StepSimulator>(*model_, settingsFor(*model_, e.simulation));
    if (!e.referencePath.empty()) {
        reference_ = std::make_unique<ReferenceData>(ReferenceData::load(e.referencePath));
        measureOptions_.reference = reference_.get();
    }
    for (std::size_t i = 0; i < e.costTerms.size(); ++i) {
        terms_.push_back(makeCostTerm(e.costTerms[i]));
        if (terms_.back()->needsReference() && !reference_)
            e.costTerms[i].fail("this objective needs a `reference:` file in the experiment");
        if (terms_.back()->scaleFromInitial() && i < e.costScales.size())
            terms_.back()->setScaleFromInitial(e.costScales[i]);
    }
}

std::vector<std::string> RunnerEvaluator::partNames() const {
    std::vector<std::string> names;
    for (const auto& t : terms_) names.push_back(t->name());
    if (!constraints_.empty()) names.push_back("constraints");
    names.push_back("failure");
    return names;
}

std::vector<double> RunnerEvaluator::rawValues(const Solution& s) {
    const StepResult step = sim_->simulate(s, Detail::Cost);
    std::vector<double> out(terms_.size(), std::nan(""));
    if (!step.ok()) return out;
    const bool full = sim_->settings().fullStride;
    const StrideTable table = buildStrideTable(*model_, step, s.strideDuration, full);
    const Measures m = computeMeasures(*model_, step, s.strideDuration, full, table, measureOptions_);
    const CostContext ctx{*model_, s, step, table, m, reference_.get()};
    for (std::size_t i = 0; i < terms_.size(); ++i) out[i] = terms_[i]->value(ctx);
    return out;
}

Evaluation RunnerEvaluator::evaluate(const std::vector<double>& x) {
    const Solution s = e_.variables.decode(x, e_.start);
    Evaluation ev;
    const std::size_t nTerms = terms_.size() + (constraints_.empty() ? 0 : 1);
    ev.parts.assign(nTerms + 1, 0.0);
    const StepResult step = sim_->simulate(s, Detail::Cost);
    if (!step.ok()) {
        constraints_.failed(ev.equalities, ev.inequalities, 1e3);
        // A failure ranks by how early it failed, above any completed step.
        const double reached = step.targetTime > 0 ? std::min(1.0, step.endTime / step.targetTime) : 0;
        ev.status = static_cast<int>(step.status);
        ev.cost = e_.failure.base + e_.failure.perMissingFraction * (1 - reached);
        ev.parts.back() = ev.cost;
        return ev;
    }
    const bool full = sim_->settings().fullStride;
    const StrideTable table = buildStrideTable(*model_, step, s.strideDuration, full);
    const Measures m = computeMeasures(*model_, step, s.strideDuration, full, table, measureOptions_);
    const CostContext ctx{*model_, s, step, table, m, reference_.get()};
    double cost = 0;
    for (std::size_t i = 0; i < terms_.size(); ++i) {
        const double v = terms_[i]->weighted(ctx);
        ev.parts[i] = v;
        cost += v;
    }
    if (!constraints_.empty()) {
        constraints_.evaluate(ctx, ev.equalities, ev.inequalities, ev.penalty);
        ev.parts[terms_.size()] = ev.penalty;
        cost += ev.penalty;
    }
    if (!std::isfinite(cost)) {
        ev.status = static_cast<int>(StepStatus::NonFinite);
        cost = e_.failure.base;
        ev.parts.back() = cost;
    } else {
        cost = belowFailures(cost, e_.failure);  // the parts stay as computed
    }
    ev.cost = cost;
    return ev;
}

}  // namespace stride
