#include "optimize/optimize_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/atomic_file.h"
#include "common/run_directory.h"
#include "common/registry.h"
#include "common/table.h"
#include "optimize/checkpoint_io.h"
#include "optimize/experiment.h"
#include "optimize/option_reading.h"
#include "optimize/optimizer_registry.h"
#include "optimize/problem_fingerprint.h"
#include "optimize/runner_evaluator.h"
#include "optimize/mpi_launch.h"
#ifdef STRIDE_HAVE_MPI
#include "optimize/mpi_job.h"
#endif

namespace stride {

namespace {

std::atomic<bool> gInterrupt{false};
extern "C" void onSignal(int) { gInterrupt = true; }

// Records the best cost after each batch (history.csv), counting evaluations
// across resumes.
class HistoryEvaluator : public BatchEvaluator {
public:
    HistoryEvaluator(BatchEvaluator& inner, std::vector<std::string> parts)
        : inner_(inner), parts_(std::move(parts)), start_(std::chrono::steady_clock::now()) {
        table_.comments.push_back("stride optimize: best cost after each batch that improved it");
        table_.columns = {"evaluations", "best_cost"};
        for (const auto& p : parts_) table_.columns.push_back(p);
        table_.columns.push_back("status");
        table_.columns.push_back("wall_time_s");
    }
    void resumeFrom(const Table& old, std::int64_t evaluations, double seconds) {
        for (const auto& r : old.rows)
            if (r.size() == table_.columns.size() && r[0] <= evaluations) {
                table_.rows.push_back(r);
                best_ = std::min(best_, r[1]);
            }
        count_ = evaluations;
        offsetSeconds_ = seconds;
    }
    void evaluate(const std::vector<std::vector<double>>& xs, std::vector<Evaluation>& out) override {
        inner_.evaluate(xs, out);
        count_ += static_cast<std::int64_t>(xs.size());
        const Evaluation* best = nullptr;
        for (const auto& e : out)
            if (sanitizedCost(e.cost) < best_ && (!best || e.cost < best->cost)) best = &e;
        if (best) {
            best_ = best->cost;
            std::vector<double> row = {static_cast<double>(count_), best->cost};
            row.insert(row.end(), best->parts.begin(), best->parts.end());
            row.resize(table_.columns.size() - 2, 0.0);
            row.push_back(best->status);
            row.push_back(wallSeconds());
            table_.rows.push_back(row);
        }
    }
    int concurrency() const override { return inner_.concurrency(); }
    std::vector<std::string> partNames() const override { return parts_; }
    const Table& table() const { return table_; }
    std::int64_t evaluations() const { return count_; }
    double wallSeconds() const {
        return offsetSeconds_ +
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    BatchEvaluator& inner_;
    std::vector<std::string> parts_;
    Table table_;
    std::int64_t count_ = 0;
    double best_ = std::numeric_limits<double>::infinity();
    double offsetSeconds_ = 0;
    std::chrono::steady_clock::time_point start_;
};

// The best cost after `evaluations` (the last history row at or before it),
// or +inf before the first row.
double bestAt(const Table& history, double evaluations) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& row : history.rows)
        if (row[0] <= evaluations) best = row[1];
    return best;
}

// The convergence report of a run: what the start cost, how much the best
// cost fell over the last 10 % and 50 % of the evaluations (relative to the
// final best), and the optimizer's own figures.
std::string convergenceReport(const Table& history, const OptimizationResult& result, const Evaluation& start,
                              const std::vector<std::string>& names) {
    std::ostringstream o;
    o << "  convergence:\n";
    o << "    start_cost: " << formatDouble(start.cost) << "\n";
    o << "    start_parts:\n";
    for (std::size_t i = 0; i < names.size() && i < start.parts.size(); ++i)
        o << "      " << names[i] << ": " << formatDouble(start.parts[i]) << "\n";
    const double E = static_cast<double>(result.evaluations);
    const double last = bestAt(history, E);
    for (const auto& [label, fraction] : {std::pair{"last_10_percent", 0.9}, std::pair{"last_50_percent", 0.5}}) {
        const double before = bestAt(history, std::floor(fraction * E));
        const double drop = std::isfinite(before) && std::isfinite(last) && last != 0
                                ? (before - last) / std::fabs(last)
                                : std::numeric_limits<double>::quiet_NaN();
        o << "    best_cost_drop_" << label << ": " << formatDouble(drop) << "  # relative to the final best\n";
    }
    for (const auto& [key, value] : result.report) o << "    " << key << ": " << value << "\n";
    return o.str();
}

std::string formatDuration(double s) {
    char buf[32];
    if (s < 0) return "?";
    if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 7200) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
    else std::snprintf(buf, sizeof buf, "%.1fh", s / 3600);
    return buf;
}

}  // namespace

void setInitialScales(Experiment& e) {
    RunnerEvaluator probe(e);
    e.costScales = probe.rawValues(e.start);
}

int threadsOf(const OptimizeJobOptions& o) {
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    return o.threads > 0 ? o.threads : static_cast<int>(hw);
}

namespace {
// What makes a part fail before its first evaluation, checked before any
// part runs or any directory is made: its directory (a previous run, without
// --force or --resume) and a budget too small for the optimizer's first batch.
// A whole-problem optimizer registered for the experiment's optimizer type
// (collocation/), or null; a chain (a list of stages) has none.
const Registry<PartRunnerSignature>::Factory* partRunnerFor(const Experiment& e) {
    if (!e.optimizer.isMap()) return nullptr;
    return Registry<PartRunnerSignature>::instance().find(e.optimizer.string("type", ""));
}

void checkBeforeRunning(const JobPart& part, const OptimizeJobOptions& o) {
    if (o.checkOutputDirectory) checkRunDirectory(part.outDir, o.force, o.resume);
    const Experiment& e = part.experiment;
    if (partRunnerFor(e)) return;  // it checks its own options and budget
    const std::int64_t budget = o.maxEvaluations >= 0 ? o.maxEvaluations : e.budget.maxEvaluations;
    const auto optimizer = makeOptimizer(e.optimizer);
    const std::size_t firstBatch = optimizer->firstBatchSize(e.dimension());
    if (budget > 0 && static_cast<std::size_t>(budget) < firstBatch)
        throw InputError(o.maxEvaluations >= 0 ? "command line" : e.file, 0,
                         o.maxEvaluations >= 0 ? "--budget" : "budget.evaluations",
                         "a budget of " + std::to_string(budget) + " evaluations ends before the first batch of " +
                             std::to_string(firstBatch) + " candidates of " + optimizer->name() +
                             ": give at least that many");
}
}  // namespace

std::vector<JobPart> loadJobParts(const OptimizeJobOptions& o) {
    const std::vector<SweepVariant> variants = readSweep(Config::loadFile(o.experimentFile));
    std::vector<JobPart> parts;
    if (variants.empty()) {
        if (!o.variants.empty())
            throw InputError(o.experimentFile, 0, "--variants", "the experiment has no sweep");
        parts.push_back({Experiment::loadFile(o.experimentFile), o.outDir});
        checkBeforeRunning(parts.back(), o);
        return parts;
    }
    // --variants picks some (a sweep shared between processes or sessions);
    // every name must be one of the file's, checked before any run starts.
    for (const std::string& name : o.variants)
        if (std::none_of(variants.begin(), variants.end(), [&](const SweepVariant& v) { return v.name == name; })) {
            std::vector<std::string> names;
            for (const auto& v : variants) names.push_back(v.name);
            throw InputError(o.experimentFile, 0, "--variants",
                             "the sweep has no variant '" + name + "' (it has " + option::joined(names) + ")");
        }
    std::string plan;
    for (const auto& v : variants) {
        if (!o.variants.empty() && std::find(o.variants.begin(), o.variants.end(), v.name) == o.variants.end())
            continue;
        parts.push_back({Experiment::loadFile(o.experimentFile, &v), o.outDir + "/" + v.name});
        plan += "  " + v.name + ": " + v.description + "\n";
    }
    if (!o.quiet) std::printf("sweep: %zu optimization(s)\n%s", parts.size(), plan.c_str());
    for (const auto& p : parts) checkBeforeRunning(p, o);
    return parts;
}

namespace {

// What one optimization left: its best solution (model path of the
// experiment) and the `optimization:` block of its summary.yaml.
struct OptimizationOutcome {
    int status = 0;
    Solution best;
    std::string optimizationBlock;
};

}  // namespace

std::string writeBest(const std::string& outDir, const Experiment& e, Solution best,
                      const std::string& experimentFile, double* speed, std::string* status) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::absolute(outDir);
    if (e.modelChanged) {
        writeFileAtomically(outDir + "/model.yaml", e.modelYaml());
        best.modelFile = "model.yaml";
        best.modelPath = outDir + "/model.yaml";
    } else {
        best.modelFile = fs::relative(fs::absolute(e.modelPath), dir).string();
        best.modelPath = e.modelPath;
    }
    best.save(outDir + "/best.yaml");

    SimulateOptions so = e.simulation;
    so.referenceFile = e.referencePath;
    SimulationRun run = simulateSolution(best, so, Detail::Full);
    writeSimulationFiles(outDir, *run.model, *run.simulator, run.step, run.stride, run.measures,
                         "solution: best.yaml of experiment " + experimentFile +
                             (e.variant.empty() ? "" : ", sweep variant " + e.variant));
    if (speed) *speed = run.measures.speed;
    if (status) *status = run.measures.status;
    return summaryYaml(run.measures);
}

namespace {

OptimizationOutcome runOptimization(JobPart& part, const OptimizeJobOptions& o,
                                    const BatchEvaluatorMaker& makeEvaluator, int threads, int ranks) {
    namespace fs = std::filesystem;
    Experiment& e = part.experiment;
    const std::string& outDir = part.outDir;
    auto optimizer = makeOptimizer(e.optimizer);
    prepareOutputDirectory(outDir);
    removeStaleTemporaries(outDir);  // of writes a kill interrupted
    if (!o.quiet)
        std::fprintf(stderr, "[optimize %s] %zu decision variables, %s, %zu candidates per batch\n", e.name.c_str(),
                     e.dimension(), optimizer->name().c_str(), optimizer->candidatesPerBatch(e.dimension()));
    gInterrupt = false;
    std::unique_ptr<BatchEvaluator> evaluator = makeEvaluator(e, gInterrupt);
    HistoryEvaluator history(*evaluator, evaluator->partNames());

    const std::string checkpointPath = outDir + "/checkpoint";
    const std::string historyPath = outDir + "/history.csv";
    std::int64_t checkpointEvaluations = -1;  // of the last checkpoint there is; -1 none
    RunSettings rs;
    rs.seed = e.seed;
    rs.budget = e.budget;
    if (o.maxEvaluations >= 0) rs.budget.maxEvaluations = o.maxEvaluations;
    if (o.maxSeconds > 0) rs.budget.maxSeconds = o.maxSeconds;
    rs.start = e.variables.encode(e.start);
    const ProblemFingerprint problem = problemFingerprint(e);
    if (o.resume && fs::exists(checkpointPath)) {
        rs.resume = Config::loadFile(checkpointPath);
        if (!checkFingerprint(*rs.resume, problem, e.file))
            std::fprintf(stderr, "warning: %s has no problem fingerprint (written by an older stride): resuming "
                                 "without checking that the experiment is unchanged\n", checkpointPath.c_str());
        const Config run = (*rs.resume)["run"];
        Table old;
        if (fs::exists(historyPath)) old = readCsv(historyPath);
        checkpointEvaluations = run.integer("evaluations");
        history.resumeFrom(old, checkpointEvaluations, run.number("seconds", 0));
        if (!o.quiet)
            std::fprintf(stderr, "resuming from %s at %ld evaluations\n", checkpointPath.c_str(),
                         run.integer("evaluations"));
    } else if (o.resume) {
        std::fprintf(stderr, "[optimize %s] --resume: no checkpoint in %s, starting fresh\n", e.name.c_str(),
                     outDir.c_str());
    }
    rs.checkpoint.everyEvaluations = e.checkpointEveryEvaluations;
    rs.checkpoint.everySeconds = e.checkpointEverySeconds;
    rs.checkpoint.write = [&](const std::string& text) {
        writeCsv(history.table(), historyPath);
        writeFileAtomically(checkpointPath, text + fingerprintYaml(problem));
        checkpointEvaluations = history.evaluations();
    };
    rs.onProgress = [&](const Progress& p) {
        if (o.quiet) return;
        std::fprintf(stderr, "[optimize %s] %lld evaluations | best %.6g | %.1f eval/s | left %s\n",
                     e.name.c_str(), static_cast<long long>(p.evaluations), p.bestCost,
                     p.evaluationsPerSecond, formatDuration(p.secondsLeft).c_str());
    };
    rs.progressEverySeconds = 10;
    rs.interrupt = &gInterrupt;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    OptimizationResult result;
    try {
        result = optimizer->minimize(history, rs);
    } catch (const InputError&) {
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        throw;
    } catch (const std::exception& ex) {
        // Say what is left to resume from: the failed batch is lost, the
        // checkpoint before it is complete (written atomically).
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        const std::string left =
            checkpointEvaluations >= 0
                ? "the last checkpoint, " + checkpointPath + " at " + std::to_string(checkpointEvaluations) +
                      " evaluations, resumes the run with --resume"
                : "no checkpoint was written yet";
        throw std::runtime_error(std::string(ex.what()) + "; " + left);
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    writeCsv(history.table(), historyPath);
    if (result.bestX.empty())  // (a gradient's stencil is n + 1 candidates)
        throw std::runtime_error("nothing was evaluated: the budget ended before the first batch of " +
                                 std::to_string(optimizer->firstBatchSize(e.dimension())) +
                                 " candidates (give at least that many evaluations)");

    OptimizationOutcome outcome;
    outcome.best = e.variables.decode(result.bestX, e.start);
    outcome.best.modelPath = e.modelPath;
    outcome.best.simulation = recordOf(e.simulation);  // re-simulating repeats the optimizer's arithmetic
    double speed = 0;
    std::string simStatus;
    const std::string measures = writeBest(outDir, e, outcome.best, o.experimentFile, &speed, &simStatus);
    std::ostringstream opt;
    opt << "optimization:\n"
        << "  experiment: \"" << o.experimentFile << "\"\n";
    if (!e.variant.empty()) opt << "  variant: \"" << e.variant << "\"\n";
    opt << "  optimizer: " << optimizer->name() << "\n"
        << "  decision_variables: " << e.dimension() << "\n"
        << "  evaluations: " << result.evaluations << "\n"
        << "  wall_time_s: " << history.wallSeconds() << "\n"
        << "  threads: " << threads << "\n"
        << "  ranks: " << ranks << "\n"
        << "  seed: " << e.seed << "\n"
        << "  best_cost: " << formatDouble(result.bestCost) << "\n"
        << "  stop_reason: " << (result.infeasible ? "infeasible" : toString(result.reason)) << "\n"
        << "  stop_detail: \"" << result.detail << "\"\n"
        << "  cost_parts:\n";
    const auto names = evaluator->partNames();
    for (std::size_t i = 0; i < names.size() && i < result.bestEvaluation.parts.size(); ++i)
        opt << "    " << names[i] << ": " << formatDouble(result.bestEvaluation.parts[i]) << "\n";
    {
        // The start's evaluation, for the report (not counted: it is not a candidate of the run).
        RunnerEvaluator probe(e);
        opt << convergenceReport(history.table(), result, probe.evaluate(e.variables.encode(e.start)), names);
    }
    outcome.optimizationBlock = opt.str();
    writeFileAtomically(outDir + "/summary.yaml", measures + outcome.optimizationBlock);
    if (!o.quiet) {
        // A best step that fell is no gait: say so, and give no speed.
        char gait[64];
        if (simStatus == "ok") std::snprintf(gait, sizeof gait, "speed %.3f m/s", speed);
        else std::snprintf(gait, sizeof gait, "NOT A GAIT, no gait measures");
        std::fprintf(stderr, "done%s%s: %lld evaluations, best cost %.6g (%s); status %s, %s; wrote %s\n",
                     e.variant.empty() ? "" : " ", e.variant.c_str(),
                     static_cast<long long>(result.evaluations), result.bestCost, toString(result.reason),
                     simStatus.c_str(), gait, outDir.c_str());
    }
    outcome.status = result.reason == StopReason::Interrupted ? 1 : 0;
    return outcome;
}

}  // namespace

namespace {
int runParts(JobPart& part, const OptimizeJobOptions& o, const BatchEvaluatorMaker& makeEvaluator, int threads,
             int ranks);
}  // namespace

int runJobPart(JobPart& part, const OptimizeJobOptions& o, const BatchEvaluatorMaker& makeEvaluator,
               int threads, int ranks) {
    Experiment& e = part.experiment;
    if (const auto* run = partRunnerFor(e)) return (*run)(part, o, threads);  // a whole-problem optimizer
    // Scales "initial": the term's magnitude at the start point (same on
    // resume, and kept by the bound rule's repeats: one problem, wider bounds).
    setInitialScales(e);
    // DIR/INCOMPLETE until the part's last file is written; a fresh run
    // removes the previous run's files first (checked by loadJobParts).
    std::vector<std::string> files = kSimulationFiles;
    files.insert(files.end(), {"best.yaml", "history.csv", "checkpoint", "model.yaml", "attempt_*"});
    RunDirectory dir(part.outDir, files, o.resume);
    dir.begin();
    try {
        const int status = runParts(part, o, makeEvaluator, threads, ranks);
        if (status == 0) dir.finish();
        return status;
    } catch (const InputError&) {
        dir.abandon();  // e.g. a --resume of another problem: the run stays as it was
        throw;
    }
}

namespace {

// The optimization of one part, or the bound rule's attempts.
int runParts(JobPart& part, const OptimizeJobOptions& o, const BatchEvaluatorMaker& makeEvaluator, int threads,
             int ranks) {
    Experiment& e = part.experiment;
    if (!e.boundRule.enabled) return runOptimization(part, o, makeEvaluator, threads, ranks).status;

    // The bound rule: attempt k in DIR/attempt_k, each from the optimum of
    // the one before; DIR gets the last attempt's best and a summary of all.
    const BoundRule& rule = e.boundRule;
    const DesignVariable& v = e.variables.variables()[rule.index];
    const double centre = 0.5 * (v.lower + v.upper), half = 0.5 * (v.upper - v.lower);
    std::ostringstream record;
    record << "bound_rule:\n"
           << "  variable: " << rule.variable << "\n"
           << "  threshold: " << formatDouble(rule.threshold) << "\n"
           << "  sd: " << formatDouble(rule.sd) << "\n"
           << "  widen_sd: " << formatDouble(rule.widenSd) << "\n"
           << "  max_repeats: " << rule.maxRepeats << "\n"
           << "  attempts:\n";
    JobPart attempt = part;
    OptimizationOutcome last;
    int repeats = 0;
    for (int k = 0; k <= rule.maxRepeats; ++k) {
        const double lower = centre - (half + k * rule.widenSd * rule.sd);
        const double upper = centre + (half + k * rule.widenSd * rule.sd);
        attempt.experiment.variables.setBounds(rule.index, lower, upper);
        attempt.outDir = part.outDir + "/attempt_" + std::to_string(k);
        if (k > 0) attempt.experiment.start = last.best;
        if (!o.quiet)
            std::fprintf(stderr, "[bound rule %s] attempt %d: %s in [%.6g, %.6g]%s\n", e.name.c_str(), k,
                         rule.variable.c_str(), lower, upper, k > 0 ? ", from the optimum of the last attempt" : "");
        last = runOptimization(attempt, o, makeEvaluator, threads, ranks);
        if (last.status != 0) return last.status;  // interrupted: --resume continues this attempt
        Solution probe = last.best;
        const double value = attempt.experiment.variables.variables()[rule.index].ref(probe);
        const bool fires = value > rule.threshold * upper;
        record << "    - {folder: attempt_" << k << ", lower: " << formatDouble(lower)
               << ", upper: " << formatDouble(upper) << ", optimum: " << formatDouble(value)
               << ", of_upper: " << formatDouble(value / upper) << ", fired: " << (fires ? "true" : "false")
               << "}\n";
        if (!fires) break;
        if (k == rule.maxRepeats) {
            record << "  note: \"the optimum is still above the threshold after max_repeats repeats\"\n";
            break;
        }
        ++repeats;
        if (!o.quiet)
            std::fprintf(stderr, "[bound rule %s] %s = %.6g is above %.3g of its upper bound %.6g: widening\n",
                         e.name.c_str(), rule.variable.c_str(), value, rule.threshold, upper);
    }
    record << "  repeats: " << repeats << "\n"
           << "  final: attempt_" << repeats << "\n";
    prepareOutputDirectory(part.outDir);
    const std::string measures = writeBest(part.outDir, attempt.experiment, last.best, o.experimentFile, nullptr, nullptr);
    writeFileAtomically(part.outDir + "/summary.yaml", measures + last.optimizationBlock + record.str());
    return 0;
}

}  // namespace

int runOptimizeJob(const OptimizeJobOptions& o) {
#ifdef STRIDE_HAVE_MPI
    if (launchedByMpi()) return runOptimizeJobOverMpi(o);
#else
    // Each copy would run the whole job and write the same files.
    if (launchedByMpi() && launchedProcessCount() > 1)
        throw std::runtime_error("started as " + std::to_string(launchedProcessCount()) +
                                 " processes by mpirun or srun, but this stride was built without MPI "
                                 "(install libopenmpi-dev and rebuild)");
#endif
    std::vector<JobPart> parts = loadJobParts(o);
    const int threads = threadsOf(o);
    const BatchEvaluatorMaker threadPool = [threads](const Experiment& e, const std::atomic<bool>&) {
        return std::make_unique<ThreadPoolEvaluator>([&e] { return std::make_unique<RunnerEvaluator>(e); },
                                                     threads);
    };
    // A sweep's variants one after another; an interrupt ends the sweep.
    int status = 0;
    for (JobPart& part : parts) {
        status = runJobPart(part, o, threadPool, threads, 1);
        if (status != 0) break;
    }
    return status;
}

}  // namespace stride
