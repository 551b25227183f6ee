#include "simulate/solution.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "model/runner_model.h"
#include "simulate/settings.h"
#include "simulate/setting_bounds.h"

namespace stride {

std::string resolvePath(const std::string& path, const std::string& relativeTo) {
    if (path.empty() || path[0] == '/') return path;
    const auto slash = relativeTo.find_last_of('/');
    if (slash == std::string::npos) return path;
    return relativeTo.substr(0, slash + 1) + path;
}

namespace {
std::map<std::string, double> readNamedNumbers(const Config& c, const Bound& b) {
    std::map<std::string, double> out;
    for (const auto& k : c.keys()) out[k] = c.within(k, b);
    return out;
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
}  // namespace

Solution Solution::load(const Config& c) {
    c.allowOnly({"model", "stride_duration", "arm_swing", "mtp_stiffness", "initial",
                 "excitations", "notes", "simulation"});
    Solution s;
    s.source_ = c;
    s.modelFile = c.string("model");
    s.modelPath = resolvePath(s.modelFile, c.file());
    std::error_code ec;  // (no exception for an unreadable or overlong path)
    if (std::filesystem::is_directory(s.modelPath, ec))
        c["model"].fail("'" + s.modelPath + "' is a directory, not a model file");
    if (!std::ifstream(s.modelPath)) c["model"].fail("cannot open the model file '" + s.modelPath + "'");
    s.strideDuration = c.within("stride_duration", settingBound("stride_duration"));
    if (c.has("arm_swing")) {
        const Config a = c["arm_swing"];
        a.allowOnly({"amplitude_bw", "phase"});
        s.armAmplitudeBW = a.within("amplitude_bw", settingBound("arm_swing.amplitude_bw"));
        s.armPhase = a.within("phase", settingBound("arm_swing.phase"));
    }
    if (c.has("mtp_stiffness")) s.mtpStiffness = c.within("mtp_stiffness", settingBound("mtp_stiffness"));
    const Config init = c["initial"];
    init.allowOnly({"angles_deg", "speeds_deg_per_s", "trunk_velocity"});
    s.initialAnglesDeg = readNamedNumbers(init["angles_deg"], settingBound("initial.angles_deg"));
    if (init.has("speeds_deg_per_s"))
        s.initialSpeedsDegPerS = readNamedNumbers(init["speeds_deg_per_s"], settingBound("initial.speeds_deg_per_s"));
    if (init.has("trunk_velocity")) {
        const Config tv = init["trunk_velocity"];
        const auto v = tv.asNumbers(2);
        const char* const axes[] = {"trunk_velocity.x", "trunk_velocity.y"};
        for (int i = 0; i < 2; ++i)
            if (!settingBound(axes[i]).contains(v[i])) tv.at(i).fail(settingBound(axes[i]).violation(num(v[i])));
        s.initialVx = v[0];
        s.initialVy = v[1];
    }
    if (c.has("simulation")) {
        const Config b = c["simulation"];
        b.allowOnly({"integrator", "accuracy", "fixed_steps", "full_stride"});
        if (b.has("integrator")) {
            s.simulation.integrator = b.string("integrator");
            if (!isKnownIntegrator(s.simulation.integrator))
                b["integrator"].fail("unknown integrator '" + s.simulation.integrator + "' (" +
                                     knownIntegratorsText() + ")");
        }
        if (b.has("accuracy")) s.simulation.accuracy = b.inRange("accuracy", 1e-14, 1.0);
        if (b.has("fixed_steps")) s.simulation.fixedSteps = readFixedSteps(b);
        if (b.has("full_stride")) s.simulation.fullStride = b.boolean("full_stride") ? 1 : 0;
    }
    const Config ex = c["excitations"];
    for (const auto& k : ex.keys()) {
        const Config row = ex[k];
        const auto v = row.asNumbers(ControlValues::kNodes);
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i] < 0 || v[i] > 1)
                row.at(i).fail("an excitation node must lie in [0, 1], found " + num(v[i]));
        s.excitations[k] = v;
    }
    return s;
}

ControlValues Solution::controlsFor(const RunnerModel& model) const {
    ControlValues cv = model.controls().defaults();
    cv.strideDuration = strideDuration;
    cv.armAmplitude = armAmplitudeBW * model.bodyWeight();
    cv.armPhase = armPhase;
    cv.mtpStiffness = mtpStiffness;
    const auto& groups = model.channelNames();
    const Config where = source_.has("excitations") ? source_["excitations"] : source_;
    for (std::size_t ch = 0; ch < groups.size(); ++ch) {
        auto it = excitations.find(groups[ch]);
        if (it == excitations.end())
            where.fail("no excitation for muscle '" + groups[ch] + "' of model '" + model.name() + "'");
        for (int k = 0; k < ControlValues::kNodes; ++k)
            cv.nodes[ch * ControlValues::kNodes + k] = it->second[k];
    }
    for (const auto& kv : excitations) {
        bool known = false;
        for (const auto& g : groups) known = known || g == kv.first;
        if (!known) where.failAt(kv.first, "model '" + model.name() + "' has no muscle '" + kv.first + "'");
    }
    // Initial-state names must be coordinates of the model.
    const Config init = source_.has("initial") ? source_["initial"] : source_;
    auto checkNames = [&](const std::map<std::string, double>& m, const std::string& key) {
        for (const auto& kv : m) {
            bool ok = kv.first == "trunk";
            for (const auto& co : model.coordinates()) ok = ok || (co.isAngle && co.name == kv.first);
            if (!ok) {
                const Config w = init.has(key) ? init[key] : init;
                w.failAt(kv.first, "unknown coordinate '" + kv.first +
                                       "' (use trunk, hip_r, knee_r, ankle_r, hip_l, ...)");
            }
        }
    };
    checkNames(initialAnglesDeg, "angles_deg");
    checkNames(initialSpeedsDegPerS, "speeds_deg_per_s");
    return cv;
}

std::string Solution::toYaml() const {
    std::ostringstream o;
    o << "# stride solution: controls and initial state of one step (re-run with `stride simulate`)\n";
    o << "model: " << modelFile << "\n";
    o << "stride_duration: " << num(strideDuration) << "  # [s]\n";
    o << "arm_swing: {amplitude_bw: " << num(armAmplitudeBW) << ", phase: " << num(armPhase) << "}\n";
    o << "mtp_stiffness: " << num(mtpStiffness) << "  # [N m/rad]\n";
    o << "initial:  # right heel-strike; user convention (hip/knee flexion +, ankle dorsiflexion +)\n";
    o << "  angles_deg:\n";
    for (const auto& kv : initialAnglesDeg) o << "    " << kv.first << ": " << num(kv.second) << "\n";
    o << "  speeds_deg_per_s:\n";
    for (const auto& kv : initialSpeedsDegPerS) o << "    " << kv.first << ": " << num(kv.second) << "\n";
    o << "  trunk_velocity: [" << num(initialVx) << ", " << num(initialVy) << "]  # [m/s]\n";
    if (!simulation.empty()) {
        // What the optimizer integrated with; the model file's settings fill the rest.
        o << "simulation:\n";
        if (!simulation.integrator.empty()) o << "  integrator: " << simulation.integrator << "\n";
        if (simulation.accuracy > 0) o << "  accuracy: " << num(simulation.accuracy) << "\n";
        if (simulation.fixedSteps >= 0) o << "  fixed_steps: " << simulation.fixedSteps << "\n";
        if (simulation.fullStride >= 0) o << "  full_stride: " << (simulation.fullStride ? "true" : "false") << "\n";
    }
    o << "excitations:  # 20 nodes per muscle at t_k = k T/20 (node 21 = node 1); left side shifted by T/2\n";
    for (const auto& kv : excitations) {
        o << "  " << kv.first << ": [";
        for (std::size_t i = 0; i < kv.second.size(); ++i) o << (i ? ", " : "") << num(kv.second[i]);
        o << "]\n";
    }
    return o.str();
}

void Solution::save(const std::string& path) const { writeFileAtomically(path, toYaml()); }

}  // namespace stride
