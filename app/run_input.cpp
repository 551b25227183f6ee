#include "app/run_input.h"

#include <filesystem>

#include "common/input_error.h"

std::string solutionFileOf(const std::string& input) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(input)) return input;
    const std::string best = (fs::path(input) / "best.yaml").string();
    if (!fs::exists(best))
        throw stride::InputError(input, 0, "", "a run folder must hold best.yaml (the result of stride optimize)");
    return best;
}
