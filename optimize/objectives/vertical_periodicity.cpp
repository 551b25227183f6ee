// Vertical periodicity: the CoM's vertical velocity at the end of the step
// against its start, (|dvy| - tolerance)^2 beyond the tolerance [m^2/s^2].
// Not one of Miller's penalties (the spec's periodicity is the segments'
// angles and angular velocities only): without it a step may end falling
// faster than it began, and so save the vertical impulse a steady gait
// must make (README, "Objectives and penalties"; the committed runs of
// studies 1-3 end the step 0.26-0.91 m/s faster downward than they begin).
#include <cmath>

#include "optimize/cost_term.h"

namespace stride {
namespace {
class VerticalPeriodicity : public CostTerm {
public:
    explicit VerticalPeriodicity(const Config& c) : CostTerm(c, false) {
        c.allowOnly(withCommonKeys({"tolerance_m_per_s"}));
        tolerance_ = c.has("tolerance_m_per_s") ? c.nonNegative("tolerance_m_per_s") : 0.05;
    }
    std::string name() const override { return "vertical_periodicity"; }
    double value(const CostContext& c) const override {
        const double excess = std::fabs(c.measures.comVyChange) - tolerance_;
        if (std::isnan(excess)) return excess;  // never "within tolerance"
        return excess > 0 ? excess * excess : 0.0;
    }

private:
    double tolerance_;
};
}  // namespace
void registerVerticalPeriodicity() {
    registerCostTerm("VerticalPeriodicity", [](const Config& c) { return std::make_unique<VerticalPeriodicity>(c); });
}
}  // namespace stride
