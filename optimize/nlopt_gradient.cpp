#include "optimize/nlopt_gradient.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "optimize/checkpoint_io.h"
#include "optimize/option_reading.h"
#include "optimize/run_tracker.h"

namespace stride {

namespace {
bool known(const std::string& name) { return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0; }
nlopt::algorithm algorithmOf(const std::string& name) {
    return static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(name.c_str()));
}
bool holdsEqualities(const std::string& a) { return a == "LD_SLSQP" || a.rfind("LD_AUGLAG", 0) == 0; }
bool holdsInequalities(const std::string& a) {
    return holdsEqualities(a) || a == "LD_MMA" || a == "LD_CCSAQ";
}
bool takesLocal(const std::string& a) { return a.rfind("LD_AUGLAG", 0) == 0 || a.find("MLSL") != std::string::npos; }

std::string hexOf(const std::vector<double>& v) {
    std::string s;
    char buf[40];
    for (double d : v) {
        std::snprintf(buf, sizeof buf, "%a ", d);
        s += buf;
    }
    return s;
}
std::vector<double> doublesOfHex(const std::string& s) {
    std::vector<double> v;
    const char* p = s.c_str();
    char* end = nullptr;
    for (;;) {
        const double d = std::strtod(p, &end);
        if (end == p) break;
        v.push_back(d);
        p = end;
    }
    return v;
}
}  // namespace

bool NloptGradientOptions::handles(const std::string& a) { return a.rfind("LD_", 0) == 0 && known(a); }

NloptGradientOptions NloptGradientOptions::fromConfig(const Config& c) {
    c.allowOnly({"type", "algorithm", "local_algorithm", "ftol_rel", "ftol_abs", "xtol_rel", "xtol_abs", "fd_step",
                 "fd_scheme", "constraint_tolerance", "max_gradients", "budget"});
    NloptGradientOptions o;
    o.algorithm = c.string("algorithm");
    if (!handles(o.algorithm)) c["algorithm"].fail("unknown derivative-based NLopt algorithm '" + o.algorithm + "'");
    if (c.has("local_algorithm")) {
        o.localAlgorithm = c.string("local_algorithm");
        if (!takesLocal(o.algorithm)) c["local_algorithm"].fail("'" + o.algorithm + "' takes no local optimizer");
        if (!known(o.localAlgorithm) || (o.localAlgorithm.rfind("LD_", 0) != 0 && o.localAlgorithm.rfind("LN_", 0) != 0))
            c["local_algorithm"].fail("expected a local NLopt algorithm (LD_... or LN_...), found '" +
                                      o.localAlgorithm + "'");
    } else if (takesLocal(o.algorithm)) {
        c.failAt("local_algorithm", "'" + o.algorithm + "' needs a local_algorithm (e.g. LD_LBFGS or LD_MMA)");
    }
    o.ftolRel = option::nonNegativeNumber(c, "ftol_rel", o.ftolRel);
    o.ftolAbs = option::nonNegativeNumber(c, "ftol_abs", o.ftolAbs);
    o.xtolRel = option::nonNegativeNumber(c, "xtol_rel", o.xtolRel);
    o.xtolAbs = option::nonNegativeNumber(c, "xtol_abs", o.xtolAbs);
    o.fd.step = option::numberBetween(c, "fd_step", o.fd.step, 0, 0.25);
    o.fd.central = option::choice(c, "fd_scheme", "forward", {"forward", "central"}) == "central";
    o.constraintTolerance = option::positiveNumber(c, "constraint_tolerance", o.constraintTolerance);
    o.maxGradients = option::integerAtLeast(c, "max_gradients", 0, 0);
    if (o.ftolRel == 0 && o.ftolAbs == 0 && o.xtolRel == 0 && o.xtolAbs == 0 && o.maxGradients == 0)
        c.failAt("ftol_rel", "give a stop rule (ftol_rel, ftol_abs, xtol_rel, xtol_abs or max_gradients)");
    return o;
}

NloptGradientOptimizer::NloptGradientOptimizer(NloptGradientOptions options, std::optional<Config> origin)
    : options_(std::move(options)), origin_(std::move(origin)) {
    if (!NloptGradientOptions::handles(options_.algorithm))
        throw std::invalid_argument("NloptGradientOptimizer: not an LD_ algorithm: " + options_.algorithm);
    if (takesLocal(options_.algorithm) == options_.localAlgorithm.empty())
        throw std::invalid_argument("NloptGradientOptimizer: local algorithm given exactly for AUGLAG and MLSL");
}

std::string NloptGradientOptimizer::optionsText() const {
    const auto& o = options_;
    std::ostringstream s;
    s << "algorithm=" << o.algorithm << " local_algorithm=" << o.localAlgorithm << " ftol_rel="
      << formatDouble(o.ftolRel) << " ftol_abs=" << formatDouble(o.ftolAbs) << " xtol_rel=" << formatDouble(o.xtolRel)
      << " xtol_abs=" << formatDouble(o.xtolAbs) << " fd_step=" << formatDouble(o.fd.step)
      << " fd_scheme=" << (o.fd.central ? "central" : "forward")
      << " constraint_tolerance=" << formatDouble(o.constraintTolerance) << " max_gradients=" << o.maxGradients;
    return s.str();
}

// What NLopt received at one point: values, and derivatives when asked.
struct Point {
    std::vector<double> x;
    bool hasGradient = false;
    PointValues values;
    std::vector<double> gradient;                    // objective, n
    std::vector<std::vector<double>> eqJac, inJac;  // m x n
};

struct NloptGradientOptimizer::Run {
    Run(BatchEvaluator& e, const RunSettings& s) : evaluator(e), settings(s), tracker(s) {}
    BatchEvaluator& evaluator;
    const RunSettings& settings;
    RunTracker tracker;
    const NloptGradientOptions* o = nullptr;
    const NloptGradientOptimizer* self = nullptr;
    std::size_t n = 0;
    bool constrained = false;  // the algorithm holds the problem's constraints
    std::vector<double> start;
    // The record: per batch, x's fingerprint, whether a gradient, the values.
    std::vector<std::string> recordFingerprints, recordValues;
    std::vector<int> recordGradient;
    std::size_t answered = 0;
    Point cache;
    bool haveCache = false;
    std::optional<StopReason> stop;
    std::exception_ptr error;
    long gradients = 0;
    // The best point NLopt asked for, by (feasible, objective) and by merit.
    Point bestFeasible, bestMerit;
    bool haveFeasible = false, haveMerit = false;
    double bestMeritValue = 0;
    std::size_t mEq = 0, mIn = 0;
};

namespace {
std::vector<double> flatten(const Point& p) {
    const Evaluation& e = p.values.evaluation;
    std::vector<double> v{p.values.objective, static_cast<double>(p.values.status), e.cost, e.penalty,
                          static_cast<double>(e.parts.size())};
    v.insert(v.end(), e.parts.begin(), e.parts.end());
    v.insert(v.end(), p.values.equalities.begin(), p.values.equalities.end());
    v.insert(v.end(), p.values.inequalities.begin(), p.values.inequalities.end());
    if (p.hasGradient) {
        v.insert(v.end(), p.gradient.begin(), p.gradient.end());
        for (const auto& r : p.eqJac) v.insert(v.end(), r.begin(), r.end());
        for (const auto& r : p.inJac) v.insert(v.end(), r.begin(), r.end());
    }
    return v;
}
// The constraint count of a recorded gradient batch (the first record is one).
std::size_t constraintCountOf(const std::vector<double>& v, std::size_t n) {
    if (v.size() < 5) throw std::runtime_error("NLopt resume: a recorded batch is too short");
    const std::size_t parts = static_cast<std::size_t>(v[4]);
    return (v.size() - 5 - parts - n) / (1 + n);
}
Point unflatten(const std::vector<double>& v, const std::vector<double>& x, bool gradient, std::size_t mEq,
                std::size_t mIn) {
    const std::size_t n = x.size();
    if (v.size() < 5) throw std::runtime_error("NLopt resume: a recorded batch is too short");
    const std::size_t parts = static_cast<std::size_t>(v[4]);
    const std::size_t need = 5 + parts + mEq + mIn + (gradient ? n * (1 + mEq + mIn) : 0);
    if (v.size() != need) throw std::runtime_error("NLopt resume: a recorded batch has the wrong size");
    Point p;
    p.x = x;
    p.hasGradient = gradient;
    Evaluation& e = p.values.evaluation;
    std::size_t k = 0;
    p.values.objective = v[k++];
    p.values.status = static_cast<int>(v[k++]);
    e.cost = v[k++];
    e.penalty = v[k++];
    e.status = p.values.status;
    ++k;
    e.parts.assign(v.begin() + k, v.begin() + k + parts);
    k += parts;
    p.values.equalities.assign(v.begin() + k, v.begin() + k + mEq);
    k += mEq;
    p.values.inequalities.assign(v.begin() + k, v.begin() + k + mIn);
    k += mIn;
    e.equalities = p.values.equalities;
    e.inequalities = p.values.inequalities;
    if (gradient) {
        p.gradient.assign(v.begin() + k, v.begin() + k + n);
        k += n;
        for (std::size_t j = 0; j < mEq; ++j, k += n) p.eqJac.emplace_back(v.begin() + k, v.begin() + k + n);
        for (std::size_t j = 0; j < mIn; ++j, k += n) p.inJac.emplace_back(v.begin() + k, v.begin() + k + n);
    }
    return p;
}
double largestViolation(const PointValues& v) {
    double w = 0;
    for (double e : v.equalities) w = std::max(w, std::fabs(e));
    for (double c : v.inequalities) w = std::max(w, c);
    return w;
}
double merit(const PointValues& v) { return sanitizedCost(v.evaluation.cost); }
}  // namespace

OptimizationResult NloptGradientOptimizer::minimize(BatchEvaluator& evaluator, const RunSettings& settings) {
    Run r(evaluator, settings);
    r.o = &options_;
    r.self = this;
    const std::string& alg = options_.algorithm;
    r.constrained = holdsInequalities(alg);
    if (settings.resume) {
        const CheckpointContents c = openCheckpoint(*settings.resume, *this, settings.start);
        r.n = c.dimension;
        r.tracker.load(c.run, r.n);
        r.start = readDoubles(c.state["start"], r.n);
        const Config recs = c.state["records"];
        if (!recs.isSequence()) recs.fail("expected a list of records");
        for (std::size_t i = 0; i < recs.size(); ++i) {
            const Config rec = recs.at(i);
            r.recordFingerprints.push_back(rec.string("x"));
            r.recordGradient.push_back(static_cast<int>(rec.integer("gradient")));
            r.recordValues.push_back(rec.string("values"));
        }
    } else {
        checkUnitBoxPoint(settings.start, "the start point");
        r.n = settings.start.size();
        r.start = settings.start;
    }

    auto checkpointText = [&]() {
        return composeCheckpoint(*this, r.n, r.tracker, [&](YAML::Emitter& out) {
            out << YAML::Key << "start" << YAML::Value;
            emitDoubles(out, r.start);
            out << YAML::Key << "equalities" << YAML::Value << r.mEq;
            out << YAML::Key << "records" << YAML::Value << YAML::BeginSeq;
            for (std::size_t i = 0; i < r.recordFingerprints.size(); ++i)
                out << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << r.recordFingerprints[i]
                    << YAML::Key << "gradient" << YAML::Value << r.recordGradient[i] << YAML::Key << "values"
                    << YAML::Value << YAML::DoubleQuoted << r.recordValues[i] << YAML::EndMap;
            out << YAML::EndSeq;
        });
    };

    // The values (and derivatives) at x: from the cache, the record, or a batch.
    auto pointAt = [&](const std::vector<double>& x, bool gradient) -> const Point& {
        if (r.haveCache && r.cache.x == x && (r.cache.hasGradient || !gradient)) return r.cache;
        Point p;
        if (r.answered < r.recordFingerprints.size()) {
            if (r.recordFingerprints[r.answered] != fingerprint(x) || (r.recordGradient[r.answered] != 0) != gradient)
                throw std::runtime_error("NLopt resume: the replay asked for another point than the checkpoint "
                                         "recorded at batch " + std::to_string(r.answered + 1) +
                                         " (different NLopt build or options?)");
            if (r.answered == 0) {
                // The first record (a gradient) fixes the constraint counts.
                const std::size_t m = constraintCountOf(doublesOfHex(r.recordValues[0]), r.n);
                const Config counts = (*settings.resume)["state"];
                r.mEq = static_cast<std::size_t>(counts.integer("equalities"));
                if (r.mEq > m) counts["equalities"].fail("more equalities than recorded values");
                r.mIn = m - r.mEq;
            }
            p = unflatten(doublesOfHex(r.recordValues[r.answered]), x, gradient, r.mEq, r.mIn);
            ++r.answered;
        } else {
            const std::size_t size = gradient ? candidatesPerBatch(r.n) : 1;
            if (auto stop = r.tracker.stopBefore(size)) {
                r.stop = stop;
                throw nlopt::forced_stop();
            }
            if (gradient && r.o->maxGradients > 0 && r.gradients >= r.o->maxGradients) {
                r.stop = StopReason::Converged;
                throw nlopt::forced_stop();
            }
            p.x = x;
            p.hasGradient = gradient;
            if (gradient) {
                const Stencil s = makeStencil(x, r.o->fd);
                std::vector<Evaluation> results;
                r.evaluator.evaluate(s.points, results);
                r.tracker.record(s.points, results);
                const GradientResult g = differenceStencil(
                    s, results, r.o->fd, r.constrained, [&](const std::vector<std::vector<double>>& pts) {
                        std::vector<Evaluation> out;
                        r.evaluator.evaluate(pts, out);
                        r.tracker.record(pts, out);
                        return out;
                    });
                p.values = g.at;
                p.gradient = g.objectiveGradient;
                p.eqJac = g.equalityJacobian;
                p.inJac = g.inequalityJacobian;
            } else {
                std::vector<std::vector<double>> xs{x};
                std::vector<Evaluation> results;
                r.evaluator.evaluate(xs, results);
                r.tracker.record(xs, results);
                p.values = pointValuesOf(results.at(0), r.constrained);
            }
            if (r.recordFingerprints.empty()) {
                r.mEq = p.values.equalities.size();
                r.mIn = p.values.inequalities.size();
            }
            if (p.values.equalities.size() != r.mEq || p.values.inequalities.size() != r.mIn)
                throw std::runtime_error("the problem's constraint count changed between candidates");
            r.recordFingerprints.push_back(fingerprint(x));
            r.recordGradient.push_back(gradient ? 1 : 0);
            r.recordValues.push_back(hexOf(flatten(p)));
            ++r.answered;
            if (r.tracker.checkpointDue()) {
                settings.checkpoint.write(checkpointText());
                r.tracker.checkpointTaken();
            }
            r.tracker.reportProgress(false);
        }
        if (gradient) ++r.gradients;
        // The best so far among the points NLopt asked for.
        const double viol = largestViolation(p.values);
        const bool feasible = p.values.status == 0 && viol <= 10 * r.o->constraintTolerance;
        if (feasible && (!r.haveFeasible || p.values.objective < r.bestFeasible.values.objective)) {
            r.bestFeasible = p;
            r.haveFeasible = true;
        }
        if (!r.haveMerit || merit(p.values) < r.bestMeritValue) {
            r.bestMerit = p;
            r.bestMeritValue = merit(p.values);
            r.haveMerit = true;
        }
        r.cache = std::move(p);
        r.haveCache = true;
        return r.cache;
    };

    auto guarded = [&](auto&& body) {
        try {
            body();
        } catch (const nlopt::forced_stop&) {
            throw;
        } catch (...) {
            r.error = std::current_exception();
            throw nlopt::forced_stop();
        }
    };
    struct Callbacks {
        std::function<double(unsigned, const double*, double*)> objective;
        std::function<void(unsigned, double*, unsigned, const double*, double*, bool)> constraints;
    } cb;
    cb.objective = [&](unsigned n, const double* x, double* grad) {
        double f = 0;
        guarded([&] {
            const Point& p = pointAt(std::vector<double>(x, x + n), grad != nullptr);
            f = p.values.objective;
            if (grad) std::copy(p.gradient.begin(), p.gradient.end(), grad);
        });
        return f;
    };
    cb.constraints = [&](unsigned m, double* result, unsigned n, const double* x, double* grad, bool eq) {
        guarded([&] {
            const Point& p = pointAt(std::vector<double>(x, x + n), grad != nullptr);
            const auto& v = eq ? p.values.equalities : p.values.inequalities;
            const auto& J = eq ? p.eqJac : p.inJac;
            for (unsigned i = 0; i < m; ++i) {
                result[i] = v[i];
                if (grad) std::copy(J[i].begin(), J[i].end(), grad + static_cast<std::size_t>(i) * n);
            }
        });
    };
    auto objectiveThunk = [](unsigned n, const double* x, double* grad, void* d) {
        return static_cast<Callbacks*>(d)->objective(n, x, grad);
    };
    auto eqThunk = [](unsigned m, double* res, unsigned n, const double* x, double* grad, void* d) {
        static_cast<Callbacks*>(d)->constraints(m, res, n, x, grad, true);
    };
    auto inThunk = [](unsigned m, double* res, unsigned n, const double* x, double* grad, void* d) {
        static_cast<Callbacks*>(d)->constraints(m, res, n, x, grad, false);
    };

    StopReason reason = StopReason::Converged;
    std::string detail;
    std::vector<double> x = r.start;
    try {
        // The start with its gradient first: it fixes the constraint counts.
        try {
            pointAt(r.start, true);
        } catch (const nlopt::forced_stop&) {
            if (r.error) std::rethrow_exception(r.error);
            throw;
        }
        if (r.constrained && r.mEq > 0 && !holdsEqualities(alg))
            throw std::invalid_argument("'" + alg + "' holds inequality constraints only, and the problem has " +
                                        std::to_string(r.mEq) +
                                        " equalities (use LD_SLSQP or LD_AUGLAG, or bands instead of targets)");
        nlopt::opt opt(algorithmOf(alg), static_cast<unsigned>(r.n));
        opt.set_lower_bounds(0.0);
        opt.set_upper_bounds(1.0);
        if (options_.ftolRel > 0) opt.set_ftol_rel(options_.ftolRel);
        if (options_.ftolAbs > 0) opt.set_ftol_abs(options_.ftolAbs);
        if (options_.xtolRel > 0) opt.set_xtol_rel(options_.xtolRel);
        if (options_.xtolAbs > 0) opt.set_xtol_abs(options_.xtolAbs);
        if (!options_.localAlgorithm.empty()) {
            nlopt::opt local(algorithmOf(options_.localAlgorithm), static_cast<unsigned>(r.n));
            if (options_.ftolRel > 0) local.set_ftol_rel(options_.ftolRel);
            if (options_.xtolRel > 0) local.set_xtol_rel(options_.xtolRel);
            opt.set_local_optimizer(local);
        }
        opt.set_min_objective(objectiveThunk, &cb);
        if (r.constrained && r.mEq > 0)
            opt.add_equality_mconstraint(eqThunk, &cb, std::vector<double>(r.mEq, options_.constraintTolerance));
        if (r.constrained && r.mIn > 0)
            opt.add_inequality_mconstraint(inThunk, &cb, std::vector<double>(r.mIn, options_.constraintTolerance));
        double fx = 0;
        try {
            const nlopt::result res = opt.optimize(x, fx);
            detail = std::string("NLopt: ") + nlopt_result_to_string(static_cast<nlopt_result>(res));
        } catch (const nlopt::roundoff_limited&) {
            detail = "NLopt: ROUNDOFF_LIMITED (converged as far as round-off allows)";
        } catch (const nlopt::forced_stop&) {
            throw;
        } catch (const std::runtime_error& e) {
            // NLOPT_FAILURE: for LBFGS, a line search that cannot progress (at
            // the optimum as far as the differences resolve it); the best point stands.
            if (r.error || std::string(e.what()) != "nlopt failure") throw;
            detail = "NLopt: FAILURE (no further progress along the search direction)";
        }
    } catch (const nlopt::forced_stop&) {
        if (r.error) std::rethrow_exception(r.error);
        reason = r.stop.value_or(StopReason::Interrupted);
        if (r.stop && *r.stop == StopReason::Converged) detail = "max_gradients reached";
        else detail = std::string("stopped: ") + toString(reason);
    } catch (const std::invalid_argument& e) {
        if (r.error) std::rethrow_exception(r.error);
        const std::string what = std::string("NLopt rejected the settings: ") + e.what();
        if (origin_) origin_->failAt("algorithm", what);
        throw std::invalid_argument(what);
    } catch (const std::exception&) {
        if (r.error) std::rethrow_exception(r.error);
        throw;
    }
    if (r.error) std::rethrow_exception(r.error);

    const bool anyConstraints = r.mEq + r.mIn > 0;
    const Point& chosen = r.haveFeasible ? r.bestFeasible : r.bestMerit;
    if (settings.checkpoint.write) settings.checkpoint.write(checkpointText());
    r.tracker.reportProgress(true);
    OptimizationResult result = r.tracker.result(reason, detail);
    if (!r.haveMerit) return result;  // nothing was evaluated
    // The chosen point and its evaluation (recorded with its parts, so the
    // same after a resume).
    result.bestX = chosen.x;
    result.bestEvaluation = chosen.values.evaluation;
    result.bestCost = sanitizedCost(chosen.values.evaluation.cost);
    result.infeasible = anyConstraints && !r.haveFeasible;

    // The convergence figures at the last gradient NLopt received (the cache
    // holds the last point; its gradient if it has one, else the chosen one's).
    const Point& g = r.cache.hasGradient ? r.cache : chosen;
    auto num = [](double v) { return formatDouble(v); };
    result.report.emplace_back("gradients", std::to_string(r.gradients));
    if (g.hasGradient) {
        double norm2 = 0;
        int lower = 0, upper = 0;
        for (std::size_t i = 0; i < r.n; ++i) {
            const double gi = g.gradient[i];
            const bool atLower = g.x[i] <= 1e-9, atUpper = g.x[i] >= 1 - 1e-9;
            lower += atLower;
            upper += atUpper;
            if ((atLower && gi > 0) || (atUpper && gi < 0)) continue;
            norm2 += gi * gi;
        }
        result.report.emplace_back("projected_gradient_norm", num(std::sqrt(norm2)));
        result.report.emplace_back("variables_at_lower_bound", std::to_string(lower));
        result.report.emplace_back("variables_at_upper_bound", std::to_string(upper));
    }
    if (anyConstraints) {
        result.report.emplace_back("constraints_held", r.constrained ? "true" : "false  # as a penalty");
        result.report.emplace_back("equality_constraints", std::to_string(r.mEq));
        result.report.emplace_back("inequality_constraints", std::to_string(r.mIn));
        result.report.emplace_back("constraint_tolerance", num(options_.constraintTolerance));
        const PointValues v = pointValuesOf(result.bestEvaluation, r.constrained);
        result.report.emplace_back("largest_constraint_violation", num(largestViolation(v)));
        int active = 0;
        for (double c : v.inequalities) active += c > -10 * options_.constraintTolerance;
        result.report.emplace_back("active_inequalities", std::to_string(active));
        result.report.emplace_back("feasible", result.infeasible ? "false" : "true");
    }
    return result;
}

}  // namespace stride
