#include "optimize/cost_term.h"

#include <cmath>
#include <mutex>

namespace stride {

CostTerm::CostTerm(const Config& c, bool scaleAtInitialByDefault) {
    weight_ = c.has("weight") ? c.nonNegative("weight") : 1.0;
    scaleFromInitial_ = scaleAtInitialByDefault;
    if (c.has("scale")) {
        const Config s = c["scale"];
        if (s.isScalar() && s.asString() == "initial") {
            scaleFromInitial_ = true;
        } else {
            scale_ = c.positive("scale");
            scaleFromInitial_ = false;
        }
    }
}

void CostTerm::setScaleFromInitial(double v) {
    scale_ = (std::isfinite(v) && std::fabs(v) > 1e-12) ? std::fabs(v) : 1.0;
}

std::vector<std::string> CostTerm::withCommonKeys(std::vector<std::string> keys) {
    keys.insert(keys.end(), {"type", "weight", "scale"});
    return keys;
}

namespace {
class MeasureTerm : public CostTerm {
public:
    MeasureTerm(const Config& c, std::string name, bool scaleAtInitial,
                std::function<double(const Measures&)> value)
        : CostTerm(c, scaleAtInitial), name_(std::move(name)), value_(std::move(value)) {
        c.allowOnly(withCommonKeys({}));
    }
    std::string name() const override { return name_; }
    double value(const CostContext& c) const override { return value_(c.measures); }

private:
    std::string name_;
    std::function<double(const Measures&)> value_;
};
}  // namespace

void registerMeasureTerm(const std::string& type, const std::string& name, bool scaleAtInitial,
                         std::function<double(const Measures&)> value) {
    registerCostTerm(type, [=](const Config& c) { return std::make_unique<MeasureTerm>(c, name, scaleAtInitial, value); });
}

// Defined in optimize/objectives/*.cpp.
void registerTracking();
void registerMinCoT();
void registerMinAct();
void registerMinStress();
void registerMaxSpeed();
void registerPeriodicity();
void registerVerticalPeriodicity();
void registerPassiveMoments();
void registerGrfImpulse();
void registerTargetSpeed();
void registerSpeedRange();

void registerBuiltinCostTerms() {
    static std::once_flag once;
    std::call_once(once, [] {
        registerTracking();
        registerMinCoT();
        registerMinAct();
        registerMinStress();
        registerMaxSpeed();
        registerPeriodicity();
        registerVerticalPeriodicity();
        registerPassiveMoments();
        registerGrfImpulse();
        registerTargetSpeed();
        registerSpeedRange();
    });
}

std::unique_ptr<CostTerm> makeCostTerm(const Config& c) {
    registerBuiltinCostTerms();
    if (!c.isMap()) c.fail("a cost term is a map with a `type:`");
    const std::string type = c.string("type");
    const auto* f = CostTermRegistry::instance().find(type);
    if (!f && type == "Python")
        c["type"].fail("a Python cost term runs only from the Python module (stride.optimize; docs/python.md)");
    if (!f) {
        std::string known;
        for (const auto& t : CostTermRegistry::instance().types()) known += (known.empty() ? "" : ", ") + t;
        c["type"].fail("unknown objective or penalty '" + type + "' (known: " + known + ")");
    }
    return (*f)(c);
}

}  // namespace stride
