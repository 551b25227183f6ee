#include "optimize/experiment.h"

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>

#include "common/plugins.h"
#include "model/builtin_elements.h"
#include "model/runner_model.h"
#include "optimize/cost_term.h"

namespace stride {

namespace {
// The name of a muscle entry, or "" for an entry that is not a map with a
// plain name (the model builder reports those with their line).
std::string nameOf(const YAML::Node& muscle) {
    if (!muscle.IsMap()) return "";
    const YAML::Node name = muscle["name"];
    return name && name.IsScalar() ? name.Scalar() : "";
}

// The muscle entries of a model tree (none if `muscles` is not a list).
std::vector<YAML::Node> muscleEntries(const YAML::Node& root) {
    std::vector<YAML::Node> out;
    const YAML::Node muscles = root["muscles"];
    if (muscles && muscles.IsSequence())
        for (const auto& m : muscles) out.push_back(m);
    return out;
}

std::vector<std::string> muscleNames(const YAML::Node& root) {
    std::vector<std::string> out;
    for (const auto& m : muscleEntries(root))
        if (!nameOf(m).empty()) out.push_back(nameOf(m));
    return out;
}

// true or false (not a number): a switch such as force_velocity.
bool isBoolean(const YAML::Node& n) {
    bool b;
    double d;
    return n.IsScalar() && YAML::convert<bool>::decode(n, b) && !YAML::convert<double>::decode(n, d);
}

// `{path: P, value: V}` on the node at P: a number or a switch replaces a
// single value of its kind; a list or map replaces a list or map (e.g.
// `{path: muscles, value: []}` removes the muscles). `{path: P, append: V}`
// adds V to the list at P (e.g. a force element to `forces`).
void changeAtPath(YAML::Node node, const Config& ch, const std::string& path) {
    if (ch.has("append")) {
        if (!node.IsSequence()) ch["path"].fail("'" + path + "' is not a list to append to");
        node.push_back(YAML::Clone(ch["append"].node()));
        return;
    }
    const Config value = ch["value"];
    if (node.IsScalar() != value.isScalar())
        ch["value"].fail(node.IsScalar() ? "'" + path + "' is a single value; give one"
                                         : "'" + path + "' is a list or map; give one to replace it");
    if (!value.isScalar()) {
        node = YAML::Clone(value.node());
    } else if (isBoolean(node)) {
        if (!isBoolean(value.node())) ch["value"].fail("'" + path + "' is a switch: give true or false");
        node = value.asBool();
    } else {
        node = value.asNumber();
    }
}
}  // namespace

YAML::Node applyModelChanges(const Config& modelFile, const Config& changes) {
    YAML::Node root = YAML::Clone(modelFile.node());
    // The changed model is written elsewhere (DIR/model.yaml): its plugin
    // paths, relative to the original file, become absolute.
    if (modelFile.has("plugins") && modelFile["plugins"].isSequence())
        for (std::size_t i = 0; i < modelFile["plugins"].size(); ++i)
            root["plugins"][i] = pluginPath(modelFile["plugins"].at(i));
    if (!changes.isSequence()) changes.fail("expected a list of changes");
    const auto names = muscleNames(root);
    for (std::size_t i = 0; i < changes.size(); ++i) {
        const Config ch = changes.at(i);
        ch.allowOnly({"muscles", "set", "scale", "path", "value", "append"});
        if (ch.has("path")) {
            // A single value anywhere in the tree: "segments.trunk.mass".
            const std::string path = ch.string("path");
            YAML::Node node = root;
            std::string rest = path;
            std::vector<YAML::Node> chain;
            while (true) {
                const auto dot = rest.find('.');
                const std::string key = rest.substr(0, dot);
                if (!node.IsMap() || !node[key]) ch["path"].fail("the model has no '" + path + "'");
                node.reset(node[key]);
                if (dot == std::string::npos) break;
                rest = rest.substr(dot + 1);
            }
            changeAtPath(node, ch, path);
            continue;
        }
        std::vector<std::string> which;
        const Config mc = ch["muscles"];
        if (mc.isScalar() && mc.asString() == "all") {
            which = names;
        } else {
            for (std::size_t k = 0; k < mc.size(); ++k) {
                const std::string n = mc.at(k).asString();
                if (std::find(names.begin(), names.end(), n) == names.end())
                    mc.at(k).fail("the model has no muscle '" + n + "'");
                which.push_back(n);
            }
        }
        const YAML::Node defaults = root["muscle_defaults"];
        for (const char* op : {"set", "scale"}) {
            if (!ch.has(op)) continue;
            const Config ops = ch[op];
            for (const auto& key : ops.keys()) {
                // A switch (true/false) is set like a number (model.md removal options).
                const bool toggle = std::string(op) == "set" && isBoolean(ops[key].node());
                const double v = toggle ? 0.0 : ops.number(key);
                for (auto m : muscleEntries(root)) {
                    const std::string name = nameOf(m);
                    if (name.empty() || std::find(which.begin(), which.end(), name) == which.end()) continue;
                    const YAML::Node own = static_cast<const YAML::Node&>(m)[key];
                    const YAML::Node current =
                        own ? own : (defaults && defaults.IsMap() ? defaults[key] : YAML::Node());
                    if (!current || !current.IsScalar())
                        ops.failAt(key, "muscles have no numeric parameter '" + key + "'");
                    if (toggle || isBoolean(current)) {
                        if (!toggle || !isBoolean(current))
                            ops.failAt(key, "'" + key + "' is " + (toggle ? "not a switch" : "a switch: set it to true or false"));
                        m[key] = ops[key].asBool();
                        continue;
                    }
                    double old = 0;
                    if (!YAML::convert<double>::decode(current, old))
                        ops.failAt(key, "muscle '" + name + "' has no numeric '" + key + "' to change (found '" +
                                            current.Scalar() + "')");
                    m[key] = std::string(op) == "set" ? v : old * v;
                }
            }
        }
    }
    return root;
}

Experiment Experiment::loadFile(const std::string& path, const SweepVariant* variant) {
    const Config c = Config::loadFile(path);
    c.allowOnly({"name", "description", "plugins", "model", "model_changes", "start",
                 "start_excitations", "reference", "variables", "cost", "failure", "simulation",
                 "optimizer", "budget", "seed", "checkpoint", "sweep", "bound_rule"});
    // Built-in types first, so that a plugin's type of the same name replaces
    // the built-in one; then the plugins, before any model or term is made.
    registerBuiltinElements();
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
    auto model = RunnerModel::build(e.model);  // checks the (changed) model now
    if (c.has("start_excitations")) {
        const double u = c.inRange("start_excitations", 0, 1);
        for (const auto& g : model->channelNames()) e.start.excitations[g].assign(ControlValues::kNodes, u);
    }
    e.start.modelPath = e.modelPath;
    e.start.controlsFor(*model);  // excitations match the model's muscles
    e.variables = DesignVariables::parse(c["variables"], e.start, model->channelNames());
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
        e.failure.base = f.number("cost", e.failure.base);
        e.failure.perMissingFraction = f.number("per_missing_fraction", e.failure.perMissingFraction);
    }
    if (c.has("reference")) e.referencePath = readable("reference");
    for (const auto& t : e.costTerms) makeCostTerm(t);  // unknown types and bad options, before any work
    if (c.has("simulation")) {
        const Config s = c["simulation"];
        s.allowOnly({"integrator", "accuracy", "full_stride"});
        e.simulation.integrator = s.string("integrator", "");
        if (s.has("accuracy")) e.simulation.accuracy = s.inRange("accuracy", 1e-14, 1);
        if (s.has("full_stride")) e.simulation.fullStride = s.boolean("full_stride") ? 1 : 0;
    }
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

}  // namespace stride
