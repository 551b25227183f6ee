// The model-independent stability tools (stability/return_map.h, floquet.h,
// parallel.h) on systems whose multipliers are known in closed form.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include "stability/floquet.h"
#include "stability/parallel.h"
#include "stability/return_map.h"

namespace {

using stride::stability::Vector;
using stride::stability::ReturnMap;
using Complex = std::complex<double>;

// x'' + 2 zeta w x' + w^2 f(x) = 0 integrated over T by classical RK4 (f(x) = x
// for the linear oscillator, sin x for the damped pendulum): the return map of
// sampling the motion once every T.
ReturnMap oscillatorMap(double w, double zeta, double T, bool pendulum) {
    return [=](const Vector& s) {
        auto rate = [&](double x, double v, double& dx, double& dv) {
            dx = v;
            dv = -2 * zeta * w * v - w * w * (pendulum ? std::sin(x) : x);
        };
        const int n = 4000;
        const double h = T / n;
        double x = s[0], v = s[1];
        for (int k = 0; k < n; ++k) {
            double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
            rate(x, v, k1x, k1v);
            rate(x + h / 2 * k1x, v + h / 2 * k1v, k2x, k2v);
            rate(x + h / 2 * k2x, v + h / 2 * k2v, k3x, k3v);
            rate(x + h * k3x, v + h * k3v, k4x, k4v);
            x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
            v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        return Vector{x, v};
    };
}

// exp((-zeta w +- i w_d) T), w_d = w sqrt(1 - zeta^2): the multipliers of the
// linear oscillator (and of the pendulum's rest position), +imag first.
std::vector<Complex> closedFormMultipliers(double w, double zeta, double T) {
    const double wd = w * std::sqrt(1 - zeta * zeta);
    const Complex a = std::exp(Complex(-zeta * w, wd) * T);
    return a.imag() >= 0 ? std::vector<Complex>{a, std::conj(a)} : std::vector<Complex>{std::conj(a), a};
}

void expectMultipliers(const stride::stability::FloquetAnalysis& f, const std::vector<Complex>& expected, double tol) {
    ASSERT_EQ(f.multipliers.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
        EXPECT_LT(std::abs(f.multipliers[k].value - expected[k]), tol)
            << "multiplier " << k << ": " << f.multipliers[k].value << " expected " << expected[k];
}

}  // namespace

TEST(Floquet, DampedLinearOscillatorSampledOncePerPeriod) {
    // Several damping ratios and sampling periods (not the natural period, so
    // the multipliers are complex and off the real axis).
    for (double zeta : {0.05, 0.2, 0.6})
        for (double T : {0.3, 0.8, 1.7}) {
            const double w = 2 * M_PI;
            const ReturnMap map = oscillatorMap(w, zeta, T, false);
            const auto lin = stride::stability::linearize({map}, {0.0, 0.0}, {1e-3, 1e-3 * w});
            const auto f = stride::stability::floquetAnalysis(lin.jacobian, {1.0, w});
            expectMultipliers(f, closedFormMultipliers(w, zeta, T), 1e-6);
            EXPECT_NEAR(f.maxModulus, std::exp(-zeta * w * T), 1e-6);
            EXPECT_TRUE(f.stable());
            // The rest position is a fixed point: zero residual.
            for (double r : lin.residual()) EXPECT_EQ(r, 0.0);
        }
}

TEST(Floquet, NegativeDampingIsUnstable) {
    const double w = 2 * M_PI, zeta = -0.1, T = 0.8;
    const auto lin = stride::stability::linearize({oscillatorMap(w, zeta, T, false)}, {0.0, 0.0}, {1e-3, 1e-3});
    const auto f = stride::stability::floquetAnalysis(lin.jacobian, {1.0, 1.0});
    expectMultipliers(f, closedFormMultipliers(w, zeta, T), 1e-6);
    EXPECT_GT(f.maxModulus, 1.0);
    EXPECT_FALSE(f.stable());
}

TEST(Floquet, DampedPendulumAtRestHasTheLinearMultipliers) {
    // Nonlinear map: central differences are exact only to O(h^2), which at
    // h = 1e-4 rad is far inside the tolerance.
    const double w = 3.0, zeta = 0.15, T = 1.1;
    const auto lin = stride::stability::linearize({oscillatorMap(w, zeta, T, true)}, {0.0, 0.0}, {1e-4, 3e-4});
    const auto f = stride::stability::floquetAnalysis(lin.jacobian, {1.0, w});
    expectMultipliers(f, closedFormMultipliers(w, zeta, T), 1e-6);
}

TEST(Floquet, OverdampedOscillatorHasTwoRealMultipliersSortedByModulus) {
    // zeta > 1: eigenvalues -w(zeta -+ sqrt(zeta^2 - 1)), both real.
    const double w = 2.0, zeta = 1.5, T = 0.5;
    const auto lin = stride::stability::linearize({oscillatorMap(w, zeta, T, false)}, {0.0, 0.0}, {1e-3, 1e-3});
    const auto f = stride::stability::floquetAnalysis(lin.jacobian, {1.0, 1.0});
    const double r = std::sqrt(zeta * zeta - 1);
    expectMultipliers(f, {std::exp(-w * (zeta - r) * T), std::exp(-w * (zeta + r) * T)}, 1e-6);
    EXPECT_EQ(f.multipliers[0].value.imag(), 0.0);
}

TEST(Floquet, HenonMapAtItsFixedPoint) {
    // (x, y) -> (1 - a x^2 + y, b x); at the fixed point the Jacobian is
    // [[-2 a x*, 1], [b, 0]], eigenvalues -a x* -+ sqrt(a^2 x*^2 + b).
    const double a = 1.4, b = 0.3;
    const ReturnMap henon = [&](const Vector& s) { return Vector{1 - a * s[0] * s[0] + s[1], b * s[0]}; };
    const double xs = (-(1 - b) + std::sqrt((1 - b) * (1 - b) + 4 * a)) / (2 * a);
    const auto lin = stride::stability::linearize({henon}, {xs, b * xs}, {1e-5, 1e-5});
    for (double r : lin.residual()) EXPECT_NEAR(r, 0.0, 1e-15);
    const auto f = stride::stability::floquetAnalysis(lin.jacobian, {1.0, 1.0});
    const double s = std::sqrt(a * a * xs * xs + b);
    expectMultipliers(f, {-a * xs - s, -a * xs + s}, 1e-8);
    EXPECT_FALSE(f.stable());  // the Henon fixed point is a saddle
}

TEST(Linearize, UsesEachVariablesOwnStep) {
    // f = (x^3, y^3) at (1, 1): a central difference gives 3 + h^2 exactly,
    // so each column shows the step it was taken with.
    const ReturnMap cube = [](const Vector& s) { return Vector{s[0] * s[0] * s[0], s[1] * s[1] * s[1]}; };
    const auto lin = stride::stability::linearize({cube}, {1.0, 1.0}, {1e-1, 1e-3});
    EXPECT_NEAR(lin.jacobian(0, 0), 3 + 1e-2, 1e-12);
    EXPECT_NEAR(lin.jacobian(1, 1), 3 + 1e-6, 1e-9);
    EXPECT_EQ(lin.jacobian(0, 1), 0.0);
    EXPECT_EQ(lin.jacobian(1, 0), 0.0);
    EXPECT_EQ(lin.evaluations, 5);
}

TEST(Linearize, RejectsBadStepsAndWrongSizes) {
    const ReturnMap id = [](const Vector& s) { return s; };
    EXPECT_THROW(stride::stability::linearize({id}, {0.0, 0.0}, {1e-3}), std::invalid_argument);
    EXPECT_THROW(stride::stability::linearize({id}, {0.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(stride::stability::linearize({id}, {0.0}, {-1e-3}), std::invalid_argument);
    EXPECT_THROW(stride::stability::linearize({id}, {0.0}, {NAN}), std::invalid_argument);
    EXPECT_THROW(stride::stability::linearize({}, {0.0}, {1e-3}), std::invalid_argument);
    const ReturnMap shrinks = [](const Vector&) { return Vector{}; };
    EXPECT_THROW(stride::stability::linearize({shrinks}, {0.0}, {1e-3}), std::logic_error);
}

TEST(Linearize, ThreadCountDoesNotChangeTheResult) {
    const double w = 2 * M_PI;
    std::vector<ReturnMap> one{oscillatorMap(w, 0.1, 0.7, true)};
    std::vector<ReturnMap> three(3, one[0]);
    const auto a = stride::stability::linearize(one, {0.2, -0.4}, {1e-3, 1e-3});
    const auto b = stride::stability::linearize(three, {0.2, -0.4}, {1e-3, 1e-3});
    EXPECT_EQ(a.jacobian.data, b.jacobian.data);
    EXPECT_EQ(a.image, b.image);
}

TEST(Linearize, AFailingEvaluationIsReported) {
    const ReturnMap failsRight = [](const Vector& s) {
        if (s[0] > 0) throw stride::stability::MapFailure("fell at x = " + std::to_string(s[0]));
        return s;
    };
    EXPECT_THROW(stride::stability::linearize({failsRight, failsRight}, {0.0}, {1e-3}), stride::stability::MapFailure);
}

TEST(Iterate, StopsAtTheFirstFailure) {
    const ReturnMap halve = [](const Vector& s) {
        if (s[0] < 0.1) throw stride::stability::MapFailure("too small");
        return Vector{s[0] / 2};
    };
    std::string failure;
    const auto orbit = stride::stability::iterate(halve, {1.0}, 10, &failure);
    ASSERT_EQ(orbit.size(), 5u);  // 1, 0.5, 0.25, 0.125, 0.0625
    EXPECT_EQ(orbit.back()[0], 0.0625);
    EXPECT_EQ(failure, "too small");
    EXPECT_EQ(stride::stability::iterate(halve, {1.0}, 2).size(), 3u);
}

TEST(Floquet, EigenvectorsAreInScaledVariables) {
    // J = V diag(0.9, 0.3) V^-1 with V's columns (1, 100) and (1, -100): with
    // scales (1, 100) both modes move both variables equally; with unit scales
    // the slow mode is all second variable.
    stride::stability::Matrix J(2, 2);
    // V = [[1, 1], [100, -100]], V^-1 = [[0.5, 0.005], [0.5, -0.005]].
    const double l1 = 0.9, l2 = 0.3;
    J(0, 0) = 0.5 * (l1 + l2);
    J(0, 1) = 0.005 * (l1 - l2);
    J(1, 0) = 50 * (l1 - l2);
    J(1, 1) = 0.5 * (l1 + l2);
    const auto scaled = stride::stability::floquetAnalysis(J, {1.0, 100.0});
    ASSERT_EQ(scaled.multipliers.size(), 2u);
    EXPECT_NEAR(scaled.multipliers[0].value.real(), 0.9, 1e-12);
    EXPECT_NEAR(scaled.multipliers[1].value.real(), 0.3, 1e-12);
    const auto slow = stride::stability::mainComponents(scaled.multipliers[0]);
    ASSERT_EQ(slow.size(), 2u);
    EXPECT_NEAR(slow[0].magnitude, 1.0, 1e-12);
    EXPECT_NEAR(slow[1].magnitude, 1.0, 1e-12);
    EXPECT_NEAR(slow[0].phaseDeg, 0.0, 0.05);
    EXPECT_NEAR(slow[1].phaseDeg, 0.0, 0.05);
    const auto fast = stride::stability::mainComponents(scaled.multipliers[1]);
    ASSERT_EQ(fast.size(), 2u);
    EXPECT_NEAR(std::fabs(fast[0].phaseDeg - fast[1].phaseDeg), 180.0, 0.05);  // opposite signs

    const auto raw = stride::stability::floquetAnalysis(J, {1.0, 1.0});
    const auto rawSlow = stride::stability::mainComponents(raw.multipliers[0]);
    ASSERT_EQ(rawSlow.size(), 1u);
    EXPECT_EQ(rawSlow[0].index, 1);
    EXPECT_NEAR(raw.multipliers[0].vector[0].real(), 0.01, 1e-12);
}

TEST(Floquet, RejectsNonFiniteOrNonSquareMatrices) {
    stride::stability::Matrix bad(2, 2);
    bad(0, 0) = NAN;
    EXPECT_THROW(stride::stability::floquetAnalysis(bad, {1.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(stride::stability::floquetAnalysis(stride::stability::Matrix(2, 3), {1.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(stride::stability::floquetAnalysis(stride::stability::Matrix(2, 2), {1.0, 0.0}), std::invalid_argument);
}

TEST(ParallelFor, RunsEveryIndexOnceAndRethrowsTheLowestFailure) {
    std::vector<std::atomic<int>> hits(50);
    stride::stability::parallelFor(hits.size(), 4, [&](int worker, std::size_t i) {
        EXPECT_GE(worker, 0);
        EXPECT_LT(worker, 4);
        ++hits[i];
    });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    try {
        stride::stability::parallelFor(20, 3, [](int, std::size_t i) {
            if (i == 7 || i == 13) throw std::runtime_error("job " + std::to_string(i));
        });
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "job 7");
    }
    stride::stability::parallelFor(0, 2, [](int, std::size_t) { FAIL(); });
}
