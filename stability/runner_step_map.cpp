#include "stability/runner_step_map.h"

#include <chrono>
#include <cmath>

namespace stride::stability {

namespace {

constexpr double kHeightTolerance = 1e-10;  // [m]
constexpr double kTimeTolerance = 1e-12;    // [s]

}  // namespace

RunnerStepMap::RunnerStepMap(const RunnerSection& section, const StepSimulator& simulator, double T)
    : section_(section), simulator_(simulator), strideDuration_(T), firstSpan_(0.6 * T) {
    if (&simulator.model() != &section.model())
        throw std::invalid_argument("RunnerStepMap: the simulator and the section belong to different models");
}

SimTK::State RunnerStepMap::stateAt(const SimTK::State& like, const Sample& sample) const {
    // A Sample holds the whole state of this model: q, u and the two muscle states.
    SimTK::State s = like;
    s.setTime(sample.t);
    for (std::size_t i = 0; i < sample.q.size(); ++i) s.updQ()[static_cast<int>(i)] = sample.q[i];
    for (std::size_t i = 0; i < sample.u.size(); ++i) s.updU()[static_cast<int>(i)] = sample.u[i];
    const auto& muscles = section_.model().muscles();
    for (std::size_t i = 0; i < muscles.size(); ++i) {
        muscles[i]->setActivation(s, sample.activation[i]);
        muscles[i]->setFiberLength(s, sample.fiberLength[i]);
    }
    return s;
}

// Regula falsi (Illinois) on the event time in (before.time, tAfter], each
// trial re-integrated from `before`. Fills heelStrike and heelStrikeTime.
bool RunnerStepMap::refine(const SimTK::State& before, double tAfter, StepOutcome& out) const {
    const double t0 = before.getTime();
    double a = t0, fa = section_.footHeight(before, "l");
    double b = tAfter;
    SimTK::State sb;
    auto height = [&](double t, SimTK::State& at) -> bool {
        const StepResult r = simulator_.simulateFrom(before, t - t0, Detail::Cost);
        out.integratorSteps += r.integratorSteps;
        if (!r.ok()) {
            out.reason = std::string("simulation ") + statusName(r.status) + ": " + r.reason;
            return false;
        }
        at = r.finalState;
        return true;
    };
    if (!height(b, sb)) return false;
    double fb = section_.footHeight(sb, "l");
    // Re-integration may differ from the first run by the integrator's error:
    // move b on by a sample interval until the crossing is bracketed again.
    for (int k = 0; fb > 0 && k < 5; ++k) {
        b += simulator_.settings().sampleInterval;
        if (!height(b, sb)) return false;
        fb = section_.footHeight(sb, "l");
    }
    if (fb > 0) {
        out.reason = "the left heel-strike found in the samples was not found again on re-integration";
        return false;
    }
    SimTK::State best = sb;
    double tBest = b, fBest = fb;
    int side = 0;
    for (int it = 0; it < 60 && std::fabs(fBest) > kHeightTolerance && b - a > kTimeTolerance; ++it) {
        double t = (a * fb - b * fa) / (fb - fa);
        if (!(t > a && t < b)) t = 0.5 * (a + b);
        SimTK::State st;
        if (!height(t, st)) return false;
        const double ft = section_.footHeight(st, "l");
        best = st;
        tBest = t;
        fBest = ft;
        if (ft > 0) {
            a = t;
            fa = ft;
            if (side == -1) fb /= 2;
            side = -1;
        } else {
            b = t;
            fb = ft;
            if (side == 1) fa /= 2;
            side = 1;
        }
    }
    out.heelStrike = best;
    out.heelStrikeTime = tBest - out.start.getTime();
    return true;
}

StepOutcome RunnerStepMap::step(const SimTK::State& start) const {
    using Clock = std::chrono::steady_clock;
    const auto clockStart = Clock::now();
    StepOutcome out;
    out.start = start;
    const double t0 = start.getTime();
    std::vector<Sample> samples;
    SimTK::State spanStart = start;
    double span = firstSpan_;
    bool rightOff = false;
    std::size_t scanned = 0;  // samples whose foot heights have been looked at
    double previousLeft = 0;
    int bracket = -1;  // sample index before the crossing
    SimTK::State scratch = start;
    std::string stopped;
    while (bracket < 0) {
        const StepResult r = simulator_.simulateFrom(spanStart, span, Detail::Cost);
        out.integratorSteps += r.integratorSteps;
        const std::size_t first = samples.empty() ? 0 : 1;  // a span's first sample repeats the last one
        for (std::size_t k = first; k < r.samples.size(); ++k) samples.push_back(r.samples[k]);
        if (!r.ok()) stopped = std::string("simulation ") + statusName(r.status) + ": " + r.reason;
        for (; scanned < samples.size() && bracket < 0; ++scanned) {
            const std::vector<double>& q = samples[scanned].q;
            for (std::size_t i = 0; i < q.size(); ++i) scratch.updQ()[static_cast<int>(i)] = q[i];
            const double left = section_.footHeight(scratch, "l");
            const double right = section_.footHeight(scratch, "r");
            if (scanned > 0 && rightOff && previousLeft > 0 && left <= 0) bracket = static_cast<int>(scanned) - 1;
            if (scanned > 0 && right > 0) rightOff = true;
            previousLeft = left;
        }
        if (bracket >= 0) break;
        if (!stopped.empty()) {
            out.reason = stopped + " before the left heel-strike";
            break;
        }
        const double reached = samples.back().t;
        if (reached - t0 >= strideDuration_ - 1e-12) {
            out.reason = rightOff ? "no left heel-strike within one stride"
                                  : "the right foot did not leave the ground within one stride";
            break;
        }
        spanStart = r.finalState;
        span = std::min(0.1 * strideDuration_, strideDuration_ - (reached - t0));
    }
    if (bracket >= 0) {
        const SimTK::State before = stateAt(start, samples[bracket]);
        if (refine(before, samples[bracket + 1].t, out)) {
            out.ok = true;
            for (int k = 0; k <= bracket; ++k) {
                out.time.push_back(samples[k].t - t0);
                out.comHeight.push_back(samples[k].comY);
            }
            const auto& matter = section_.model().matter();
            section_.model().system().realize(out.heelStrike, SimTK::Stage::Position);
            out.time.push_back(out.heelStrikeTime);
            out.comHeight.push_back(matter.calcSystemMassCenterLocationInGround(out.heelStrike)[1]);
            try {
                out.next = section_.expand(section_.reduce(section_.mirrored(out.heelStrike)));
            } catch (const MapFailure& e) {
                out.ok = false;
                out.reason = e.what();
            }
        }
    }
    out.wallSeconds = std::chrono::duration<double>(Clock::now() - clockStart).count();
    return out;
}

Vector RunnerStepMap::operator()(const Vector& x) const {
    const StepOutcome o = step(section_.expand(x));
    if (!o.ok) throw MapFailure(o.reason);
    return section_.reduce(o.next);
}

}  // namespace stride::stability
