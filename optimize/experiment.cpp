#include "optimize/experiment.h"

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <map>

#include "common/plugins.h"
#include "model/runner_model.h"
#include "optimize/constraint.h"
#include "optimize/cost_term.h"
#include "optimize/model_changes.h"
#include "optimize/option_reading.h"
#include "simulate/setting_bounds.h"

namespace stride {

Experiment Experiment::loadFile(const std::string& path, const SweepVariant* variant) {
    const Config c = Config::loadFile(path);
    c.allowOnly({"name", "description", "plugins", "model", "model_changes", "start", "start_excitations",
                 "start_excitation_scale", "reference", "variables", "cost", "constraints", "failure", "simulation",
                 "optimizer", "budget", "seed", "checkpoint", "sweep", "bound_rule"});
    // Built-in types first (the element types registered themselves when
    // stride_model was loaded), so that a plugin's type of the same name
    // replaces the built-in one; then the plugins, before any model or term is made.
    registerBuiltinCostTerms();
    loadEnvironmentPlugins();
    loadPlugins(c);
    Experiment e;
    e.file = path;
    e.name = c.string("name", "experiment");
    if (variant) {
        e.variant = variant->name;
        e.name += "/" + variant->name;
    }
    auto readable = [&](const std::string& key) {
        const std::string p = resolvePath(c.string(key), path);
        std::error_code ec;  // (no exception for an unreadable or overlong path)
        if (std::filesystem::is_directory(p, ec)) c[key].fail("'" + p + "' is a directory, not a file");
        if (!std::ifstream(p)) c[key].fail("cannot open the file '" + p + "'");
        return p;
    };
    if (variant && variant->hasStart) {
        const std::string p = resolvePath(variant->start.asString(), path);
        if (!std::ifstream(p)) variant->start.fail("cannot open the file '" + p + "'");
        e.start = Solution::loadFile(p);
    } else {
        e.start = Solution::loadFile(readable("start"));
    }
    e.modelPath = c.has("model") ? readable("model") : e.start.modelPath;
    const Config modelFile = Config::loadFile(e.modelPath);
    if (c.has("model_changes")) {
        e.model = modelFile.derived(applyModelChanges(modelFile, c["model_changes"]), "");
        e.modelChanged = true;
    } else {
        e.model = modelFile;
    }
    if (variant) {
        e.model = e.model.derived(applyModelChanges(e.model, variant->modelChanges), "");
        e.modelChanged = true;
    }
    // Checks the (changed) model now. A changed value has no line in the
    // model file: the error names the change that made it, in this file.
    std::unique_ptr<RunnerModel> model;
    try {
        model = RunnerModel::build(e.model);
    } catch (const InputError& err) {
        if (!e.modelChanged || err.file() != e.modelPath) throw;
        const Config where = variant ? variant->modelChanges : c["model_changes"];
        throw InputError(where.file(), where.line(), where.path(),
                         "the model after these changes is invalid: " + err.key() + ": " + err.reason());
    }
    if (c.has("start_excitations")) {
        const double u = c.inRange("start_excitations", 0, 1);
        for (const auto& g : model->channelNames()) e.start.excitations[g].assign(ControlValues::kNodes, u);
    }
    if (c.has("start_excitation_scale")) {
        // A continuation onto a weaker (or stronger) model: the start's
        // pattern with every node times a factor, clamped to [0, 1], so that
        // the muscles' forces start near the ones that made the step (study 3:
        // Fo x 0.84 -> x 0.7 from the half-aged to the aged model, 1.2054).
        // One number for every muscle, or a map muscle -> factor.
        const Config scale = c["start_excitation_scale"];
        if (c.has("start_excitations"))
            scale.fail("scales the start's pattern: not with start_excitations");
        const auto& names = model->channelNames();
        std::map<std::string, double> factors;
        if (scale.isMap()) {
            for (const auto& g : scale.keys()) {
                option::requireMuscle(scale[g], g, names);
                factors[g] = scale.positive(g);
            }
        } else {
            const double f = c.positive("start_excitation_scale");
            for (const auto& g : names) factors[g] = f;
        }
        for (const auto& [g, f] : factors)
            for (double& u : e.start.excitations[g]) u = std::clamp(u * f, 0.0, 1.0);
    }
    e.start.modelPath = e.modelPath;
    e.start.controlsFor(*model);  // excitations match the model's muscles
    Config variables = c["variables"];
    if (variant && variant->hasVariables) {
        // The variant's entries replace the experiment's whole entries of the
        // same key, or add to them; keys and values keep their own lines for
        // the error messages (a variant's error names the variant's line).
        if (!variables.isMap()) variables.fail("expected a map (a sweep variant changes its entries)");
        YAML::Node merged(YAML::NodeType::Map);
        for (const auto& kv : variables.node())
            if (!variant->variables.has(kv.first.Scalar())) merged.force_insert(kv.first, kv.second);
        for (const auto& kv : variant->variables.node()) merged.force_insert(kv.first, kv.second);
        variables = variables.derived(merged, variables.path());
    }
    e.variables = DesignVariables::parse(variables, e.start, model->channelNames());
    if (c.has("bound_rule")) {
        const Config r = c["bound_rule"];
        r.allowOnly({"variable", "threshold", "sd", "widen_sd", "max_repeats"});
        BoundRule& rule = e.boundRule;
        rule.enabled = true;
        rule.variable = r.string("variable");
        const long index = e.variables.indexOf(rule.variable);
        if (index < 0)
            r["variable"].fail("'" + rule.variable + "' is not a decision variable of this experiment "
                               "(e.g. trunk_velocity.x, stride_duration, initial_angle.trunk)");
        rule.index = static_cast<std::size_t>(index);
        if (!(e.variables.variables()[rule.index].upper > 0))
            r["variable"].fail("the rule compares the optimum with a fraction of the upper bound, "
                               "which must be positive");
        rule.threshold = r.has("threshold") ? r.inRange("threshold", 0.0, 1.0) : rule.threshold;
        if (!(rule.threshold > 0)) r["threshold"].fail("must be positive");
        rule.sd = r.positive("sd");
        if (r.has("widen_sd")) rule.widenSd = r.positive("widen_sd");
        rule.maxRepeats = static_cast<int>(r.integer("max_repeats", rule.maxRepeats));
        if (rule.maxRepeats < 1 || rule.maxRepeats > 20) r["max_repeats"].fail("must be 1 .. 20");
    }
    const Config cost = c["cost"];
    if (!cost.isSequence() || cost.size() == 0) cost.fail("expected a list of objectives and penalties");
    for (std::size_t i = 0; i < cost.size(); ++i) e.costTerms.push_back(cost.at(i));
    if (c.has("failure")) {
        const Config f = c["failure"];
        f.allowOnly({"cost", "per_missing_fraction"});
        if (f.has("cost")) e.failure.base = f.positive("cost");  // (belowFailures divides it)
        if (f.has("per_missing_fraction")) e.failure.perMissingFraction = f.nonNegative("per_missing_fraction");
    }
    if (c.has("reference")) e.referencePath = readable("reference");
    for (const auto& t : e.costTerms) makeCostTerm(t);  // unknown types and bad options, before any work
    if (c.has("constraints")) {
        const Config list = c["constraints"];
        if (!list.isSequence()) list.fail("expected a list of constraints, each a map with a `type:`");
        for (std::size_t i = 0; i < list.size(); ++i) {
            e.constraints.push_back(list.at(i));
            makeConstraint(list.at(i));
        }
    }
    if (c.has("simulation")) {
        const Config s = c["simulation"];
        s.allowOnly({"integrator", "accuracy", "full_stride", "fixed_steps"});
        e.simulation.integrator = s.string("integrator", "");
        if (!e.simulation.integrator.empty() && !isKnownIntegrator(e.simulation.integrator))
            s["integrator"].fail("unknown integrator '" + e.simulation.integrator + "' (" + knownIntegratorsText() + ")");
        if (s.has("accuracy")) e.simulation.accuracy = s.within("accuracy", settingBound("accuracy"));
        if (s.has("full_stride")) e.simulation.fullStride = s.boolean("full_stride") ? 1 : 0;
        if (s.has("fixed_steps")) e.simulation.fixedSteps = readFixedSteps(s);
    }
    settingsFor(*model, e.simulation);  // the (changed) model's simulation block, as simulate reads it
    e.optimizer = c["optimizer"];
    if (c.has("budget")) {
        const Config b = c["budget"];
        b.allowOnly({"evaluations", "wall_seconds"});
        if (b.has("evaluations")) e.budget.maxEvaluations = b.integer("evaluations");
        if (b.has("wall_seconds")) e.budget.maxSeconds = b.positive("wall_seconds");
        if (e.budget.maxEvaluations < 0) b["evaluations"].fail("must not be negative");
    }
    if (c.has("seed")) {
        const long s = c.integer("seed");
        if (s < 0) c["seed"].fail("must not be negative");
        e.seed = static_cast<std::uint64_t>(s);
    }
    if (c.has("checkpoint")) {
        const Config k = c["checkpoint"];
        k.allowOnly({"every_evaluations", "every_seconds"});
        if (k.has("every_evaluations")) e.checkpointEveryEvaluations = k.integer("every_evaluations");
        if (e.checkpointEveryEvaluations < 0) k["every_evaluations"].fail("must not be negative (0: by time only)");
        if (k.has("every_seconds")) e.checkpointEverySeconds = k.positive("every_seconds");
    }
    return e;
}

std::string Experiment::modelYaml() const {
    YAML::Emitter out;
    out << model.node();
    return std::string("# model of experiment ") + name + " (" + modelPath +
           " with the experiment's model_changes)\n" + out.c_str() + "\n";
}

double belowFailures(double c, const FailureCost& f) {
    const double t = f.base / 100, k = f.base / 1000;
    return c <= t ? c : t + k * std::log1p((c - t) / k);
}

}  // namespace stride
