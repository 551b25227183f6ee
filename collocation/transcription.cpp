#include "collocation/transcription.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "common/input_error.h"
#include "model/runner_model.h"
#include "optimize/cost_term.h"
#include "simulate/measures.h"
#include "simulate/run.h"
#include "simulate/step.h"

namespace stride {

namespace {
const double kDeg = SimTK::Pi / 180.0;
const double kInf = std::numeric_limits<double>::infinity();

// "thigh_r" <-> "thigh_l" (Miller's mirrored periodicity); names without a side stay.
std::string mirrored(std::string n) {
    const std::size_t k = n.size();
    if (k > 2 && n[k - 2] == '_' && (n[k - 1] == 'r' || n[k - 1] == 'l')) n[k - 1] = n[k - 1] == 'r' ? 'l' : 'r';
    return n;
}

// An angle difference in (-180, 180] deg.
double wrapDeg(double d) { return std::remainder(d, 360.0); }

// Trapezoidal weight of mesh point k of N.
double trapWeight(int k, int N) { return k == 0 || k == N ? 0.5 : 1.0; }

// The two excitation nodes (and their weights) that give channel c's
// excitation at stride phase `phase` (ControlValues::excitation's hat functions).
void nodeWeights(double phase, int& k0, int& k1, double& w0, double& w1) {
    phase -= std::floor(phase);
    const double x = phase * ControlValues::kNodes;
    k0 = std::min(static_cast<int>(x), ControlValues::kNodes - 1);
    const double w = x - k0;
    k1 = (k0 + 1) % ControlValues::kNodes;
    w0 = 1 - w;
    w1 = w;
}
}  // namespace

struct Transcription::Worker {
    std::unique_ptr<RunnerModel> model;
    SimTK::State s;
    std::vector<double> p;  // the controls set in s
    long realizations = 0;
    std::vector<double> passive;
};

Transcription::Transcription(const Experiment& e, const TranscriptionOptions& o) : e_(e), o_(o) {
    if (o.intervals < 2) throw std::invalid_argument("collocation needs at least 2 mesh intervals");
    N_ = o.intervals;
    for (int t = 0; t < std::max(1, o.threads); ++t) {
        auto w = std::make_unique<Worker>();
        w->model = RunnerModel::build(e.model);
        w->s = w->model->defaultState();
        w->model->system().realize(w->s, SimTK::Stage::Model);
        workers_.push_back(std::move(w));
    }
    layout(e);
}

Transcription::~Transcription() = default;

const RunnerModel& Transcription::model() const { return *workers_[0]->model; }

long Transcription::realizations() const {
    long n = 0;
    for (const auto& w : workers_) n += w->realizations;
    return n;
}

std::string Transcription::stateName(int i) const {
    const RunnerModel& m = model();
    if (i < nq_) return m.coordinates()[i].name + ".q";
    if (i < nq_ + nu_) return m.coordinates()[i - nq_].name + ".u";
    for (std::size_t j = 0; j < m.muscles().size(); ++j) {
        if (actIndex_[j] == i) return m.muscles()[j]->activationStateName();
        if (lceIndex_[j] == i) return m.muscles()[j]->fiberLengthStateName();
    }
    return "z" + std::to_string(i - nq_ - nu_);
}

void Transcription::layout(const Experiment& e) {
    const RunnerModel& m = model();
    SimTK::State s = m.defaultState();
    nq_ = s.getNQ();
    nu_ = s.getNU();
    nz_ = s.getNZ();
    ny_ = nq_ + nu_ + nz_;
    if (nq_ != nu_ || static_cast<int>(m.coordinates().size()) != nq_)
        throw std::runtime_error("collocation needs one speed per coordinate (qdot = u)");
    for (int j = 0; j < nq_; ++j)
        if (m.coordinates()[j].q != j || m.coordinates()[j].u != j)
            throw std::runtime_error("collocation expects coordinates in q and u order");
    // The Y index of each muscle's activation and fiber length: set, compare.
    const int nm = static_cast<int>(m.muscles().size());
    m.system().realize(s, SimTK::Stage::Model);
    for (int i = 0; i < nm; ++i) {
        const Muscle* mu = m.muscles()[i];
        auto changed = [&](auto set) {
            SimTK::State t = s;
            const SimTK::Vector before = t.getY();
            set(t);
            for (int j = 0; j < ny_; ++j)
                if (t.getY()[j] != before[j]) return j;
            throw std::runtime_error("muscle " + mu->name() + " has no state collocation can find");
        };
        actIndex_.push_back(changed([&](SimTK::State& t) { mu->setActivation(t, 0.123456); }));
        lceIndex_.push_back(changed([&](SimTK::State& t) { mu->setFiberLength(t, 0.0123456); }));
        muscleChannel_.push_back(mu->channel());
        muscleShift_.push_back(mu->phaseShift());
        musclePcsaCm2_.push_back(mu->pcsa() * 1e4);
    }
    for (int i = 0; i < nm; ++i) {
        const std::string other = mirrored(m.muscles()[i]->name());
        int j = -1;
        for (int k = 0; k < nm; ++k)
            if (m.muscles()[k]->name() == other) j = k;
        if (j < 0) throw std::runtime_error("muscle " + m.muscles()[i]->name() + " has no mirror " + other);
        mirrorMuscle_.push_back(j);
    }
    {
        std::vector<double> a, w;
        m.system().realize(s, SimTK::Stage::Position);
        segmentAngles(m, s, segmentNames_, a, w);
        for (const auto& n : segmentNames_) {
            const auto it = std::find(segmentNames_.begin(), segmentNames_.end(), mirrored(n));
            mirrorSegment_.push_back(static_cast<int>(it - segmentNames_.begin()));
        }
    }
    bodyMass_ = m.bodyMass();

    channels_ = static_cast<int>(m.channelNames().size());
    nNodes_ = channels_ * ControlValues::kNodes;
    pAmp_ = nNodes_;
    pPhase_ = nNodes_ + 1;
    pMtp_ = nNodes_ + 2;
    pT_ = nNodes_ + 3;
    np_ = nNodes_ + 4;
    nx_ = (N_ + 1) * ny_ + np_;
    pointCols_ = ny_ + 4;
    nF_ = ny_ + nOut_;

    // --- variables' bounds: the start's fixed values or the experiment's bounds ---
    xl_.assign(nx_, -kInf);
    xu_.assign(nx_, kInf);
    const Solution& st = e.start;
    auto variable = [&](const std::string& name, double& lo, double& hi) {
        const long i = e.variables.indexOf(name);
        if (i < 0) return false;
        lo = e.variables.variables()[i].lower;
        hi = e.variables.variables()[i].upper;
        return true;
    };
    const Config vblock = Config::loadFile(e.file);
    for (const auto& v : e.variables.variables())
        if (v.apply)
            throw InputError(e.file, vblock.has("variables") ? vblock["variables"].line() : 0, "variables",
                             "collocation has no variable for '" + v.name +
                                 "' (excitation gains and offsets): give the excitation nodes instead");
    auto fix = [&](int i, double lo, double hi) {
        xl_[i] = std::min(lo, hi);
        xu_[i] = std::max(lo, hi);
    };
    for (int j = 0; j < nq_; ++j) {
        const Coordinate& c = m.coordinates()[j];
        double lo, hi;
        if (j == 1) {
            fix(j, 0, 0);
            if (!variable("trunk_velocity.x", lo, hi)) lo = hi = st.initialVx;
            fix(nq_ + j, lo, hi);
            continue;
        }
        if (j == 2) {
            if (!variable("trunk_velocity.y", lo, hi)) lo = hi = st.initialVy;
            fix(nq_ + j, lo, hi);
            continue;
        }
        const std::string key = j == 0 ? "trunk" : c.name;
        const auto a = st.initialAnglesDeg.find(key);
        if (!variable("initial_angle." + key, lo, hi)) lo = hi = a == st.initialAnglesDeg.end() ? 0 : a->second;
        fix(j, lo * kDeg / c.userSign, hi * kDeg / c.userSign);
        const auto w = st.initialSpeedsDegPerS.find(key);
        if (!variable("initial_speed." + key, lo, hi))
            lo = hi = w == st.initialSpeedsDegPerS.end() ? 0 : w->second;
        fix(nq_ + j, lo * kDeg / c.userSign, hi * kDeg / c.userSign);
    }
    for (int k = 0; k <= N_; ++k)
        for (int i = 0; i < nm; ++i) {
            xl_[k * ny_ + actIndex_[i]] = 0;
            xu_[k * ny_ + actIndex_[i]] = 1;
            xl_[k * ny_ + lceIndex_[i]] = 1e-4;
        }
    const auto& groups = m.channelNames();
    for (int ch = 0; ch < channels_; ++ch) {
        const auto it = st.excitations.find(groups[ch]);
        for (int n = 0; n < ControlValues::kNodes; ++n) {
            double lo, hi;
            if (!variable("excitation." + groups[ch] + "." + std::to_string(n), lo, hi))
                lo = hi = it == st.excitations.end() ? 0 : it->second[n];
            fix(pIndex(ch * ControlValues::kNodes + n), lo, hi);
        }
    }
    auto param = [&](int p, const std::string& name, double value) {
        double lo, hi;
        if (!variable(name, lo, hi)) lo = hi = value;
        fix(pIndex(p), lo, hi);
    };
    param(pAmp_, "arm_swing.amplitude_bw", st.armAmplitudeBW);
    param(pPhase_, "arm_swing.phase", st.armPhase);
    param(pMtp_, "mtp_stiffness", st.mtpStiffness);
    param(pT_, "stride_duration", st.strideDuration);

    // --- cost terms: criteria into the objective, penalties into constraints ---
    // A periodicity, vertical-periodicity or impulse condition: the same keys as
    // a penalty in the cost list and as an entry of the `constraints:` block.
    auto condition = [&](const Config& c, const std::string& type, double impulseDefault) {
        if (type == "Periodicity") {
            angleTol_ = c.number("angle_tolerance_deg", 3.0);
            velTol_ = c.number("velocity_tolerance_deg_per_s", 20.0);
        } else if (type == "VerticalPeriodicity") {
            vyTol_ = c.number("tolerance_m_per_s", 0.05);
        } else if (type == "GrfImpulse") {
            impulseTol_ = c.number("tolerance", impulseDefault);
            gImpulse_ = 0;  // placed below
        } else {
            return false;
        }
        return true;
    };
    for (std::size_t i = 0; i < e.costTerms.size(); ++i) {
        const Config& c = e.costTerms[i];
        const std::string type = c.string("type");
        const auto term = makeCostTerm(c);
        double scale = term->scale();
        if (term->scaleFromInitial() && i < e.costScales.size())
            scale = std::isfinite(e.costScales[i]) && e.costScales[i] != 0 ? std::fabs(e.costScales[i]) : 1.0;
        const double factor = term->weight() / scale;
        if (type == "MinAct") terms_.push_back({type, "min_act", factor});
        else if (type == "MinStress") terms_.push_back({type, "min_stress", factor});
        else if (type == "PassiveMoments") terms_.push_back({type, "passive_moment_integral", factor});
        else if (condition(c, type, 0.0)) continue;
        else if (type == "SpeedRange") {
            speedMin_ = c.number("min_m_per_s", 0.0);
            speedMax_ = c.number("max_m_per_s", 0.0);
        } else
            throw InputError(c.file(), c["type"].line(), c["type"].path(),
                             "collocation has no transcription of the cost term '" + type +
                                 "' (objectives: MinAct, MinStress, PassiveMoments; constraints: Periodicity, "
                                 "VerticalPeriodicity, GrfImpulse, SpeedRange)");
    }
    // The experiment's `constraints:` block (optimize/constraints/) poses the same
    // conditions as the penalties above, and is read the same way.
    for (const Config& c : e.constraints) {
        const std::string type = c.string("type");
        if (condition(c, type, 0.03)) {
            continue;
        } else if (type == "Speed") {
            if (c.has("target_m_per_s")) {
                speedMin_ = speedMax_ = c.number("target_m_per_s");
            } else {
                speedMin_ = c.number("min_m_per_s", 0.0);
                speedMax_ = c.number("max_m_per_s", 0.0);
            }
        } else {
            throw InputError(c.file(), c["type"].line(), c["type"].path(),
                             "collocation has no transcription of the constraint '" + type +
                                 "' (Periodicity, VerticalPeriodicity, GrfImpulse, Speed)");
        }
    }
    if (terms_.empty())
        throw InputError(e.file, 0, "cost", "collocation needs a criterion among the cost terms (MinAct, MinStress)");

    angleTol_ = std::max(0.0, angleTol_ - o_.angleMarginDeg);
    velTol_ = std::max(0.0, velTol_ - o_.velocityMarginDegPerS);
    if (speedMin_ > 0) speedMin_ += o_.speedMargin;
    if (speedMax_ > 0) speedMax_ = std::max(speedMin_, speedMax_ - o_.speedMargin);

    // --- constraint rows ---
    nB_ = 0;
    bFoot_ = nB_; nB_ += 1;
    bIso_ = nB_; nB_ += nm;
    bAngle_ = nB_; nB_ += static_cast<int>(segmentNames_.size());
    bVel_ = nB_; nB_ += static_cast<int>(segmentNames_.size());
    bVy_ = nB_; nB_ += 1;
    bAct_ = nB_; nB_ += nm;
    bDx_ = nB_; nB_ += 1;
    int r = 0;
    gDefect_ = r; r += N_ * ny_;
    const int gB = r;  // boundary rows except dx map one to one
    gFoot_ = gB + bFoot_;
    gIso_ = gB + bIso_;
    gAngle_ = gB + bAngle_;
    gVel_ = gB + bVel_;
    gVy_ = gB + bVy_;
    gAct_ = gB + bAct_;
    r = gB + bDx_;  // dx is not a row itself
    if (speedMin_ > 0) gSpeed_ = r++;
    if (speedMax_ > 0) gSpeedMax_ = r++;
    if (gImpulse_ >= 0) {
        gImpulse_ = r;
        r += 2;
    }
    ng_ = r;
    gl_.assign(ng_, 0);
    gu_.assign(ng_, 0);
    const int ns = static_cast<int>(segmentNames_.size());
    for (int i = 0; i < ns; ++i) {
        gl_[gAngle_ + i] = -angleTol_;
        gu_[gAngle_ + i] = angleTol_;
        gl_[gVel_ + i] = -velTol_;
        gu_[gVel_ + i] = velTol_;
    }
    gl_[gVy_] = -vyTol_;
    gu_[gVy_] = vyTol_;
    if (gSpeed_ >= 0) gu_[gSpeed_] = kInf;
    if (gSpeedMax_ >= 0) gl_[gSpeedMax_] = -kInf;
    if (gImpulse_ >= 0) gl_[gImpulse_] = gl_[gImpulse_ + 1] = -kInf;
}

std::string Transcription::constraintName(int i) const {
    if (i < gDefect_ + N_ * ny_) return "defect " + std::to_string(i / ny_) + " " + stateName(i % ny_);
    const RunnerModel& m = model();
    if (i == gFoot_) return "right foot on the ground at heel-strike";
    if (i >= gIso_ && i < gIso_ + static_cast<int>(m.muscles().size()))
        return "isometric fiber at heel-strike " + m.muscles()[i - gIso_]->name();
    if (i >= gAngle_ && i < gVel_) return "periodicity angle " + segmentNames_[i - gAngle_];
    if (i >= gVel_ && i < gVy_) return "periodicity angular velocity " + segmentNames_[i - gVel_];
    if (i == gVy_) return "periodicity CoM vertical velocity";
    if (i >= gAct_ && i < gAct_ + static_cast<int>(m.muscles().size()))
        return "periodicity activation " + m.muscles()[i - gAct_]->name();
    if (i == gSpeed_) return "speed floor";
    if (i == gSpeedMax_) return "speed ceiling";
    if (gImpulse_ >= 0 && (i == gImpulse_ || i == gImpulse_ + 1)) return "horizontal impulse balance";
    return "constraint " + std::to_string(i);
}

void Transcription::setControls(Worker& w, const double* p) const {
    if (!w.p.empty() && std::equal(w.p.begin(), w.p.end(), p)) return;
    w.p.assign(p, p + np_);
    const RunnerModel& m = *w.model;
    ControlValues& cv = m.controls().upd(w.s);
    cv = m.controls().defaults();
    cv.channels = channels_;
    cv.nodes.assign(p, p + nNodes_);
    cv.armAmplitude = p[pAmp_] * m.bodyWeight();
    cv.armPhase = p[pPhase_];
    cv.mtpStiffness = p[pMtp_];
    cv.strideDuration = p[pT_];
}

void Transcription::pointFunction(Worker& w, const double* y, const double* p, int k, double* out) const {
    setControls(w, p);
    const RunnerModel& m = *w.model;
    SimTK::State& s = w.s;
    s.setTime(static_cast<double>(k) / N_ * 0.5 * p[pT_]);
    SimTK::Vector& Y = s.updY();
    for (int i = 0; i < ny_; ++i) Y[i] = y[i];
    ++w.realizations;
    try {
        m.system().realize(s, SimTK::Stage::Acceleration);
        const SimTK::Vector& yd = s.getYDot();
        for (int i = 0; i < ny_; ++i) out[i] = yd[i];
        double fx = 0;
        for (const auto* f : m.feet()) fx += f->force(s)[0];
        w.passive.clear();
        for (const auto* pe : m.passiveElements()) pe->passiveMoments(s, w.passive);
        double p2 = 0;
        for (double v : w.passive) p2 += v * v;
        double s2 = 0;
        for (std::size_t i = 0; i < m.muscles().size(); ++i) {
            const double st = m.muscles()[i]->tendonForce(s) / musclePcsaCm2_[i];
            s2 += st * st;
        }
        out[ny_] = fx;
        out[ny_ + 1] = p2;
        out[ny_ + 2] = s2;
    } catch (const std::exception&) {
        for (int i = 0; i < nF_; ++i) out[i] = std::numeric_limits<double>::quiet_NaN();
    }
}

void Transcription::boundaryFunction(Worker& w, const double* y0, const double* yN, double* out) const {
    const RunnerModel& m = *w.model;
    SimTK::State& s = w.s;
    const int nm = static_cast<int>(m.muscles().size());
    const int ns = static_cast<int>(segmentNames_.size());
    std::vector<std::string> names;
    std::vector<double> a0, w0, a1, w1;
    double vy[2], cx[2];
    try {
        for (int end = 0; end < 2; ++end) {
            const double* y = end == 0 ? y0 : yN;
            s.setTime(0);
            SimTK::Vector& Y = s.updY();
            for (int i = 0; i < ny_; ++i) Y[i] = y[i];
            m.system().realize(s, SimTK::Stage::Velocity);
            ++w.realizations;
            segmentAngles(m, s, names, end == 0 ? a0 : a1, end == 0 ? w0 : w1);
            cx[end] = m.matter().calcSystemMassCenterLocationInGround(s)[0];
            vy[end] = m.matter().calcSystemMassCenterVelocityInGround(s)[1];
            if (end == 0) {
                const FootGroundContact* right = m.foot("r");
                out[bFoot_] = right ? right->lowestPointHeight(s) : 0.0;
                for (int i = 0; i < nm; ++i)
                    out[bIso_ + i] = y[lceIndex_[i]] - m.muscles()[i]->isometricFiberLength(s, y[actIndex_[i]]);
            }
        }
        for (int i = 0; i < ns; ++i) {
            out[bAngle_ + i] = wrapDeg(a1[mirrorSegment_[i]] - a0[i]);
            out[bVel_ + i] = w1[mirrorSegment_[i]] - w0[i];
        }
        out[bVy_] = vy[1] - vy[0];
        for (int i = 0; i < nm; ++i) out[bAct_ + i] = yN[actIndex_[mirrorMuscle_[i]]] - y0[actIndex_[i]];
        out[bDx_] = cx[1] - cx[0];
    } catch (const std::exception&) {
        for (int i = 0; i < nB_; ++i) out[i] = std::numeric_limits<double>::quiet_NaN();
    }
}

void Transcription::evaluateMesh(const std::vector<double>& x, bool withJacobian) {
    if (!lastX_.empty() && x == lastX_ && (haveJacobian_ || (!withJacobian && haveValues_))) return;
    if (lastX_.empty() || x != lastX_) {
        haveValues_ = haveJacobian_ = false;
        lastX_ = x;
    }
    const auto start = std::chrono::steady_clock::now();
    F_.assign((N_ + 1) * nF_, 0);
    if (withJacobian) {
        dF_.assign(static_cast<std::size_t>(N_ + 1) * nF_ * pointCols_, 0);
        dAdotDu_.assign((N_ + 1) * actIndex_.size(), 0);
    }
    const double* p = x.data() + pIndex(0);
    const int nt = static_cast<int>(workers_.size());
    auto job = [&](int t) {
        Worker& w = *workers_[t];
        std::vector<double> y(ny_), pp(p, p + np_), plus(nF_), minus(nF_);
        for (int k = t; k <= N_; k += nt) {
            const double* yk = x.data() + k * ny_;
            double* Fk = F_.data() + k * nF_;
            y.assign(yk, yk + ny_);
            pointFunction(w, y.data(), pp.data(), k, Fk);
            if (!withJacobian) continue;
            double* J = dF_.data() + static_cast<std::size_t>(k) * nF_ * pointCols_;
            for (int c = 0; c < pointCols_; ++c) {
                double* v = c < ny_ ? &y[c] : &pp[pAmp_ + (c - ny_)];
                const double scale = c < ny_ ? xs_[k * ny_ + c] : xs_[pIndex(pAmp_ + (c - ny_))];
                const double h = o_.relativeStep * scale;
                const double v0 = *v;
                *v = v0 + h;
                pointFunction(w, y.data(), pp.data(), k, plus.data());
                if (o_.centralDifferences) {
                    *v = v0 - h;
                    pointFunction(w, y.data(), pp.data(), k, minus.data());
                }
                *v = v0;
                for (int r = 0; r < nF_; ++r)
                    J[r * pointCols_ + c] = o_.centralDifferences ? (plus[r] - minus[r]) / (2 * h)
                                                                 : (plus[r] - Fk[r]) / h;
            }
            // The excitation nodes act through each muscle's activation law.
            setControls(w, p);
            const RunnerModel& m = *w.model;
            const double tk = static_cast<double>(k) / N_ * 0.5 * p[pT_];
            for (std::size_t i = 0; i < actIndex_.size(); ++i) {
                const double a = yk[actIndex_[i]];
                const double u = std::min(
                    1.0, std::max(0.0, m.controls().get(w.s).excitation(muscleChannel_[i], tk, muscleShift_[i])));
                const double du = 1e-4;
                dAdotDu_[k * actIndex_.size() + i] =
                    (m.muscles()[i]->activationRate(u + du, a) - m.muscles()[i]->activationRate(u - du, a)) /
                    (2 * du);
            }
        }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < nt; ++t) threads.emplace_back(job, t);
    job(0);
    for (auto& th : threads) th.join();
    evaluateBoundary(x, withJacobian);
    haveValues_ = true;
    if (withJacobian) haveJacobian_ = true;
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    (withJacobian ? jacobianSeconds_ : valueSeconds_) += sec;
}

void Transcription::evaluateBoundary(const std::vector<double>& x, bool withJacobian) {
    Worker& w = *workers_[0];
    B_.assign(nB_, 0);
    std::vector<double> y0(x.begin(), x.begin() + ny_), yN(x.begin() + N_ * ny_, x.begin() + (N_ + 1) * ny_);
    boundaryFunction(w, y0.data(), yN.data(), B_.data());
    if (!withJacobian) return;
    dB_.assign(static_cast<std::size_t>(nB_) * 2 * ny_, 0);
    std::vector<double> plus(nB_), minus(nB_);
    for (int c = 0; c < 2 * ny_; ++c) {
        double* v = c < ny_ ? &y0[c] : &yN[c - ny_];
        const double h = o_.relativeStep * xs_[c < ny_ ? c : N_ * ny_ + (c - ny_)];
        const double v0 = *v;
        *v = v0 + h;
        boundaryFunction(w, y0.data(), yN.data(), plus.data());
        *v = v0 - h;
        boundaryFunction(w, y0.data(), yN.data(), minus.data());
        *v = v0;
        for (int r = 0; r < nB_; ++r) {
            double d = plus[r] - minus[r];
            if (r >= bAngle_ && r < bVel_) d = wrapDeg(d);
            dB_[static_cast<std::size_t>(r) * 2 * ny_ + c] = d / (2 * h);
        }
    }
}

std::vector<double> Transcription::guessFrom(const Solution& sol) { return guessFrom(sol, {}); }

std::vector<double> Transcription::guessFrom(const Solution& sol, const std::vector<std::vector<double>>& states) {
    Worker& w = *workers_[0];
    const RunnerModel& m = *w.model;
    std::vector<double> x(nx_, 0);
    SimulateOptions so = e_.simulation;
    StepSimulator sim(m, settingsFor(m, so));
    SimTK::State s;
    std::string reason;
    if (sim.initialState(sol, s, reason) != StepStatus::Ok)
        throw std::runtime_error("the initial guess has no valid initial state: " + reason);
    const double T = sol.strideDuration;
    {
        SimTK::RungeKuttaMersonIntegrator integ(m.system());
        integ.setAccuracy(1e-6);
        integ.setFinalTime(T / 2);
        integ.initialize(s);
        std::vector<double> y(ny_);
        bool failed = false;
        for (int k = 0; k <= N_; ++k) {
            if (!failed) {
                try {
                    if (k > 0) integ.stepTo(static_cast<double>(k) / N_ * T / 2);
                    const SimTK::Vector& Y = integ.getState().getY();
                    for (int i = 0; i < ny_; ++i) y[i] = Y[i];
                } catch (const std::exception&) {
                    failed = true;  // keep the last state for the rest of the mesh
                }
            }
            std::copy(y.begin(), y.end(), x.begin() + k * ny_);
        }
    }
    if (!states.empty()) {
        if (static_cast<int>(states.size()) != N_ + 1)
            throw std::invalid_argument("the previous trajectory has " + std::to_string(states.size()) +
                                        " mesh points, this mesh " + std::to_string(N_ + 1));
        for (int k = 0; k <= N_; ++k) {
            if (static_cast<int>(states[k].size()) != ny_)
                throw std::invalid_argument("the previous trajectory's states do not match the model's");
            std::copy(states[k].begin(), states[k].end(), x.begin() + k * ny_);
        }
    }
    const ControlValues cv = sol.controlsFor(m);
    for (int j = 0; j < nNodes_; ++j) x[pIndex(j)] = cv.nodes[j];
    x[pIndex(pAmp_)] = sol.armAmplitudeBW;
    x[pIndex(pPhase_)] = sol.armPhase;
    x[pIndex(pMtp_)] = sol.mtpStiffness;
    x[pIndex(pT_)] = T;
    for (int i = 0; i < nx_; ++i) x[i] = std::min(xu_[i], std::max(xl_[i], x[i]));

    // Scales: each state's largest magnitude over the guess, with floors.
    std::vector<double> ys(ny_, 0);
    for (int k = 0; k <= N_; ++k)
        for (int i = 0; i < ny_; ++i) ys[i] = std::max(ys[i], std::fabs(x[k * ny_ + i]));
    for (int i = 0; i < ny_; ++i) {
        const double floor = i < nq_ ? 0.1 : i < nq_ + nu_ ? 1.0 : 0.01;
        ys[i] = std::max(ys[i], floor);
    }
    for (std::size_t i = 0; i < actIndex_.size(); ++i) ys[actIndex_[i]] = std::max(ys[actIndex_[i]], 0.2);
    xs_.assign(nx_, 1);
    for (int k = 0; k <= N_; ++k)
        for (int i = 0; i < ny_; ++i) xs_[k * ny_ + i] = ys[i];
    xs_[pIndex(pAmp_)] = std::max(0.05, std::fabs(x[pIndex(pAmp_)]));
    xs_[pIndex(pPhase_)] = std::max(1.0, std::fabs(x[pIndex(pPhase_)]));
    xs_[pIndex(pMtp_)] = std::max(10.0, std::fabs(x[pIndex(pMtp_)]));
    xs_[pIndex(pT_)] = std::max(0.1, std::fabs(x[pIndex(pT_)]));

    // The structure of each point's block: the q and muscle rows as found
    // over the guess (their couplings are structural: qdot = u, a muscle's
    // own states and path); the accelerations and outputs dense in q, u and
    // the parameters (contact switches on and off) and as found in the muscle
    // states (the tendon force reads L_CE, never the activation).
    haveValues_ = haveJacobian_ = false;
    lastX_.clear();
    evaluateMesh(x, true);
    mask_.assign(static_cast<std::size_t>(nF_) * pointCols_, 0);
    for (int r = 0; r < nF_; ++r)
        for (int c = 0; c < pointCols_; ++c) {
            const bool dense = ((r >= nq_ && r < nq_ + nu_) || r >= ny_) && (c < nq_ + nu_ || c >= ny_);
            bool any = dense;
            for (int k = 0; k <= N_ && !any; ++k)
                any = dF_[(static_cast<std::size_t>(k) * nF_ + r) * pointCols_ + c] != 0;
            // No non-finite probe: then the row is taken dense.
            mask_[r * pointCols_ + c] = any;
        }
    buildStructure();

    gs_.assign(ng_, 1);
    for (int k = 0; k < N_; ++k)
        for (int i = 0; i < ny_; ++i) gs_[gDefect_ + k * ny_ + i] = ys[i];
    gs_[gFoot_] = 0.01;
    for (std::size_t i = 0; i < actIndex_.size(); ++i) {
        gs_[gIso_ + i] = 0.01;
        gs_[gAct_ + i] = 0.05;
    }
    for (std::size_t i = 0; i < segmentNames_.size(); ++i) {
        gs_[gAngle_ + i] = std::max(angleTol_, 1.0);
        gs_[gVel_ + i] = std::max(velTol_, 5.0);
    }
    gs_[gVy_] = std::max(vyTol_, 0.02);
    if (gSpeed_ >= 0) gs_[gSpeed_] = 0.05;
    if (gSpeedMax_ >= 0) gs_[gSpeedMax_] = 0.05;
    if (gImpulse_ >= 0) {
        double sum = 0;
        for (int k = 0; k <= N_; ++k) sum += trapWeight(k, N_) * std::fabs(F_[k * nF_ + ny_]);
        gs_[gImpulse_] = gs_[gImpulse_ + 1] = std::max(sum, 1.0);
    }
    fs_ = std::max(std::fabs(objective(x)), 1e-6);
    return x;
}

void Transcription::buildStructure() {
    jac_.clear();
    std::vector<double> dummy;
    // The rows' columns, as jacobianValues() fills them (values unused here).
    std::vector<double> x = lastX_;
    std::vector<double> v;
    jacobianValues(x, v);  // with jac_ empty: collects the structure
}

// Row by row, every contribution (column, value) of the constraint Jacobian.
// With an empty jac_ the structure is collected (every masked column,
// whatever its value at x); otherwise values are written in jac_ order.
void Transcription::jacobianValues(const std::vector<double>& x, std::vector<double>& values) {
    evaluateMesh(x, true);
    const bool collect = jac_.empty();
    const double T = x[pIndex(pT_)];
    const double h = T / (2 * N_);
    const std::size_t nm = actIndex_.size();
    std::vector<int> pos(nx_, -1);
    std::vector<int> used;
    std::vector<double> acc;
    std::size_t cursor = 0;
    if (!collect) values.assign(jac_.size(), 0);
    auto add = [&](int col, double v) {
        if (pos[col] < 0) {
            pos[col] = static_cast<int>(used.size());
            used.push_back(col);
            acc.push_back(0);
        }
        acc[pos[col]] += v;
    };
    auto flush = [&](int row) {
        if (collect) {
            std::vector<int> cols = used;
            std::sort(cols.begin(), cols.end());
            for (int c : cols) jac_.push_back({row, c});
        } else {
            for (; cursor < jac_.size() && jac_[cursor].row == row; ++cursor) {
                const int p = pos[jac_[cursor].col];
                values[cursor] = p >= 0 ? acc[p] : 0.0;
            }
        }
        for (int c : used) pos[c] = -1;
        used.clear();
        acc.clear();
    };
    // Point k's block row r times `factor` into the current row.
    auto pointRow = [&](int k, int r, double factor) {
        const double* J = dF_.data() + (static_cast<std::size_t>(k) * nF_ + r) * pointCols_;
        const char* M = mask_.data() + static_cast<std::size_t>(r) * pointCols_;
        for (int c = 0; c < pointCols_; ++c) {
            if (!M[c]) continue;
            const int col = c < ny_ ? k * ny_ + c : pIndex(pAmp_ + (c - ny_));
            add(col, factor * J[c]);
        }
    };
    auto nodeTerms = [&](int k, int i, double factor) {  // state row i at point k, if an activation
        for (std::size_t mu = 0; mu < nm; ++mu) {
            if (actIndex_[mu] != i) continue;
            int k0, k1;
            double w0, w1;
            nodeWeights(0.5 * k / N_ + muscleShift_[mu], k0, k1, w0, w1);
            const double d = dAdotDu_[k * nm + mu];
            add(pIndex(muscleChannel_[mu] * ControlValues::kNodes + k0), factor * d * w0);
            add(pIndex(muscleChannel_[mu] * ControlValues::kNodes + k1), factor * d * w1);
        }
    };
    for (int k = 0; k < N_; ++k)
        for (int i = 0; i < ny_; ++i) {
            const int row = gDefect_ + k * ny_ + i;
            add((k + 1) * ny_ + i, 1.0);
            add(k * ny_ + i, -1.0);
            pointRow(k, i, -h / 2);
            pointRow(k + 1, i, -h / 2);
            nodeTerms(k, i, -h / 2);
            nodeTerms(k + 1, i, -h / 2);
            add(pIndex(pT_), -(F_[k * nF_ + i] + F_[(k + 1) * nF_ + i]) / (4.0 * N_));
            flush(row);
        }
    auto boundaryRow = [&](int b) {
        const double* J = dB_.data() + static_cast<std::size_t>(b) * 2 * ny_;
        for (int c = 0; c < ny_; ++c) add(c, J[c]);
        for (int c = 0; c < ny_; ++c) add(N_ * ny_ + c, J[ny_ + c]);
    };
    for (int b = 0; b < bDx_; ++b) {
        boundaryRow(b);
        flush(gDefect_ + N_ * ny_ + b);
    }
    if (gSpeed_ >= 0) {
        boundaryRow(bDx_);
        add(pIndex(pT_), -speedMin_ / 2);
        flush(gSpeed_);
    }
    if (gSpeedMax_ >= 0) {
        boundaryRow(bDx_);
        add(pIndex(pT_), -speedMax_ / 2);
        flush(gSpeedMax_);
    }
    if (gImpulse_ >= 0)
        for (int side = 0; side < 2; ++side) {
            for (int k = 0; k <= N_; ++k) {
                const double fx = F_[k * nF_ + ny_];
                const double w = trapWeight(k, N_);
                // g1 = P - (1 + tol) B, g2 = B - (1 + tol) P; P = sum w max(0, fx), B = sum w max(0, -fx)
                double d;
                if (side == 0) d = fx > 0 ? w : -(1 + impulseTol_) * -w;
                else d = fx > 0 ? -(1 + impulseTol_) * w : -w;
                if (collect) d = 1;
                pointRow(k, ny_, d);
            }
            flush(gImpulse_ + side);
        }
}

void Transcription::constraints(const std::vector<double>& x, std::vector<double>& g) {
    evaluateMesh(x, false);
    g.assign(ng_, 0);
    const double h = x[pIndex(pT_)] / (2 * N_);
    for (int k = 0; k < N_; ++k)
        for (int i = 0; i < ny_; ++i)
            g[gDefect_ + k * ny_ + i] =
                x[(k + 1) * ny_ + i] - x[k * ny_ + i] - h / 2 * (F_[k * nF_ + i] + F_[(k + 1) * nF_ + i]);
    for (int b = 0; b < bDx_; ++b) g[gDefect_ + N_ * ny_ + b] = B_[b];
    const double T = x[pIndex(pT_)];
    if (gSpeed_ >= 0) g[gSpeed_] = B_[bDx_] - speedMin_ * T / 2;
    if (gSpeedMax_ >= 0) g[gSpeedMax_] = B_[bDx_] - speedMax_ * T / 2;
    if (gImpulse_ >= 0) {
        double P = 0, Bk = 0;
        for (int k = 0; k <= N_; ++k) {
            const double fx = F_[k * nF_ + ny_], w = trapWeight(k, N_);
            P += w * std::max(0.0, fx);
            Bk += w * std::max(0.0, -fx);
        }
        g[gImpulse_] = P - (1 + impulseTol_) * Bk;
        g[gImpulse_ + 1] = Bk - (1 + impulseTol_) * P;
    }
}

std::vector<std::pair<std::string, double>> Transcription::criteria(const std::vector<double>& x) {
    evaluateMesh(x, false);
    const double T = x[pIndex(pT_)];
    double act = 0, stress = 0, passive = 0;
    for (int k = 0; k <= N_; ++k) {
        const double w = trapWeight(k, N_);
        for (int i : actIndex_) act += w * x[k * ny_ + i] * x[k * ny_ + i];
        stress += w * F_[k * nF_ + ny_ + 2];
        passive += w * F_[k * nF_ + ny_ + 1];
    }
    return {{"min_act", act / N_}, {"min_stress", stress / N_}, {"passive_moment_integral", passive * T / (2 * N_)}};
}

double Transcription::objective(const std::vector<double>& x) {
    const auto c = criteria(x);
    double f = 0;
    for (const Term& t : terms_)
        for (const auto& kv : c)
            if (kv.first == t.measure) f += t.factor * kv.second;
    return f;
}

void Transcription::objectiveGradient(const std::vector<double>& x, std::vector<double>& grad) {
    evaluateMesh(x, true);
    grad.assign(nx_, 0);
    const double T = x[pIndex(pT_)];
    for (const Term& t : terms_) {
        for (int k = 0; k <= N_; ++k) {
            const double w = trapWeight(k, N_);
            if (t.measure == "min_act") {
                for (int i : actIndex_) grad[k * ny_ + i] += t.factor * w * 2 * x[k * ny_ + i] / N_;
                continue;
            }
            const int r = t.measure == "min_stress" ? ny_ + 2 : ny_ + 1;
            const double f = t.measure == "min_stress" ? t.factor * w / N_ : t.factor * w * T / (2 * N_);
            const double* J = dF_.data() + (static_cast<std::size_t>(k) * nF_ + r) * pointCols_;
            for (int c = 0; c < pointCols_; ++c)
                grad[c < ny_ ? k * ny_ + c : pIndex(pAmp_ + (c - ny_))] += f * J[c];
            if (t.measure == "passive_moment_integral") grad[pIndex(pT_)] += t.factor * w * F_[k * nF_ + r] / (2 * N_);
        }
    }
}

Solution Transcription::solutionOf(const std::vector<double>& x) const {
    const RunnerModel& m = model();
    Solution s = e_.start;
    s.modelPath = e_.modelPath;
    const auto& groups = m.channelNames();
    for (int ch = 0; ch < channels_; ++ch) {
        std::vector<double> nodes(ControlValues::kNodes);
        for (int n = 0; n < ControlValues::kNodes; ++n)
            nodes[n] = std::min(1.0, std::max(0.0, x[pIndex(ch * ControlValues::kNodes + n)]));
        s.excitations[groups[ch]] = nodes;
    }
    s.armAmplitudeBW = x[pIndex(pAmp_)];
    s.armPhase = x[pIndex(pPhase_)];
    s.mtpStiffness = x[pIndex(pMtp_)];
    s.strideDuration = x[pIndex(pT_)];
    for (int j = 0; j < nq_; ++j) {
        const Coordinate& c = m.coordinates()[j];
        if (j == 1) {
            s.initialVx = x[nq_ + j];
            continue;
        }
        if (j == 2) {
            s.initialVy = x[nq_ + j];
            continue;
        }
        const std::string key = j == 0 ? "trunk" : c.name;
        if (s.initialAnglesDeg.count(key)) s.initialAnglesDeg[key] = x[j] * c.userSign / kDeg;
        if (s.initialSpeedsDegPerS.count(key)) s.initialSpeedsDegPerS[key] = x[nq_ + j] * c.userSign / kDeg;
    }
    return s;
}

double Transcription::meshTime(const std::vector<double>& x, int k) const {
    return static_cast<double>(k) / N_ * 0.5 * x[pIndex(pT_)];
}

std::vector<double> Transcription::meshState(const std::vector<double>& x, int k) const {
    return std::vector<double>(x.begin() + k * ny_, x.begin() + (k + 1) * ny_);
}

std::vector<double> Transcription::meshDerivatives(const std::vector<double>& x, int k) {
    evaluateMesh(x, false);
    return std::vector<double>(F_.begin() + k * nF_, F_.begin() + k * nF_ + ny_);
}

double Transcription::maxScaledDefect(const std::vector<double>& x, std::string* where) {
    std::vector<double> g;
    constraints(x, g);
    double worst = 0;
    for (int r = gDefect_; r < gDefect_ + N_ * ny_; ++r) {
        const double v = std::fabs(g[r]) / gs_[r];
        if (v > worst || std::isnan(v)) {
            worst = v;
            if (where) *where = stateName(r % ny_);
        }
    }
    return worst;
}

}  // namespace stride
