#include "simulate/momentum_balance.h"

#include <algorithm>
#include <cmath>

namespace stride {

MomentumBalance momentumBalance(const RunnerModel& model, const StepResult& step) {
    MomentumBalance b;
    const auto& S = step.samples;
    if (S.size() < 2) return b;
    auto sum = [](const Sample& s, int c) {
        double f = 0;
        for (const auto& v : s.footForce) f += v[c];
        return f;
    };
    for (std::size_t k = 1; k < S.size(); ++k) {
        const double h = S[k].t - S[k - 1].t;
        const double x0 = sum(S[k - 1], 0), x1 = sum(S[k], 0);
        b.grfImpulseX += 0.5 * h * (x0 + x1);
        b.grfImpulseY += 0.5 * h * (sum(S[k - 1], 1) + sum(S[k], 1));
        b.brakingImpulse += 0.5 * h * (std::max(0.0, -x0) + std::max(0.0, -x1));
    }
    const double m = model.bodyMass();
    const double t0 = S.front().t, t1 = S.back().t;
    b.gravityImpulse = m * model.gravity() * (t1 - t0);
    // The arm-swing force A sin(4 pi t / T + phi) (passive/passive_laws.h),
    // integrated exactly; zero over a whole step or stride.
    const ControlValues& c = model.controls().get(step.initialState);
    if (c.armAmplitude != 0 && c.strideDuration > 0) {
        const double w = 4.0 * SimTK::Pi / c.strideDuration;
        b.armImpulse = c.armAmplitude / w * (std::cos(w * t0 + c.armPhase) - std::cos(w * t1 + c.armPhase));
    }
    b.momentumChangeX = m * (S.back().comVx - S.front().comVx);
    b.momentumChangeY = m * (S.back().comVy - S.front().comVy);
    b.errorX = b.grfImpulseX - b.momentumChangeX;
    b.errorY = b.grfImpulseY + b.armImpulse - b.gravityImpulse - b.momentumChangeY;
    b.relativeX = b.brakingImpulse > 0 ? std::fabs(b.errorX) / b.brakingImpulse : 0;
    b.relativeY = b.grfImpulseY > 0 ? std::fabs(b.errorY) / b.grfImpulseY : 0;
    return b;
}

}  // namespace stride
