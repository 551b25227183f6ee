#include "optimize/problem_fingerprint.h"

#include "common/atomic_file.h"

#include <cinttypes>
#include <cstdio>
#include <set>

namespace stride {

namespace {

std::string hashText(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
    return buf;
}

std::string emitted(const YAML::Node& n) {
    YAML::Emitter out;
    out << n;
    return out.c_str();
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Sections that do not change the problem.
const std::set<std::string> kNotProblem = {"name", "description", "budget", "checkpoint", "sweep"};

}  // namespace

ProblemFingerprint problemFingerprint(const Experiment& e) {
    ProblemFingerprint f;
    f.emplace_back("model", hashText(emitted(e.model.node())));
    f.emplace_back("start", hashText(e.start.toYaml()));
    std::string vars;
    for (const auto& v : e.variables.variables()) vars += v.name + " " + number(v.lower) + " " + number(v.upper) + "\n";
    f.emplace_back("variables", hashText(vars));
    f.emplace_back("variant", hashText(e.variant));
    if (!e.referencePath.empty()) f.emplace_back("reference", hashText(readWholeFile(e.referencePath)));  // its data
    if (e.file.empty()) return f;  // an experiment made in code has no file sections
    const Config c = Config::loadFile(e.file);
    for (const auto& key : c.keys())
        if (!kNotProblem.count(key)) f.emplace_back("section." + key, hashText(emitted(c.node()[key])));
    return f;
}

std::string fingerprintYaml(const ProblemFingerprint& f) {
    std::string y = "problem:  # what this checkpoint is a run of (optimize/problem_fingerprint.h)\n";
    for (const auto& [part, hash] : f) y += "  " + part + ": \"" + hash + "\"\n";
    return y;
}

bool checkFingerprint(const Config& checkpoint, const ProblemFingerprint& now, const std::string& experimentFile) {
    if (!checkpoint.has("problem")) return false;
    const Config old = checkpoint["problem"];
    std::vector<std::string> changed;
    std::set<std::string> seen;
    for (const auto& [part, hash] : now) {
        seen.insert(part);
        if (!old.has(part)) changed.push_back(part + " (not in the checkpoint's problem)");
        else if (old.string(part) != hash) changed.push_back(part);
    }
    for (const auto& part : old.keys())
        if (!seen.count(part)) changed.push_back(part + " (no longer in the experiment)");
    if (changed.empty()) return true;
    std::string list;
    for (const auto& c : changed) list += (list.empty() ? "" : ", ") + c;
    throw InputError(experimentFile, 0, "",
                     "the experiment is not the one " + checkpoint.file() + " was written for: changed " + list +
                         ". Resuming would mix two problems; run it fresh (--force, or another directory)");
}

}  // namespace stride
