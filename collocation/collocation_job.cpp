#include "collocation/collocation_job.h"

#include <IpIpoptApplication.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "collocation/ipopt_problem.h"
#include "collocation/transcription.h"
#include "common/atomic_file.h"
#include "common/registry.h"
#include "common/table.h"
#include "model/runner_model.h"
#include "optimize/checkpoint_io.h"
#include "optimize/runner_evaluator.h"
#include "simulate/run.h"

namespace stride {

namespace {

const double kDegPerRad = 180.0 / SimTK::Pi;

struct CollocationOptions {
    int intervals = 50;
    double tolerance = 1e-4;
    // "Solved To Acceptable Level": for acceptableIterations iterations in a
    // row, the scaled NLP error below acceptableTolerance, the constraint
    // violation below acceptableConstraintTolerance and the objective's
    // relative change below acceptableObjectiveChange (docs/collocation.md).
    double acceptableTolerance = 0.2;
    double acceptableConstraintTolerance = 1e-3;
    double acceptableObjectiveChange = 1e-4;
    int acceptableIterations = 10;
    double constraintTolerance = 1e-4;
    int maxIterations = 3000;
    double maxWallSeconds = 0;  // 0: the budget's wall time
    bool central = false;
    std::string initialGuess;  // a solution file; empty: the experiment's start
    Config polish;             // an optimizer block; undefined: none
    bool hasPolish = false;
    std::int64_t polishEvaluations = 0;
    double polishSeconds = 0;
    double angleMargin = 0, velocityMargin = 0, speedMargin = 0;  // TranscriptionOptions' margins
    Config ipopt;              // options handed to IPOPT as they are
    bool hasIpopt = false;
};

CollocationOptions readOptions(const Experiment& e, const OptimizeJobOptions& o) {
    const Config& c = e.optimizer;
    c.allowOnly({"type", "mesh_intervals", "tolerance", "acceptable_tolerance", "acceptable_constraint_tolerance",
                 "acceptable_objective_change", "acceptable_iterations", "constraint_tolerance",
                 "max_iterations", "max_wall_seconds", "differences", "initial_guess", "polish", "ipopt", "margins"});
    CollocationOptions r;
    if (c.has("margins")) {
        const Config m = c["margins"];
        m.allowOnly({"angle_deg", "velocity_deg_per_s", "speed_m_per_s"});
        r.angleMargin = m.has("angle_deg") ? m.nonNegative("angle_deg") : 0.0;
        r.velocityMargin = m.has("velocity_deg_per_s") ? m.nonNegative("velocity_deg_per_s") : 0.0;
        r.speedMargin = m.has("speed_m_per_s") ? m.nonNegative("speed_m_per_s") : 0.0;
    }
    if (c.has("mesh_intervals")) {
        r.intervals = static_cast<int>(c.integer("mesh_intervals"));
        if (r.intervals < 2 || r.intervals > 2000) c["mesh_intervals"].fail("mesh_intervals must be in [2, 2000]");
    }
    if (c.has("tolerance")) r.tolerance = c.positive("tolerance");
    if (c.has("acceptable_tolerance")) r.acceptableTolerance = c.positive("acceptable_tolerance");
    if (c.has("constraint_tolerance")) r.constraintTolerance = c.positive("constraint_tolerance");
    if (c.has("acceptable_constraint_tolerance"))
        r.acceptableConstraintTolerance = c.positive("acceptable_constraint_tolerance");
    if (c.has("acceptable_objective_change")) r.acceptableObjectiveChange = c.positive("acceptable_objective_change");
    if (c.has("acceptable_iterations")) {
        r.acceptableIterations = static_cast<int>(c.integer("acceptable_iterations"));
        if (r.acceptableIterations < 0) c["acceptable_iterations"].fail("acceptable_iterations cannot be negative");
    }
    if (c.has("max_iterations")) {
        r.maxIterations = static_cast<int>(c.integer("max_iterations"));
        if (r.maxIterations < 0) c["max_iterations"].fail("max_iterations cannot be negative");
    }
    r.maxWallSeconds = e.budget.maxSeconds;
    if (c.has("max_wall_seconds")) r.maxWallSeconds = c.positive("max_wall_seconds");
    if (o.maxSeconds > 0) r.maxWallSeconds = o.maxSeconds;
    if (c.has("differences")) {
        const std::string d = c.string("differences");
        if (d != "forward" && d != "central") c["differences"].fail("differences must be forward or central");
        r.central = d == "central";
    }
    if (c.has("initial_guess")) {
        r.initialGuess = resolvePath(c.string("initial_guess"), e.file);
        if (!std::filesystem::exists(r.initialGuess))
            c["initial_guess"].fail("no solution file " + r.initialGuess);
    }
    if (c.has("polish")) {
        const Config p = c["polish"];
        p.allowOnly({"optimizer", "evaluations", "wall_seconds"});
        if (!p.has("optimizer")) p.fail("polish needs an `optimizer:` block (cmaes, nlopt, ...)");
        r.polish = p["optimizer"];
        if (r.polish.string("type", "") == "collocation") p["optimizer"].fail("polish is by shooting, not collocation");
        r.hasPolish = true;
        r.polishEvaluations = p.integer("evaluations", 0);
        r.polishSeconds = p.number("wall_seconds", 0);
        if (r.polishEvaluations <= 0 && r.polishSeconds <= 0)
            p.fail("polish needs a budget: evaluations or wall_seconds");
    }
    if (c.has("ipopt")) {
        r.ipopt = c["ipopt"];
        if (!r.ipopt.isMap()) r.ipopt.fail("ipopt must be a map of IPOPT options");
        r.hasIpopt = true;
    }
    return r;
}

double processCpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Linear interpolation of the replay's joint angles at time t.
std::vector<double> replayAt(const StepResult& step, double t) {
    const auto& S = step.samples;
    std::size_t j = 0;
    while (j + 1 < S.size() && S[j + 1].t < t) ++j;
    if (j + 1 >= S.size()) return S.back().q;
    const double w = std::min(1.0, std::max(0.0, (t - S[j].t) / (S[j + 1].t - S[j].t)));
    std::vector<double> q(S[j].q.size());
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = (1 - w) * S[j].q[i] + w * S[j + 1].q[i];
    return q;
}

}  // namespace

void registerCollocation() {
    Registry<PartRunnerSignature>::instance().add("collocation", runCollocationPart);
}

int runCollocationPart(JobPart& part, const OptimizeJobOptions& o, int threads) {
    namespace fs = std::filesystem;
    Experiment& e = part.experiment;
    const CollocationOptions co = readOptions(e, o);
    const auto wallStart = std::chrono::steady_clock::now();
    const double cpuStart = processCpuSeconds();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(true);
    auto opts = app->Options();
    opts->SetStringValue("hessian_approximation", "limited-memory");
    opts->SetStringValue("mu_strategy", "adaptive");
    opts->SetStringValue("nlp_scaling_method", "user-scaling");
    opts->SetStringValue("linear_solver", "mumps");
    // PORD: 4x faster factorizations than MUMPS's automatic choice on this
    // block-banded KKT system (docs/collocation.md, "Where the time goes").
    opts->SetIntegerValue("mumps_pivot_order", 4);
    opts->SetStringValue("print_timing_statistics", "yes");
    opts->SetNumericValue("tol", co.tolerance);
    opts->SetNumericValue("acceptable_tol", co.acceptableTolerance);
    opts->SetNumericValue("constr_viol_tol", co.constraintTolerance);
    opts->SetNumericValue("acceptable_constr_viol_tol", co.acceptableConstraintTolerance);
    opts->SetNumericValue("acceptable_obj_change_tol", co.acceptableObjectiveChange);
    opts->SetIntegerValue("acceptable_iter", co.acceptableIterations);
    opts->SetIntegerValue("max_iter", co.maxIterations);
    opts->SetIntegerValue("print_level", o.quiet ? 0 : 5);
    if (co.hasIpopt)
        for (const std::string& key : co.ipopt.keys()) {
            const Config v = co.ipopt[key];
            const std::string text = v.asString();
            char* end = nullptr;
            const long asLong = std::strtol(text.c_str(), &end, 10);
            bool ok = false;
            if (end && *end == 0 && !text.empty()) ok = opts->SetIntegerValue(key, static_cast<int>(asLong));
            if (!ok) {
                const double asDouble = std::strtod(text.c_str(), &end);
                if (end && *end == 0 && !text.empty()) ok = opts->SetNumericValue(key, asDouble);
            }
            if (!ok) ok = opts->SetStringValue(key, text);
            if (!ok) co.ipopt.failAt(key, "IPOPT has no option '" + key + "' taking the value '" + text + "'");
        }
    setInitialScales(e);
    TranscriptionOptions to;
    to.intervals = co.intervals;
    to.threads = threads;
    to.centralDifferences = co.central;
    to.angleMarginDeg = co.angleMargin;
    to.velocityMarginDegPerS = co.velocityMargin;
    to.speedMargin = co.speedMargin;
    Transcription tr(e, to);  // input errors before any file is written
    prepareOutputDirectory(part.outDir);
    const std::string logPath = part.outDir + "/ipopt.log";
    opts->SetStringValue("output_file", logPath);
    opts->SetIntegerValue("file_print_level", 5);
    const Solution guess = co.initialGuess.empty() ? e.start : Solution::loadFile(co.initialGuess);
    // A previous run's own mesh trajectory, when it sits beside its best.yaml
    // on the same mesh and model: a warm restart. Otherwise the forward
    // simulation of the solution.
    std::vector<std::vector<double>> previous;
    if (!co.initialGuess.empty()) {
        const fs::path sto = fs::path(co.initialGuess).parent_path() / "collocation.sto";
        if (fs::exists(sto)) {
            const Table t = readSto(sto.string());
            bool same = static_cast<int>(t.rows.size()) == tr.intervals() + 1 &&
                        static_cast<int>(t.columns.size()) == tr.stateSize() + 1;
            for (int i = 0; same && i < tr.stateSize(); ++i) same = t.columns[i + 1] == tr.stateName(i);
            if (same)
                for (const auto& row : t.rows) previous.emplace_back(row.begin() + 1, row.end());
            if (!o.quiet)
                std::fprintf(stderr, "[collocation %s] %s %s\n", e.name.c_str(),
                             same ? "warm restart from the mesh trajectory" : "not the same mesh, so not restarting from",
                             sto.string().c_str());
        }
    }
    std::vector<double> x0 = tr.guessFrom(guess, previous);
    if (!previous.empty()) {
        // Keep the restart point where it is: IPOPT would push it 1 % into
        // the box, and nodes at 0 or 1 moved by that break the defects.
        opts->SetNumericValue("bound_push", 1e-8);
        opts->SetNumericValue("bound_frac", 1e-8);
        opts->SetNumericValue("mu_init", 1e-5);
    }
    if (!o.quiet)
        std::fprintf(stderr,
                     "[collocation %s] %d mesh intervals, %d variables, %d constraints, %zu Jacobian entries, %d threads\n",
                     e.name.c_str(), tr.intervals(), tr.numVariables(), tr.numConstraints(),
                     tr.jacobianStructure().size(), threads);

    if (app->Initialize() != Ipopt::Solve_Succeeded)
        throw std::runtime_error("IPOPT could not be initialized (see " + logPath + ")");
    auto* problem = new IpoptProblem(tr, x0, co.maxWallSeconds);
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = problem;
    const Ipopt::ApplicationReturnStatus ret = app->OptimizeTNLP(nlp);
    const IpoptOutcome& out = problem->outcome();
    const double ipoptWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const double ipoptCpu = processCpuSeconds() - cpuStart;
    const bool converged = out.status == Ipopt::SUCCESS || out.status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    const bool budget = out.status == Ipopt::MAXITER_EXCEEDED || out.status == Ipopt::CPUTIME_EXCEEDED ||
                        out.stoppedByWallTime;
    std::vector<double> x = out.x.empty() ? x0 : out.x;

    // The collocation trajectory.
    {
        Table t;
        t.name = "collocation";
        t.comments.push_back("stride optimize: the collocation mesh trajectory of experiment " + o.experimentFile +
                             " (Simbody states, SI units, radians)");
        t.columns.push_back("time");
        for (int i = 0; i < tr.stateSize(); ++i) t.columns.push_back(tr.stateName(i));
        for (int k = 0; k <= tr.intervals(); ++k) {
            std::vector<double> row = {tr.meshTime(x, k)};
            const auto y = tr.meshState(x, k);
            row.insert(row.end(), y.begin(), y.end());
            t.rows.push_back(row);
        }
        writeSto(t, part.outDir + "/collocation.sto");
    }

    // best.yaml, its forward replay and the replay gap.
    Solution best = tr.solutionOf(x);
    double speed = 0;
    std::string simStatus;
    const std::string measures = writeBest(part.outDir, e, best, o.experimentFile, &speed, &simStatus);
    SimulateOptions so = e.simulation;
    Solution replayed = best;
    replayed.modelPath = e.modelChanged ? part.outDir + "/model.yaml" : e.modelPath;
    const SimulationRun run = simulateSolution(replayed, so, Detail::Cost);
    double sum = 0;
    int count = 0;
    const auto& coords = tr.model().coordinates();
    for (int k = 0; k <= tr.intervals() && !run.step.samples.empty(); ++k) {
        const double t = tr.meshTime(x, k);
        if (t > run.step.samples.back().t + 1e-9) break;
        const auto q = replayAt(run.step, t);
        const auto y = tr.meshState(x, k);
        for (std::size_t j = 3; j < coords.size(); ++j) {
            const double d = (y[coords[j].q] - q[coords[j].q]) * kDegPerRad;
            sum += d * d;
            ++count;
        }
    }
    const double gap = count > 0 ? std::sqrt(sum / count) : std::nan("");
    std::string defectState;
    const double maxDefect = tr.maxScaledDefect(x, &defectState);
    const auto criteria = tr.criteria(x);

    std::ostringstream s;
    s << "optimization:\n"
      << "  experiment: \"" << o.experimentFile << "\"\n";
    if (!e.variant.empty()) s << "  variant: \"" << e.variant << "\"\n";
    s << "  optimizer: collocation\n"
      << "  decision_variables: " << tr.numVariables() << "\n"
      << "  wall_time_s: " << ipoptWall << "\n"
      << "  threads: " << threads << "\n"
      << "  best_cost: " << formatDouble(out.objective) << "\n"
      << "  stop_reason: \"" << ipoptStatusName(out.status) << "\"\n"
      << "collocation:\n"
      << "  transcription: trapezoidal\n"
      << "  mesh_intervals: " << tr.intervals() << "\n"
      << "  variables: " << tr.numVariables() << "\n"
      << "  constraints: " << tr.numConstraints() << "\n"
      << "  jacobian_nonzeros: " << tr.jacobianStructure().size() << "\n"
      << "  differences: " << (co.central ? "central" : "forward") << "\n"
      << "  margins: {angle_deg: " << formatDouble(co.angleMargin) << ", velocity_deg_per_s: "
      << formatDouble(co.velocityMargin) << ", speed_m_per_s: " << formatDouble(co.speedMargin) << "}\n"
      << "  ipopt_status: \"" << ipoptStatusName(out.status) << "\"\n"
      << "  converged: " << (converged ? "true" : "false") << "\n"
      << "  iterations: " << out.iterations << "\n"
      << "  primal_infeasibility: " << formatDouble(out.primalInfeasibility) << "\n"
      << "  dual_infeasibility: " << formatDouble(out.dualInfeasibility) << "\n"
      << "  tolerance: " << formatDouble(co.tolerance) << "\n"
      << "  acceptable_tolerance: " << formatDouble(co.acceptableTolerance) << "\n"
      << "  constraint_tolerance: " << formatDouble(co.constraintTolerance) << "\n"
      << "  acceptable_constraint_tolerance: " << formatDouble(co.acceptableConstraintTolerance) << "\n"
      << "  acceptable_objective_change: " << formatDouble(co.acceptableObjectiveChange) << "\n"
      << "  acceptable_iterations: " << co.acceptableIterations << "\n"
      << "  wall_time_s: " << ipoptWall << "\n"
      << "  cpu_time_s: " << ipoptCpu << "\n"
      << "  jacobian_wall_s: " << tr.jacobianSeconds() << "\n"
      << "  values_wall_s: " << tr.valueSeconds() << "\n"
      << "  realizations: " << tr.realizations() << "\n"
      << "  max_scaled_defect: " << formatDouble(maxDefect) << "\n"
      << "  max_scaled_defect_state: \"" << defectState << "\"\n"
      << "  initial_guess: \"" << (co.initialGuess.empty() ? "start" : co.initialGuess) << "\"\n"
      << "  objective: " << formatDouble(out.objective) << "\n"
      << "  replay_gap_joint_angle_rms_deg: " << formatDouble(gap) << "\n"
      << "  replay_status: " << run.measures.status << "\n"
      << "  criteria:\n";
    for (const auto& kv : criteria) {
        double replay = std::nan("");
        if (kv.first == "min_act") replay = run.measures.minAct;
        if (kv.first == "min_stress") replay = run.measures.minStress;
        if (kv.first == "passive_moment_integral") replay = run.measures.passiveMomentIntegral;
        s << "    " << kv.first << ": {collocation: " << formatDouble(kv.second)
          << ", replay: " << formatDouble(replay) << "}\n";
    }
    writeFileAtomically(part.outDir + "/summary.yaml", measures + s.str());
    if (!o.quiet)
        std::fprintf(stderr,
                     "[collocation %s] IPOPT: %s after %d iterations (%.0f s wall, %.0f s CPU); replay %s at %.3f "
                     "m/s, joint-angle gap %.2f deg RMS; wrote %s\n",
                     e.name.c_str(), ipoptStatusName(out.status), out.iterations, ipoptWall, ipoptCpu,
                     simStatus.c_str(), speed, gap, part.outDir.c_str());
    (void)ret;

    if (!converged && !budget) {
        std::fprintf(stderr,
                     "collocation failed: IPOPT stopped with \"%s\" after %d iterations (primal infeasibility %.3g, "
                     "dual infeasibility %.3g); the last iterate is in %s/best.yaml, IPOPT's log in %s\n",
                     ipoptStatusName(out.status), out.iterations, out.primalInfeasibility, out.dualInfeasibility,
                     part.outDir.c_str(), logPath.c_str());
        return 1;
    }
    if (!converged && !o.quiet)
        std::fprintf(stderr, "[collocation %s] not converged: stopped by its budget (%s)\n", e.name.c_str(),
                     ipoptStatusName(out.status));

    if (co.hasPolish) {
        JobPart polish{e, part.outDir + "/polish"};
        polish.experiment.start = best;
        polish.experiment.start.modelPath = replayed.modelPath;
        polish.experiment.optimizer = co.polish;
        polish.experiment.budget.maxEvaluations = co.polishEvaluations > 0 ? co.polishEvaluations : 1000000000;
        polish.experiment.budget.maxSeconds = co.polishSeconds;
        const BatchEvaluatorMaker pool = [threads](const Experiment& pe, const std::atomic<bool>&) {
            return std::make_unique<ThreadPoolEvaluator>([&pe] { return std::make_unique<RunnerEvaluator>(pe); },
                                                         threads);
        };
        OptimizeJobOptions po = o;
        po.maxSeconds = co.polishSeconds;
        po.maxEvaluations = -1;
        if (!o.quiet) std::fprintf(stderr, "[collocation %s] polishing by shooting into %s\n", e.name.c_str(),
                                   polish.outDir.c_str());
        return runJobPart(polish, po, pool, threads, 1);
    }
    return 0;
}

}  // namespace stride
