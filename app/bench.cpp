// `stride bench`: simulation speed as ratios against a baseline run in the same
// process, and accuracy against a tight-tolerance reference.
//
//   baseline   RK-Merson at accuracy 1e-3 (Simbody's integrator, the spec's model)
//   fast       the model file's own simulation settings (the default)
//   reference  RK-Merson at 1e-8, once, for the errors
//
// Each timed run is one step of the solution with Detail::Cost, as an
// optimization evaluates it (initial state, integration, samples). Baseline and
// fast runs alternate so that a change in machine load hits both alike; the
// median of the repeats is reported.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include "app/commands.h"
#include "app/shared_files.h"
#include "common/input_error.h"
#include "common/option_parser.h"
#include "simulate/setting_bounds.h"
#include "simulate/compare.h"
#include "simulate/momentum_balance.h"
#include "simulate/run.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool fileExists(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0;
}

// One configuration: its own model and simulator.
struct BenchConfig {
    std::string label;
    std::unique_ptr<stride::RunnerModel> model;
    std::unique_ptr<stride::StepSimulator> sim;
    std::vector<double> wall;
    stride::StepResult last;
};

BenchConfig makeConfig(const std::string& label, const stride::Solution& sol, const stride::SimulateOptions& o) {
    BenchConfig c;
    c.label = label;
    c.model = stride::RunnerModel::buildFromFile(sol.modelPath);
    c.sim = std::make_unique<stride::StepSimulator>(*c.model, stride::settingsFor(*c.model, o));
    return c;
}

double timedRun(BenchConfig& c, const stride::Solution& sol) {
    const auto t0 = Clock::now();
    c.last = c.sim->simulate(sol, stride::Detail::Cost);
    const double w = seconds(t0);
    if (!c.last.ok())
        throw std::runtime_error(c.label + " simulation ended with status " +
                                 stride::statusName(c.last.status) + ": " + c.last.reason);
    return w;
}

struct Analyzed {
    stride::StrideTable table;
    stride::Measures measures;
};

Analyzed analyze(const BenchConfig& c, const stride::Solution& sol) {
    Analyzed a;
    const bool full = c.sim->settings().fullStride;
    a.table = stride::buildStrideTable(*c.model, c.last, sol.strideDuration, full);
    a.measures = stride::computeMeasures(*c.model, c.last, sol.strideDuration, full, a.table, {});
    return a;
}

// Throughput (simulations per second) of `threads` workers, each with its own
// model (warmed up by one untimed simulation), sharing threads x runs
// simulations: a worker takes the next one when it is free, as the
// optimizer's thread pool hands out candidates. (A fixed share per worker
// timed the slower worker: a host that slowed one vCPU for a while left the
// other idle at the end.)
double throughput(const stride::Solution& sol, int threads, int runs, const stride::SimulateOptions& o) {
    std::vector<BenchConfig> configs;
    for (int t = 0; t < threads; ++t) {
        configs.push_back(makeConfig("worker", sol, o));
        timedRun(configs.back(), sol);
    }
    const int total = threads * runs;
    std::atomic<int> next{0};
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            while (next.fetch_add(1) < total) configs[t].last = configs[t].sim->simulate(sol, stride::Detail::Cost);
        });
    for (auto& th : pool) th.join();
    return total / seconds(t0);
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
    std::string solutionFile;
    int repeat = 5;
    bool json = false;
    double referenceAccuracy = 1e-8;
    // Rounds of about 2 s: with 20 runs (0.2 s) one round's ratio ranged 1.4-2.5
    // on this 2-vCPU host, whose speed moves by 20 % within seconds.
    int threadRuns = 150;
    int threadRounds = 9;
    stride::SimulateOptions fastOptions;  // empty and 0: the model file's
    stride::OptionParser p("bench",
                           "Simulation speed as a ratio against the RK-Merson baseline (accuracy 1e-3), accuracy\n"
                           "against a tight reference, and two threads against one (the median of rounds). The fast\n"
                           "configuration is the model file's simulation: block, or the options below.");
    p.positional("SOLUTION.yaml", "the solution (default models/runner2d_running.yaml)", &solutionFile, false);
    p.flag("--json", "also print one JSON line of the results", &json);
    p.integer("--repeat", "N", "timed runs of each configuration", 1, 10000, &repeat);
    p.number("--reference-accuracy", "A", "accuracy of the reference run", stride::settingBound("accuracy"),
             &referenceAccuracy);
    p.integer("--thread-runs", "N", "simulations per worker in a thread round", 1, 100000, &threadRuns);
    p.integer("--thread-rounds", "N", "rounds of the thread measurement", 1, 1000, &threadRounds);
    p.text("--integrator", "NAME", "integrator of the fast configuration", &fastOptions.integrator);
    p.number("--accuracy", "A", "accuracy of the fast configuration", stride::settingBound("accuracy"),
             &fastOptions.accuracy);
    p.number("--max-step", "S", "longest step of the fast configuration [s]", stride::settingBound("max_step"),
             &fastOptions.maxStep);
    p.number("--max-step-flight", "S", "longest step in flight (ros2, ros34pw2) [s]",
             stride::settingBound("max_step_flight"), &fastOptions.maxStepFlight);
    p.integer("--smooth-jacobian-steps", "N", "steps a smooth Jacobian serves (ros2, ros34pw2)", 1, 1000,
              &fastOptions.smoothJacobianSteps);
    if (!p.parse(args)) return 0;
    if (solutionFile.empty()) {
        solutionFile = "models/runner2d_running.yaml";
        if (!fileExists(solutionFile)) solutionFile = findSharedFile(solutionFile);
        if (solutionFile.empty()) throw std::runtime_error("the shipped models/runner2d_running.yaml is missing");
    }
    const stride::Solution sol = stride::Solution::loadFile(solutionFile);

    auto rkMerson = [](double accuracy) {
        stride::SimulateOptions o;
        o.integrator = "rk_merson";
        o.accuracy = accuracy;
        return o;
    };
    BenchConfig baseline = makeConfig("baseline", sol, rkMerson(1e-3));
    BenchConfig fast = makeConfig("fast", sol, fastOptions);
    const stride::SimulationSettings& fs = fast.sim->settings();
    std::printf("stride bench: %s\n", solutionFile.c_str());
    std::printf("  baseline: rk_merson, accuracy 1e-3\n");
    const bool fromFile = fastOptions.integrator.empty() && fastOptions.accuracy == 0 && fastOptions.maxStep == 0 &&
                          fastOptions.maxStepFlight == 0 && fastOptions.smoothJacobianSteps == 0;
    std::printf("  fast:     %s, accuracy %g, max step %g s, in flight %g s, smooth J for %d steps (%s)\n",
                fs.integrator.c_str(), fs.accuracy, fs.maxStep, std::max(fs.maxStep, fs.maxStepFlight),
                fs.smoothJacobianSteps,
                fromFile ? "the model file's settings" : "from the options");
    std::printf("  reference for errors: rk_merson, accuracy %g\n", referenceAccuracy);
    std::fflush(stdout);

    timedRun(baseline, sol);  // warm-up (page faults, caches)
    timedRun(fast, sol);
    for (int k = 0; k < repeat; ++k) {
        baseline.wall.push_back(timedRun(baseline, sol));
        fast.wall.push_back(timedRun(fast, sol));
    }
    BenchConfig reference = makeConfig("reference", sol, rkMerson(referenceAccuracy));
    timedRun(reference, sol);
    // The whole-body momentum balance of the step (docs/simulation.md), for
    // the fast configuration and RK-Merson at 1e-6.
    BenchConfig tight = makeConfig("rk_merson 1e-6", sol, rkMerson(1e-6));
    timedRun(tight, sol);
    const stride::MomentumBalance mbFast = stride::momentumBalance(*fast.model, fast.last);
    const stride::MomentumBalance mbTight = stride::momentumBalance(*tight.model, tight.last);

    const Analyzed ref = analyze(reference, sol);
    const Analyzed base = analyze(baseline, sol);
    const Analyzed quick = analyze(fast, sol);
    const stride::StrideDifference dBase = stride::compareStrides(base.table, base.measures, ref.table, ref.measures);
    const stride::StrideDifference dFast = stride::compareStrides(quick.table, quick.measures, ref.table, ref.measures);

    const double simSeconds = fast.last.endTime;
    const double w0 = median(baseline.wall), w1 = median(fast.wall);
    const double r0 = baseline.last.endTime / w0, r1 = simSeconds / w1;

    // The two-thread ratio of `threadRounds` rounds, each measuring one and two
    // workers back to back (in alternating order, so a drift of the machine's
    // speed does not favour either): the median ratio, and its range. One
    // pair alone varied by +-8 % between runs on a 2-core VM.
    std::vector<double> ratios, ones, twos;
    for (int k = 0; k < threadRounds; ++k) {
        double one = 0, two = 0;
        if (k % 2 == 0) {
            one = throughput(sol, 1, threadRuns, fastOptions);
            two = throughput(sol, 2, threadRuns, fastOptions);
        } else {
            two = throughput(sol, 2, threadRuns, fastOptions);
            one = throughput(sol, 1, threadRuns, fastOptions);
        }
        ones.push_back(one);
        twos.push_back(two);
        ratios.push_back(two / one);
    }
    const double threads2 = median(ratios), one = median(ones), two = median(twos);
    const auto [ratioMin, ratioMax] = std::minmax_element(ratios.begin(), ratios.end());

    std::printf("\n%-10s %10s %10s %9s %9s %12s %10s %10s %10s %10s\n", "config", "wall [ms]",
                "realtime", "steps", "realiz.", "angle [deg]", "GRF [BW]", "speed", "CoT", "stride L");
    auto row = [&](const BenchConfig& c, const stride::StrideDifference& d) {
        std::printf("%-10s %10.2f %9.2fx %9ld %9ld %12.4f %10.4f %9.3f%% %9.3f%% %9.3f%%\n", c.label.c_str(),
                    1000 * median(c.wall), c.last.endTime / median(c.wall), c.last.integratorSteps,
                    c.last.realizations, d.maxAngleRmsDeg, d.maxGrfRmsBW, 100 * d.speedRelative,
                    100 * d.cotRelative, 100 * d.strideLengthRelative);
    };
    row(baseline, dBase);
    row(fast, dFast);
    std::printf("%-10s %10.2f %9.2fx %9ld %9ld\n", "reference", 1000 * reference.last.wallSeconds,
                reference.last.endTime / reference.last.wallSeconds, reference.last.integratorSteps,
                reference.last.realizations);
    std::printf("\nspeedup of fast over baseline: %.2fx; two threads: %.2fx the throughput of one "
                "(median of %d rounds, %.2f-%.2fx; %.2f vs %.2f simulations/s)\n",
                r1 / r0, threads2, threadRounds, *ratioMin, *ratioMax, two, one);
    std::printf("worst angle: %s (%.4f deg RMS), worst GRF: %s (%.4f BW RMS)\n", dFast.worstAngle.c_str(),
                dFast.maxAngleRmsDeg, dFast.worstGrf.c_str(), dFast.maxGrfRmsBW);
    std::printf("\nmomentum balance over the step (GRF + arm impulse - m g t vs m dv_CoM; band 3 %% of braking):\n");
    for (const auto& [label, b] : {std::pair<const char*, const stride::MomentumBalance&>{"fast", mbFast},
                                   std::pair<const char*, const stride::MomentumBalance&>{"rk_merson 1e-6", mbTight}})
        std::printf("  %-15s x %+.4f N s (%.2f %% of braking %.2f N s), y %+.4f N s (%.2f %% of %.1f N s)%s\n",
                    label, b.errorX, 100 * b.relativeX, b.brakingImpulse, b.errorY, 100 * b.relativeY,
                    b.grfImpulseY, b.relativeX > 0.03 || b.relativeY > 0.03 ? "  ABOVE THE BAND" : "");
    if (json) {
        std::printf("{\"sim_seconds\": %.6g, \"baseline_realtime_factor\": %.6g, \"realtime_factor\": %.6g, "
                    "\"speedup_vs_baseline\": %.6g, \"threads2_throughput_ratio\": %.6g, "
                    "\"max_angle_rms_error_deg\": %.6g, \"max_grf_rms_error_bw\": %.6g, "
                    "\"speed_rel_error\": %.6g, \"cot_rel_error\": %.6g, "
                    "\"momentum_error_x_rel\": %.6g, \"momentum_error_y_rel\": %.6g, "
                    "\"momentum_error_x_rel_rk_merson_1e-6\": %.6g, \"momentum_error_y_rel_rk_merson_1e-6\": %.6g}\n",
                    simSeconds, r0, r1, r1 / r0, threads2, dFast.maxAngleRmsDeg, dFast.maxGrfRmsBW,
                    dFast.speedRelative, dFast.cotRelative, mbFast.relativeX, mbFast.relativeY,
                    mbTight.relativeX, mbTight.relativeY);
    }
    return 0;
}
