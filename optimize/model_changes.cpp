#include "optimize/model_changes.h"

#include <algorithm>
#include <string>
#include <vector>

#include "common/plugins.h"
#include "optimize/option_reading.h"
#include "passive/riener_edrich.h"
#include "simulate/solution.h"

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

// A muscle's value of `key`: its own entry's, else the model's muscle_defaults'
// (an undefined node if neither has it).
YAML::Node muscleValue(const YAML::Node& root, const YAML::Node& muscle, const std::string& key) {
    const YAML::Node own = muscle[key];
    if (own) return own;
    const YAML::Node defaults = root["muscle_defaults"];
    return defaults && defaults.IsMap() ? defaults[key] : YAML::Node();
}

// The file named by `key` of `c` (relative to c's file), parsed. A file that
// cannot be read is reported at `key`; a mistake inside it at its own line.
Config loadNamedFile(const Config& c, const std::string& key, const std::string& what) {
    const std::string path = resolvePath(c.string(key), c.file());
    try {
        return Config::loadFile(path);
    } catch (const InputError& e) {
        if (e.file() == path && e.line() == 0) c.failAt(key, "cannot read the " + what + " '" + path + "': " + e.reason());
        throw;
    }
}

// The muscles a change names: `all` or a list of the model's muscle names.
std::vector<std::string> selectedMuscles(const Config& mc, const std::vector<std::string>& names) {
    if (mc.isScalar() && mc.asString() == "all") return names;
    if (!mc.isSequence()) mc.fail("expected 'all' or a list of muscle names");
    std::vector<std::string> which;
    for (std::size_t k = 0; k < mc.size(); ++k) {
        const std::string n = mc.at(k).asString();
        option::requireMuscle(mc.at(k), n, names);
        which.push_back(n);
    }
    return which;
}

bool selected(const std::vector<std::string>& which, const std::string& name) {
    return !name.empty() && std::find(which.begin(), which.end(), name) != which.end();
}

// true or false (not a number): a switch such as force_velocity.
bool isBoolean(const YAML::Node& n) {
    bool b;
    double d;
    return n.IsScalar() && YAML::convert<bool>::decode(n, b) && !YAML::convert<double>::decode(n, d);
}

// {path: a.b.c, value: v}: a number or a switch replaces a single value of its
// kind anywhere in the tree; a list or map replaces a list or map (e.g.
// `{path: muscles, value: []}` removes the muscles). {path: a.b, append: v}
// adds v to the list at the path (e.g. a force element to `forces`).
void setPath(YAML::Node& root, const Config& ch) {
    ch.allowOnly({"path", "value", "append"});
    const std::string path = ch.string("path");
    YAML::Node node = root;
    std::string rest = path;
    while (true) {
        const auto dot = rest.find('.');
        const std::string key = rest.substr(0, dot);
        if (!node.IsMap() || !node[key]) ch["path"].fail("the model has no '" + path + "'");
        node.reset(node[key]);
        if (dot == std::string::npos) break;
        rest = rest.substr(dot + 1);
    }
    if (ch.has("append")) {
        if (ch.has("value")) ch.fail("give either value or append");
        if (!node.IsSequence()) ch["path"].fail("'" + path + "' is not a list to append to");
        node.push_back(YAML::Clone(ch["append"].node()));
        return;
    }
    const Config value = ch["value"];
    if (node.IsScalar() != value.isScalar())
        value.fail(node.IsScalar() ? "'" + path + "' is a single value; give one"
                                   : "'" + path + "' is a list or map; give one to replace it");
    if (!value.isScalar()) {
        node = YAML::Clone(value.node());
    } else if (isBoolean(node)) {
        if (!isBoolean(value.node())) value.fail("'" + path + "' is a switch: give true or false");
        node = value.asBool();
    } else {
        node = value.asNumber();
    }
}

// {muscles, set: {key: v}, scale: {key: f}}: a muscle without its own value
// of a key takes the default's, and the result is written into its entry.
void setOrScaleMuscles(YAML::Node& root, const Config& ch, const std::vector<std::string>& which) {
    for (const char* op : {"set", "scale"}) {
        if (!ch.has(op)) continue;
        const Config ops = ch[op];
        if (!ops.isMap()) ops.fail("expected {parameter: value, ...}");
        for (const auto& key : ops.keys()) {
            // A switch (true/false, docs/model.md 6.7) is set like a number, never scaled.
            const bool toggle = std::string(op) == "set" && isBoolean(ops[key].node());
            const double v = toggle ? 0.0 : ops.number(key);
            for (auto m : muscleEntries(root)) {
                const std::string name = nameOf(m);
                if (!selected(which, name)) continue;
                const YAML::Node current = muscleValue(root, m, key);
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

// {muscles, restore: [keys], from: MODEL_FILE}: each selected muscle takes
// the other model's value of each key (its own entry's or that model's default).
void restoreMuscles(YAML::Node& root, const Config& ch, const std::vector<std::string>& which) {
    const Config keys = ch["restore"];
    if (!keys.isSequence() || keys.size() == 0) keys.fail("expected a list of muscle parameters, e.g. [pcsa]");
    if (!ch.has("from")) ch.fail("missing key 'from' (the model file whose values are restored)");
    const Config from = loadNamedFile(ch, "from", "model file");
    const YAML::Node fromRoot = from.node();
    const std::vector<YAML::Node> fromMuscles = muscleEntries(fromRoot);
    const std::string fromPath = from.file();
    for (auto m : muscleEntries(root)) {
        const std::string name = nameOf(m);
        if (!selected(which, name)) continue;
        const auto source = std::find_if(fromMuscles.begin(), fromMuscles.end(),
                                         [&](const YAML::Node& f) { return nameOf(f) == name; });
        if (source == fromMuscles.end())
            ch.failAt("from", "the model file '" + fromPath + "' has no muscle '" + name + "'");
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string key = keys.at(k).asString();
            if (key == "name" || key == "type")
                keys.at(k).fail("'" + key + "' is not a parameter to restore");
            const YAML::Node value = muscleValue(fromRoot, *source, key);
            if (!value)
                keys.at(k).fail("muscle '" + name + "' of '" + fromPath + "' has no parameter '" + key + "'");
            m[key] = YAML::Clone(value);
        }
    }
}

// {passive_range: {joint, <positive>_deg, <negative>_deg}}: the range of motion
// of a joint's Riener-Edrich passive moment grows (d > 0) or shrinks (d < 0)
// at either end. Each term that limits the positive end (rangeLimitOf) is
// shifted by d_pos along the joint's angle, so it reaches at phi what it
// reached at phi - d_pos; each term of the negative end by -d_neg.
void changePassiveRange(YAML::Node& root, const Config& modelFile, const Config& ch) {
    ch.allowOnly({"passive_range"});
    const Config pr = ch["passive_range"];
    if (!pr.isMap()) pr.fail("expected {joint, flexion_deg, extension_deg}");
    const std::string jointName = pr.string("joint");
    PassiveJoint joint;
    std::string positiveKey, negativeKey;
    if (jointName == "hip" || jointName == "knee") {
        joint = jointName == "hip" ? PassiveJoint::Hip : PassiveJoint::Knee;
        positiveKey = "flexion_deg";
        negativeKey = "extension_deg";
    } else if (jointName == "ankle") {
        joint = PassiveJoint::Ankle;
        positiveKey = "plantarflexion_deg";
        negativeKey = "dorsiflexion_deg";
    } else {
        pr.failAt("joint", "expected hip, knee or ankle, found '" + jointName + "'");
    }
    pr.allowOnly({"joint", positiveKey, negativeKey});
    if (!pr.has(positiveKey) && !pr.has(negativeKey))
        pr.fail("give " + positiveKey + " or " + negativeKey + " (the change of the range at that end, deg)");
    const double dPositive = pr.number(positiveKey, 0.0);
    const double dNegative = pr.number(negativeKey, 0.0);

    bool positiveFound = false, negativeFound = false, momentFound = false;
    YAML::Node forces = root["forces"];
    if (forces && forces.IsSequence()) {
        for (std::size_t i = 0; i < forces.size(); ++i) {
            YAML::Node element = forces[i];
            if (!element.IsMap() || !element["type"] || !element["type"].IsScalar() ||
                element["type"].Scalar() != "RienerEdrichPassive")
                continue;
            const RienerEdrichParameters p =
                readRienerEdrichParameters(modelFile.derived(element, "forces[" + std::to_string(i) + "]"));
            if (!p.hasMoment[static_cast<int>(joint)]) continue;
            momentFound = true;
            const ExponentialMoment& moment = p.moment[static_cast<int>(joint)];
            for (std::size_t k = 0; k < moment.terms.size(); ++k) {
                const ExponentialTerm& term = moment.terms[k];
                const RangeLimit limit = rangeLimitOf(term, joint);
                double delta = 0;
                if (limit == RangeLimit::Positive) {
                    positiveFound = true;
                    delta = dPositive;
                } else if (limit == RangeLimit::Negative) {
                    negativeFound = true;
                    delta = -dNegative;
                } else if (limit == RangeLimit::NotALimit) {
                    pr.failAt("joint", "term " + std::to_string(k) + " of the " + jointName + " moment of forces[" +
                                           std::to_string(i) + "] grows in the direction it pushes: it limits "
                                           "neither end of the range");
                }
                if (delta == 0) continue;
                YAML::Node t = element[jointName]["terms"][k];
                const double old = term.shift[static_cast<int>(joint)];
                t["shift"][jointName] = old + delta;
            }
        }
    }
    if (!momentFound) pr.failAt("joint", "the model has no RienerEdrichPassive moment of the " + jointName);
    if (dPositive != 0 && !positiveFound)
        pr.failAt(positiveKey, "no term of the " + jointName + " moment limits the " +
                                   positiveKey.substr(0, positiveKey.size() - 4) + " end of its range");
    if (dNegative != 0 && !negativeFound)
        pr.failAt(negativeKey, "no term of the " + jointName + " moment limits the " +
                                   negativeKey.substr(0, negativeKey.size() - 4) + " end of its range");
}

struct TransformUse {
    std::string file, name;
};

void applyList(YAML::Node& root, const Config& modelFile, const Config& changes, std::vector<TransformUse>& stack);

// {transform: NAME, file: FILE}: the change list NAME of FILE, in place.
void applyTransform(YAML::Node& root, const Config& modelFile, const Config& ch, std::vector<TransformUse>& stack) {
    ch.allowOnly({"transform", "file"});
    const std::string name = ch.string("transform");
    if (!ch.has("file")) ch.fail("missing key 'file' (the file of named change lists, e.g. models/transforms.yaml)");
    const Config file = loadNamedFile(ch, "file", "transforms file");
    for (const auto& use : stack)
        if (use.file == file.file() && use.name == name)
            ch.failAt("transform", "the transform '" + name + "' of '" + file.file() + "' uses itself");
    if (!file.isMap()) file.fail("expected named change lists (NAME: [change, ...])");
    if (!file.has(name)) ch.failAt("transform", "'" + file.file() + "' has no transform '" + name +
                                                    "' (known: " + option::joined(file.keys()) + ")");
    stack.push_back({file.file(), name});
    applyList(root, modelFile, file[name], stack);
    stack.pop_back();
}

void applyList(YAML::Node& root, const Config& modelFile, const Config& changes, std::vector<TransformUse>& stack) {
    if (!changes.isSequence()) changes.fail("expected a list of changes");
    const auto names = muscleNames(root);
    for (std::size_t i = 0; i < changes.size(); ++i) {
        const Config ch = changes.at(i);
        if (!ch.isMap())
            ch.fail("expected a change: {muscles, set | scale | restore}, {path, value}, {passive_range} or "
                    "{transform, file}");
        ch.allowOnly({"muscles", "set", "scale", "restore", "from", "path", "value", "append", "passive_range",
                      "transform", "file"});
        if (ch.has("path")) {
            setPath(root, ch);
        } else if (ch.has("passive_range")) {
            changePassiveRange(root, modelFile, ch);
        } else if (ch.has("transform")) {
            applyTransform(root, modelFile, ch, stack);
        } else if (ch.has("muscles")) {
            const auto which = selectedMuscles(ch["muscles"], names);
            if (ch.has("restore")) {
                ch.allowOnly({"muscles", "restore", "from"});
                restoreMuscles(root, ch, which);
            } else {
                ch.allowOnly({"muscles", "set", "scale"});
                if (!ch.has("set") && !ch.has("scale")) ch.fail("a muscle change needs set, scale or restore");
                setOrScaleMuscles(root, ch, which);
            }
        } else {
            ch.fail("expected a change: {muscles, set | scale | restore}, {path, value}, {passive_range} or "
                    "{transform, file}");
        }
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
    std::vector<TransformUse> stack;
    applyList(root, modelFile, changes, stack);
    return root;
}

}  // namespace stride
