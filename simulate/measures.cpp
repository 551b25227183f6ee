#include "simulate/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <sstream>

namespace stride {

namespace an = stride::analysis;

namespace {
const double kDeg = 180.0 / SimTK::Pi;

std::string mirrorName(const std::string& n) {
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) return n.substr(0, n.size() - 1) + "l";
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0) return n.substr(0, n.size() - 1) + "r";
    return n;
}

double wrapDeg(double d) {
    while (d > 180) d -= 360;
    while (d < -180) d += 360;
    return d;
}

// Integral over the step's samples of g(sample).
template <class G>
double integrate(const std::vector<Sample>& samples, G g) {
    double sum = 0;
    for (std::size_t i = 1; i < samples.size(); ++i)
        sum += 0.5 * (g(samples[i - 1]) + g(samples[i])) * (samples[i].t - samples[i - 1].t);
    return sum;
}
}  // namespace

void segmentAngles(const RunnerModel& model, const SimTK::State& s, std::vector<std::string>& names,
                   std::vector<double>& angles, std::vector<double>& velocities) {
    names.clear();
    angles.clear();
    velocities.clear();
    model.system().realize(s, SimTK::Stage::Velocity);
    for (const auto& seg : model.segments()) {
        const auto& b = model.matter().getMobilizedBody(seg.body);
        const SimTK::Rotation& R = b.getBodyRotation(s);
        names.push_back(seg.name);
        angles.push_back(std::atan2(R[1][0], R[0][0]) * kDeg);
        velocities.push_back(b.getBodyAngularVelocity(s)[2] * kDeg);
    }
}

Measures computeMeasures(const RunnerModel& model, const StepResult& step, double T,
                         bool fullStride, const StrideTable& table, const MeasureOptions& opt) {
    Measures m;
    m.status = statusName(step.status);
    m.reason = step.reason;
    m.endTime = step.endTime;
    m.targetTime = step.targetTime;
    m.simWallTimeS = step.wallSeconds;
    m.integratorSteps = step.integratorSteps;
    const auto& S = step.samples;
    if (S.size() < 2) return m;
    const double mass = model.bodyMass();
    const double BW = model.bodyWeight();
    const double tf = S.back().t - S.front().t;
    const double dx = S.back().comX - S.front().comX;
    const double tStep = fullStride ? tf / 2 : tf;
    const double dxStep = fullStride ? dx / 2 : dx;

    m.comVyChange = S.back().comVy - S.front().comVy;
    m.comHeightChange = S.back().comY - S.front().comY;

    const auto kin = an::strideKinematics(dxStep, tStep);
    m.speed = kin.speed_m_s;
    m.strideLength = kin.stride_length_m;
    m.strideFrequency = 1.0 / T;

    // Energetics over the step: all muscles, both legs.
    const std::size_t nm = model.muscles().size();
    m.muscleEnergyStepJ = integrate(S, [&](const Sample& s) {
        double r = 0;
        for (double v : s.metabolicRate) r += v;
        return r;
    });
    an::WholeBodyEnergyRates rates = opt.params.energetics;
    const Config& cfg = model.config();
    if (cfg.has("energetics")) {
        const Config e = cfg["energetics"];
        e.allowOnly({"resting_rate", "arm_swing_rate"});
        rates.resting_w_per_kg = e.number("resting_rate", rates.resting_w_per_kg);
        rates.arm_swing_w_per_kg = e.number("arm_swing_rate", rates.arm_swing_w_per_kg);
    }
    const double energyPerStep = fullStride ? m.muscleEnergyStepJ / 2 : m.muscleEnergyStepJ;
    const auto met = an::metabolicCost(energyPerStep, mass, tStep, dxStep, rates);
    m.metabolicPowerWPerKg = met.power_w_per_kg;
    m.costOfTransport = met.cost_of_transport;

    // Criteria (over the simulated interval).
    double sumA2 = 0, sumS2 = 0;
    for (std::size_t i = 0; i < nm; ++i) {
        const double pcsaCm2 = model.muscles()[i]->pcsa() * 1e4;
        sumA2 += integrate(S, [&](const Sample& s) { return s.activation[i] * s.activation[i]; });
        sumS2 += integrate(S, [&](const Sample& s) {
            const double st = s.tendonForce[i] / pcsaCm2;
            return st * st;
        });
    }
    m.minAct = sumA2 / tf;
    m.minStress = sumS2 / tf;
    m.minCot = m.muscleEnergyStepJ / (mass * dx);
    m.maxSpeed = -dx / tf;
    m.passiveMomentIntegral = integrate(S, [](const Sample& s) {
        double r = 0;
        for (double v : s.passive) r += v * v;
        return r;
    });
    // Horizontal impulse balance (eps_grf), both feet over the step.
    {
        const double prop = integrate(S, [](const Sample& s) {
            double f = 0;
            for (const auto& v : s.footForce) f += v[0];
            return std::max(0.0, f);
        });
        const double brake = integrate(S, [](const Sample& s) {
            double f = 0;
            for (const auto& v : s.footForce) f += v[0];
            return std::max(0.0, -f);
        });
        const double lo = std::min(prop, brake), hi = std::max(prop, brake);
        m.grfImpulseImbalance = lo > 1e-9 * (1 + hi) ? hi / lo - 1 : 1e3;
        m.grfPropellingImpulse = prop;
        m.grfBrakingImpulse = brake;
    }

    // Stride curves on a fine grid (the step's sampling) for gait events and GRF measures.
    const bool complete = step.ok();
    int footIndex[2] = {-1, -1};
    for (std::size_t i = 0; i < model.feet().size(); ++i)
        footIndex[model.feet()[i]->side() == "r" ? 0 : 1] = static_cast<int>(i);
    if (complete && footIndex[0] >= 0 && footIndex[1] >= 0) {
        StrideMapper map(S, T, fullStride);
        const int n = 2 * static_cast<int>(fullStride ? S.size() / 2 : S.size()) + 1;
        an::Curve t(n);
        for (int k = 0; k < n; ++k) t[k] = T * k / (n - 1);
        auto grf = [&](int comp, int side) {
            return map.curve([&](const Sample& s, int sd) { return s.footForce[footIndex[sd]][comp]; }, side, n);
        };
        const an::Curve fyR = grf(1, 0), fyL = grf(1, 1), fxR = grf(0, 0), fxL = grf(0, 1);
        an::Curve fyRbw(n), fyLbw(n), fxTot(n), fyTot(n);
        for (int k = 0; k < n; ++k) {
            fyRbw[k] = fyR[k] / BW;
            fyLbw[k] = fyL[k] / BW;
            fxTot[k] = fxR[k] + fxL[k];
            fyTot[k] = fyR[k] + fyL[k];
        }
        const auto contact = an::footContact(t, fyRbw, opt.params.contact);
        m.stanceFraction = contact.stance_fraction;
        m.flightFraction = an::flightFraction(t, fyRbw, fyLbw, opt.params.contact);
        m.toeOffFraction = contact.first_contact_end / T;
        m.peakVgrfBW = an::maximum(t, fyRbw).value;
        const auto impact = an::impactPeak(t, fyRbw, opt.params.impact);
        m.impactPeakBW = impact.value_bw;
        m.impactPeakDistinct = impact.distinct;
        m.loadingRateBWPerS = impact.loading_rate_bw_s;
        const an::Curve vx = map.curve([](const Sample& s, int) { return s.comVx; }, 0, n);
        const an::Curve vy = map.curve([](const Sample& s, int) { return s.comVy; }, 0, n);
        m.externalWorkJPerMKg =
            an::externalWork(t, fxTot, fyTot, vx, vy, mass, m.strideLength).per_kg_per_m;
        m.comExcursionM = an::excursion(map.curve([](const Sample& s, int) { return s.comY; }, 0, n));

        if (table.has("knee_flexion_r_deg") && std::isfinite(m.toeOffFraction)) {
            const auto& knee = table.column("knee_flexion_r_deg");
            const auto rom = an::kneeRangeOfMotion(knee, m.toeOffFraction);
            m.kneeFlexionHeelStrikeDeg = rom.at_heel_strike_deg;
            m.kneeRomStanceDeg = rom.stance_deg;
            m.kneeRomSwingDeg = rom.swing_deg;
            const std::size_t to = static_cast<std::size_t>(std::lround(m.toeOffFraction * (knee.size() - 1)));
            m.kneeFlexionStanceMaxDeg = *std::max_element(knee.begin(), knee.begin() + to + 1);
            m.kneeFlexionSwingMaxDeg = *std::max_element(knee.begin() + to, knee.end());
        }
    }
    if (!S.front().kneeContact.empty()) {
        double peak = 0;
        for (const auto& s : S)
            for (double v : s.kneeContact) peak = std::max(peak, v);
        m.peakKneeContactBW = peak / BW;
    }

    // Periodicity: the final state mirrored against the initial state.
    {
        std::vector<std::string> names, namesF;
        std::vector<double> a0, w0, a1, w1;
        segmentAngles(model, step.initialState, names, a0, w0);
        segmentAngles(model, step.finalState, namesF, a1, w1);
        std::vector<double> a1m(a0.size()), w1m(w0.size());
        for (std::size_t i = 0; i < names.size(); ++i) {
            const std::string target = fullStride ? names[i] : mirrorName(names[i]);
            const auto j = std::find(namesF.begin(), namesF.end(), target) - namesF.begin();
            a1m[i] = a0[i] + wrapDeg(a1[j] - a0[i]);
            w1m[i] = w1[j];
        }
        m.periodicity.segments = names;
        m.periodicity.result = an::periodicity(a0, a1m, w0, w1m, opt.params.periodicity);
    }

    // Per muscle group: energy of one muscle over the stride, peaks over both sides.
    for (std::size_t i = 0; i < nm; ++i) {
        const Muscle* mu = model.muscles()[i];
        MuscleMeasures& mm = m.muscles[mu->group()];
        const double e = integrate(S, [&](const Sample& s) { return s.metabolicRate[i]; });
        mm.energyJ += fullStride ? e / 2 : e;  // r + l over a step = one muscle over a stride
        for (const auto& s : S) {
            mm.peakStressNPerCm2 = std::max(mm.peakStressNPerCm2, s.tendonForce[i] / (mu->pcsa() * 1e4));
            mm.peakSecStrain = std::max(mm.peakSecStrain, s.tendonStrain[i]);
        }
    }

    // Reference comparisons.
    if (opt.reference && complete) {
        const ReferenceData& ref = *opt.reference;
        m.hasReference = true;
        m.referenceFile = ref.file();
        struct Pair { const char* key; const char* sim; const char* ref; double sign; };
        const Pair pairs[] = {{"hip", "hip_flexion_r_deg", refvar::kHipFlexion, 1},
                              {"knee", "knee_flexion_r_deg", refvar::kKneeAngle, -1},
                              {"ankle", "ankle_dorsiflexion_r_deg", refvar::kAnkleAngle, 1},
                              {"grf_x", "GRF_x_r_bw", refvar::kGrfX, 1},
                              {"grf_y", "GRF_y_r_bw", refvar::kGrfY, 1}};
        double sum = 0;
        int count = 0;
        for (const auto& p : pairs) {
            if (!table.has(p.sim) || !ref.has(p.ref)) continue;
            an::Curve sim = table.column(p.sim);
            for (double& v : sim) v *= p.sign;
            m.rmse[p.key] = an::rmse(sim, ref.variable(p.ref));
            sum += m.rmse[p.key].in_sd;
            ++count;
        }
        m.rmseMeanSd = count ? sum / count : an::kNaN;
    }
    if (opt.emg && complete) {
        for (auto& kv : m.muscles) {
            const std::string col = table.has(kv.first + "_r_activation") ? kv.first + "_r_activation" : "";
            if (col.empty()) continue;
            for (const std::string name : {kv.first, kv.first + "_r"})
                if (opt.emg->has(name)) {
                    kv.second.zlcc = an::zeroLagCrossCorrelation(table.column(col), opt.emg->curve(name));
                    break;
                }
        }
    }
    return m;
}

namespace {
std::string num(double v) {
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
}  // namespace

std::string summaryYaml(const Measures& m) {
    std::ostringstream o;
    o << "# stride simulate: measures of one simulated stride (docs/analysis.md); units in the key names\n";
    const bool ok = m.status == "ok";
    if (!ok)
        o << "# NOT A GAIT: the step " << (m.status == "fell" ? "fell" : "failed") << " at " << num(m.endTime)
          << " s of " << num(m.targetTime) << " s; its gait measures are .nan (not measured)\n";
    o << "status: " << m.status << "\n";
    if (!ok) o << "failed: true\n";
    if (!m.reason.empty()) o << "reason: \"" << m.reason << "\"\n";
    // A step that fell or failed has no gait to measure: .nan, not the partial step's numbers.
    const auto gait = [ok](double v) { return num(ok ? v : std::numeric_limits<double>::quiet_NaN()); };
    o << "end_time_s: " << num(m.endTime) << "\n";
    o << "target_time_s: " << num(m.targetTime) << "\n";
    o << "speed_m_per_s: " << gait(m.speed) << "\n";
    o << "stride_length_m: " << gait(m.strideLength) << "\n";
    o << "stride_frequency_hz: " << gait(m.strideFrequency) << "\n";
    o << "stance_fraction: " << gait(m.stanceFraction) << "\n";
    o << "flight_fraction: " << gait(m.flightFraction) << "\n";
    o << "toe_off_fraction: " << gait(m.toeOffFraction) << "\n";
    o << "metabolic_power_w_per_kg: " << gait(m.metabolicPowerWPerKg) << "\n";
    o << "cot_j_per_m_kg: " << gait(m.costOfTransport) << "\n";
    o << "muscle_energy_step_j: " << gait(m.muscleEnergyStepJ) << "\n";
    o << "peak_vgrf_bw: " << gait(m.peakVgrfBW) << "\n";
    o << "impact_peak_bw: " << gait(m.impactPeakBW) << "\n";
    o << "impact_peak_distinct: " << (ok && m.impactPeakDistinct ? "true" : "false") << "\n";
    o << "loading_rate_bw_per_s: " << gait(m.loadingRateBWPerS) << "\n";
    o << "knee_flexion_heelstrike_deg: " << gait(m.kneeFlexionHeelStrikeDeg) << "\n";
    o << "knee_flexion_stance_max_deg: " << gait(m.kneeFlexionStanceMaxDeg) << "\n";
    o << "knee_flexion_swing_max_deg: " << gait(m.kneeFlexionSwingMaxDeg) << "\n";
    o << "knee_rom_stance_deg: " << gait(m.kneeRomStanceDeg) << "\n";
    o << "knee_rom_swing_deg: " << gait(m.kneeRomSwingDeg) << "\n";
    o << "external_work_j_per_m_kg: " << gait(m.externalWorkJPerMKg) << "\n";
    o << "com_vertical_excursion_m: " << gait(m.comExcursionM) << "\n";
    o << "com_vertical_velocity_change_m_per_s: " << gait(m.comVyChange) << "\n";
    o << "com_height_change_m: " << gait(m.comHeightChange) << "\n";
    o << "peak_knee_contact_bw: " << gait(m.peakKneeContactBW) << "\n";
    o << "periodicity:\n";
    o << "  ok: " << (m.periodicity.result.ok ? "true" : "false") << "\n";
    o << "  eps_theta: " << num(m.periodicity.result.eps_theta) << "\n";
    o << "  eps_omega: " << num(m.periodicity.result.eps_omega) << "\n";
    o << "  angle_error_deg:\n";
    for (std::size_t i = 0; i < m.periodicity.segments.size(); ++i)
        o << "    " << m.periodicity.segments[i] << ": " << num(m.periodicity.result.angle_errors_deg[i]) << "\n";
    o << "  velocity_error_deg_per_s:\n";
    for (std::size_t i = 0; i < m.periodicity.segments.size(); ++i)
        o << "    " << m.periodicity.segments[i] << ": "
          << num(m.periodicity.result.velocity_errors_deg_s[i]) << "\n";
    o << "criteria:\n";
    o << "  min_act: " << num(m.minAct) << "\n";
    o << "  min_stress: " << num(m.minStress) << "\n";
    o << "  min_cot: " << num(m.minCot) << "\n";
    o << "  max_speed: " << num(m.maxSpeed) << "\n";
    o << "  passive_moment_integral: " << num(m.passiveMomentIntegral) << "\n";
    o << "  grf_impulse_imbalance: " << num(m.grfImpulseImbalance) << "\n";
    if (m.hasReference) {
        o << "reference: \"" << m.referenceFile << "\"\n";
        o << "rmse_sd:\n";
        for (const auto& kv : m.rmse) o << "  " << kv.first << ": " << num(kv.second.in_sd) << "\n";
        o << "  mean: " << num(m.rmseMeanSd) << "\n";
        o << "rmse_abs:\n";
        const std::map<std::string, std::string> unit = {
            {"hip", "hip_deg"}, {"knee", "knee_deg"}, {"ankle", "ankle_deg"},
            {"grf_x", "grf_x_bw"}, {"grf_y", "grf_y_bw"}};
        for (const auto& kv : m.rmse) o << "  " << unit.at(kv.first) << ": " << num(kv.second.absolute) << "\n";
    }
    o << "muscles:\n";
    for (const auto& kv : m.muscles) {
        o << "  " << kv.first << ": {energy_j: " << num(kv.second.energyJ)
          << ", peak_stress_n_per_cm2: " << num(kv.second.peakStressNPerCm2)
          << ", peak_sec_strain: " << num(kv.second.peakSecStrain);
        if (std::isfinite(kv.second.zlcc)) o << ", zlcc: " << num(kv.second.zlcc);
        o << "}\n";
    }
    o << "sim_wall_time_s: " << num(m.simWallTimeS) << "\n";
    o << "integrator_steps: " << m.integratorSteps << "\n";
    return o.str();
}

}  // namespace stride
