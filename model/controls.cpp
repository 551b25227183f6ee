#include "model/controls.h"

#include <cmath>

#include "model/state_values.h"

namespace stride {

double ControlValues::excitation(int channel, double t, double phaseShift) const {
    if (!held.empty()) return held[static_cast<std::size_t>(channel) * 2 + (phaseShift != 0.0 ? 1 : 0)];
    const double T = strideDuration;
    double phase = t / T + phaseShift;  // in strides
    phase -= std::floor(phase);
    const double x = phase * kNodes;    // node coordinate in [0, kNodes)
    int k = static_cast<int>(x);
    if (k >= kNodes) k = kNodes - 1;
    const double w = x - k;
    const double* row = nodes.data() + static_cast<std::size_t>(channel) * kNodes;
    const double a = row[k];
    const double b = row[(k + 1) % kNodes];  // node 21 = node 1
    return a + w * (b - a);
}

void ControlsElement::realizeTopology(SimTK::State& s) const {
    index_ = s.allocateDiscreteVariable(forces_, SimTK::Stage::Instance,
                                        new SimTK::Value<ControlValues>(defaults_));
}

const ControlValues& ControlsElement::get(const SimTK::State& s) const {
    return stateValue<ControlValues>(s.getDiscreteVariable(forces_, index_));
}

ControlValues& ControlsElement::upd(SimTK::State& s) const {
    return updStateValue<ControlValues>(s.updDiscreteVariable(forces_, index_));
}

}  // namespace stride
