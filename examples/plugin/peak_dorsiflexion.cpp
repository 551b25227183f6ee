// PeakDorsiflexion: the largest ankle dorsiflexion of one side over the stride
// [deg], the maximum of stride.csv's ankle_dorsiflexion_<side>_deg column; for
// example to see what an ankle exoskeleton does to the ankle's range.
//
// Experiment file entry (under `cost:`; the experiment names this plugin in `plugins:`):
//   - {type: PeakDorsiflexion, side: r, weight: 1, scale: 1}
// Its part in history.csv and summary.yaml's cost_parts: peak_dorsiflexion_<side>.
//
// The pattern of every stride objective (docs/extending.md): a CostTerm whose
// constructor reads and checks its options and whose value() reads the
// evaluated step, stride table or measures; registered under its `type:`.
#include <algorithm>
#include <stdexcept>

#include "optimize/cost_term.h"

namespace {

using stride::Config;
using stride::CostContext;

class PeakDorsiflexion : public stride::CostTerm {
public:
    // Default scale 1 (false: not the value at the initial guess).
    explicit PeakDorsiflexion(const Config& c) : CostTerm(c, false) {
        c.allowOnly(withCommonKeys({"side"}));
        side_ = c.string("side", "r");
        if (side_ != "r" && side_ != "l") c["side"].fail("expected r or l, found '" + side_ + "'");
    }
    std::string name() const override { return "peak_dorsiflexion_" + side_; }
    double value(const CostContext& c) const override {
        const std::string column = "ankle_dorsiflexion_" + side_ + "_deg";
        if (!c.stride.has(column))
            throw std::runtime_error("PeakDorsiflexion: model '" + c.model.name() +
                                     "' has no ankle_dorsiflexion coordinate");
        const std::vector<double>& angles = c.stride.column(column);
        return *std::max_element(angles.begin(), angles.end());
    }

private:
    std::string side_;
};

const bool registered = [] {
    stride::registerCostTerm("PeakDorsiflexion",
                             [](const Config& c) { return std::make_unique<PeakDorsiflexion>(c); });
    return true;
}();

}  // namespace
