// The experiment loader: what `stride optimize` reads and checks before any
// evaluation: the experiment file (written to the scratch folder, since it
// names its start solution, model and reference relative to itself), its
// model changes, decision variables, cost terms and optimizer options.
//
// An input may carry a model of its own after a line "%%model": that part is
// written to fuzzed_model.yaml, so model changes also meet malformed models
// (an experiment names it with `model: fuzzed_model.yaml`).
#include "fuzz_support.h"
#include "optimize/experiment.h"
#include "optimize/optimizer_registry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stride;
    const std::string input = fuzz::bytes(data, size);
    if (fuzz::mentionsPlugins(input)) return 0;  // its own model could load libraries
    const std::string marker = "\n%%model\n";
    const auto split = input.find(marker);
    const std::string path = fuzz::scratchDir() + "/experiment.yaml";
    fuzz::writeText(path, input.substr(0, split));
    fuzz::writeText(fuzz::scratchDir() + "/fuzzed_model.yaml",
                    split == std::string::npos ? std::string() : input.substr(split + marker.size()));
    fuzz::loadsOrReportsInputError([&] {
        const Experiment e = Experiment::loadFile(path);
        makeOptimizer(e.optimizer);
        if (e.modelChanged) e.modelYaml();
    });
    return 0;
}
