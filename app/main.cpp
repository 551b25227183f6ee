// The `stride` command. Exit status: 0 success, 1 runtime failure, 2 bad input.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/input_error.h"
#include "common/plugins.h"
#include "model/model_summary.h"
#include "model/runner_model.h"
#include "simulate/run.h"
#include "collocation/collocation_job.h"
#include "optimize/optimize_job.h"
#include "stability/stability_job.h"
#include "common/atomic_file.h"
#include "common/option_parser.h"
#include "common/run_directory.h"
#include "simulate/setting_bounds.h"

namespace {

int modelCheck(const std::vector<std::string>& args) {
    std::string modelFile;
    stride::OptionParser p("model check", "Check a model file (and its simulation: block, as simulate reads it) "
                                          "and print its summary.");
    p.positional("MODEL.yaml", "the model file", &modelFile);
    if (!p.parse(args)) return 0;
    auto model = stride::RunnerModel::buildFromFile(modelFile);
    stride::settingsFor(*model, {});  // the simulation: block, checked as simulate checks it
    stride::printModelSummary(*model, std::cout);
    for (const auto& p : stride::loadedPlugins()) std::cout << "plugin: " << p << "\n";
    std::cout << "model check: ok\n";
    return 0;
}

int simulate(const std::vector<std::string>& args) {
    std::string solutionFile, outDir;
    stride::SimulateOptions opt;
    bool fullStride = false, force = false;
    stride::OptionParser p("simulate", "Simulate one step of a solution and write DIR/{states.sto, outputs.sto, "
                                       "stride.csv, summary.yaml}.");
    p.positional("SOLUTION.yaml", "the solution (controls and initial state)", &solutionFile);
    p.text("-o", "DIR", "output directory (refused if it holds a run, unless --force)", &outDir, true);
    p.alias("--output", "-o");
    p.text("--reference", "REF.csv", "reference data: RMSE in SD units in summary.yaml", &opt.referenceFile);
    p.text("--emg", "EMG.csv", "EMG envelopes: timing agreement in summary.yaml", &opt.emgFile);
    p.flag("--full-stride", "simulate two steps instead of one step and symmetry", &fullStride);
    p.text("--integrator", "NAME", "integrator (default: the model file's)", &opt.integrator);
    p.number("--accuracy", "A", "integrator accuracy", stride::settingBound("accuracy"), &opt.accuracy);
    p.integer("--fixed-steps", "N", "N equal integrator steps without error control (0: adaptive; default: "
              "the solution's simulation: block)", 0, 1000000, &opt.fixedSteps);
    p.flag("--force", "replace the run in DIR", &force);
    if (!p.parse(args)) return 0;
    if (fullStride) opt.fullStride = 1;
    stride::checkRunDirectory(outDir, force, false);
    const stride::Solution solution = stride::Solution::loadFile(solutionFile);
    stride::RunDirectory dir(outDir, stride::kSimulationFiles, false);
    dir.begin();
    stride::SimulationRun run = stride::simulateSolution(solution, opt);
    stride::writeSimulationFiles(outDir, *run.model, *run.simulator, run.step, run.stride, run.measures,
                                 "solution: " + solutionFile);
    dir.finish();
    const auto& m = run.measures;
    if (m.status != "ok") {
        std::printf("status %s%s%s | NOT A GAIT: the step stopped at %.0f of %.0f ms; no gait measures "
                    "(summary.yaml: .nan)\n",
                    m.status.c_str(), m.reason.empty() ? "" : ": ", m.reason.c_str(), 1000 * m.endTime,
                    1000 * m.targetTime);
    } else {
        std::printf("status %s%s%s | speed %.3f m/s, stride %.3f m at %.3f Hz, stance %.1f %%, flight %.1f %%,"
                    " CoT %.2f J/(m kg) | %.0f ms simulated in %.3f s (%.1fx real time)\n",
                    m.status.c_str(), m.reason.empty() ? "" : ": ", m.reason.c_str(), m.speed, m.strideLength,
                    m.strideFrequency, 100 * m.stanceFraction, 100 * m.flightFraction, m.costOfTransport,
                    1000 * m.endTime, m.simWallTimeS, m.endTime / std::max(1e-9, m.simWallTimeS));
    }
    std::printf("wrote %s/{states.sto, outputs.sto, stride.csv, summary.yaml}\n", outDir.c_str());
    return 0;
}

int optimize(const std::vector<std::string>& args) {
    stride::OptimizeJobOptions o;
    std::int64_t budget = 0;
    stride::OptionParser p("optimize",
                           "Optimize the controls of an experiment; writes DIR/{best.yaml, history.csv, checkpoint}\n"
                           "and the simulation of the best solution. Under mpirun or srun it runs over MPI ranks\n"
                           "(docs/cluster.md). DIR/INCOMPLETE marks a run that has not finished.");
    p.positional("EXPERIMENT.yaml", "the experiment file", &o.experimentFile);
    p.text("-o", "DIR", "output directory (refused if it holds a run, unless --force or --resume)", &o.outDir, true);
    p.alias("--output", "-o");
    p.integer("--threads", "N", "worker threads per process (0: one per core)", 0, stride::kMaxThreads, &o.threads);
    p.flag("--resume", "continue from DIR/checkpoint (the same problem only)", &o.resume);
    p.flag("--force", "replace the run in DIR", &o.force);
    p.integer("--budget", "EVALS", "evaluations of the whole run (default: the experiment's budget)", 1,
              1000000000000LL, &budget);
    p.number("--seconds", "S", "wall time of this session", stride::settingBound("seconds"), &o.maxSeconds);
    p.number("--rank-timeout", "S", "MPI: seconds a rank may hold a candidate (0: automatic)",
             stride::settingBound("rank_timeout"), &o.rankTimeout);
    p.flag("--quiet", "no progress lines", &o.quiet);
    p.list("--variants", "NAME,NAME...", "a sweep's named variants only", &o.variants);
    if (!p.parse(args)) return 0;
    if (p.given("--budget")) o.maxEvaluations = budget;
    if (o.resume && o.force) throw stride::InputError("command line", 0, "--force", "give --resume or --force, not both");
    stride::registerCollocation();  // optimizer: {type: collocation}
    return stride::runOptimizeJob(o);
}

int stability(const std::vector<std::string>& args) {
    stride::stability::StabilityOptions o;
    if (!stride::stability::parseStabilityArguments(args, o)) return 0;
    return stride::stability::runStability(o);
}

// The commands: name (as typed after `stride`), one line of help, the function.
// A new command adds one line here (its implementation in its own app/ file).
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const std::vector<std::string>&);
};
const Command kCommands[] = {
    {"model check", "check a model file and print its summary", modelCheck},
    {"simulate", "simulate one step of a solution and write its files", simulate},
    {"optimize", "optimize the controls of an experiment", optimize},
    {"stability", "Floquet multipliers and return map of a solution's step", stability},
    {"bench", "simulation speed and accuracy against a baseline", benchCommand},
    {"gradient-check", "finite-difference gradients of an experiment at two steps", gradientCheckCommand},
    {"export-opensim", "a run as OpenSim 4.x files (model, motion, GRF, external loads)", exportOpenSimCommand},
    {"animate", "a stick-figure animation of a run's stride (GIF or MP4)", animateCommand},
    {"compare", "one table of several runs' summaries", compareCommand},
};

std::string usage() {
    std::string u =
        "stride: predictive simulation of human running on Simbody\n"
        "\n"
        "usage: stride COMMAND ARGUMENTS...   (stride COMMAND --help: its synopsis and options)\n"
        "       stride --version\n"
        "\n"
        "commands:\n";
    for (const Command& c : kCommands) {
        std::string name = c.name;
        u += "  stride " + name + std::string(name.size() < 16 ? 16 - name.size() : 2, ' ') + c.summary + "\n";
    }
    u += "\n"
         "Plugins (shared libraries with more force elements and objectives) are named\n"
         "by a `plugins:` list in the model or experiment file, or by STRIDE_PLUGIN_PATH\n"
         "(colon-separated libraries or directories; docs/extending.md).\n"
         "\n"
         "Exit status: 0 done, 1 failure while running (a failed write names the path\n"
         "and the system's reason), 2 bad input (the message names the file, the line\n"
         "and the key, or the option).\n";
    return u;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
            (args.empty() ? std::cerr : std::cout) << usage();
            return args.empty() ? 2 : 0;
        }
        if (args[0] == "--version") return versionCommand({args.begin() + 1, args.end()});
        // The longest command name the arguments start with ("model check").
        for (const Command& c : kCommands) {
            std::vector<std::string> words;
            std::istringstream name(c.name);
            for (std::string w; name >> w;) words.push_back(w);
            if (args.size() < words.size() || !std::equal(words.begin(), words.end(), args.begin())) continue;
            return c.run({args.begin() + static_cast<std::ptrdiff_t>(words.size()), args.end()});
        }
        std::cerr << "stride: unknown command '" << args[0] << "'\n\n" << usage();
        return 2;
    } catch (const stride::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const stride::FileWriteError& e) {
        // A failed write is a failure while running, whatever the stage.
        std::cerr << "stride: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "stride: " << e.what() << "\n";
        return 1;
    } catch (...) {
        std::cerr << "stride: stopped by an unknown error\n";
        return 1;
    }
}
