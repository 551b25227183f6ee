// stride gradient-check EXPERIMENT.yaml [--solution S] [--threads N] [--step H]
//
// Is the experiment's cost smooth enough for finite-difference gradients at
// a point (the experiment's start, or a solution)? The forward-difference
// gradient at steps H and 10 H and the central one at H are computed, each
// as one batch through the thread pool, and compared variable by variable:
// the relative difference |a - b| / max(|a|, |b|, 1e-6 max_j |b_j|), its
// median and its worst, for the objective and for the constraints' Jacobian
// (over all its entries). Printed as YAML on stdout. A smooth cost agrees to
// about H or better between the two steps (docs/optimization.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/commands.h"

#include "common/option_parser.h"
#include "common/input_error.h"
#include "optimize/experiment.h"
#include "optimize/finite_differences.h"
#include "optimize/optimize_job.h"
#include "optimize/runner_evaluator.h"

namespace {

struct Agreement {
    double median = 0, worst = 0;
    std::size_t count = 0;
};

// Over rows (each row compared with its own scale).
Agreement compare(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    std::vector<double> rel;
    for (std::size_t r = 0; r < a.size(); ++r) {
        double scale = 0;
        for (double v : b[r]) scale = std::max(scale, std::fabs(v));
        if (scale == 0) continue;  // a row that does not depend on any variable
        for (std::size_t i = 0; i < a[r].size(); ++i) {
            const double d = std::max({std::fabs(a[r][i]), std::fabs(b[r][i]), 1e-6 * scale});
            rel.push_back(std::fabs(a[r][i] - b[r][i]) / d);
        }
    }
    Agreement g;
    g.count = rel.size();
    if (rel.empty()) return g;
    std::sort(rel.begin(), rel.end());
    g.median = rel[rel.size() / 2];
    g.worst = rel.back();
    return g;
}

std::vector<std::vector<double>> constraintRows(const stride::GradientResult& g) {
    std::vector<std::vector<double>> rows = g.equalityJacobian;
    rows.insert(rows.end(), g.inequalityJacobian.begin(), g.inequalityJacobian.end());
    return rows;
}

void print(const char* label, const Agreement& obj, const Agreement& con) {
    std::printf("%s:\n  objective: {median: %.3g, worst: %.3g, variables: %zu}\n", label, obj.median, obj.worst,
                obj.count);
    std::printf("  constraints: {median: %.3g, worst: %.3g, entries: %zu}\n", con.median, con.worst, con.count);
}

}  // namespace

int gradientCheckCommand(const std::vector<std::string>& args) {
    std::string experimentFile, solutionFile;
    int threads = 0;
    double step = 1e-6;
    stride::OptionParser p("gradient-check", "Finite-difference gradients of an experiment's objective and "
                                             "constraints at steps H and 10 H, and forward vs central: the median "
                                             "and worst relative difference over the variables.");
    p.positional("EXPERIMENT.yaml", "the experiment", &experimentFile);
    p.text("--solution", "S", "the point (default: the experiment's start)", &solutionFile);
    p.integer("--threads", "N", "worker threads (0: one per core)", 0, stride::kMaxThreads, &threads);
    p.number("--step", "H", "the finite-difference step in the unit box", stride::Bound{0, 0.01, true, false,
             "a step in the unit box: positive, at most 1 %"}, &step);
    if (!p.parse(args)) return 0;
    stride::Experiment e = stride::Experiment::loadFile(experimentFile);
    stride::setInitialScales(e);  // the experiment's scales, from its start
    const stride::Solution at = solutionFile.empty() ? e.start : stride::Solution::loadFile(solutionFile);
    const std::vector<double> x = e.variables.encode(at);
    stride::OptimizeJobOptions jo;
    jo.threads = threads;
    stride::ThreadPoolEvaluator pool([&e] { return std::make_unique<stride::RunnerEvaluator>(e); },
                                     stride::threadsOf(jo));
    const bool constrained = !e.constraints.empty();
    auto gradient = [&](double h, bool central) {
        stride::FiniteDifferenceOptions o;
        o.step = h;
        o.central = central;
        return stride::finiteDifferenceGradient(pool, x, o, constrained);
    };
    const stride::GradientResult fwd = gradient(step, false);
    if (fwd.at.status != 0) throw std::runtime_error("the simulation at the point failed: no gradient there");
    const stride::GradientResult fwd10 = gradient(10 * step, false);
    const stride::GradientResult cen = gradient(step, true);

    std::printf("# stride gradient-check: finite-difference gradients of %s at %s\n", experimentFile.c_str(),
                solutionFile.empty() ? "its start" : solutionFile.c_str());
    std::printf("decision_variables: %zu\nstep: %.3g  # in the unit box\nobjective: %.17g\n", x.size(), step,
                fwd.at.objective);
    std::printf("constraint_components: %zu\nfailed_points: %zu\n",
                fwd.at.equalities.size() + fwd.at.inequalities.size(),
                fwd.failedPoints + fwd10.failedPoints + cen.failedPoints);
    print("steps_h_vs_10h", compare({fwd.objectiveGradient}, {fwd10.objectiveGradient}),
          compare(constraintRows(fwd), constraintRows(fwd10)));
    print("forward_vs_central", compare({fwd.objectiveGradient}, {cen.objectiveGradient}),
          compare(constraintRows(fwd), constraintRows(cen)));
    return 0;
}
