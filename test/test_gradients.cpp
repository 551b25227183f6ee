// Finite-difference gradients and NLopt's derivative-based algorithms
// (optimize/finite_differences.h, optimize/nlopt_gradient.h) on analytic
// problems whose gradients and constrained optima are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/evaluator.h"
#include "optimize/finite_differences.h"
#include "optimize/nlopt_gradient.h"
#include "optimize/optimizer_registry.h"

using namespace stride;

namespace {
using Vec = std::vector<double>;

// f(x) = sum_i (i + 1) sin(3 x_i) + x_0 x_1^2, gradient known in closed form.
double smooth(const Vec& x) {
    double f = x[0] * x[1] * x[1];
    for (std::size_t i = 0; i < x.size(); ++i) f += (i + 1.0) * std::sin(3 * x[i]);
    return f;
}
Vec smoothGradient(const Vec& x) {
    Vec g(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) g[i] = 3 * (i + 1.0) * std::cos(3 * x[i]);
    g[0] += x[1] * x[1];
    g[1] += 2 * x[0] * x[1];
    return g;
}

Evaluation valueOnly(const Vec& x) {
    Evaluation e;
    e.cost = smooth(x);
    return e;
}

// min (x0 - 0.8)^2 + (x1 - 0.8)^2 subject to x0 + x1 <= 1 and x0 - x1 = 0.2:
// the optimum is the vertex (0.6, 0.4) with both constraints active.
Evaluation constrained(const Vec& x) {
    Evaluation e;
    const double objective = (x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.8) * (x[1] - 0.8);
    e.inequalities = {x[0] + x[1] - 1};
    e.equalities = {x[0] - x[1] - 0.2};
    const double g = std::max(0.0, e.inequalities[0]);
    e.penalty = 10 * (g * g + e.equalities[0] * e.equalities[0]);
    e.cost = objective + e.penalty;
    return e;
}

class FunctionCandidate : public CandidateEvaluator {
public:
    explicit FunctionCandidate(Evaluation (*f)(const Vec&)) : f_(f) {}
    Evaluation evaluate(const Vec& x) override { return f_(x); }

private:
    Evaluation (*f_)(const Vec&);
};

std::unique_ptr<Optimizer> optimizerOf(const std::string& yaml) {
    return makeOptimizer(Config::loadString(yaml, "test.yaml"));
}

// The constrained problem from (0.1, 0.9) on `threads` threads, optionally
// keeping every checkpoint (one per batch) or resuming from one.
OptimizationResult runConstrained(Optimizer& opt, int threads, std::vector<std::string>* checkpoints,
                                  const std::string* resume, std::uint64_t seed = 1) {
    ThreadPoolEvaluator pool([] { return std::make_unique<FunctionCandidate>(constrained); }, threads);
    RunSettings rs;
    rs.start = {0.1, 0.9};
    rs.seed = seed;
    rs.budget.maxEvaluations = 3000;
    if (checkpoints) {
        rs.checkpoint.everyEvaluations = 1;
        rs.checkpoint.write = [checkpoints](const std::string& t) { checkpoints->push_back(t); };
    }
    if (resume) rs.resume = Config::loadString(*resume, "checkpoint");
    return opt.minimize(pool, rs);
}
}  // namespace

// The forward difference's error is O(h) and the central one's O(h^2): at
// h = 1e-6 both match the exact gradient to about 1e-6 and 1e-9.
TEST(FiniteDifferences, MatchExactGradients) {
    FunctionEvaluator ev(valueOnly);
    const Vec x = {0.3, 0.55, 0.7, 0.1};
    const Vec exact = smoothGradient(x);
    for (bool central : {false, true}) {
        FiniteDifferenceOptions o;
        o.central = central;
        const GradientResult g = finiteDifferenceGradient(ev, x, o, false);
        EXPECT_EQ(g.evaluations, central ? 2 * x.size() + 1 : x.size() + 1);
        for (std::size_t i = 0; i < x.size(); ++i)
            EXPECT_NEAR(g.objectiveGradient[i], exact[i], central ? 1e-8 : 2e-5) << (central ? "central " : "forward ") << i;
    }
}

// At the upper bound a step goes backward (forward) or to the inner side's
// second-order formula (central), and never leaves the box.
TEST(FiniteDifferences, StayInTheBox) {
    FunctionEvaluator ev(valueOnly);
    const Vec x = {1.0, 0.0, 0.5};
    const Vec exact = smoothGradient(x);
    for (bool central : {false, true}) {
        FiniteDifferenceOptions o;
        o.central = central;
        o.step = 1e-5;
        const Stencil s = makeStencil(x, o);
        for (const Vec& p : s.points)
            for (double v : p) EXPECT_TRUE(v >= 0 && v <= 1);
        EXPECT_EQ(s.direction[0], -1);
        const GradientResult g = finiteDifferenceGradient(ev, x, o, false);
        for (std::size_t i = 0; i < x.size(); ++i)
            EXPECT_NEAR(g.objectiveGradient[i], exact[i], central ? 1e-6 : 2e-4) << i;
    }
}

// A failed forward point: the derivative is taken on the other side.
TEST(FiniteDifferences, FailedSideFallsBack) {
    FunctionEvaluator ev([](const Vec& x) {
        Evaluation e = valueOnly(x);
        if (x[1] > 0.5) e.status = 3;  // the forward step of x1 fails
        return e;
    });
    const Vec x = {0.3, 0.5, 0.2};
    const GradientResult g = finiteDifferenceGradient(ev, x, FiniteDifferenceOptions{}, false);
    EXPECT_EQ(g.failedPoints, 1u);
    EXPECT_EQ(g.evaluations, 5u);  // 4 + the retry
    EXPECT_NEAR(g.objectiveGradient[1], smoothGradient(x)[1], 2e-5);
}

// The constraints' Jacobian rows are differenced like the objective.
TEST(FiniteDifferences, ConstraintJacobian) {
    FunctionEvaluator ev(constrained);
    const GradientResult g = finiteDifferenceGradient(ev, {0.2, 0.3}, FiniteDifferenceOptions{}, true);
    ASSERT_EQ(g.inequalityJacobian.size(), 1u);
    ASSERT_EQ(g.equalityJacobian.size(), 1u);
    EXPECT_NEAR(g.inequalityJacobian[0][0], 1, 1e-8);
    EXPECT_NEAR(g.equalityJacobian[0][1], -1, 1e-8);
    // Constrained, the objective excludes the penalty: d/dx0 (x0 - 0.8)^2 = -1.2.
    EXPECT_NEAR(g.objectiveGradient[0], -1.2, 1e-5);
}

// SLSQP reaches the vertex (0.6, 0.4), where both constraints are active and
// hold to the tolerance.
TEST(NloptGradient, SlsqpReachesTheConstrainedOptimum) {
    FunctionEvaluator ev(constrained);
    auto opt = optimizerOf("type: nlopt\nalgorithm: LD_SLSQP\nftol_rel: 1e-12\nconstraint_tolerance: 1e-9\n");
    RunSettings rs;
    rs.start = {0.1, 0.9};
    rs.budget.maxEvaluations = 2000;
    const OptimizationResult r = opt->minimize(ev, rs);
    ASSERT_EQ(r.bestX.size(), 2u);
    EXPECT_NEAR(r.bestX[0], 0.6, 1e-5);
    EXPECT_NEAR(r.bestX[1], 0.4, 1e-5);
    EXPECT_FALSE(r.infeasible);
    EXPECT_NEAR(r.bestEvaluation.inequalities[0], 0, 1e-6);
}

// MMA holds inequalities only: an equality is refused with a clear message.
TEST(NloptGradient, MmaRefusesEqualities) {
    FunctionEvaluator ev(constrained);
    auto opt = optimizerOf("type: nlopt\nalgorithm: LD_MMA\n");
    RunSettings rs;
    rs.start = {0.1, 0.9};
    EXPECT_THROW(opt->minimize(ev, rs), std::runtime_error);  // an InputError at `algorithm`
}

// LBFGS (no constraint support) minimizes the cost with its penalty: it ends
// near the vertex, within the penalty's O(1/weight) offset.
TEST(NloptGradient, LbfgsMinimizesTheMerit) {
    FunctionEvaluator ev(constrained);
    auto opt = optimizerOf("type: nlopt\nalgorithm: LD_LBFGS\nftol_rel: 1e-12\n");
    RunSettings rs;
    rs.start = {0.1, 0.9};
    rs.budget.maxEvaluations = 3000;
    const OptimizationResult r = opt->minimize(ev, rs);
    EXPECT_NEAR(r.bestX[0], 0.6, 0.03);
    EXPECT_NEAR(r.bestX[1], 0.4, 0.03);
}

// Same result with 1 and 4 threads, and a resume from any checkpoint ends
// bitwise where the uninterrupted run ends.
TEST(NloptGradient, ThreadsAndResumeBitIdentical) {
    const std::string yaml = "type: nlopt\nalgorithm: LD_SLSQP\nftol_rel: 1e-12\nconstraint_tolerance: 1e-9\n";
    auto run = [&](int threads, std::vector<std::string>* checkpoints, const std::string* resume) {
        return runConstrained(*optimizerOf(yaml), threads, checkpoints, resume);
    };
    std::vector<std::string> checkpoints;
    const OptimizationResult one = run(1, &checkpoints, nullptr);
    const OptimizationResult four = run(4, nullptr, nullptr);
    EXPECT_EQ(one.bestX, four.bestX);
    EXPECT_EQ(one.evaluations, four.evaluations);
    ASSERT_GE(checkpoints.size(), 4u);
    for (std::size_t k : {std::size_t{1}, checkpoints.size() / 2, checkpoints.size() - 2}) {
        const OptimizationResult resumed = run(2, nullptr, &checkpoints[k]);
        EXPECT_EQ(resumed.bestX, one.bestX) << "from checkpoint " << k;
        EXPECT_EQ(resumed.bestCost, one.bestCost);
        EXPECT_EQ(resumed.evaluations, one.evaluations);
    }
}

// A chain: CMA-ES for a fixed budget, then SLSQP from its best. The second
// stage reaches the vertex; the evaluations are those of both stages; 1 and
// 3 threads give the same end, and a resume from a checkpoint inside either
// stage ends bitwise there too.
TEST(Chain, CmaesThenSlsqpResumesInsideEitherStage) {
    const std::string yaml =
        "optimizer:\n"
        "  - {type: cmaes, sigma0: 0.1, budget: {evaluations: 200}}\n"
        "  - {type: nlopt, algorithm: LD_SLSQP, ftol_rel: 1e-12, constraint_tolerance: 1e-9}\n";
    auto chainOf = [](const std::string& text) {
        return makeOptimizer(Config::loadString(text, "experiment.yaml")["optimizer"]);
    };
    auto run = [&](int threads, std::vector<std::string>* checkpoints, const std::string* resume) {
        return runConstrained(*chainOf(yaml), threads, checkpoints, resume, 5);
    };
    std::vector<std::string> checkpoints;
    const OptimizationResult one = run(1, &checkpoints, nullptr);
    EXPECT_EQ(chainOf(yaml)->name(), "chain");
    EXPECT_NEAR(one.bestX[0], 0.6, 1e-5);
    EXPECT_NEAR(one.bestX[1], 0.4, 1e-5);
    EXPECT_GT(one.evaluations, 200);
    const OptimizationResult three = run(3, nullptr, nullptr);
    EXPECT_EQ(three.bestX, one.bestX);
    ASSERT_GE(checkpoints.size(), 4u);
    std::size_t inFirst = 0, inSecond = 0;
    for (std::size_t k = 0; k < checkpoints.size(); ++k)
        (checkpoints[k].find("stage: 0") != std::string::npos ? inFirst : inSecond) = k;
    for (std::size_t k : {inFirst / 2, inFirst, (inFirst + inSecond) / 2}) {
        const OptimizationResult resumed = run(2, nullptr, &checkpoints[k]);
        EXPECT_EQ(resumed.bestX, one.bestX) << "from checkpoint " << k;
        EXPECT_EQ(resumed.evaluations, one.evaluations);
    }
}
