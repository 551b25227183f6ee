// The solution loader: read a fuzzed solution file (its model named relative
// to the scratch folder, as `stride simulate` resolves it) and check its
// controls and initial-state names against the shipped model, all that
// `stride simulate` does before it starts integrating.
#include <memory>

#include "fuzz_support.h"
#include "model/runner_model.h"
#include "simulate/solution.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stride;
    static const std::unique_ptr<RunnerModel> model = RunnerModel::buildFromFile(fuzz::scratchDir() + "/model.yaml");
    fuzz::loadsOrReportsInputError([&] {
        const Solution s =
            Solution::load(Config::loadString(fuzz::bytes(data, size), fuzz::scratchDir() + "/solution.yaml"));
        s.controlsFor(*model);
        s.toYaml();
    });
    return 0;
}
