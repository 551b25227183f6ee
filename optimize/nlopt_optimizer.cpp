#include "optimize/nlopt_optimizer.h"

#include <nlopt.hpp>

#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "optimize/checkpoint_io.h"
#include "optimize/option_reading.h"
#include "optimize/run_tracker.h"

namespace stride {

namespace {
bool known(const std::string& name) {
    return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0;
}
bool needsGradient(const std::string& name) {
    return name.size() > 2 && name[1] == 'D' && name[2] == '_';  // LD_*, GD_*
}
bool takesLocalOptimizer(const std::string& name) {
    return name.find("MLSL") != std::string::npos || name.find("AUGLAG") != std::string::npos;
}
nlopt::algorithm algorithmOf(const std::string& name) {
    return static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(name.c_str()));
}

void setTolerances(nlopt::opt& opt, const NloptOptions& o) {
    if (o.xtolRel > 0) opt.set_xtol_rel(o.xtolRel);
    if (o.xtolAbs > 0) opt.set_xtol_abs(o.xtolAbs);
    if (o.ftolRel > 0) opt.set_ftol_rel(o.ftolRel);
    if (o.ftolAbs > 0) opt.set_ftol_abs(o.ftolAbs);
}
}  // namespace

NloptOptions NloptOptions::fromConfig(const Config& c) {
    c.allowOnly({"type", "algorithm", "local_algorithm", "xtol_rel", "xtol_abs", "ftol_rel",
                 "ftol_abs", "stopval", "initial_step", "population"});
    NloptOptions o;
    o.algorithm = c.string("algorithm");
    if (!known(o.algorithm))
        c["algorithm"].fail("unknown NLopt algorithm '" + o.algorithm +
                            "' (use NLopt's name without NLOPT_, e.g. LN_BOBYQA, LN_SBPLX, GN_CRS2_LM)");
    if (needsGradient(o.algorithm))
        c["algorithm"].fail("'" + o.algorithm + "' needs gradients: of the derivative-based algorithms, the LD_ ones are offered (finite differences)");
    if (c.has("local_algorithm")) {
        o.localAlgorithm = c.string("local_algorithm");
        if (!takesLocalOptimizer(o.algorithm))
            c["local_algorithm"].fail("'" + o.algorithm + "' takes no local optimizer");
        if (!known(o.localAlgorithm) || o.localAlgorithm.rfind("LN_", 0) != 0)
            c["local_algorithm"].fail("expected a derivative-free local NLopt algorithm (LN_...), found '" +
                                      o.localAlgorithm + "'");
    } else if (takesLocalOptimizer(o.algorithm)) {
        // Required even where NLopt has a default: NLopt 2.7.1 crashes making
        // GN_MLSL's default local optimizer (measured).
        c.failAt("local_algorithm", "'" + o.algorithm + "' needs a local_algorithm (e.g. LN_BOBYQA)");
    }
    o.xtolRel = option::nonNegativeNumber(c, "xtol_rel", o.xtolRel);
    o.xtolAbs = option::nonNegativeNumber(c, "xtol_abs", o.xtolAbs);
    o.ftolRel = option::nonNegativeNumber(c, "ftol_rel", o.ftolRel);
    o.ftolAbs = option::nonNegativeNumber(c, "ftol_abs", o.ftolAbs);
    o.stopval = c.number("stopval", o.stopval);
    o.initialStep = option::positiveNumber(c, "initial_step", o.initialStep);
    if (c.has("initial_step") && o.initialStep > 1) c["initial_step"].fail("must not exceed 1 (the box width)");
    o.population = option::integerAtLeast(c, "population", o.population, 1);
    return o;
}

NloptOptimizer::NloptOptimizer(NloptOptions options, std::optional<Config> origin)
    : options_(std::move(options)), origin_(std::move(origin)) {
    const auto& o = options_;
    if (!known(o.algorithm) || needsGradient(o.algorithm) ||
        takesLocalOptimizer(o.algorithm) == o.localAlgorithm.empty())
        throw std::invalid_argument("NloptOptimizer: unusable algorithm '" + o.algorithm +
                                    "' (or local algorithm '" + o.localAlgorithm + "')");
    if (!(o.xtolRel >= 0 && o.xtolAbs >= 0 && o.ftolRel >= 0 && o.ftolAbs >= 0 &&
          o.initialStep >= 0 && o.population >= 0))
        throw std::invalid_argument("NloptOptimizer: option out of range");
}

std::string NloptOptimizer::optionsText() const {
    const auto& o = options_;
    std::ostringstream s;
    s << "algorithm=" << o.algorithm << " local_algorithm=" << o.localAlgorithm
      << " xtol_rel=" << formatDouble(o.xtolRel) << " xtol_abs=" << formatDouble(o.xtolAbs)
      << " ftol_rel=" << formatDouble(o.ftolRel) << " ftol_abs=" << formatDouble(o.ftolAbs)
      << " stopval=" << formatDouble(o.stopval) << " initial_step=" << formatDouble(o.initialStep)
      << " population=" << o.population;
    return s.str();
}

struct NloptOptimizer::Run {
    Run(BatchEvaluator& e, const RunSettings& s) : evaluator(e), settings(s), tracker(s) {}
    BatchEvaluator& evaluator;
    const RunSettings& settings;
    RunTracker tracker;
    NloptOptimizer* self = nullptr;
    std::size_t n = 0;
    std::uint64_t seed = 0;
    std::vector<double> start;
    // Every evaluation of the run in NLopt's order: its cost and x's fingerprint.
    std::vector<double> costs;
    std::vector<std::string> fingerprints;
    std::size_t answered = 0;  // calls of NLopt answered so far (replayed or evaluated)
    std::optional<StopReason> stop;
    std::exception_ptr error;
    std::vector<std::vector<double>> batch{1};
    std::vector<Evaluation> results;
};

std::string NloptOptimizer::checkpointText(const Run& r) const {
    return composeCheckpoint(*this, r.n, r.tracker, [&](YAML::Emitter& out) {
        out << YAML::Key << "seed" << YAML::Value << std::to_string(r.seed);
        out << YAML::Key << "start" << YAML::Value;
        emitDoubles(out, r.start);
        out << YAML::Key << "history_costs" << YAML::Value;
        emitDoubles(out, r.costs);
        out << YAML::Key << "history_fingerprints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const auto& f : r.fingerprints) out << f;
        out << YAML::EndSeq;
    });
}

double NloptOptimizer::evaluateOne(Run& r, const std::vector<double>& x) {
    if (r.answered < r.costs.size()) {  // replaying the checkpointed history
        if (fingerprint(x) != r.fingerprints[r.answered])
            throw std::runtime_error("NLopt resume: the replay asked for another candidate than the "
                                     "checkpoint recorded at evaluation " + std::to_string(r.answered + 1) +
                                     " (different NLopt build or options?)");
        return r.costs[r.answered++];
    }
    if (auto stop = r.tracker.stopBefore(1)) {
        r.stop = stop;
        throw nlopt::forced_stop();
    }
    r.batch[0] = x;
    r.evaluator.evaluate(r.batch, r.results);
    if (r.results.size() != 1) throw std::logic_error("the evaluator returned no result");
    r.tracker.record(r.batch, r.results);
    const double cost = sanitizedCost(r.results[0].cost);
    r.costs.push_back(cost);
    r.fingerprints.push_back(fingerprint(x));
    ++r.answered;
    if (r.tracker.checkpointDue()) {
        r.settings.checkpoint.write(checkpointText(r));
        r.tracker.checkpointTaken();
    }
    r.tracker.reportProgress(false);
    return cost;
}

double NloptOptimizer::objective(unsigned n, const double* x, double* /*grad*/, void* data) {
    Run& r = *static_cast<Run*>(data);
    try {
        return r.self->evaluateOne(r, std::vector<double>(x, x + n));
    } catch (const nlopt::forced_stop&) {
        throw;
    } catch (...) {
        // NLopt's wrapper would turn any exception into a bare "nlopt failure":
        // keep ours and rethrow it after NLopt has stopped.
        r.error = std::current_exception();
        throw nlopt::forced_stop();
    }
}

OptimizationResult NloptOptimizer::minimize(BatchEvaluator& evaluator, const RunSettings& settings) {
    Run r(evaluator, settings);
    r.self = this;
    if (settings.resume) {
        const CheckpointContents c = openCheckpoint(*settings.resume, *this, settings.start);
        r.n = c.dimension;
        r.tracker.load(c.run, r.n);
        r.seed = readUnsigned(c.state["seed"]);
        r.start = readDoubles(c.state["start"], r.n);
        r.costs = readDoubles(c.state["history_costs"]);
        const Config fps = c.state["history_fingerprints"];
        if (!fps.isSequence() || fps.size() != r.costs.size())
            fps.fail("expected one fingerprint per cost");
        for (std::size_t i = 0; i < fps.size(); ++i) r.fingerprints.push_back(fps.at(i).asString());
        if (static_cast<std::int64_t>(r.costs.size()) != r.tracker.evaluations())
            c.state["history_costs"].fail("the history does not match run.evaluations");
    } else {
        checkUnitBoxPoint(settings.start, "the start point");
        r.n = settings.start.size();
        r.seed = settings.seed;
        r.start = settings.start;
    }

    const auto& o = options_;
    nlopt::opt opt(algorithmOf(o.algorithm), static_cast<unsigned>(r.n));
    opt.set_lower_bounds(0.0);
    opt.set_upper_bounds(1.0);
    setTolerances(opt, o);
    if (std::isfinite(o.stopval)) opt.set_stopval(o.stopval);
    if (o.initialStep > 0) opt.set_initial_step(o.initialStep);
    if (o.population > 0) opt.set_population(static_cast<unsigned>(o.population));
    if (!o.localAlgorithm.empty()) {
        nlopt::opt local(algorithmOf(o.localAlgorithm), static_cast<unsigned>(r.n));
        setTolerances(local, o);
        opt.set_local_optimizer(local);
    }
    opt.set_min_objective(&NloptOptimizer::objective, &r);

    std::vector<double> x = r.start;
    double fx = 0;
    StopReason reason = StopReason::Converged;
    std::string detail;
    nlopt::srand(static_cast<unsigned long>(r.seed));  // same seed, same path on replay
    try {
        const nlopt::result res = opt.optimize(x, fx);
        detail = std::string("NLopt: ") + nlopt_result_to_string(static_cast<nlopt_result>(res));
        if (res == nlopt::STOPVAL_REACHED) reason = StopReason::TargetReached;
        if (res == nlopt::MAXEVAL_REACHED) reason = StopReason::MaxEvaluations;
        if (res == nlopt::MAXTIME_REACHED) reason = StopReason::MaxTime;
    } catch (const nlopt::roundoff_limited&) {
        // Thrown after convergence when round-off limits further progress: the
        // best point so far is the result.
        detail = "NLopt: ROUNDOFF_LIMITED (converged as far as round-off allows)";
    } catch (const nlopt::forced_stop&) {
        if (r.error) std::rethrow_exception(r.error);
        reason = r.stop.value_or(StopReason::Interrupted);
    } catch (const std::invalid_argument& e) {
        if (r.error) std::rethrow_exception(r.error);
        const std::string what = std::string("NLopt rejected the settings: ") + e.what();
        if (origin_) origin_->failAt("algorithm", what);
        throw std::invalid_argument(what);
    } catch (...) {
        if (r.error) std::rethrow_exception(r.error);
        throw;
    }
    if (r.error) std::rethrow_exception(r.error);
    if (settings.checkpoint.write) settings.checkpoint.write(checkpointText(r));
    r.tracker.reportProgress(true);
    return r.tracker.result(reason, detail);
}

}  // namespace stride
