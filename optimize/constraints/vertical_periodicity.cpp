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
        if (tolerance_ > 0) addBand(name(), out);
        else out.push_back({name(), true});
        return out;
    }
    void values(const CostContext& c, std::vector<double>& out) const override {
        const double e = c.measures.comVyChange;
        if (tolerance_ > 0) bandValues(e, tolerance_, out);
        else out.push_back(e);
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
