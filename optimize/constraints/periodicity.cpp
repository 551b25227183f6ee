// Periodicity as constraints: each of the 9 segments' angle and angular
// velocity, final state mirrored left-to-right minus initial state, within
// its tolerance (a band, two inequalities per quantity; a tolerance of 0
// makes it an equality, normalized by 1 deg or 1 deg/s). The cost term of
// the same name is Miller's penalty, zero inside and squared outside: that
// cliff at the tolerance is what this form avoids.
#include <cmath>

#include "optimize/constraint.h"

namespace stride {
namespace {
const char* const kSegments[] = {"trunk", "thigh_r", "shank_r", "foot_r", "toes_r",
                                 "thigh_l", "shank_l", "foot_l", "toes_l"};
constexpr std::size_t kCount = sizeof kSegments / sizeof kSegments[0];

class PeriodicityConstraint : public Constraint {
public:
    explicit PeriodicityConstraint(const Config& c) : Constraint(c) {
        c.allowOnly(withCommonKeys({"angle_tolerance_deg", "velocity_tolerance_deg_per_s"}));
        angleTol_ = c.has("angle_tolerance_deg") ? c.nonNegative("angle_tolerance_deg") : 3.0;
        velocityTol_ = c.has("velocity_tolerance_deg_per_s") ? c.nonNegative("velocity_tolerance_deg_per_s") : 20.0;
    }
    std::string name() const override { return "periodicity"; }
    std::vector<ConstraintComponent> components() const override {
        std::vector<ConstraintComponent> out;
        for (const auto& [kind, tol] : {std::pair{"angle", angleTol_}, std::pair{"velocity", velocityTol_}})
            for (const char* s : kSegments) addBandOrEquality(std::string("periodicity.") + s + "." + kind, tol, out);
        return out;
    }
    void values(const CostContext& c, std::vector<double>& out) const override {
        const auto& p = c.measures.periodicity.result;
        if (p.angle_errors_deg.size() != kCount || p.velocity_errors_deg_s.size() != kCount)
            throw std::runtime_error("the Periodicity constraint expects the 9 segments of the 2D runner, found " +
                                     std::to_string(p.angle_errors_deg.size()));
        for (double e : p.angle_errors_deg) bandOrEqualityValues(e, angleTol_, out);
        for (double e : p.velocity_errors_deg_s) bandOrEqualityValues(e, velocityTol_, out);
    }

private:
    double angleTol_, velocityTol_;
};
}  // namespace
void registerPeriodicityConstraint() {
    registerConstraint("Periodicity", [](const Config& c) { return std::make_unique<PeriodicityConstraint>(c); });
}
}  // namespace stride
