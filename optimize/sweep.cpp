#include "optimize/sweep.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace stride {

namespace {

bool isDirectoryName(const std::string& s) {
    if (s.empty() || s == "." || s == "..") return false;
    for (char ch : s) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                        ch == '.' || ch == '_' || ch == '-' || ch == '+';
        if (!ok) return false;
    }
    return true;
}

std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

// `{parameter: P, set|scale: [v...], muscles: [...], name: prefix}`: one
// variant per value, each one model change for the muscles.
void expandParameter(const Config& item, std::vector<SweepVariant>& out) {
    item.allowOnly({"parameter", "set", "scale", "muscles", "name"});
    const std::string parameter = item.string("parameter");
    const bool set = item.has("set");
    if (set == item.has("scale")) item.fail("give either `set:` or `scale:`, a list of values");
    const char* op = set ? "set" : "scale";
    const Config values = item[op];
    if (!values.isSequence() || values.size() == 0) values.fail("expected a list of values");
    const std::string prefix = item.string("name", parameter);
    for (std::size_t k = 0; k < values.size(); ++k) {
        const Config value = values.at(k);
        const double v = value.asNumber();
        // Built from the file's own nodes, so an error in a change names their line.
        YAML::Node change;
        change["muscles"] = item.has("muscles") ? item["muscles"].node() : YAML::Node("all");
        YAML::Node ops;
        ops[parameter] = value.node();
        change[op] = ops;
        YAML::Node list;
        list.push_back(change);
        SweepVariant variant;
        variant.name = prefix + (set ? "_" : "_x") + shortNumber(v);
        std::string who = "all muscles";
        if (item.has("muscles")) {
            const Config m = item["muscles"];
            who = m.isSequence() ? "" : m.asString();
            for (std::size_t j = 0; m.isSequence() && j < m.size(); ++j) who += (j ? ", " : "") + m.at(j).asString();
        }
        variant.description = set ? "set " + parameter + " = " + shortNumber(v) + " on " + who +
                                        " (absolute: the same value, in the model file's unit, for each)"
                                  : "scale " + parameter + " x " + shortNumber(v) + " on " + who +
                                        " (relative: each muscle's own value times " + shortNumber(v) + ")";
        variant.modelChanges = value.derived(list, item.path());
        out.push_back(std::move(variant));
    }
}

}  // namespace

std::vector<SweepVariant> readSweep(const Config& experiment) {
    std::vector<SweepVariant> out;
    if (!experiment.has("sweep")) return out;
    const Config sweep = experiment["sweep"];
    if (!sweep.isSequence() || sweep.size() == 0)
        sweep.fail("expected a list of variants ({name, model_changes} or {parameter, set|scale})");
    for (std::size_t i = 0; i < sweep.size(); ++i) {
        const Config item = sweep.at(i);
        if (!item.isMap()) item.fail("expected {name, model_changes} or {parameter, set|scale}");
        const std::size_t before = out.size();
        if (item.has("parameter")) {
            expandParameter(item, out);
        } else {
            item.allowOnly({"name", "model_changes", "start", "variables"});
            SweepVariant variant;
            variant.name = item.string("name");
            if (item.has("start")) {
                variant.hasStart = true;
                variant.start = item["start"];
            }
            if (item.has("variables")) {
                variant.hasVariables = true;
                variant.variables = item["variables"];
                if (!variant.variables.isMap() || variant.variables.size() == 0)
                    variant.variables.fail("expected a map of `variables:` entries, e.g. {trunk_velocity: {x: [2, 7]}}");
            }
            variant.modelChanges = item["model_changes"];
            if (!variant.modelChanges.isSequence()) variant.modelChanges.fail("expected a list of changes");
            variant.description = std::to_string(variant.modelChanges.size()) + " model change(s)" +
                                  (variant.hasStart ? ", its own start" : "") +
                                  (variant.hasVariables ? ", its own variables" : "");
            out.push_back(std::move(variant));
        }
        for (std::size_t k = before; k < out.size(); ++k) {
            if (!isDirectoryName(out[k].name))
                item.fail("variant name '" + out[k].name +
                          "' is not a directory name (letters, digits, '.', '_', '-', '+')");
            for (std::size_t j = 0; j < k; ++j)
                if (out[j].name == out[k].name) item.fail("a second variant named '" + out[k].name + "'");
        }
    }
    return out;
}

RankGroups planRankGroups(int ranks, int threadsPerRank, std::size_t batchSize, std::size_t optimizations) {
    RankGroups plan;
    ranks = std::max(1, ranks);
    threadsPerRank = std::max(1, threadsPerRank);
    const std::size_t perThread = static_cast<std::size_t>(threadsPerRank);
    const std::size_t usable = std::max<std::size_t>(1, (batchSize + perThread - 1) / perThread);
    const std::size_t ranksPerOptimization = std::min<std::size_t>(usable, static_cast<std::size_t>(ranks));
    const std::size_t groups = std::max<std::size_t>(
        1, std::min(optimizations, static_cast<std::size_t>(ranks) / ranksPerOptimization));
    plan.groups = static_cast<int>(groups);
    // Consecutive blocks as equal as can be (the first ones one rank larger).
    const int base = ranks / plan.groups, extra = ranks % plan.groups;
    for (int g = 0; g < plan.groups; ++g)
        plan.groupOfRank.insert(plan.groupOfRank.end(), base + (g < extra ? 1 : 0), g);
    return plan;
}

}  // namespace stride
