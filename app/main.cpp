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

namespace {

const char* kUsage =
    "stride: predictive simulation of human running on Simbody\n"
    "\n"
    "usage:\n"
    "  stride model check MODEL.yaml        check a model file and print its summary\n"
    "  stride simulate SOLUTION.yaml -o DIR simulate one step and write states.sto,\n"
    "        [--reference REF.csv]          outputs.sto, stride.csv and summary.yaml\n"
    "        [--emg EMG.csv] [--full-stride] [--integrator NAME] [--accuracy A]\n"
    "  stride optimize EXPERIMENT.yaml -o DIR optimize the controls of an experiment;\n"
    "        [--threads N] [--resume]       writes best.yaml, history.csv, checkpoint and\n"
    "        [--budget EVALS] [--seconds S] the simulation of the best solution; under\n"
    "        [--rank-timeout S]             mpirun or srun, over MPI ranks (docs/cluster.md);\n"
    "        [--variants NAME,NAME...]      a sweep's named variants only\n"
    "  stride bench [SOLUTION.yaml] [--json] simulation speed against the RK-Merson\n"
    "        [--repeat N]                   baseline, accuracy against a 1e-8 reference,\n"
    "        [--thread-rounds N]            two threads against one (median of N rounds)\n"
    "        [--integrator NAME] [--accuracy A] [--max-step S]  (the fast configuration)\n"
    "        [--max-step-flight S] [--smooth-jacobian-steps N]\n"
    "  stride stability SOLUTION.yaml -o DIR Floquet multipliers of the step-to-step map\n"
    "        [--threads N] [--states all|mechanical] at heel-strike; CoM-height return map\n"
    "        [--perturb SIZE[,SIZE...]] [--perturb-variable NAME] [--steps N]\n"
    "        [--fd-step REL] [--accuracy A] [--integrator NAME] [--no-figures]\n"
    "  stride help                          this text\n"
    "\n"
    "Plugins (shared libraries with more force elements and objectives) are named\n"
    "by a `plugins:` list in the model or experiment file, or by STRIDE_PLUGIN_PATH\n"
    "(colon-separated libraries or directories; docs/extending.md).\n"
    "\n"
    "Exit status: 0 done, 1 failure while running, 2 bad input (the message names\n"
    "the file, the line and the key).\n";

int modelCheck(const std::vector<std::string>& args) {
    if (args.size() != 1) {
        std::cerr << "usage: stride model check MODEL.yaml\n";
        return 2;
    }
    auto model = stride::RunnerModel::buildFromFile(args[0]);
    stride::printModelSummary(*model, std::cout);
    for (const auto& p : stride::loadedPlugins()) std::cout << "plugin: " << p << "\n";
    std::cout << "model check: ok\n";
    return 0;
}

// Value of option `name` at args[i] (advances i); exits with status 2 if missing.
std::string optionValue(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) throw stride::InputError("", 0, args[i], "option needs a value");
    return args[++i];
}

// A numeric option value: the whole text must be a number in [lo, hi] (an
// integer where `integer` is set); otherwise a bad-input error naming the option.
double numberOption(const std::vector<std::string>& args, std::size_t& i, bool integer, double lo, double hi) {
    const std::string name = args[i];
    const std::string text = optionValue(args, i);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) ||
        (integer && (v != std::floor(v) || std::fabs(v) > 1e15)))
        throw stride::InputError("", 0, name, std::string("expected ") + (integer ? "an integer" : "a number") +
                                                  ", found '" + text + "'");
    if (v < lo || v > hi) {
        std::ostringstream range;
        range << "must lie in [" << lo << ", " << hi << "], found " << text;
        throw stride::InputError("", 0, name, range.str());
    }
    return v;
}

int simulate(const std::vector<std::string>& args) {
    std::string solutionFile, outDir;
    stride::SimulateOptions opt;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-o" || a == "--output") outDir = optionValue(args, i);
        else if (a == "--reference") opt.referenceFile = optionValue(args, i);
        else if (a == "--emg") opt.emgFile = optionValue(args, i);
        else if (a == "--full-stride") opt.fullStride = 1;
        else if (a == "--integrator") opt.integrator = optionValue(args, i);
        else if (a == "--accuracy") opt.accuracy = numberOption(args, i, false, 1e-14, 1);
        else if (!a.empty() && a[0] == '-') throw stride::InputError("", 0, a, "unknown option");
        else if (solutionFile.empty()) solutionFile = a;
        else throw stride::InputError("", 0, a, "unexpected argument");
    }
    if (solutionFile.empty() || outDir.empty()) {
        std::cerr << "usage: stride simulate SOLUTION.yaml -o DIR [--reference REF.csv] [--emg EMG.csv]\n"
                     "                       [--full-stride] [--integrator NAME] [--accuracy A]\n";
        return 2;
    }
    const stride::Solution solution = stride::Solution::loadFile(solutionFile);
    stride::prepareOutputDirectory(outDir);
    stride::SimulationRun run = stride::simulateSolution(solution, opt);
    stride::writeSimulationFiles(outDir, *run.model, *run.simulator, run.step, run.stride, run.measures,
                                 "solution: " + solutionFile);
    const auto& m = run.measures;
    std::printf("status %s%s%s | speed %.3f m/s, stride %.3f m at %.3f Hz, stance %.1f %%, flight %.1f %%,"
                " CoT %.2f J/(m kg) | %.0f ms simulated in %.3f s (%.1fx real time)\n",
                m.status.c_str(), m.reason.empty() ? "" : ": ", m.reason.c_str(), m.speed, m.strideLength,
                m.strideFrequency, 100 * m.stanceFraction, 100 * m.flightFraction, m.costOfTransport,
                1000 * m.endTime, m.simWallTimeS, m.endTime / std::max(1e-9, m.simWallTimeS));
    std::printf("wrote %s/{states.sto, outputs.sto, stride.csv, summary.yaml}\n", outDir.c_str());
    return 0;
}

int optimize(const std::vector<std::string>& args) {
    stride::OptimizeJobOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-o" || a == "--output") o.outDir = optionValue(args, i);
        else if (a == "--threads") o.threads = static_cast<int>(numberOption(args, i, true, 0, 1024));
        else if (a == "--resume") o.resume = true;
        else if (a == "--budget") o.maxEvaluations = static_cast<std::int64_t>(numberOption(args, i, true, 0, 1e15));
        else if (a == "--seconds") o.maxSeconds = numberOption(args, i, false, 1e-3, 1e9);
        else if (a == "--quiet") o.quiet = true;
        else if (a == "--variants") {
            std::stringstream names(optionValue(args, i));
            for (std::string n; std::getline(names, n, ',');)
                if (!n.empty()) o.variants.push_back(n);
        } else if (a == "--rank-timeout") o.rankTimeout = std::stod(optionValue(args, i));
        else if (!a.empty() && a[0] == '-') throw stride::InputError("", 0, a, "unknown option");
        else if (o.experimentFile.empty()) o.experimentFile = a;
        else throw stride::InputError("", 0, a, "unexpected argument");
    }
    if (o.experimentFile.empty() || o.outDir.empty()) {
        std::cerr << "usage: stride optimize EXPERIMENT.yaml -o DIR [--threads N] [--resume]\n"
                     "                       [--budget EVALUATIONS] [--seconds S] [--rank-timeout S] [--quiet]\n"
                     "                       [--variants NAME,NAME...]\n";
        return 2;
    }
    stride::registerCollocation();  // optimizer: {type: collocation}
    return stride::runOptimizeJob(o);
}

int stability(const std::vector<std::string>& args) {
    const stride::stability::StabilityOptions o = stride::stability::parseStabilityArguments(args);
    if (o.solutionFile.empty() || o.outDir.empty()) {
        std::cerr << stride::stability::kStabilityUsage;
        return 2;
    }
    return stride::stability::runStability(o);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
            std::cout << kUsage;
            return args.empty() ? 2 : 0;
        }
        const std::string cmd = args[0];
        if (cmd == "model") {
            if (args.size() < 2 || args[1] != "check") {
                std::cerr << "usage: stride model check MODEL.yaml\n";
                return 2;
            }
            return modelCheck({args.begin() + 2, args.end()});
        }
        if (cmd == "simulate") return simulate({args.begin() + 1, args.end()});
        if (cmd == "optimize") return optimize({args.begin() + 1, args.end()});
        if (cmd == "bench") return benchCommand({args.begin() + 1, args.end()});
        if (cmd == "stability") return stability({args.begin() + 1, args.end()});
        std::cerr << "stride: unknown command '" << cmd << "'\n\n" << kUsage;
        return 2;
    } catch (const stride::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const stride::FileWriteError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "stride: " << e.what() << "\n";
        return 1;
    } catch (...) {
        std::cerr << "stride: stopped by an unknown error\n";
        return 1;
    }
}
