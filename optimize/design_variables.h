// The decision vector of a problem: each entry a named quantity of the
// solution file, scaled to [0, 1] between its bounds (docs/optimization.md 1).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "common/config.h"
#include "simulate/solution.h"

namespace stride {

struct DesignVariable {
    std::string name;   // e.g. "excitation.VAS.3", "initial_speed.knee_r", "stride_duration"
    double lower = 0, upper = 1;
    std::function<double&(Solution&)> ref;  // the solution entry it sets, or
    // a change of the base solution's entries (the per-muscle excitation gains
    // and offsets), applied after every `ref` variable; `neutral` is the value
    // that leaves the base unchanged (what encode() returns for it).
    std::function<void(Solution&, double)> apply;
    double neutral = 0;
};

class DesignVariables {
public:
    // Parse an experiment's `variables:` block against the start solution and
    // the model's muscle groups. Bounds given as [lo, hi] are absolute; a single
    // number w means start +- w. Errors name the file, line and key.
    static DesignVariables parse(const Config& block, const Solution& start,
                                 const std::vector<std::string>& muscleGroups);

    std::size_t size() const { return vars_.size(); }
    // Index of the variable called `name`, or -1.
    long indexOf(const std::string& name) const;
    // New bounds for variable i (the bound rule of optimize_job.h widens one).
    void setBounds(std::size_t i, double lower, double upper);
    const std::vector<DesignVariable>& variables() const { return vars_; }

    // x in [0,1]^n -> a copy of `base` with every variable set. Gains and
    // offsets act on base's excitation pattern: e = clamp(gain e_base + offset, 0, 1).
    Solution decode(const std::vector<double>& x, const Solution& base) const;
    // The start solution's values, scaled (clamped into [0, 1]).
    std::vector<double> encode(const Solution& s) const;

private:
    std::vector<DesignVariable> vars_;
};

}  // namespace stride
