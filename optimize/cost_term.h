// Objectives and penalties: f = sum of weight * raw / scale over the terms of
// an experiment file's `cost:` list (docs/optimization.md 2). One term per file in
// optimize/objectives/, each registered under its YAML `type:` (as Moco's
// goals: a weight, a scale and a few options, nothing else).
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "common/config.h"
#include "common/reference_data.h"
#include "common/registry.h"
#include "simulate/measures.h"

namespace stride {

// What a term sees of one evaluated candidate.
struct CostContext {
    const RunnerModel& model;
    const Solution& solution;
    const StepResult& step;
    const StrideTable& stride;
    const Measures& measures;
    const ReferenceData* reference;  // the experiment's reference, if any
};

class CostTerm {
public:
    // Reads `weight` (default 1) and `scale` (a positive number, or "initial":
    // the term's magnitude at the initial guess; default: `defaultScale`).
    explicit CostTerm(const Config& c, bool scaleAtInitialByDefault);
    virtual ~CostTerm() = default;

    virtual std::string name() const = 0;  // part name in history.csv
    // The unweighted, unscaled value for a completed step.
    virtual double value(const CostContext& c) const = 0;
    // Whether the term needs a reference file (Tracking does).
    virtual bool needsReference() const { return false; }

    double weight() const { return weight_; }
    double scale() const { return scale_; }
    bool scaleFromInitial() const { return scaleFromInitial_; }
    // Set the scale from the value at the initial guess (|v|, or 1 if it is 0 or not finite).
    void setScaleFromInitial(double initialValue);
    double weighted(const CostContext& c) const { return weight_ * value(c) / scale_; }

protected:
    // Keys this term reads besides type, weight and scale.
    static std::vector<std::string> withCommonKeys(std::vector<std::string> keys);

private:
    double weight_ = 1;
    double scale_ = 1;
    bool scaleFromInitial_ = false;
};

using CostTermFactory = std::unique_ptr<CostTerm>(const Config& c);
using CostTermRegistry = Registry<CostTermFactory>;

inline void registerCostTerm(const std::string& type, CostTermRegistry::Factory f) {
    CostTermRegistry::instance().add(type, std::move(f));
}
// Register a term whose value is one number of the Measures (most criteria
// and penalties), so that its file holds only its definition.
void registerMeasureTerm(const std::string& type, const std::string& name, bool scaleAtInitialByDefault,
                         std::function<double(const Measures&)> value);

void registerBuiltinCostTerms();  // once; thread-safe
std::unique_ptr<CostTerm> makeCostTerm(const Config& c);  // InputError on unknown type

}  // namespace stride
