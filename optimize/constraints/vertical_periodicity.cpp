// The CoM's vertical velocity at the end of the step against its start,
// |dv_y| <= tolerance_m_per_s (default 0.05; 0: an equality in m/s).
#include "optimize/constraint.h"

namespace stride {
namespace {
class VerticalPeriodicityConstraint : public Constraint {
public:
    explicit VerticalPeriodicityConstraint(const Config& c) : Constraint(c) {
        c.allowOnly(withCommonKeys({"tolerance_m_per_s"}));
        tolerance_ = c.has("tolerance_m_per_s") ? c.nonNegative("tolerance_m_per_s") : 0.05;
    }
    std::string name() const override { return "vertical_periodicity"; }
    std::vector<ConstraintComponent> components() const override {
        std::vector<ConstraintComponent> out;
        addBandOrEquality(name(), tolerance_, out);
        return out;
    }
    void values(const CostContext& c, std::vector<double>& out) const override {
        const double e = c.measures.comVyChange;
        bandOrEqualityValues(e, tolerance_, out);
    }

private:
    double tolerance_;
};
}  // namespace
void registerVerticalPeriodicityConstraint() {
    registerConstraint("VerticalPeriodicity",
                       [](const Config& c) { return std::make_unique<VerticalPeriodicityConstraint>(c); });
}
}  // namespace stride
