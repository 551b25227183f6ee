// Measures of a simulated stride (docs/analysis.md) as plain,
// stateless functions over sampled curves: times t_i (non-decreasing, not
// necessarily uniform) and values y_i.
//
// Conventions shared by every function:
// - A curve is the piecewise-linear interpolant of its samples; integrals,
//   crossings and fractions are exact for that interpolant.
// - Two samples at the same time are a jump (a zero-length segment);
//   interpolation at that time gives the later sample (right-continuous).
// - Malformed input (sizes that differ, too few samples, times that decrease
//   or are not finite, bad parameters) is a programming error and throws
//   std::invalid_argument. Values should be finite; a NaN in the values gives
//   NaN (or "not loaded" for the gait events), never a crash.
// - Every threshold is a field of a parameter struct with its documented
//   default; AnalysisParams collects them so that the model file can override
//   them in one place.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/reference_data.h"

namespace stride::analysis {

using Curve = std::vector<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ------------------------------------------------------------ parameters

struct ContactParams {
    // A foot is loaded while its vertical GRF is above this (docs/simulation.md:
    // 1 % of body weight; model file simulation.contact_threshold_bw).
    double threshold_bw = 0.01;
};

struct ImpactParams {
    // The fall after a candidate impact peak, and the rise after that fall,
    // must both be at least this large, so that contact-model ripples are
    // not taken for an impact peak.
    double min_prominence_bw = 0.05;
    // The impact peak must lie in this first fraction of the stance ("early
    // stance"): impact peaks come some 20-50 ms after contact (under a quarter
    // of a running stance), the active peak near mid-stance, and a later
    // local maximum followed by a dip would otherwise pass for an impact.
    double max_stance_fraction = 0.3;
    // Loading rate: mean slope between these fractions of the impact peak on
    // the rising edge (docs/analysis.md: 20 % and 80 %).
    double loading_low_fraction = 0.2;
    double loading_high_fraction = 0.8;
};

struct OnOffParams {
    // A simulated activation is "on" where it exceeds `threshold`, taken as a
    // fraction of the curve's own peak when relative_to_peak (default: on
    // above 20 % of the peak), or as an absolute activation otherwise.
    double threshold = 0.2;
    bool relative_to_peak = true;
};

struct PeriodicityTolerances {
    // docs/optimization.md eps_theta / eps_omega: a segment within these contributes zero.
    double angle_deg = 3.0;
    double velocity_deg_s = 20.0;
};

struct WholeBodyEnergyRates {
    // model.md 6 / docs/analysis.md: resting rate and arm-swing rate, W per kg of
    // body mass (model file energetics.resting_rate, energetics.arm_swing_rate).
    double resting_w_per_kg = 1.13;
    double arm_swing_w_per_kg = 0.76;
};

struct AnalysisParams {
    ContactParams contact;
    ImpactParams impact;
    OnOffParams on_off;
    PeriodicityTolerances periodicity;
    WholeBodyEnergyRates energetics;
};

// ------------------------------------------------------------ resampling, integrals

// y at time tq by linear interpolation; tq must lie in [t.front(), t.back()]
// (a relative slack of 1e-9 of the span is clamped).
double interpolate(const Curve& t, const Curve& y, double tq);
// n values at n evenly spaced times from t_begin to t_end (both included).
Curve resample(const Curve& t, const Curve& y, double t_begin, double t_end,
               std::size_t n = kStridePoints);
// The whole curve (t.front() .. t.back(), taken as one stride) at n points.
Curve resampleStride(const Curve& t, const Curve& y, std::size_t n = kStridePoints);

double trapezoid(const Curve& t, const Curve& y);  // integral of y dt
// Integral of y^2 dt for the piecewise-linear y: sum h (a^2 + a b + b^2) / 3,
// exact for the interpolant (the trapezoid rule on y_i^2 would overestimate).
double integralOfSquares(const Curve& t, const Curve& y);
// Integral of max(0, y) dt for the piecewise-linear y (zero crossings inside a
// segment are found exactly). External work is this of the power GRF . v.
double integralOfPositivePart(const Curve& t, const Curve& y);
double timeAverage(const Curve& t, const Curve& y);  // integral / (t.back() - t.front())
double mean(const Curve& y);                         // arithmetic mean of the samples

// ------------------------------------------------------------ gait events

struct ContactInterval {
    double start;  // first loaded time (t.front() if loaded at the start)
    double end;    // time it falls to or below the threshold (t.back() if still loaded)
};

struct FootContact {
    std::vector<ContactInterval> intervals;  // in time order
    double contact_time = 0.0;               // sum of the interval lengths
    double stance_fraction = 0.0;            // contact_time / (t.back() - t.front())
    // End of the first interval: right toe-off when the curve starts at right
    // heel strike. NaN if the foot is never loaded.
    double first_contact_end = kNaN;
};

// Loaded = vGRF > threshold; crossings are interpolated linearly. A stance
// that wraps around the stride end shows as a first interval starting at
// t.front() and a last one ending at t.back(); both count in the fraction.
FootContact footContact(const Curve& t, const Curve& vgrf_bw, const ContactParams& p = {});
// Fraction of [t.front(), t.back()] with neither foot loaded (both vGRF <=
// threshold). Both curves are sampled at the same times t.
double flightFraction(const Curve& t, const Curve& vgrf_right_bw, const Curve& vgrf_left_bw,
                      const ContactParams& p = {});

// ------------------------------------------------------------ vertical GRF impact peak

struct ImpactPeak {
    // True when the stance has a distinct impact peak: the first local maximum
    // in early stance (ImpactParams::max_stance_fraction) that the vGRF falls
    // from by at least min_prominence_bw and then rises again from by at least
    // min_prominence_bw (toward the active peak). When false (a forefoot-like
    // single hump, or ripples only), value/time/loading rate are NaN.
    bool distinct = false;
    double value_bw = kNaN;
    double time = kNaN;
    // Mean slope on the rising edge just before the impact peak, between the
    // last upward crossings of low and high fraction of the peak:
    // (high - low) * peak / (t_high - t_low). NaN if the edge starts above the
    // low level (too coarse sampling) or there is no distinct peak.
    double loading_rate_bw_s = kNaN;
    // The largest vGRF of the stance after the dip that follows the impact
    // peak (of the whole stance when there is none); NaN if never loaded.
    double active_peak_bw = kNaN;
    double active_peak_time = kNaN;
};

// Looks at the first stance of the curve (the first contact interval of
// footContact). Values are taken at samples (the interpolant's extrema are at
// samples).
ImpactPeak impactPeak(const Curve& t, const Curve& vgrf_bw, const ImpactParams& p = {},
                      const ContactParams& contact = {});

// ------------------------------------------------------------ comparison with reference data

// sqrt(mean((sim_i - ref_i)^2)) over equally long curves (e.g. the 101 points).
double rmse(const Curve& sim, const Curve& ref);
struct Rmse {
    double absolute = kNaN;  // in the variable's units
    double in_sd = kNaN;     // absolute / stride-averaged SD
};
Rmse rmse(const Curve& sim, const Curve& ref_mean, double stride_sd);
Rmse rmse(const Curve& sim, const ReferenceCurve& ref);

// docs/analysis.md: ZLCC = sum (x_i - x_mean)(y_i - y_mean) /
//   sqrt(sum (x_i - x_mean)^2 sum (y_i - y_mean)^2); NaN if either is constant.
double zeroLagCrossCorrelation(const Curve& x, const Curve& y);

// Fraction of points where the simulated on/off state (OnOffParams) equals
// the reference timing (on where > 0.5; EmgData::loadOnOff gives 0 or 1).
double onOffAgreement(const Curve& activation, const Curve& timing, const OnOffParams& p = {});

// ------------------------------------------------------------ speed, energy, work

struct StrideKinematics {
    double speed_m_s = kNaN;          // v = dx_CoM / t_step
    double stride_length_m = kNaN;    // SL = 2 dx_CoM over the step
    double stride_time_s = kNaN;      // T = 2 t_step
    double stride_frequency_hz = kNaN;  // SF = 1 / T (so v = SL SF)
};
StrideKinematics strideKinematics(double step_com_dx_m, double step_time_s);

struct MetabolicCost {
    double power_w = kNaN;            // E_muscles / t_step + (resting + arm swing) m
    double power_w_per_kg = kNaN;     // power_w / m (docs/analysis.md's P)
    double cost_of_transport = kNaN;  // P / v, J / (m kg)
};
// docs/analysis.md: P = (E_muscles + (r_rest + r_arm) m t_step) / t_step per kg;
// CoT = P / v with v = step distance / t_step.
MetabolicCost metabolicCost(double muscle_energy_step_j, double body_mass_kg, double step_time_s,
                            double step_distance_m, const WholeBodyEnergyRates& rates = {});

struct ExternalWork {
    double positive_work_j = kNaN;  // integral of max(0, GRF . v_CoM) dt
    double per_kg_per_m = kNaN;     // positive_work_j / (m stride_length), J / (m kg)
};
// GRF: the total of both feet, in N, and the CoM velocity, sampled at t over
// one stride.
ExternalWork externalWork(const Curve& t, const Curve& grf_x_n, const Curve& grf_y_n,
                          const Curve& com_vx_m_s, const Curve& com_vy_m_s, double body_mass_kg,
                          double stride_length_m);
// max - min (e.g. the vertical excursion of the CoM over the stride).
double excursion(const Curve& y);

// ------------------------------------------------------------ periodicity

struct Periodicity {
    std::vector<double> angle_errors_deg;       // final mirrored - initial, per segment
    std::vector<double> velocity_errors_deg_s;  // final mirrored - initial, per segment
    // Sums of the squared errors of the segments outside the tolerance (a
    // segment within it contributes zero; one outside contributes its whole
    // squared error, as docs/optimization.md states).
    double eps_theta = 0.0;
    double eps_omega = 0.0;
    bool ok = true;  // every segment within both tolerances
    double penalty() const { return eps_theta + eps_omega; }
};
// The caller mirrors the final state left-to-right; the four vectors list the
// same segments in the same order.
Periodicity periodicity(const std::vector<double>& initial_angles_deg,
                        const std::vector<double>& final_mirrored_angles_deg,
                        const std::vector<double>& initial_velocities_deg_s,
                        const std::vector<double>& final_mirrored_velocities_deg_s,
                        const PeriodicityTolerances& tol = {});

// ------------------------------------------------------------ peaks, ranges of motion

struct Peak {
    double value = kNaN;
    double time = kNaN;
    std::size_t index = 0;  // first sample with that value
};
Peak maximum(const Curve& t, const Curve& y);
Peak minimum(const Curve& t, const Curve& y);
// max - min of y[first..last] (both included).
double rangeOfMotion(const Curve& y, std::size_t first, std::size_t last);

struct KneeRangeOfMotion {
    double at_heel_strike_deg = kNaN;  // the first point
    double stance_deg = kNaN;          // ROM over points 0 .. toe-off
    double swing_deg = kNaN;           // ROM over points toe-off .. last
};
// knee: a stride curve (e.g. 101 points from heel strike), in either sign
// convention (ROM does not depend on it). The toe-off point is
// round(toe_off_fraction (n - 1)); it belongs to both windows.
KneeRangeOfMotion kneeRangeOfMotion(const Curve& knee_deg, double toe_off_fraction);

}  // namespace stride::analysis
