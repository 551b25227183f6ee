#include "optimize/design_variables.h"

#include "simulate/setting_bounds.h"

#include <algorithm>
#include <cmath>

#include "common/table.h"
#include "optimize/option_reading.h"

namespace stride {

namespace {
// [lo, hi] absolute, or a half-width around the start value.
void bounds(const Config& c, double start, double& lo, double& hi) {
    if (c.isSequence()) {
        const auto b = c.asNumbers(2);
        lo = b[0];
        hi = b[1];
    } else {
        const double w = c.asNumber();
        if (w < 0) c.fail("a half-width must not be negative");
        lo = start - w;
        hi = start + w;
    }
    if (!(lo < hi)) c.fail("the lower bound must be below the upper bound");
}

// The muscle groups named by a block's `muscles: [...]`, or all of them.
std::vector<std::string> muscles(const Config& block, const std::vector<std::string>& groups) {
    if (!block.has("muscles")) return groups;
    std::vector<std::string> which;
    const Config m = block["muscles"];
    for (std::size_t i = 0; i < m.size(); ++i) {
        const std::string g = m.at(i).asString();
        option::requireMuscle(m.at(i), g, groups);
        which.push_back(g);
    }
    return which;
}

const std::vector<std::string> kAngleNames = {"trunk", "hip_r", "knee_r", "ankle_r",
                                              "hip_l", "knee_l", "ankle_l", "mtp_r", "mtp_l"};
}  // namespace

DesignVariables DesignVariables::parse(const Config& b, const Solution& start,
                                       const std::vector<std::string>& groups) {
    b.allowOnly({"excitations", "excitation_gains", "excitation_offsets", "initial_angles", "initial_speeds",
                 "trunk_velocity", "arm_swing", "mtp_stiffness", "stride_duration"});
    DesignVariables dv;
    auto add = [&](std::string name, double lo, double hi, std::function<double&(Solution&)> ref) {
        // A value of the solution must stay where a solution file accepts it
        // (simulate/setting_bounds.h), or best.yaml would not load again.
        static const std::pair<const char*, const char*> kSolutionKeys[] = {
            {"initial_angle.", "initial.angles_deg"}, {"initial_speed.", "initial.speeds_deg_per_s"},
            {"trunk_velocity.x", "trunk_velocity.x"}, {"trunk_velocity.y", "trunk_velocity.y"},
            {"arm_swing.amplitude_bw", "arm_swing.amplitude_bw"}, {"arm_swing.phase", "arm_swing.phase"},
            {"mtp_stiffness", "mtp_stiffness"}, {"stride_duration", "stride_duration"}};
        for (const auto& [prefix, key] : kSolutionKeys)
            if (name.rfind(prefix, 0) == 0) {
                const Bound& bound = settingBound(key);
                if (!bound.contains(lo) || !bound.contains(hi))
                    b.fail("the bounds of '" + name + "', [" + formatNumber(lo) + ", " + formatNumber(hi) +
                           "], leave what a solution accepts: " + bound.text() + " (" + bound.reason + ")");
            }
        dv.vars_.push_back({std::move(name), lo, hi, std::move(ref)});
    };
    if (b.has("excitations")) {
        const Config e = b["excitations"];
        double lo = 0, hi = 1;
        double halfWidth = -1;  // >= 0: each node's bounds are its start value +- this, within [0, 1]
        bool on = true;
        if (e.isScalar()) {
            on = e.asBool();
        } else {
            e.allowOnly({"bounds", "muscles"});
            if (e.has("bounds") && e["bounds"].isSequence()) {
                bounds(e["bounds"], 0, lo, hi);
                if (lo < 0 || hi > 1) e["bounds"].fail("excitation bounds must lie within [0, 1]");
            } else if (e.has("bounds")) {
                halfWidth = e["bounds"].asNumber();
                if (!(halfWidth > 0)) e["bounds"].fail("a half-width must be positive");
            }
        }
        const std::vector<std::string> which = e.isScalar() ? groups : muscles(e, groups);
        if (on)
            for (const auto& g : which)
                for (int k = 0; k < ControlValues::kNodes; ++k) {
                    double l = lo, h = hi;
                    if (halfWidth >= 0) {
                        const auto it = start.excitations.find(g);
                        const double s0 = it != start.excitations.end() && k < static_cast<int>(it->second.size())
                                              ? std::clamp(it->second[k], 0.0, 1.0)
                                              : 0.5;
                        l = std::max(0.0, s0 - halfWidth);
                        h = std::min(1.0, s0 + halfWidth);
                    }
                    add("excitation." + g + "." + std::to_string(k), l, h,
                        [g, k](Solution& s) -> double& { return s.excitations[g][k]; });
                }
    }
    // One gain (multiplier) or offset (added) per muscle on the start's whole
    // excitation pattern: a few variables that move a muscle's level, e.g. to
    // lower co-activation, which the 20 free nodes move only together.
    // Not with `excitations` for the same muscle: the two would set one node.
    auto patternChange = [&](const std::string& key, const std::string& prefix, double neutral,
                             bool gain) {
        if (!b.has(key)) return;
        const Config c = b[key];
        double lo, hi;
        if (c.isMap()) {
            c.allowOnly({"bounds", "muscles"});
            if (!c.has("bounds")) c.fail("needs 'bounds: [lo, hi]'");
            bounds(c["bounds"], neutral, lo, hi);
        } else {
            bounds(c, neutral, lo, hi);
        }
        for (const auto& g : c.isMap() ? muscles(c, groups) : groups) {
            if (dv.indexOf("excitation." + g + ".0") >= 0)
                c.fail("muscle '" + g + "' has free excitation nodes ('excitations'); a " + key +
                       " entry would set the same nodes");
            DesignVariable v;
            v.name = prefix + g;
            v.lower = lo;
            v.upper = hi;
            v.neutral = neutral;
            v.apply = [g, gain](Solution& s, double value) {
                for (double& e : s.excitations[g]) e = gain ? e * value : e + value;
            };
            dv.vars_.push_back(std::move(v));
        }
    };
    patternChange("excitation_gains", "excitation_gain.", 1.0, true);
    patternChange("excitation_offsets", "excitation_offset.", 0.0, false);
    auto angleLike = [&](const std::string& key, const std::string& prefix,
                         std::map<std::string, double> Solution::*member) {
        if (!b.has(key)) return;
        const Config c = b[key];
        for (const auto& name : c.keys()) {
            if (std::find(kAngleNames.begin(), kAngleNames.end(), name) == kAngleNames.end())
                c.failAt(name, "unknown coordinate '" + name + "' (trunk, hip_r, knee_r, ankle_r, hip_l, ...)");
            const auto it = (start.*member).find(name);
            const double s0 = it == (start.*member).end() ? 0.0 : it->second;
            double lo, hi;
            bounds(c[name], s0, lo, hi);
            add(prefix + name, lo, hi, [member, name](Solution& s) -> double& { return (s.*member)[name]; });
        }
    };
    angleLike("initial_angles", "initial_angle.", &Solution::initialAnglesDeg);
    angleLike("initial_speeds", "initial_speed.", &Solution::initialSpeedsDegPerS);
    if (b.has("trunk_velocity")) {
        const Config c = b["trunk_velocity"];
        c.allowOnly({"x", "y"});
        double lo, hi;
        if (c.has("x")) {
            bounds(c["x"], start.initialVx, lo, hi);
            add("trunk_velocity.x", lo, hi, [](Solution& s) -> double& { return s.initialVx; });
        }
        if (c.has("y")) {
            bounds(c["y"], start.initialVy, lo, hi);
            add("trunk_velocity.y", lo, hi, [](Solution& s) -> double& { return s.initialVy; });
        }
    }
    if (b.has("arm_swing")) {
        const Config c = b["arm_swing"];
        c.allowOnly({"amplitude_bw", "phase"});
        double lo, hi;
        if (c.has("amplitude_bw")) {
            bounds(c["amplitude_bw"], start.armAmplitudeBW, lo, hi);
            if (lo < 0) c["amplitude_bw"].fail("the arm-swing amplitude cannot be negative");
            add("arm_swing.amplitude_bw", lo, hi, [](Solution& s) -> double& { return s.armAmplitudeBW; });
        }
        if (c.has("phase")) {
            bounds(c["phase"], start.armPhase, lo, hi);
            add("arm_swing.phase", lo, hi, [](Solution& s) -> double& { return s.armPhase; });
        }
    }
    if (b.has("mtp_stiffness")) {
        double lo, hi;
        bounds(b["mtp_stiffness"], start.mtpStiffness, lo, hi);
        if (lo < 0) b["mtp_stiffness"].fail("the MTP stiffness cannot be negative");
        add("mtp_stiffness", lo, hi, [](Solution& s) -> double& { return s.mtpStiffness; });
    }
    if (b.has("stride_duration")) {
        double lo, hi;
        bounds(b["stride_duration"], start.strideDuration, lo, hi);
        if (lo <= 0) b["stride_duration"].fail("the stride duration must stay positive");
        add("stride_duration", lo, hi, [](Solution& s) -> double& { return s.strideDuration; });
    }
    if (dv.vars_.empty()) b.fail("no decision variables");
    return dv;
}

long DesignVariables::indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < vars_.size(); ++i)
        if (vars_[i].name == name) return static_cast<long>(i);
    return -1;
}

void DesignVariables::setBounds(std::size_t i, double lower, double upper) {
    vars_.at(i).lower = lower;
    vars_.at(i).upper = upper;
}

Solution DesignVariables::decode(const std::vector<double>& x, const Solution& base) const {
    Solution s = base;
    auto value = [&](std::size_t i) {
        const auto& v = vars_[i];
        return v.lower + std::min(1.0, std::max(0.0, x[i])) * (v.upper - v.lower);
    };
    bool changed = false;
    for (std::size_t i = 0; i < vars_.size(); ++i)
        if (vars_[i].ref) vars_[i].ref(s) = value(i);
    // Gains before offsets (parse() lists them so), then one clamp.
    for (std::size_t i = 0; i < vars_.size(); ++i)
        if (vars_[i].apply) {
            vars_[i].apply(s, value(i));
            changed = true;
        }
    if (changed)
        for (auto& [g, nodes] : s.excitations)
            for (double& e : nodes) e = std::min(1.0, std::max(0.0, e));
    return s;
}

std::vector<double> DesignVariables::encode(const Solution& s0) const {
    Solution s = s0;
    std::vector<double> x(vars_.size());
    for (std::size_t i = 0; i < vars_.size(); ++i) {
        const auto& v = vars_[i];
        const double value = v.ref ? v.ref(s) : v.neutral;
        const double xi = (value - v.lower) / (v.upper - v.lower);
        x[i] = std::min(1.0, std::max(0.0, xi));
    }
    return x;
}

}  // namespace stride
