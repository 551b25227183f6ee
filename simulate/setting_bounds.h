// The one table of bounds for the numeric settings of a simulation, each with
// its reason. The model file's `simulation:` block, a solution, an
// experiment's `simulation:` block and the command-line options
// (--accuracy, --max-step, ...) are all checked against it, so `stride model
// check`, `simulate`, `optimize`, `stability` and `bench` accept the same
// values, and nothing reaches Simbody that Simbody would assert on.
#pragma once
#include <string>
#include <vector>

#include "common/bound.h"

namespace stride {

struct SettingBound {
    const char* key;  // YAML key, e.g. "accuracy", "fall.min_hip_height", "trunk_velocity.y"
    const char* unit;
    Bound bound;
};

// Every bounded setting, in the order docs list them.
const std::vector<SettingBound>& settingBounds();

// The bound of `key` (a key of the table; std::logic_error otherwise).
const Bound& settingBound(const std::string& key);

// The most samples one simulation keeps (duration / sample_interval): the
// stride-duration and sample-interval bounds keep every run below it, and
// the simulator refuses a span that would exceed it.
constexpr double kMaxSamplesPerRun = 1.0e6;

}  // namespace stride
