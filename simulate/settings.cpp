#include "simulate/settings.h"

#include "simulate/setting_bounds.h"

namespace stride {

namespace {
const char* const kIntegrators[] = {"ros2", "ros34pw2", "rk_merson", "rk_feldberg", "rk3", "rk2", "cpodes",
                                    "semi_explicit_euler2", "verlet", "explicit_euler"};
}  // namespace

int readFixedSteps(const Config& block) {
    const long n = block.integer("fixed_steps");
    if (!settingBound("fixed_steps").contains(static_cast<double>(n)))
        block["fixed_steps"].fail(settingBound("fixed_steps").violation(std::to_string(n)));
    return static_cast<int>(n);
}

bool isKnownIntegrator(const std::string& name) {
    for (const char* k : kIntegrators)
        if (name == k) return true;
    return false;
}

std::string knownIntegratorsText() {
    std::string t;
    for (const char* k : kIntegrators) t += (t.empty() ? "" : ", ") + std::string(k);
    return t;
}

SimulationSettings SimulationSettings::fromConfig(const Config& block) {
    SimulationSettings s;
    s.override(block);
    return s;
}

void SimulationSettings::override(const Config& b) {
    b.allowOnly({"integrator", "accuracy", "max_step", "max_step_flight", "smooth_jacobian_steps", "max_steps", "max_cpu_seconds", "fall",
                 "contact_threshold_bw", "sample_interval", "full_stride", "fixed_steps"});
    // Every number against the one table (simulate/setting_bounds.h).
    auto bounded = [](const Config& block, const std::string& key, const std::string& tableKey) {
        return block.within(key, settingBound(tableKey));
    };
    auto whole = [&](const Config& block, const std::string& key) {
        const long v = block.integer(key);
        if (!settingBound(key).contains(static_cast<double>(v)))
            block[key].fail(settingBound(key).violation(std::to_string(v)));
        return v;
    };
    if (b.has("integrator")) {
        integrator = b.string("integrator");
        if (!isKnownIntegrator(integrator))
            b["integrator"].fail("unknown integrator '" + integrator + "' (" + knownIntegratorsText() + ")");
    }
    if (b.has("accuracy")) accuracy = bounded(b, "accuracy", "accuracy");
    if (b.has("max_step")) maxStep = bounded(b, "max_step", "max_step");
    if (b.has("max_step_flight")) maxStepFlight = bounded(b, "max_step_flight", "max_step_flight");
    if (b.has("smooth_jacobian_steps")) smoothJacobianSteps = static_cast<int>(whole(b, "smooth_jacobian_steps"));
    if (b.has("max_steps")) maxSteps = whole(b, "max_steps");
    if (b.has("max_cpu_seconds")) maxCpuSeconds = bounded(b, "max_cpu_seconds", "max_cpu_seconds");
    if (b.has("fall")) {
        const Config f = b["fall"];
        f.allowOnly({"min_hip_height", "max_trunk_tilt_deg"});
        if (f.has("min_hip_height")) minHipHeight = bounded(f, "min_hip_height", "fall.min_hip_height");
        if (f.has("max_trunk_tilt_deg")) maxTrunkTiltDeg = bounded(f, "max_trunk_tilt_deg", "fall.max_trunk_tilt_deg");
    }
    if (b.has("contact_threshold_bw")) contactThresholdBW = bounded(b, "contact_threshold_bw", "contact_threshold_bw");
    if (b.has("sample_interval")) sampleInterval = bounded(b, "sample_interval", "sample_interval");
    if (b.has("full_stride")) fullStride = b.boolean("full_stride");
    if (b.has("fixed_steps")) fixedSteps = readFixedSteps(b);
}

}  // namespace stride
