// Measures on synthetic curves whose answers are known analytically.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/measures.h"

namespace an = stride::analysis;
using an::Curve;

namespace {

const double kPi = 3.14159265358979323846;

// Times 0, dt, ..., T (n + 1 samples).
Curve grid(double T, std::size_t n) {
    Curve t(n + 1);
    for (std::size_t i = 0; i <= n; ++i) t[i] = T * static_cast<double>(i) / static_cast<double>(n);
    return t;
}

// The piecewise-linear curve through the vertices (tv, yv) sampled at t.
Curve polyline(const Curve& tv, const Curve& yv, const Curve& t) {
    Curve y(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) y[i] = an::interpolate(tv, yv, t[i]);
    return y;
}

// A vertical GRF "tent" of height h over [a, b], 0 elsewhere, periodic with
// period 1 (so a stance may wrap around the stride end).
double tent(double t, double a, double b, double h) {
    const double c = 0.5 * (a + b), half = 0.5 * (b - a);
    double best = 0.0;
    for (double shift : {-1.0, 0.0, 1.0}) best = std::max(best, h * (1.0 - std::fabs(t - c - shift) / half));
    return best;
}

Curve tents(const Curve& t, double a, double b, double h) {
    Curve y(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) y[i] = tent(t[i], a, b, h);
    return y;
}

}  // namespace

// Law: linear interpolation reproduces a linear function at any time, on a
// non-uniform grid; the end points are hit exactly.
TEST(Resample, ReproducesALinearFunction) {
    const Curve t = {0.0, 0.013, 0.05, 0.2, 0.21, 0.5, 0.73, 0.731, 1.0};
    Curve y;
    for (double ti : t) y.push_back(3.0 - 2.0 * ti);
    const Curve r = an::resample(t, y, 0.1, 0.9, 101);
    ASSERT_EQ(r.size(), 101u);
    for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], 3.0 - 2.0 * (0.1 + 0.008 * k), 1e-14) << k;
    const Curve s = an::resampleStride(t, y);
    ASSERT_EQ(s.size(), stride::kStridePoints);
    EXPECT_EQ(s.front(), y.front());
    EXPECT_EQ(s.back(), y.back());
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(s[k], 3.0 - 2.0 * (k / 100.0), 1e-14);
}

TEST(Resample, JumpsAndBadInput) {
    // Two samples at one time are a jump: the later value holds from there.
    const Curve t = {0.0, 0.5, 0.5, 1.0}, y = {0.0, 1.0, 5.0, 5.0};
    EXPECT_DOUBLE_EQ(an::interpolate(t, y, 0.25), 0.5);
    EXPECT_DOUBLE_EQ(an::interpolate(t, y, 0.5), 5.0);
    EXPECT_THROW(an::interpolate(t, y, 1.5), std::invalid_argument);
    EXPECT_THROW(an::interpolate({0.0, 1.0, 0.5}, {0, 0, 0}, 0.2), std::invalid_argument);
    EXPECT_THROW(an::resample(t, {1.0, 2.0}, 0.0, 1.0), std::invalid_argument);
}

// Law: the integrals are exact for piecewise-linear curves.
TEST(Integrals, ExactForPiecewiseLinearCurves) {
    const Curve t = {0.0, 0.1, 0.35, 0.5, 1.0};
    Curve line, ramp;
    for (double ti : t) line.push_back(3.0 - 2.0 * ti), ramp.push_back(ti);
    EXPECT_NEAR(an::trapezoid(t, line), 2.0, 1e-15);
    EXPECT_NEAR(an::timeAverage(t, line), 2.0, 1e-15);
    EXPECT_NEAR(an::integralOfSquares(t, ramp), 1.0 / 3.0, 1e-15);           // int t^2 dt
    EXPECT_NEAR(an::integralOfSquares({0.0, 1.0}, {0.0, 1.0}), 1.0 / 3.0, 1e-15);  // even from 2 samples
    EXPECT_NEAR(an::integralOfPositivePart({0.0, 1.0}, {-1.0, 3.0}), 0.5 * 3.0 * 0.75, 1e-15);
    EXPECT_NEAR(an::integralOfPositivePart({0.0, 1.0, 2.0}, {2.0, -2.0, -1.0}), 0.5, 1e-15);
    EXPECT_NEAR(an::mean({1.0, 2.0, 6.0}), 3.0, 1e-15);
}

// Law: RMSE of a sine against the same sine shifted by phi, over whole
// periods, is sqrt(2) |sin(phi / 2)|; in SD units it is that over the SD.
TEST(Rmse, SineAgainstShiftedSine) {
    const std::size_t n = 100;
    for (double phi : {0.1, 0.5, kPi / 2, 2.0}) {
        Curve x(n), y(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double a = 2 * kPi * static_cast<double>(i) / n;
            x[i] = std::sin(a);
            y[i] = std::sin(a + phi);
        }
        const double expected = std::sqrt(2.0) * std::fabs(std::sin(phi / 2));
        EXPECT_NEAR(an::rmse(x, y), expected, 1e-12) << phi;
        const auto r = an::rmse(x, y, 0.25);
        EXPECT_NEAR(r.absolute, expected, 1e-12);
        EXPECT_NEAR(r.in_sd, expected / 0.25, 1e-12);
    }
    // A constant offset c gives RMSE c; against a reference curve, c / stride SD.
    stride::ReferenceCurve ref;
    ref.mean = Curve(101, 10.0);
    ref.sd = Curve(101, 4.0);
    ref.stride_sd = 4.0;
    const auto r = an::rmse(Curve(101, 13.0), ref);
    EXPECT_NEAR(r.absolute, 3.0, 1e-12);
    EXPECT_NEAR(r.in_sd, 0.75, 1e-12);
    EXPECT_THROW(an::rmse(Curve(3), Curve(4)), std::invalid_argument);
}

// Law: ZLCC of a sine and the sine shifted by phi, over whole periods, is
// cos(phi); of a curve and a positive (negative) affine image of it, +1 (-1).
TEST(Zlcc, KnownCorrelations) {
    const std::size_t n = 100;
    for (double phi : {0.0, 0.3, kPi / 2, 2.5, kPi}) {
        Curve x(n), y(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double a = 2 * kPi * static_cast<double>(i) / n;
            x[i] = std::sin(a);
            y[i] = 5.0 + 2.0 * std::sin(a + phi);
        }
        EXPECT_NEAR(an::zeroLagCrossCorrelation(x, y), std::cos(phi), 1e-12) << phi;
    }
    const Curve x = {0.1, 0.5, 0.2, 0.9, 0.0};
    Curve up, down;
    for (double v : x) up.push_back(3 * v + 1), down.push_back(-0.5 * v);
    EXPECT_NEAR(an::zeroLagCrossCorrelation(x, up), 1.0, 1e-12);
    EXPECT_NEAR(an::zeroLagCrossCorrelation(x, down), -1.0, 1e-12);
    EXPECT_TRUE(std::isnan(an::zeroLagCrossCorrelation(x, Curve(5, 2.0))));  // constant: undefined
}

// Law: agreement = fraction of points where on/off states match.
TEST(OnOff, AgreementCountsMatchingPoints) {
    Curve activation(100, 0.05), timing(100, 0.0);
    for (std::size_t i = 30; i < 60; ++i) activation[i] = 0.8;  // on 30..59
    for (std::size_t i = 40; i < 70; ++i) timing[i] = 1.0;      // on 40..69
    EXPECT_NEAR(an::onOffAgreement(activation, timing), 0.8, 1e-12);  // 20 points differ
    an::OnOffParams absolute;
    absolute.relative_to_peak = false;
    absolute.threshold = 0.01;  // everything is "on"
    EXPECT_NEAR(an::onOffAgreement(activation, timing, absolute), 0.3, 1e-12);
}

// Law: stance fraction = time above the threshold / stride time, with the
// crossings of a piecewise-linear vGRF found exactly; flight = neither foot
// loaded. A tent of height h over a stance of length L is above 1 % BW for
// L (1 - 0.01 / h).
TEST(GaitEvents, StanceAndFlightOfTwoFeet) {
    const Curve t = grid(1.0, 1000);
    const double h = 2.5, L = 0.3, loaded = L * (1.0 - 0.01 / h);  // 0.2988
    const Curve right = tents(t, 0.0, 0.3, h), left = tents(t, 0.5, 0.8, h);
    const auto r = an::footContact(t, right);
    ASSERT_EQ(r.intervals.size(), 1u);
    EXPECT_NEAR(r.intervals[0].start, 0.15 - loaded / 2, 1e-12);
    EXPECT_NEAR(r.intervals[0].end, 0.15 + loaded / 2, 1e-12);
    EXPECT_NEAR(r.first_contact_end, 0.15 + loaded / 2, 1e-12);
    EXPECT_NEAR(r.stance_fraction, loaded, 1e-12);
    EXPECT_NEAR(an::footContact(t, left).stance_fraction, loaded, 1e-12);
    EXPECT_NEAR(an::flightFraction(t, right, left), 1.0 - 2 * loaded, 1e-12);

    // Overlapping stances (double support): flight = 1 - the union of contacts.
    const Curve overlap = tents(t, 0.25, 0.55, h);
    EXPECT_NEAR(an::flightFraction(t, right, overlap), 1.0 - (0.4 + loaded / 2 - (0.15 - loaded / 2)), 1e-12);

    // A stance across the stride end counts both parts.
    const Curve wrapped = tents(t, -0.02, 0.28, h);
    const auto w = an::footContact(t, wrapped);
    ASSERT_EQ(w.intervals.size(), 2u);
    EXPECT_EQ(w.intervals[0].start, 0.0);
    EXPECT_EQ(w.intervals[1].end, 1.0);
    EXPECT_NEAR(w.stance_fraction, loaded, 1e-12);

    // A higher threshold shortens the stance: L (1 - thr / h).
    an::ContactParams p;
    p.threshold_bw = 0.5;
    EXPECT_NEAR(an::footContact(t, right, p).stance_fraction, L * (1.0 - 0.5 / h), 1e-12);
    EXPECT_TRUE(an::footContact(t, Curve(t.size(), 0.0)).intervals.empty());
}

// Law: on a piecewise-linear vGRF rising at 80 BW/s to a 1.6 BW impact peak,
// dipping to 1.2 BW and rising to a 2.6 BW active peak, the impact peak is
// 1.6 BW at its vertex and the 20-80 % loading rate is 80 BW/s.
TEST(ImpactPeak, PiecewiseLinearCurveWithKnownPeakAndSlope) {
    const Curve tv = {0.0, 0.02, 0.035, 0.11, 0.25, 0.7335};
    const Curve yv = {0.0, 1.6, 1.2, 2.6, 0.0, 0.0};
    Curve t = grid(0.7335, 1467);  // 0.5 ms steps
    const Curve y = polyline(tv, yv, t);
    const auto ip = an::impactPeak(t, y);
    ASSERT_TRUE(ip.distinct);
    EXPECT_NEAR(ip.value_bw, 1.6, 1e-9);
    EXPECT_NEAR(ip.time, 0.02, 1e-9);
    EXPECT_NEAR(ip.loading_rate_bw_s, 80.0, 1e-6);
    EXPECT_NEAR(ip.active_peak_bw, 2.6, 1e-9);
    EXPECT_NEAR(ip.active_peak_time, 0.11, 1e-9);

    // Coarse, non-uniform samples at the vertices only: the same answer.
    const auto coarse = an::impactPeak(tv, yv);
    ASSERT_TRUE(coarse.distinct);
    EXPECT_NEAR(coarse.loading_rate_bw_s, 80.0, 1e-9);

    // Other fractions of the peak give the same slope on a straight edge.
    an::ImpactParams p;
    p.loading_low_fraction = 0.1;
    p.loading_high_fraction = 0.9;
    EXPECT_NEAR(an::impactPeak(t, y, p).loading_rate_bw_s, 80.0, 1e-6);
}

TEST(ImpactPeak, NoDistinctPeakGivesNaNAndAFlag) {
    // A single hump (forefoot-like): no impact peak, the active peak is reported.
    const Curve t = grid(0.7, 1400);
    const auto hump = an::impactPeak(t, polyline({0.0, 0.11, 0.25, 0.7}, {0.0, 2.6, 0.0, 0.0}, t));
    EXPECT_FALSE(hump.distinct);
    EXPECT_TRUE(std::isnan(hump.value_bw));
    EXPECT_TRUE(std::isnan(hump.loading_rate_bw_s));
    EXPECT_NEAR(hump.active_peak_bw, 2.6, 1e-9);

    // A ripple of 0.02 BW (below the 0.05 BW prominence) is not an impact peak.
    const auto ripple = an::impactPeak(
        t, polyline({0.0, 0.04, 0.045, 0.05, 0.11, 0.25, 0.7}, {0.0, 1.0, 0.98, 1.1, 2.6, 0.0, 0.0}, t));
    EXPECT_FALSE(ripple.distinct);

    // Local maxima past the first 30 % of stance (here the active peak at 40 %
    // with a later bump) are not impact peaks.
    const auto late = an::impactPeak(
        t, polyline({0.0, 0.1, 0.18, 0.2, 0.25, 0.7}, {0.0, 2.6, 1.0, 1.3, 0.0, 0.0}, t));
    EXPECT_FALSE(late.distinct);

    // An impact peak above the active peak is still the impact peak.
    const auto high = an::impactPeak(
        t, polyline({0.0, 0.02, 0.04, 0.11, 0.25, 0.7}, {0.0, 2.8, 1.9, 2.4, 0.0, 0.0}, t));
    ASSERT_TRUE(high.distinct);
    EXPECT_NEAR(high.value_bw, 2.8, 1e-9);
    EXPECT_NEAR(high.loading_rate_bw_s, 140.0, 1e-6);
    EXPECT_NEAR(high.active_peak_bw, 2.4, 1e-9);

    // Never loaded: nothing.
    const auto none = an::impactPeak(t, Curve(t.size(), 0.0));
    EXPECT_FALSE(none.distinct);
    EXPECT_TRUE(std::isnan(none.active_peak_bw));
}

// Law: P = E / t_step + (1.13 + 0.76) m, per kg; CoT = P / v. With the
// whole-body rates set to zero, CoT = E / (m dx) (docs/optimization.md MinCoT).
TEST(Energetics, MetabolicPowerAndCostOfTransport) {
    const double E = 150.0, m = 70.0, tStep = 0.36, dx = 1.26;  // 3.5 m/s
    const auto c = an::metabolicCost(E, m, tStep, dx);
    EXPECT_NEAR(c.power_w, 150.0 / 0.36 + 1.89 * 70.0, 1e-9);
    EXPECT_NEAR(c.power_w_per_kg, 7.8423809523809, 1e-9);
    EXPECT_NEAR(c.cost_of_transport, 7.8423809523809 / 3.5, 1e-9);
    an::WholeBodyEnergyRates none;
    none.resting_w_per_kg = 0.0;
    none.arm_swing_w_per_kg = 0.0;
    EXPECT_NEAR(an::metabolicCost(E, m, tStep, dx, none).cost_of_transport, E / (m * dx), 1e-12);
    EXPECT_TRUE(std::isnan(an::metabolicCost(E, m, tStep, 0.0).cost_of_transport));
    EXPECT_THROW(an::metabolicCost(E, 0.0, tStep, dx), std::invalid_argument);

    // v = SL SF.
    const auto k = an::strideKinematics(dx, tStep);
    EXPECT_NEAR(k.speed_m_s, 3.5, 1e-12);
    EXPECT_NEAR(k.stride_length_m, 2.52, 1e-12);
    EXPECT_NEAR(k.stride_time_s, 0.72, 1e-12);
    EXPECT_NEAR(k.speed_m_s, k.stride_length_m * k.stride_frequency_hz, 1e-12);
}

// Law: external work is the integral of the positive part of GRF . v; with
// a constant 700 N vertical force and a triangular vertical speed of peak
// 1 m/s over the first half, it is 700 * 0.25 = 175 J.
TEST(ExternalWork, PositivePartOfPower) {
    const Curve t = {0.0, 0.25, 0.5, 0.75, 1.0};
    const Curve fx = {100, 100, 100, 100, 100}, fy(5, 700.0), vx(5, 0.0), vy = {0, 1, 0, -1, 0};
    const auto w = an::externalWork(t, fx, fy, vx, vy, 70.0, 2.5);
    EXPECT_NEAR(w.positive_work_j, 175.0, 1e-12);
    EXPECT_NEAR(w.per_kg_per_m, 1.0, 1e-12);
    EXPECT_NEAR(an::excursion({1.0, 1.04, 0.97, 1.0}), 0.07, 1e-12);
}

// Law: a segment within tolerance (3 deg, 20 deg/s) contributes zero; one
// outside contributes its whole squared error.
TEST(Periodicity, PenaltyAndVerdict) {
    const auto p = an::periodicity({10, 20, 30, -5}, {11, 25, 30, -8}, {0, 100, 50}, {19, 130, 50});
    EXPECT_EQ(p.angle_errors_deg, (std::vector<double>{1, 5, 0, -3}));
    EXPECT_EQ(p.velocity_errors_deg_s, (std::vector<double>{19, 30, 0}));
    EXPECT_DOUBLE_EQ(p.eps_theta, 25.0);  // -3 is on the tolerance: zero
    EXPECT_DOUBLE_EQ(p.eps_omega, 900.0);
    EXPECT_DOUBLE_EQ(p.penalty(), 925.0);
    EXPECT_FALSE(p.ok);
    const auto good = an::periodicity({10, 20}, {12, 18}, {0, 100}, {-20, 110});
    EXPECT_TRUE(good.ok);
    EXPECT_EQ(good.penalty(), 0.0);
    an::PeriodicityTolerances tight;
    tight.angle_deg = 1.0;
    EXPECT_DOUBLE_EQ(an::periodicity({10, 20}, {12, 18}, {}, {}, tight).eps_theta, 8.0);
    EXPECT_THROW(an::periodicity({1, 2}, {1}, {}, {}), std::invalid_argument);
}

TEST(Peaks, PeakAndRangesOfMotion) {
    const Curve t = {0, 1, 2, 3, 4, 5};
    const Curve y = {1, 4, 2, 4, -3, 0};
    EXPECT_EQ(an::maximum(t, y).value, 4.0);
    EXPECT_EQ(an::maximum(t, y).index, 1u);  // the first of equal maxima
    EXPECT_EQ(an::minimum(t, y).time, 4.0);
    EXPECT_EQ(an::rangeOfMotion(y, 0, 2), 3.0);
    EXPECT_THROW(an::rangeOfMotion(y, 2, 6), std::invalid_argument);

    // Knee flexion: 10 deg at heel strike, 43 deg mid-stance, 105 deg in swing.
    const Curve pct = grid(100.0, 100);
    const Curve knee = polyline({0, 15, 30, 70, 100}, {10, 43, 20, 105, 10}, pct);
    const auto rom = an::kneeRangeOfMotion(knee, 0.30);
    EXPECT_NEAR(rom.at_heel_strike_deg, 10.0, 1e-12);
    EXPECT_NEAR(rom.stance_deg, 33.0, 1e-12);
    EXPECT_NEAR(rom.swing_deg, 95.0, 1e-12);
}
