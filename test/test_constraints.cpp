// Constraints (optimize/constraint.h) against the measures they are defined
// by, and the fixed-step simulation mode (simulate/settings.h) that makes a
// simulated step a smooth function of its inputs, as finite-difference
// gradients need.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <cmath>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/input_error.h"
#include "optimize/constraint.h"
#include "simulate/run.h"

using namespace stride;

namespace {
const std::string kSolution = std::string(STRIDE_SOURCE_DIR) + "/models/runner2d_running.yaml";

std::unique_ptr<Constraint> constraint(const std::string& yaml) {
    return makeConstraint(Config::loadString(yaml, "experiment.yaml"));
}

struct Simulated {
    SimulationRun run;
    CostContext ctx() const { return CostContext{*run.model, run.solution, run.step, run.stride, run.measures, nullptr}; }
};
Simulated simulate(const Solution& s, int fixedSteps) {
    SimulateOptions o;
    o.integrator = "ros2";
    o.fixedSteps = fixedSteps;
    return Simulated{simulateSolution(s, o, Detail::Cost)};
}
}  // namespace

// Each component is its measure over its tolerance, as a band: e/tol - 1 and
// -e/tol - 1, both <= 0 exactly when |e| <= tol.
TEST(Constraints, ValuesAreTheMeasuresOverTheirTolerances) {
    const Simulated s = simulate(Solution::loadFile(kSolution), 0);
    ASSERT_TRUE(s.run.step.ok());
    const Measures& m = s.run.measures;
    std::vector<double> v;

    const auto periodicity = constraint("{type: Periodicity, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}");
    periodicity->values(s.ctx(), v);
    ASSERT_EQ(v.size(), 36u);
    ASSERT_EQ(periodicity->components().size(), 36u);
    const auto& p = m.periodicity.result;
    for (std::size_t i = 0; i < 9; ++i) {
        EXPECT_DOUBLE_EQ(v[2 * i], p.angle_errors_deg[i] / 2 - 1);
        EXPECT_DOUBLE_EQ(v[2 * i + 1], -p.angle_errors_deg[i] / 2 - 1);
        EXPECT_DOUBLE_EQ(v[18 + 2 * i], p.velocity_errors_deg_s[i] / 15 - 1);
        // Inside the band exactly when the cost term's segment is within tolerance.
        const bool inside = std::max(v[2 * i], v[2 * i + 1]) <= 0;
        EXPECT_EQ(inside, std::fabs(p.angle_errors_deg[i]) <= 2);
    }

    v.clear();
    constraint("{type: GrfImpulse, tolerance: 0.03}")->values(s.ctx(), v);
    ASSERT_EQ(v.size(), 2u);
    const double ratio = m.grfPropellingImpulse / m.grfBrakingImpulse - 1;
    EXPECT_DOUBLE_EQ(v[0], ratio / 0.03 - 1);
    // max(P, B) / min(P, B) - 1 is the cost term's imbalance: the same number when P >= B.
    if (ratio >= 0) EXPECT_NEAR(ratio, m.grfImpulseImbalance, 1e-12);

    v.clear();
    constraint("{type: VerticalPeriodicity, tolerance_m_per_s: 0.05}")->values(s.ctx(), v);
    EXPECT_DOUBLE_EQ(v[0], m.comVyChange / 0.05 - 1);

    v.clear();
    constraint("{type: Speed, min_m_per_s: 3.05, max_m_per_s: 4}")->values(s.ctx(), v);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_DOUBLE_EQ(v[0], (3.05 - m.speed) / 0.01);
    EXPECT_DOUBLE_EQ(v[1], (m.speed - 4) / 0.01);
    const auto target = constraint("{type: Speed, target_m_per_s: 3.5}");
    ASSERT_EQ(target->components().size(), 1u);
    EXPECT_TRUE(target->components()[0].equality);
}

// The penalty for optimizers without constraints: zero when feasible,
// weight * violation^2 outside, continuous at the boundary (no cliff).
TEST(Constraints, PenaltyIsSmoothAndZeroWhenFeasible) {
    const Simulated s = simulate(Solution::loadFile(kSolution), 0);
    const double v = s.run.measures.speed;
    for (double floor : {v - 0.02, v, v + 0.02}) {
        char yaml[128];
        std::snprintf(yaml, sizeof yaml, "{type: Speed, min_m_per_s: %.17g, penalty_weight: 3}", floor);
        const ConstraintSet set({Config::loadString(yaml, "e.yaml")});
        std::vector<double> eq, in;
        double penalty = -1;
        set.evaluate(s.ctx(), eq, in, penalty);
        const double c = (floor - v) / 0.01;
        EXPECT_NEAR(penalty, c > 0 ? 3 * c * c : 0.0, 1e-9) << floor;
    }
}

TEST(Constraints, BadOptionsAreInputErrorsAtTheirKey) {
    auto keyOf = [](const std::string& yaml) {
        try {
            constraint(yaml);
        } catch (const InputError& e) {
            return e.key();
        }
        return std::string("(none)");
    };
    EXPECT_EQ(keyOf("{type: NoSuch}"), "type");
    EXPECT_EQ(keyOf("{type: Periodicity, angle_tol: 2}"), "angle_tol");
    EXPECT_EQ(keyOf("{type: GrfImpulse, tolerance: -1}"), "tolerance");
}

// Difference quotients of the step's outputs with respect to an input (here
// the stride duration and one excitation node) at two step sizes: with fixed
// steps they agree (the output is smooth), with error-controlled steps they
// do not (each step-size change is a jump of about the accuracy). Removing
// the fixed steps or the Jacobian blend across the force-velocity kink makes
// the fixed-step quotients disagree as much as the adaptive ones.
TEST(FixedSteps, DifferenceQuotientsConverge) {
    // The step that starts loaded (the former default solution): its adaptive
    // steps change size within the perturbed quantities' reach, as a general
    // start's do. (On the periodic MinAct default a node perturbation happens
    // not to move any step-size decision, and both kinds of quotient agree.)
    const Solution base = Solution::loadFile(std::string(STRIDE_SOURCE_DIR) + "/test/data/running_loaded_start.yaml");
    auto outputs = [](const Simulated& s) {
        std::vector<double> o{s.run.measures.minAct, s.run.measures.speed};
        const auto& p = s.run.measures.periodicity.result;
        o.insert(o.end(), p.angle_errors_deg.begin(), p.angle_errors_deg.end());
        o.insert(o.end(), p.velocity_errors_deg_s.begin(), p.velocity_errors_deg_s.end());
        return o;
    };
    // The median over the outputs of |q(h) - q(10 h)| / (|q(10 h)| + scale).
    auto disagreement = [&](int fixedSteps, const std::function<void(Solution&, double)>& perturb, double h) {
        const std::vector<double> f0 = outputs(simulate(base, fixedSteps));
        std::vector<double> q[2];
        for (int k = 0; k < 2; ++k) {
            Solution s = base;
            perturb(s, k == 0 ? h : 10 * h);
            const std::vector<double> f = outputs(simulate(s, fixedSteps));
            for (std::size_t i = 0; i < f.size(); ++i) q[k].push_back((f[i] - f0[i]) / (k == 0 ? h : 10 * h));
        }
        std::vector<double> rel;
        double scale = 0;
        for (double v : q[1]) scale = std::max(scale, std::fabs(v));
        for (std::size_t i = 0; i < q[0].size(); ++i)
            rel.push_back(std::fabs(q[0][i] - q[1][i]) / (std::fabs(q[1][i]) + 1e-3 * scale));
        std::sort(rel.begin(), rel.end());
        return rel[rel.size() / 2];
    };
    const std::function<void(Solution&, double)> duration = [](Solution& s, double d) { s.strideDuration += d; };
    const std::function<void(Solution&, double)> node = [](Solution& s, double d) {
        s.excitations.begin()->second[5] += d;
    };
    for (const auto* perturb : {&duration, &node}) {
        const double h = perturb == &duration ? 2.5e-7 : 1e-6;
        const double fixed = disagreement(350, *perturb, h);
        const double adaptive = disagreement(0, *perturb, h);
        std::printf("median relative disagreement of quotients: fixed %.3g, adaptive %.3g\n", fixed, adaptive);
        EXPECT_LT(fixed, 1e-3);
        EXPECT_GT(adaptive, 10 * fixed);
    }
}
