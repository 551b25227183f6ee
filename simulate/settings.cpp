#include "simulate/settings.h"

namespace stride {

namespace {
const char* const kIntegrators[] = {"ros2", "ros34pw2", "rk_merson", "rk_feldberg", "rk3", "rk2", "cpodes",
                                    "semi_explicit_euler2", "verlet", "explicit_euler"};
}  // namespace

int readFixedSteps(const Config& block) {
    const long n = block.integer("fixed_steps");
    if (n < 0 || n > 1000000) block["fixed_steps"].fail("must be between 0 (adaptive) and 1000000");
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
    if (b.has("integrator")) {
        integrator = b.string("integrator");
        if (!isKnownIntegrator(integrator))
            b["integrator"].fail("unknown integrator '" + integrator + "' (" + knownIntegratorsText() + ")");
    }
    if (b.has("accuracy")) accuracy = b.inRange("accuracy", 1e-14, 1.0);
    if (b.has("max_step")) maxStep = b.positive("max_step");
    if (b.has("max_step_flight")) maxStepFlight = b.positive("max_step_flight");
    if (b.has("smooth_jacobian_steps")) {
        const long n = b.integer("smooth_jacobian_steps");
        if (n < 1 || n > 1000) b["smooth_jacobian_steps"].fail("must be between 1 and 1000");
        smoothJacobianSteps = static_cast<int>(n);
    }
    if (b.has("max_steps")) {
        maxSteps = b.integer("max_steps");
        if (maxSteps <= 0) b["max_steps"].fail("must be positive");
    }
    if (b.has("max_cpu_seconds")) maxCpuSeconds = b.positive("max_cpu_seconds");
    if (b.has("fall")) {
        const Config f = b["fall"];
        f.allowOnly({"min_hip_height", "max_trunk_tilt_deg"});
        if (f.has("min_hip_height")) minHipHeight = f.number("min_hip_height");
        if (f.has("max_trunk_tilt_deg")) maxTrunkTiltDeg = f.positive("max_trunk_tilt_deg");
    }
    if (b.has("contact_threshold_bw")) contactThresholdBW = b.positive("contact_threshold_bw");
    if (b.has("sample_interval")) sampleInterval = b.positive("sample_interval");
    if (b.has("full_stride")) fullStride = b.boolean("full_stride");
    if (b.has("fixed_steps")) fixedSteps = readFixedSteps(b);
}

}  // namespace stride
