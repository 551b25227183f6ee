// The experiment loader: what `stride optimize` reads and checks before any
// evaluation: the experiment file (written to the scratch folder, since it
// names its start solution, model and reference relative to itself), its
// model changes, decision variables, cost terms and optimizer options.
#include "fuzz_support.h"
#include "optimize/experiment.h"
#include "optimize/optimizer_registry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stride;
    const std::string path = fuzz::scratchDir() + "/experiment.yaml";
    fuzz::writeText(path, fuzz::bytes(data, size));
    fuzz::loadsOrReportsInputError([&] {
        const Experiment e = Experiment::loadFile(path);
        makeOptimizer(e.optimizer);
        if (e.modelChanged) e.modelYaml();
    });
    return 0;
}
