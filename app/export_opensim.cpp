// stride export-opensim RUN_DIR|SOLUTION.yaml -o DIR: the run as OpenSim files
// (opensim_export/opensim_export.h). A run folder's best.yaml is simulated;
// the motion is the step and its mirror image (simulate/stride_motion.h).
#include <cstdio>
#include <iostream>

#include "app/commands.h"

#include "common/option_parser.h"
#include "app/run_input.h"
#include "common/input_error.h"
#include "opensim_export/opensim_export.h"
#include "simulate/run.h"

namespace {


}  // namespace

int exportOpenSimCommand(const std::vector<std::string>& args) {
    std::string input, outDir;
    stride::OptionParser p("export-opensim", "Write a run as OpenSim 4.x files: DIR/model.osim, motion.mot (the "
                                             "full stride), grf.mot, external_loads.xml and path_fit.csv "
                                             "(docs/opensim.md).");
    p.positional("RUN_DIR|SOLUTION.yaml", "a run directory (its best.yaml) or a solution file", &input);
    p.text("-o", "DIR", "output directory", &outDir, true);
    p.alias("--output", "-o");
    if (!p.parse(args)) return 0;
    const std::string solutionFile = solutionFileOf(input);
    const stride::Solution solution = stride::Solution::loadFile(solutionFile);
    stride::prepareOutputDirectory(outDir);
    const stride::SimulationRun run = stride::simulateSolution(solution, stride::SimulateOptions{});
    const auto result = stride::opensim::exportOpenSim(run, outDir, "solution: " + solutionFile);
    std::printf("simulated: status %s, %zu samples; the motion is the step and its mirror image\n",
                run.measures.status.c_str(), run.step.samples.size());
    std::printf("muscle paths fitted to the model's lengths (RMS over the motion's range +- 10 deg):\n");
    std::printf("  %-8s %12s %16s %14s\n", "muscle", "length [mm]", "moment arm [mm]", "range [mm]");
    for (const auto& f : result.fits)
        std::printf("  %-8s %12.2f %16.2f %14.1f\n", f.muscle.c_str(), 1000 * f.fit.lengthRms,
                    1000 * f.fit.momentArmRms, 1000 * f.fit.lengthRange);
    std::printf("wrote %s/{", outDir.c_str());
    for (std::size_t i = 0; i < result.files.size(); ++i)
        std::printf("%s%s", i ? ", " : "", result.files[i].c_str());
    std::printf("}\n");
    return 0;
}
