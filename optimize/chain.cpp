#include "optimize/chain.h"

#include <algorithm>
#include <stdexcept>

#include "optimize/checkpoint_io.h"
#include "optimize/run_tracker.h"

namespace stride {

namespace {
// Passes batches on and counts them for the chain's tracker.
class Counting : public BatchEvaluator {
public:
    Counting(BatchEvaluator& inner, RunTracker& tracker) : inner_(inner), tracker_(tracker) {}
    void evaluate(const std::vector<std::vector<double>>& xs, std::vector<Evaluation>& out) override {
        inner_.evaluate(xs, out);
        tracker_.record(xs, out);
    }
    int concurrency() const override { return inner_.concurrency(); }
    std::vector<std::string> partNames() const override { return inner_.partNames(); }

private:
    BatchEvaluator& inner_;
    RunTracker& tracker_;
};
}  // namespace

ChainOptimizer::ChainOptimizer(std::vector<ChainStage> stages) : stages_(std::move(stages)) {
    if (stages_.empty()) throw std::invalid_argument("a chain needs at least one stage");
}

std::string ChainOptimizer::optionsText() const {
    std::string s;
    for (std::size_t k = 0; k < stages_.size(); ++k)
        s += (k ? " | " : "") + stages_[k].optimizer->name() + " " + stages_[k].optimizer->optionsText() +
             " stage_evaluations=" + std::to_string(stages_[k].maxEvaluations);
    return s;
}

std::size_t ChainOptimizer::candidatesPerBatch(std::size_t n) const {
    std::size_t m = 1;
    for (const auto& s : stages_) m = std::max(m, s.optimizer->candidatesPerBatch(n));
    return m;
}

OptimizationResult ChainOptimizer::minimize(BatchEvaluator& evaluator, const RunSettings& settings) {
    RunTracker tracker(settings);
    std::size_t n = settings.start.size();
    std::size_t stage = 0;
    std::int64_t stageStartEvaluations = 0;  // the chain's count when the stage began
    std::vector<double> stageStart = settings.start;
    std::optional<Config> innerResume;
    if (settings.resume) {
        const CheckpointContents c = openCheckpoint(*settings.resume, *this, settings.start);
        n = c.dimension;
        tracker.load(c.run, n);
        stage = static_cast<std::size_t>(readInt(c.state["stage"]));
        if (stage >= stages_.size()) c.state["stage"].fail("no such stage");
        stageStartEvaluations = readInt(c.state["stage_start_evaluations"]);
        stageStart = readDoubles(c.state["stage_start"], n);
        if (c.state.has("inner"))
            innerResume = Config::loadString(c.state.string("inner"), settings.resume->file() + " (stage " +
                                                                          std::to_string(stage + 1) + ")");
    } else {
        checkUnitBoxPoint(settings.start, "the start point");
    }
    Counting counting(evaluator, tracker);
    OptimizationResult last;
    for (; stage < stages_.size(); ++stage) {
        Optimizer& opt = *stages_[stage].optimizer;
        RunSettings rs;
        rs.start = stageStart;
        rs.seed = settings.seed + stage;
        rs.targetCost = settings.targetCost;
        rs.onProgress = settings.onProgress;
        rs.progressEverySeconds = settings.progressEverySeconds;
        rs.interrupt = settings.interrupt;
        // The stage's budget: its own evaluations, within what the run has left.
        rs.budget.maxSeconds = settings.budget.maxSeconds;
        std::int64_t limit = stages_[stage].maxEvaluations;
        if (settings.budget.maxEvaluations > 0) {
            const std::int64_t left = settings.budget.maxEvaluations - stageStartEvaluations;
            limit = limit > 0 ? std::min(limit, left) : left;
        }
        rs.budget.maxEvaluations = limit;
        rs.checkpoint.everyEvaluations = settings.checkpoint.everyEvaluations;
        rs.checkpoint.everySeconds = settings.checkpoint.everySeconds;
        if (settings.checkpoint.write) {
            rs.checkpoint.write = [&, stage](const std::string& inner) {
                settings.checkpoint.write(composeCheckpoint(*this, n, tracker, [&](YAML::Emitter& out) {
                    out << YAML::Key << "stage" << YAML::Value << stage;
                    out << YAML::Key << "stage_start_evaluations" << YAML::Value;
                    emitInt(out, stageStartEvaluations);
                    out << YAML::Key << "stage_start" << YAML::Value;
                    emitDoubles(out, stageStart);
                    out << YAML::Key << "inner" << YAML::Value << YAML::Literal << inner;
                }));
            };
        }
        rs.resume = innerResume;
        innerResume.reset();
        last = opt.minimize(counting, rs);
        if (settings.onProgress) tracker.reportProgress(true);
        // The next stage follows a stage that converged or used its own
        // budget; any other stop (the run's budget, time, interrupt) ends the chain.
        const std::int64_t own = stages_[stage].maxEvaluations;
        const bool ownLimit = own > 0 && (settings.budget.maxEvaluations <= 0 ||
                                          own < settings.budget.maxEvaluations - stageStartEvaluations);
        const bool goOn = last.reason == StopReason::Converged || (last.reason == StopReason::MaxEvaluations && ownLimit);
        if (!goOn || stage + 1 == stages_.size() || last.bestX.empty()) break;
        stageStart = last.bestX;
        stageStartEvaluations = tracker.evaluations();
    }
    OptimizationResult r = last;
    r.evaluations = tracker.evaluations();
    r.detail = "stage " + std::to_string(std::min(stage, stages_.size() - 1) + 1) + " of " +
               std::to_string(stages_.size()) + " (" + stages_[std::min(stage, stages_.size() - 1)].optimizer->name() +
               "): " + last.detail;
    return r;
}

}  // namespace stride
