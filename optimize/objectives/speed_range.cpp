// eps_speed as a band: (v_min - v)^2 below the band, (v - v_max)^2 above it,
// 0 inside [m^2/s^2]. A criterion that is cheaper slower (MinAct, MinStress)
// otherwise leaves the speed range it is judged in; a floor, unlike
// TargetSpeed's equality, leaves the speed free wherever it is allowed.
#include <limits>

#include "common/config.h"
#include "optimize/cost_term.h"
#include "simulate/solution.h"

namespace stride {
namespace {
class SpeedRange : public CostTerm {
public:
    explicit SpeedRange(const Config& c) : CostTerm(c, false) {
        c.allowOnly(withCommonKeys({"min_m_per_s", "max_m_per_s"}));
        if (!c.has("min_m_per_s") && !c.has("max_m_per_s"))
            c.fail("give min_m_per_s, max_m_per_s or both");
        if (c.has("min_m_per_s")) min_ = c.positive("min_m_per_s");
        if (c.has("max_m_per_s")) max_ = c.positive("max_m_per_s");
        if (max_ <= min_) c["max_m_per_s"].fail("must be above min_m_per_s");
    }
    std::string name() const override { return "speed_range"; }
    double value(const CostContext& c) const override {
        const double v = c.measures.speed;
        const double d = v < min_ ? min_ - v : v > max_ ? v - max_ : v - v;  // v - v keeps a NaN
        return d * d;
    }

private:
    double min_ = -std::numeric_limits<double>::infinity();
    double max_ = std::numeric_limits<double>::infinity();
};
}  // namespace
void registerSpeedRange() {
    registerCostTerm("SpeedRange", [](const Config& c) { return std::make_unique<SpeedRange>(c); });
}
}  // namespace stride
