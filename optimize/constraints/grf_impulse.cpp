// The horizontal impulse balance of steady running: propelling impulse P
// over braking impulse B of the horizontal GRF (both feet, over the step),
// |P/B - 1| <= tolerance (default 0.03; 0: an equality). P/B - 1 is smooth
// where the cost term's max(P, B)/min(P, B) - 1 has a kink at balance.
#include "optimize/constraint.h"

namespace stride {
namespace {
class GrfImpulseConstraint : public Constraint {
public:
    explicit GrfImpulseConstraint(const Config& c) : Constraint(c) {
        c.allowOnly(withCommonKeys({"tolerance"}));
        tolerance_ = c.has("tolerance") ? c.nonNegative("tolerance") : 0.03;
    }
    std::string name() const override { return "grf_impulse"; }
    std::vector<ConstraintComponent> components() const override {
        std::vector<ConstraintComponent> out;
        addBandOrEquality(name(), tolerance_, out);
        return out;
    }
    void values(const CostContext& c, std::vector<double>& out) const override {
        const double B = c.measures.grfBrakingImpulse, P = c.measures.grfPropellingImpulse;
        const double e = B > 0 ? P / B - 1 : 1e3;
        bandOrEqualityValues(e, tolerance_, out);
    }

private:
    double tolerance_;
};
}  // namespace
void registerGrfImpulseConstraint() {
    registerConstraint("GrfImpulse", [](const Config& c) { return std::make_unique<GrfImpulseConstraint>(c); });
}
}  // namespace stride
