// The mean forward speed over the step: a floor (min_m_per_s), a ceiling
// (max_m_per_s), both (a band), or a target (target_m_per_s, an equality),
// normalized by `scale_m_per_s` (default 0.01: one unit is 1 cm/s).
#include "optimize/constraint.h"

namespace stride {
namespace {
class SpeedConstraint : public Constraint {
public:
    explicit SpeedConstraint(const Config& c) : Constraint(c) {
        c.allowOnly(withCommonKeys({"min_m_per_s", "max_m_per_s", "target_m_per_s", "scale_m_per_s"}));
        const bool bound = c.has("min_m_per_s") || c.has("max_m_per_s");
        if (c.has("target_m_per_s") == bound)
            c.fail("give target_m_per_s, or min_m_per_s and/or max_m_per_s");
        if (c.has("target_m_per_s")) target_ = c.positive("target_m_per_s");
        if (c.has("min_m_per_s")) min_ = c.positive("min_m_per_s");
        if (c.has("max_m_per_s")) max_ = c.positive("max_m_per_s");
        if (min_ > 0 && max_ > 0 && max_ <= min_) c["max_m_per_s"].fail("must be above min_m_per_s");
        if (c.has("scale_m_per_s")) scale_ = c.positive("scale_m_per_s");
    }
    std::string name() const override { return "speed"; }
    std::vector<ConstraintComponent> components() const override {
        if (target_ > 0) return {{"speed.target", true}};
        std::vector<ConstraintComponent> out;
        if (min_ > 0) out.push_back({"speed.min", false});
        if (max_ > 0) out.push_back({"speed.max", false});
        return out;
    }
    void values(const CostContext& c, std::vector<double>& out) const override {
        const double v = c.measures.speed;
        if (target_ > 0) {
            out.push_back((v - target_) / scale_);
            return;
        }
        if (min_ > 0) out.push_back((min_ - v) / scale_);
        if (max_ > 0) out.push_back((v - max_) / scale_);
    }

private:
    double min_ = 0, max_ = 0, target_ = 0, scale_ = 0.01;
};
}  // namespace
void registerSpeedConstraint() {
    registerConstraint("Speed", [](const Config& c) { return std::make_unique<SpeedConstraint>(c); });
}
}  // namespace stride
