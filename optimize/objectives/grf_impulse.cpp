// eps_grf (sprinting): the larger of the braking and propelling impulses of the
// horizontal GRF over the smaller, minus one (zero when they balance).
// Option `tolerance` (default 0, the spec's term): an imbalance up to it costs
// nothing and only the excess counts, max(0, eps_grf - tolerance). As with the
// periodicity tolerances, a band rather than an equality: a penalty that holds
// eps_grf at exactly 0 confines CMA-ES to a surface, and its step size then
// shrinks until the criterion stops moving. A 3 % imbalance changes the
// forward speed by under 0.01 m/s per step. Default scale: 1.
#include <cmath>

#include "optimize/cost_term.h"

namespace stride {
namespace {
class GrfImpulse : public CostTerm {
public:
    explicit GrfImpulse(const Config& c) : CostTerm(c, false) {
        c.allowOnly(withCommonKeys({"tolerance"}));
        tolerance_ = c.has("tolerance") ? c.nonNegative("tolerance") : 0.0;
    }
    std::string name() const override { return "grf_impulse"; }
    double value(const CostContext& c) const override {
        const double e = c.measures.grfImpulseImbalance;
        if (std::isnan(e)) return e;  // a failed measure stays visible
        return e > tolerance_ ? e - tolerance_ : 0.0;
    }

private:
    double tolerance_;
};
}  // namespace
void registerGrfImpulse() {
    registerCostTerm("GrfImpulse", [](const Config& c) { return std::make_unique<GrfImpulse>(c); });
}
}  // namespace stride
