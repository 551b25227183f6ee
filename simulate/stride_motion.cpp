#include "simulate/stride_motion.h"

#include <cmath>
#include <limits>

namespace stride {

namespace {

// Index of the other side's twin of each coordinate ("hip_r" <-> "hip_l"), itself if none.
std::vector<std::size_t> mirrorMap(const RunnerModel& model) {
    const auto& coords = model.coordinates();
    std::vector<std::size_t> map(coords.size());
    for (std::size_t i = 0; i < coords.size(); ++i) {
        map[i] = i;
        const std::string& n = coords[i].name;
        if (n.size() < 2 || n[n.size() - 2] != '_') continue;
        const char other = n.back() == 'r' ? 'l' : n.back() == 'l' ? 'r' : 0;
        if (!other) continue;
        const std::string twin = n.substr(0, n.size() - 1) + other;
        for (std::size_t j = 0; j < coords.size(); ++j)
            if (coords[j].name == twin) map[i] = j;
    }
    return map;
}

}  // namespace

std::vector<MotionFrame> fullStrideMotion(const RunnerModel& model, const StepSimulator& sim,
                                          const StepResult& step, double strideDuration) {
    const auto& names = sim.outputNames();
    const auto& feet = model.feet();
    std::vector<int> copColumn(feet.size(), -1);
    for (std::size_t k = 0; k < feet.size(); ++k)
        for (std::size_t o = 0; o < names.size(); ++o)
            if (names[o] == "foot_" + feet[k]->side() + ".cop_x") copColumn[k] = static_cast<int>(o);
    std::vector<MotionFrame> frames;
    for (const Sample& s : step.samples) {
        MotionFrame f{s.t, s.q, s.u, s.footForce, {}};
        for (std::size_t k = 0; k < feet.size(); ++k)
            f.copX.push_back(copColumn[k] >= 0 && static_cast<std::size_t>(copColumn[k]) < s.outputs.size()
                                 ? s.outputs[copColumn[k]]
                                 : std::numeric_limits<double>::quiet_NaN());
        f.footForce.resize(feet.size(), SimTK::Vec2(0, 0));
        frames.push_back(std::move(f));
    }
    const double half = strideDuration / 2;
    const bool halfStep = step.ok() && std::fabs(step.targetTime - half) < 1e-9 && !frames.empty();
    if (!halfStep) return frames;

    // The second half: each first-half frame with sides swapped, at t + T/2,
    // advanced by the step's forward displacement (the root's x).
    const std::vector<std::size_t> twin = mirrorMap(model);
    std::vector<std::size_t> footTwin(feet.size());
    for (std::size_t k = 0; k < feet.size(); ++k) {
        footTwin[k] = k;
        for (std::size_t j = 0; j < feet.size(); ++j)
            if (feet[j]->side() != feet[k]->side()) footTwin[k] = j;
    }
    const std::size_t xIndex = 1;  // the root's x (after its rotation)
    const double advance = frames.back().q[xIndex] - frames.front().q[xIndex];
    while (frames.size() > 1 && frames.back().t > half - 1e-9) frames.pop_back();  // the mirror of t = 0 replaces it
    const std::size_t n = frames.size();
    frames.reserve(2 * n);  // src below stays valid
    for (std::size_t i = 0; i < n; ++i) {
        MotionFrame m = frames[i];
        const MotionFrame& src = frames[i];
        m.t += half;
        for (std::size_t c = 0; c < twin.size(); ++c) {
            m.q[c] = src.q[twin[c]];
            m.u[c] = src.u[twin[c]];
        }
        m.q[xIndex] += advance;
        for (std::size_t k = 0; k < feet.size(); ++k) {
            m.footForce[k] = src.footForce[footTwin[k]];
            m.copX[k] = src.copX[footTwin[k]] + advance;
        }
        frames.push_back(std::move(m));
    }
    return frames;
}

}  // namespace stride
