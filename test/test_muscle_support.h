// Helpers of the muscle tests: the shipped model file's muscles, each entry
// merged with muscle_defaults as the model builder does it.
#pragma once
#include <memory>
#include <string>

#include "common/config.h"
#include "musclemodel/hill_config.h"

namespace stride::testing {

inline std::string shippedModelPath() { return std::string(STRIDE_SOURCE_DIR) + "/models/runner2d.yaml"; }

// Entry keys override the defaults.
inline Config mergedMuscleEntry(const Config& file, std::size_t i) {
    const Config entry = file["muscles"].at(i);
    // Named, not `file["muscle_defaults"].node()` in the loop header: node()
    // returns a reference into the Config, which would die before the loop.
    const Config defaults = file["muscle_defaults"];
    YAML::Node merged(YAML::NodeType::Map);
    for (const auto& kv : defaults.node()) merged[kv.first.Scalar()] = kv.second;
    for (const auto& kv : entry.node()) merged[kv.first.Scalar()] = kv.second;
    return Config(merged, std::make_shared<const std::string>(file.file()), entry.path());
}

inline Config shippedMuscleEntry(const std::string& name) {
    const Config file = Config::loadFile(shippedModelPath());
    const Config muscles = file["muscles"];
    for (std::size_t i = 0; i < muscles.size(); ++i)
        if (muscles.at(i).string("name") == name) return mergedMuscleEntry(file, i);
    throw std::logic_error("no muscle '" + name + "' in the shipped model");
}

inline hill::HillMuscleDefinition shippedMuscle(const std::string& name) {
    return hill::readHillMuscle(shippedMuscleEntry(name));
}

}  // namespace stride::testing
