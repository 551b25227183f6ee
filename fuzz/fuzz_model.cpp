// The model loader: `stride model check` on fuzzed model files (parse, build
// the Simbody System, print the summary).
#include <sstream>

#include "fuzz_support.h"
#include "model/model_summary.h"
#include "model/runner_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stride;
    const std::string text = fuzz::bytes(data, size);
    if (fuzz::mentionsPlugins(text)) return 0;
    fuzz::loadsOrReportsInputError([&] {
        auto model = RunnerModel::build(Config::loadString(text, "model.yaml"));
        std::ostringstream summary;
        printModelSummary(*model, summary);
    });
    return 0;
}
