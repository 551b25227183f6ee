#include "stability/stability_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "common/atomic_file.h"
#include "common/option_parser.h"
#include "common/run_directory.h"
#include "simulate/setting_bounds.h"
#include "common/table.h"
#include "simulate/run.h"
#include "stability/floquet.h"
#include "stability/parallel.h"
#include "stability/plot_script.h"
#include "stability/runner_step_map.h"

namespace stride::stability {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c == '\n' ? ' ' : c;
    }
    return out + "\"";
}

std::string num(double x) { return formatNumber(x); }

// What one worker thread owns: a model, its simulator, section and step map.
struct Worker {
    std::unique_ptr<RunnerModel> model;
    std::unique_ptr<StepSimulator> simulator;
    std::unique_ptr<RunnerSection> section;
    std::unique_ptr<RunnerStepMap> map;
};

double comHeight(const RunnerModel& model, const SimTK::State& s) {
    model.system().realize(s, SimTK::Stage::Position);
    return model.matter().calcSystemMassCenterLocationInGround(s)[1];
}

struct PerturbedRun {
    double size = 0;
    std::vector<double> heelStrikeComHeight;  // at the start of each step, and at the last heel-strike
    std::vector<double> heelStrikeTime;       // duration of each step [s]
    std::vector<std::vector<double>> time, com;  // per step
    std::string failure;                      // why it stopped early
};

// The residual P(x) - x summarized per kind of variable, in readable units.
struct ResidualSummary {
    double angleDeg = 0, angularSpeedDegPerS = 0, trunkSpeed = 0, activation = 0, fiberLengthLo = 0;
    bool nearFixedPoint = false;
};

ResidualSummary summarizeResidual(const RunnerSection& section, const Vector& residual) {
    ResidualSummary r;
    for (std::size_t i = 0; i < residual.size(); ++i) {
        const SectionVariable& v = section.variables()[i];
        const double e = std::fabs(residual[i]);
        switch (v.kind) {
            case SectionVariable::Kind::Q: r.angleDeg = std::max(r.angleDeg, e * kRadToDeg); break;
            case SectionVariable::Kind::U:
                if (v.unit == "m/s") r.trunkSpeed = std::max(r.trunkSpeed, e);
                else r.angularSpeedDegPerS = std::max(r.angularSpeedDegPerS, e * kRadToDeg);
                break;
            case SectionVariable::Kind::Activation: r.activation = std::max(r.activation, e); break;
            case SectionVariable::Kind::FiberLength: r.fiberLengthLo = std::max(r.fiberLengthLo, e / v.scale); break;
        }
    }
    // The periodicity tolerances of the optimization (analysis/measures.h:
    // 3 deg, 20 deg/s per segment) and 0.1 m/s for the trunk: within them the
    // state is a fixed point as far as this project's periodic gaits go.
    r.nearFixedPoint = r.angleDeg <= 3.0 && r.angularSpeedDegPerS <= 20.0 && r.trunkSpeed <= 0.1;
    return r;
}

std::string componentsText(const std::vector<Component>& comps, const std::vector<std::string>& names) {
    std::ostringstream o;
    for (std::size_t k = 0; k < comps.size(); ++k) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s%s %.3f @ %.0f deg", k ? "; " : "", names[comps[k].index].c_str(),
                      comps[k].magnitude, comps[k].phaseDeg);
        o << buf;
    }
    return o.str();
}

void writeFigures(const std::string& dir, bool quiet, std::string& status) {
    const std::string script = dir + "/plot_stability.py";
    writeFileAtomically(script, kPlotStabilityScript);
    const char* env = std::getenv("STRIDE_PYTHON");
    const std::string python = env && *env ? env : "/usr/bin/python3";
    const std::string cmd = "'" + python + "' '" + script + "' '" + dir + "'" + (quiet ? " >/dev/null 2>&1" : "");
    const int rc = std::system(cmd.c_str());
    status = rc == 0 ? "written" : "failed (python3 with matplotlib is needed; run " + script + " DIR)";
}

}  // namespace

bool parseStabilityArguments(const std::vector<std::string>& args, StabilityOptions& o) {
    OptionParser p("stability",
                   "Floquet multipliers of the step-to-step map at heel-strike, and the CoM-height return map\n"
                   "from perturbed starts (docs/stability.md). Writes DIR/{summary.yaml, multipliers.csv,\n"
                   "jacobian.csv, return_map.csv, com_height.csv} and figures.");
    std::string states = "all";
    p.positional("SOLUTION.yaml", "the solution whose heel-strike state is analysed", &o.solutionFile);
    p.text("-o", "DIR", "output directory (refused if it holds a run, unless --force)", &o.outDir, true);
    p.alias("--output", "-o");
    p.integer("--threads", "N", "worker threads (0: one per core)", 0, kMaxThreads, &o.threads);
    p.text("--states", "all|mechanical", "section variables: every state, or the mechanical ones", &states);
    p.numbers("--perturb", "SIZE[,SIZE...]", "perturbation sizes, in the perturbed variable's unit",
              Bound{-1e3, 1e3, false, false, "a perturbation of a state"}, &o.perturbations);
    p.text("--perturb-variable", "NAME", "the section variable perturbed (default u.trunk_y)", &o.perturbVariable);
    p.integer("--steps", "N", "steps per perturbed run (0: none)", 0, 1000, &o.steps);
    p.number("--fd-step", "REL", "finite-difference step, in units of each variable's scale", settingBound("fd_step"),
             &o.fdStep);
    p.number("--accuracy", "A", "integrator accuracy (default 1e-5)", settingBound("accuracy"), &o.accuracy);
    p.text("--integrator", "NAME", "integrator (default rk_merson)", &o.integrator);
    bool noFigures = false;
    p.flag("--no-figures", "do not run the plot script", &noFigures);
    p.flag("--quiet", "print nothing but errors", &o.quiet);
    p.flag("--force", "replace the run in DIR", &o.force);
    if (!p.parse(args)) return false;
    o.figures = !noFigures;
    if (states == "all") o.states = SectionStates::All;
    else if (states == "mechanical") o.states = SectionStates::Mechanical;
    else throw InputError("command line", 0, "--states", "expected 'all' or 'mechanical', got '" + states + "'");
    if (!isKnownIntegrator(o.integrator))
        throw InputError("command line", 0, "--integrator",
                         "unknown integrator '" + o.integrator + "' (" + knownIntegratorsText() + ")");
    return true;
}

int runStability(const StabilityOptions& opt) {
    const auto start = Clock::now();
    // Everything the user gave is checked before the first simulation.
    checkRunDirectory(opt.outDir, opt.force, false);
    const Solution solution = Solution::loadFile(opt.solutionFile);
    const int threads = resolvedThreads(opt.threads);
    std::vector<Worker> workers(threads);
    for (auto& w : workers) {
        w.model = RunnerModel::buildFromFile(solution.modelPath);
        SimulationSettings settings =
            w.model->config().has("simulation") ? SimulationSettings::fromConfig(w.model->config()["simulation"])
                                                : SimulationSettings{};
        YAML::Node overrides(YAML::NodeType::Map);
        if (!opt.integrator.empty()) overrides["integrator"] = opt.integrator;
        if (opt.accuracy > 0) overrides["accuracy"] = opt.accuracy;
        settings.override(Config(overrides, std::make_shared<const std::string>("command line"), ""));
        w.simulator = std::make_unique<StepSimulator>(*w.model, settings);
        w.section = std::make_unique<RunnerSection>(*w.model, solution.controlsFor(*w.model), opt.states);
        w.map = std::make_unique<RunnerStepMap>(*w.section, *w.simulator, solution.strideDuration);
    }
    const RunnerSection& section = *workers[0].section;
    const RunnerModel& model = *workers[0].model;
    const int perturbed = section.find(opt.perturbVariable);
    if (perturbed < 0) {
        std::string list;
        for (const auto& n : section.names()) list += (list.empty() ? "" : ", ") + n;
        throw InputError("command line", 0, "--perturb-variable", "no section variable '" + opt.perturbVariable + "' (" + list + ")");
    }
    if (!model.foot("r") || !model.foot("l"))
        throw InputError(solution.modelPath, 0, "forces", "the stability analysis needs a foot contact on each side");
    RunDirectory runDir(opt.outDir,
                        {"summary.yaml", "multipliers.csv", "jacobian.csv", "return_map.csv", "com_height.csv",
                         "plot_stability.py", "return_map.png", "com_height.png"},
                        false);  // DIR/INCOMPLETE until summary.yaml is written
    runDir.begin();

    // The nominal step from the solution's heel-strike state.
    SimTK::State initial;
    std::string reason;
    if (workers[0].simulator->initialState(solution, initial, reason) != StepStatus::Ok)
        throw std::runtime_error("the solution's initial state is invalid: " + reason);
    const Vector x0 = section.reduce(initial);
    const StepOutcome nominal = workers[0].map->step(section.expand(x0));
    if (!nominal.ok) throw std::runtime_error("the solution's step has no left heel-strike: " + nominal.reason);
    // Later steps are integrated just past the nominal heel-strike first.
    const double span = nominal.heelStrikeTime + std::max(0.02, 0.05 * solution.strideDuration);
    for (auto& w : workers) w.map->setFirstSpan(span);
    if (!opt.quiet)
        std::printf("nominal step: left heel-strike at %.4f s (%.1f %% of the stride), %.2f s wall\n",
                    nominal.heelStrikeTime, 100 * nominal.heelStrikeTime / solution.strideDuration,
                    nominal.wallSeconds);

    // Linearization: 2n + 1 step simulations, one step map per thread.
    const auto linStart = Clock::now();
    const Vector scales = section.scales();
    Vector steps(scales.size());
    for (std::size_t j = 0; j < scales.size(); ++j) steps[j] = opt.fdStep * scales[j];
    std::vector<ReturnMap> maps;
    for (auto& w : workers) maps.push_back([m = w.map.get()](const Vector& x) { return (*m)(x); });
    if (!opt.quiet)
        std::printf("linearizing over %d variables: %d step simulations on %d threads\n", section.size(),
                    2 * section.size() + 1, threads);
    Linearization lin;
    try {
        lin = linearize(maps, x0, steps);
    } catch (const MapFailure& e) {
        throw std::runtime_error(std::string("a perturbed step has no image (try a smaller --fd-step): ") + e.what());
    }
    const double linSeconds = seconds(linStart);
    const FloquetAnalysis floquet = floquetAnalysis(lin.jacobian, scales);
    const ResidualSummary residual = summarizeResidual(section, lin.residual());
    const std::vector<std::string> names = section.names();

    // Perturbed runs: the unperturbed start and each size, `steps` steps each.
    const auto runStart = Clock::now();
    std::vector<PerturbedRun> runs;
    if (opt.steps > 0) {
        runs.emplace_back();
        for (double s : opt.perturbations) {
            bool seen = false;
            for (const auto& r : runs) seen = seen || r.size == s;
            if (seen) continue;  // 0 is always the first run; a size given twice runs once
            runs.emplace_back();
            runs.back().size = s;
        }
    }
    parallelFor(runs.size(), threads, [&](int wi, std::size_t k) {
        const Worker& w = workers[wi];
        PerturbedRun& run = runs[k];
        Vector x = x0;
        x[perturbed] += run.size;
        SimTK::State s;
        try {
            s = w.section->expand(x);
        } catch (const MapFailure& e) {
            run.failure = std::string("step 1: ") + e.what();
            return;
        }
        run.heelStrikeComHeight.push_back(comHeight(*w.model, s));
        for (int step = 0; step < opt.steps; ++step) {
            const StepOutcome o = w.map->step(s);
            if (!o.ok) {
                run.failure = "step " + std::to_string(step + 1) + ": " + o.reason;
                break;
            }
            run.time.push_back(o.time);
            run.com.push_back(o.comHeight);
            run.heelStrikeTime.push_back(o.heelStrikeTime);
            run.heelStrikeComHeight.push_back(comHeight(*w.model, o.next));
            s = o.next;
        }
    });
    const double runSeconds = seconds(runStart);

    // Files.
    const std::string& dir = opt.outDir;
    const std::string provenance = "stride stability of " + opt.solutionFile;
    {
        std::ostringstream o;
        o << "# " << provenance << ": Jacobian dP_i/dx_j of the step-to-step map (row i = output, column j = input)\n";
        o << "variable";
        for (const auto& n : names) o << "," << n;
        o << "\n";
        for (int i = 0; i < lin.jacobian.rows; ++i) {
            o << names[i];
            for (int j = 0; j < lin.jacobian.cols; ++j) o << "," << num(lin.jacobian(i, j));
            o << "\n";
        }
        writeFileAtomically(dir + "/jacobian.csv", o.str());
    }
    {
        std::ostringstream o;
        o << "# " << provenance << ": Floquet multipliers, largest modulus first; eigenvector components in "
             "units of each variable's scale (summary.yaml), largest = 1\n";
        o << "rank,re,im,modulus,main_components\n";
        for (std::size_t k = 0; k < floquet.multipliers.size(); ++k) {
            const Multiplier& m = floquet.multipliers[k];
            o << k + 1 << "," << num(m.value.real()) << "," << num(m.value.imag()) << "," << num(m.modulus()) << ","
              << componentsText(mainComponents(m), names) << "\n";
        }
        writeFileAtomically(dir + "/multipliers.csv", o.str());
    }
    const std::string varLabel = opt.perturbVariable + " [" + section.variables()[perturbed].unit + "]";
    {
        Table rm;
        rm.comments = {provenance + ": first-return map of the CoM height at heel-strike",
                       "perturbed variable: " + varLabel,
                       "perturbation 0 is the unperturbed start; step k runs from heel-strike k to k+1"};
        for (const auto& run : runs)
            if (!run.failure.empty()) rm.comments.push_back("run " + num(run.size) + " stopped in " + run.failure);
        rm.columns = {"perturbation", "step", "com_height_m", "next_com_height_m", "step_duration_s"};
        Table ch;
        ch.comments = {provenance + ": CoM height over each step (time since its heel-strike)",
                       "perturbed variable: " + varLabel};
        ch.columns = {"perturbation", "step", "time_s", "com_height_m"};
        for (const auto& run : runs) {
            for (std::size_t k = 0; k < run.heelStrikeTime.size(); ++k) {
                rm.addRow({run.size, double(k), run.heelStrikeComHeight[k], run.heelStrikeComHeight[k + 1],
                           run.heelStrikeTime[k]});
                for (std::size_t i = 0; i < run.time[k].size(); ++i)
                    ch.addRow({run.size, double(k), run.time[k][i], run.com[k][i]});
            }
        }
        writeCsv(rm, dir + "/return_map.csv");
        writeCsv(ch, dir + "/com_height.csv");
    }
    std::string figures = "not requested (--no-figures)";
    if (opt.figures && !runs.empty()) writeFigures(dir, opt.quiet, figures);
    else if (runs.empty()) figures = "none (--steps 0)";

    const double totalSeconds = seconds(start);
    std::ostringstream y;
    y << "# stride stability: Floquet multipliers of the step-to-step map at heel-strike (docs/stability.md)\n";
    y << "solution: " << quoted(opt.solutionFile) << "\n";
    y << "model: " << quoted(solution.modelPath) << "\n";
    y << "section: \"right heel-strike: the right foot's lowest contact point at height 0, t = 0 of a step\"\n";
    y << "map: \"simulate with the solution's open-loop controls (time since heel-strike) to the left heel-strike, "
         "mirror left and right, reset the time to 0\"\n";
    y << "states: " << (opt.states == SectionStates::All ? "all" : "mechanical") << "\n";
    y << "excluded_variables:\n";
    y << "  q.trunk_x: \"the map is invariant to a horizontal shift\"\n";
    y << "  q.trunk_y: \"fixed by the section (right foot on the ground)\"\n";
    if (opt.states == SectionStates::Mechanical)
        y << "  muscle_states: \"set at each heel-strike as at the initial state (periodic activation, isometric "
             "fibres)\"\n";
    y << "integrator: " << workers[0].simulator->settings().integrator << "\n";
    y << "accuracy: " << num(workers[0].simulator->settings().accuracy) << "\n";
    y << "fd_relative_step: " << num(opt.fdStep) << "\n";
    y << "stride_duration_s: " << num(solution.strideDuration) << "\n";
    y << "nominal_heel_strike_time_s: " << num(nominal.heelStrikeTime) << "\n";
    y << "fixed_point_residual:  # max |P(x0) - x0| per kind of variable\n";
    y << "  angle_deg: " << num(residual.angleDeg) << "\n";
    y << "  angular_speed_deg_per_s: " << num(residual.angularSpeedDegPerS) << "\n";
    y << "  trunk_speed_m_per_s: " << num(residual.trunkSpeed) << "\n";
    if (opt.states == SectionStates::All) {
        y << "  activation: " << num(residual.activation) << "\n";
        y << "  fiber_length_lo: " << num(residual.fiberLengthLo) << "\n";
    }
    y << "  near_fixed_point: " << (residual.nearFixedPoint ? "true" : "false")
      << "  # within 3 deg, 20 deg/s, 0.1 m/s; if false the multipliers describe the map at this state, "
         "not a periodic gait\n";
    y << "max_modulus: " << num(floquet.maxModulus) << "\n";
    y << "stable: " << (floquet.stable() ? "true" : "false") << "  # every multiplier inside the unit circle\n";
    y << "multipliers:  # largest modulus first\n";
    for (const auto& m : floquet.multipliers)
        y << "  - {re: " << num(m.value.real()) << ", im: " << num(m.value.imag()) << ", modulus: " << num(m.modulus())
          << "}\n";
    y << "modes:  # main eigenvector components (units of each variable's scale, largest = 1) of the largest multipliers\n";
    for (std::size_t k = 0; k < floquet.multipliers.size() && k < 8; ++k) {
        const Multiplier& m = floquet.multipliers[k];
        y << "  - multiplier: {re: " << num(m.value.real()) << ", im: " << num(m.value.imag())
          << ", modulus: " << num(m.modulus()) << "}\n";
        y << "    components:\n";
        for (const auto& c : mainComponents(m))
            y << "      - {variable: " << names[c.index] << ", magnitude: " << num(c.magnitude)
              << ", phase_deg: " << num(c.phaseDeg) << "}\n";
    }
    y << "variables:  # x0 at the solution's heel-strike, finite-difference step, residual P(x0) - x0\n";
    const Vector res = lin.residual();
    for (int i = 0; i < section.size(); ++i) {
        const SectionVariable& v = section.variables()[i];
        y << "  - {name: " << v.name << ", unit: " << quoted(v.unit) << ", scale: " << num(v.scale)
          << ", value: " << num(x0[i]) << ", step: " << num(steps[i]) << ", residual: " << num(res[i]) << "}\n";
    }
    y << "perturbations:\n";
    y << "  variable: " << opt.perturbVariable << "\n";
    y << "  unit: " << quoted(section.variables()[perturbed].unit) << "\n";
    y << "  steps: " << opt.steps << "\n";
    y << "  runs:\n";
    for (const auto& run : runs) {
        y << "    - size: " << num(run.size) << "\n";
        y << "      steps_completed: " << run.heelStrikeTime.size() << "\n";
        if (!run.failure.empty()) y << "      stopped: " << quoted(run.failure) << "\n";
        y << "      com_height_at_heel_strike_m: [";
        for (std::size_t k = 0; k < run.heelStrikeComHeight.size(); ++k)
            y << (k ? ", " : "") << num(run.heelStrikeComHeight[k]);
        y << "]\n";
    }
    y << "figures: " << quoted(figures) << "\n";
    y << "evaluations: " << lin.evaluations + 1 << "  # step simulations of the linearization (and the nominal one)\n";
    y << "threads: " << threads << "\n";
    y << "wall_time_s: {total: " << num(totalSeconds) << ", linearization: " << num(linSeconds)
      << ", perturbed_runs: " << num(runSeconds) << "}\n";
    writeFileAtomically(dir + "/summary.yaml", y.str());
    runDir.finish();

    if (!opt.quiet) {
        std::printf("%s: max |multiplier| %.4f%s\n", floquet.stable() ? "stable" : "unstable", floquet.maxModulus,
                    residual.nearFixedPoint ? "" : " (the solution is not periodic: linearized at its heel-strike "
                                                   "state, not at a fixed point)");
        for (std::size_t k = 0; k < floquet.multipliers.size() && k < 6; ++k) {
            const Multiplier& m = floquet.multipliers[k];
            std::printf("  %8.4f %+8.4fi  |%.4f|  %s\n", m.value.real(), m.value.imag(), m.modulus(),
                        componentsText(mainComponents(m, 0.25, 3), names).c_str());
        }
        std::printf("%d step simulations in %.1f s; perturbed runs %.1f s; total %.1f s\n", lin.evaluations + 1,
                    linSeconds, runSeconds, totalSeconds);
        std::printf("wrote %s/{summary.yaml, multipliers.csv, jacobian.csv, return_map.csv, com_height.csv}; "
                    "figures %s\n", dir.c_str(), figures.c_str());
    }
    return 0;
}

}  // namespace stride::stability
