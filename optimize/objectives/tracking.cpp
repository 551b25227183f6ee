// Tracking: OC = sum_i sum_j ((X_sim_ij - X_ref_ij) / SD_i)^2 / (n_var n) over
// hip, knee, ankle angle and horizontal and vertical GRF at the n = 101 stride
// points; SD_i is the reference's stride-averaged SD (docs/optimization.md 2).
#include "optimize/cost_term.h"

namespace stride {
namespace {
class Tracking : public CostTerm {
public:
    explicit Tracking(const Config& c) : CostTerm(c, false) { c.allowOnly(withCommonKeys({})); }
    std::string name() const override { return "tracking"; }
    bool needsReference() const override { return true; }
    double value(const CostContext& c) const override {
        // Measures hold the RMSE of each variable in SD units: OC is the mean square.
        double sum = 0;
        int n = 0;
        for (const char* k : {"hip", "knee", "ankle", "grf_x", "grf_y"}) {
            auto it = c.measures.rmse.find(k);
            if (it == c.measures.rmse.end()) continue;
            sum += it->second.in_sd * it->second.in_sd;
            ++n;
        }
        return n ? sum / n : 0.0;
    }
};
}  // namespace
void registerTracking() {
    registerCostTerm("Tracking", [](const Config& c) { return std::make_unique<Tracking>(c); });
}
}  // namespace stride
