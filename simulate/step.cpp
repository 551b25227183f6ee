#include "simulate/step.h"

#include "simulate/setting_bounds.h"

#include <time.h>

#include "simulate/ros2_integrator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace stride {

// One accepted step of the integrator: its time, y and ydot (for the cubic
// Hermite interpolant between two of them).
struct StepPoint {
    double t = 0;
    SimTK::Vector y, ydot;
};

const char* statusName(StepStatus s) {
    switch (s) {
        case StepStatus::Ok: return "ok";
        case StepStatus::Fell: return "fell";
        case StepStatus::IntegratorFailed: return "integrator_failed";
        case StepStatus::NonFinite: return "non_finite";
        case StepStatus::StepLimit: return "step_limit";
        case StepStatus::InvalidInitialState: return "invalid_initial_state";
        case StepStatus::NoGroundContact: return "no_ground_contact";
    }
    return "unknown";
}

namespace {

const double kDeg = SimTK::Pi / 180.0;

std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(const std::string& name,
                                                         const SimTK::System& sys) {
    using namespace SimTK;
    if (name == "rk_merson") return std::make_unique<RungeKuttaMersonIntegrator>(sys);
    if (name == "rk_feldberg") return std::make_unique<RungeKuttaFeldbergIntegrator>(sys);
    if (name == "rk3") return std::make_unique<RungeKutta3Integrator>(sys);
    if (name == "rk2") return std::make_unique<RungeKutta2Integrator>(sys);
    if (name == "cpodes") return std::make_unique<CPodesIntegrator>(sys);
    if (name == "semi_explicit_euler2") return std::make_unique<SemiExplicitEuler2Integrator>(sys);
    if (name == "verlet") return std::make_unique<VerletIntegrator>(sys);
    return std::make_unique<ExplicitEulerIntegrator>(sys);
}

// Simbody's integrators as the sampling loop uses them: advance to a sample
// time, read the (interpolated) state there.
class SimbodyStepper {
public:
    SimbodyStepper(const SimTK::System& sys, const SimulationSettings& set, double finalTime)
        : integ_(makeSimbodyIntegrator(set.integrator, sys)) {
        integ_->setAccuracy(set.accuracy);
        integ_->setMaximumStepSize(set.maxStep);
        integ_->setAllowInterpolation(true);
        // stepTo returns after at most this many internal steps even short of
        // the next sample, so the caps are checked often also when the
        // integrator crawls (a normal step takes ~5 steps per sample).
        integ_->setInternalStepLimit(50);
        integ_->setFinalTime(finalTime);
    }
    void initialize(const SimTK::State& s) { integ_->initialize(s); }
    void stepTo(double t) { integ_->stepTo(t); }
    const SimTK::State& state() const { return integ_->getState(); }
    long steps() const { return integ_->getNumStepsTaken(); }
    long attempted() const { return integ_->getNumStepsAttempted(); }
    long realizations() const { return integ_->getNumRealizations(); }

private:
    std::unique_ptr<SimTK::Integrator> integ_;
};

// CPU time of the calling thread, which runs the whole simulation. Unlike
// wall time it is not stretched by other threads and processes, so the time
// cap does not turn a good candidate into a failed one on a loaded machine
// (results stay independent of the thread count and of the machine's load).
double threadCpuSeconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool allFinite(const SimTK::Vector& v) {
    for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

// The coordinate a solution's initial-state key names ("trunk" is the trunk angle).
const Coordinate* findAngle(const RunnerModel& m, const std::string& key) {
    if (key == "trunk") return &m.coordinates().front();
    for (const auto& c : m.coordinates())
        if (c.isAngle && c.name == key) return &c;
    return nullptr;
}

template <class T>
void lerpInto(const std::vector<T>& a, const std::vector<T>& b, double w, std::vector<T>& out) {
    out.resize(a.size());
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) out[i] = (1 - w) * a[i] + w * b[i];
}

// The sample at time t between two recorded ones (a.t <= t <= b.t), linear
// in every quantity: the recorded steps are at most max_step (2 ms) apart, where
// linear interpolation of q is within 1e-4 rad (5e-4 over max_step_flight's 6 ms
// in flight), and linear outputs of q (a
// spring's moment) stay exactly consistent with the interpolated q. (Cubic
// Hermite q and the contact law at interpolated point motions were tried:
// they changed the errors against a tight reference by under 3 % at 2-4 ms
// steps, where the integration error dominates, and broke that consistency.)
Sample interpolateSample(const Sample& a, const Sample& b, double t) {
    const double h = b.t - a.t;
    if (h <= 0) return a;
    const double w = (t - a.t) / h;
    Sample s;
    s.t = t;
    lerpInto(a.q, b.q, w, s.q);
    lerpInto(a.u, b.u, w, s.u);
    s.comX = (1 - w) * a.comX + w * b.comX;
    s.comY = (1 - w) * a.comY + w * b.comY;
    s.comVx = (1 - w) * a.comVx + w * b.comVx;
    s.comVy = (1 - w) * a.comVy + w * b.comVy;
    lerpInto(a.footForce, b.footForce, w, s.footForce);
    for (auto m : {&Sample::excitation, &Sample::activation, &Sample::fiberLength, &Sample::fiberVelocity,
                   &Sample::tendonForce, &Sample::tendonStrain, &Sample::metabolicRate, &Sample::passive,
                   &Sample::kneeContact, &Sample::outputs})
        lerpInto(a.*m, b.*m, w, s.*m);
    return s;
}

// y at time t between two accepted steps (a.t <= t <= b.t): the cubic Hermite
// interpolant of y and ydot at both ends, third order, above the second order
// of ros2 and within its local error.
void hermiteInto(const StepPoint& a, const StepPoint& b, double t, SimTK::Vector& y) {
    const double h = b.t - a.t;
    y = a.y;
    if (h <= 0) return;
    const double x = (t - a.t) / h, x2 = x * x, x3 = x2 * x;
    const double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x, h01 = -2 * x3 + 3 * x2, h11 = x3 - x2;
    for (int i = 0; i < y.size(); ++i)
        y[i] = h00 * a.y[i] + h10 * h * a.ydot[i] + h01 * b.y[i] + h11 * h * b.ydot[i];
}

}  // namespace

double periodicInitialActivation(const Muscle& m, const ControlValues& c) {
    const double T = c.strideDuration;
    const int n = 400;
    const double h = T / n;
    // The excitation at the RK4 nodes and midpoints, t = i h / 2.
    std::vector<double> u(2 * n + 1);
    for (int i = 0; i <= 2 * n; ++i) u[i] = c.excitation(m.channel(), i * h / 2, m.phaseShift());
    // a(T) from a(0) = a0: one stride of RK4.
    auto strideMap = [&](double a) {
        for (int k = 0; k < n; ++k) {
            const double k1 = m.activationRate(u[2 * k], a);
            const double k2 = m.activationRate(u[2 * k + 1], a + h / 2 * k1);
            const double k3 = m.activationRate(u[2 * k + 1], a + h / 2 * k2);
            const double k4 = m.activationRate(u[2 * k + 2], a + h * k3);
            a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        return a;
    };
    // The periodic solution is the root of F(a0) = a(T; a0) - a0. The
    // activation ODE is linear in a (He et al. 1991), so F is affine and the
    // secant method lands on the root in one update; the loop also covers a
    // muscle whose activation law is not linear, with fixed-point steps as a
    // fallback when the secant is not defined.
    double a0 = 0;
    for (int k = 0; k < n; ++k) a0 += u[2 * k] / n;  // start from the mean excitation
    double f0 = strideMap(a0) - a0;
    double a1 = a0 + f0;
    for (int iteration = 0; iteration < 100 && std::fabs(f0) > 1e-12; ++iteration) {
        const double f1 = strideMap(a1) - a1;
        if (std::fabs(f1) <= 1e-12) return a1;
        const double slope = (f1 - f0) / (a1 - a0);
        const double next = std::isfinite(slope) && slope != 0 ? a1 - f1 / slope : a1 + f1;
        a0 = a1;
        f0 = f1;
        a1 = next;
    }
    return std::fabs(f0) <= 1e-12 ? a0 : a1;
}

StepSimulator::StepSimulator(const RunnerModel& model, SimulationSettings settings)
    : model_(model), settings_(std::move(settings)) {
    for (const auto* o : model_.outputs()) o->outputNames(outputNames_);
    // Which muscles cross each knee: their length changes with the knee angle.
    SimTK::State s = model_.defaultState();
    for (const std::string side : {"r", "l"}) {
        shank_.push_back(model_.body("shank_" + side).getMobilizedBodyIndex());
        const Coordinate& knee = model_.coordinate("knee_" + side);
        std::vector<int> crossing;
        for (std::size_t i = 0; i < model_.muscles().size(); ++i) {
            const Muscle* mu = model_.muscles()[i];
            s.updQ()[knee.q] = -0.5;
            model_.system().realize(s, SimTK::Stage::Position);
            const double l0 = mu->mtLength(s);
            s.updQ()[knee.q] = -0.6;
            model_.system().realize(s, SimTK::Stage::Position);
            if (std::fabs(mu->mtLength(s) - l0) > 1e-9) crossing.push_back(static_cast<int>(i));
        }
        s.updQ()[knee.q] = 0;
        kneeMuscles_.push_back(crossing);
    }
}

StepStatus StepSimulator::initialState(const Solution& sol, SimTK::State& s,
                                       std::string& reason) const {
    const SimTK::MultibodySystem& sys = model_.system();
    s = model_.defaultState();
    ControlValues& cv = model_.controls().upd(s);
    cv = sol.controlsFor(model_);
    s.setTime(0);
    s.updQ() = 0;
    s.updU() = 0;
    for (const auto& kv : sol.initialAnglesDeg) {
        const Coordinate* c = findAngle(model_, kv.first);
        if (c) s.updQ()[c->q] = kv.second * kDeg / c->userSign;
    }
    for (const auto& kv : sol.initialSpeedsDegPerS) {
        const Coordinate* c = findAngle(model_, kv.first);
        if (c) s.updU()[c->u] = kv.second * kDeg / c->userSign;
    }
    const Coordinate& tx = model_.coordinates()[1];
    const Coordinate& ty = model_.coordinates()[2];
    s.updU()[tx.u] = sol.initialVx;
    s.updU()[ty.u] = sol.initialVy;
    if (!allFinite(s.getQ()) || !allFinite(s.getU())) {
        reason = "non-finite initial angle or speed";
        return StepStatus::InvalidInitialState;
    }
    // Place the trunk so that the right foot's lowest point touches the ground.
    sys.realize(s, SimTK::Stage::Position);
    const FootGroundContact* right = model_.foot("r");
    const FootGroundContact* left = model_.foot("l");
    if (right) {
        s.updQ()[ty.q] = -right->lowestPointHeight(s);
        sys.realize(s, SimTK::Stage::Position);
    }
    if (left && left->lowestPointHeight(s) < -1e-9) {
        reason = "the left foot is below the ground at right heel-strike";
        return StepStatus::InvalidInitialState;
    }
    // Activations: periodic solution of the activation ODE; CC lengths isometric.
    const ControlValues& controls = model_.controls().get(s);
    for (const Muscle* m : model_.muscles()) m->setActivation(s, periodicInitialActivation(*m, controls));
    sys.realize(s, SimTK::Stage::Position);
    for (const Muscle* m : model_.muscles()) {
        const double a = m->activation(s);
        const double lce = m->isometricFiberLength(s, a);
        if (!std::isfinite(lce)) {
            reason = "muscle " + m->name() + " has no isometric equilibrium at the initial state";
            return StepStatus::InvalidInitialState;
        }
        m->setFiberLength(s, lce);
    }
    sys.realize(s, SimTK::Stage::Dynamics);
    if (!allFinite(s.getY())) {
        reason = "non-finite initial state";
        return StepStatus::InvalidInitialState;
    }
    return StepStatus::Ok;
}

void StepSimulator::record(const SimTK::State& s, Detail detail, Sample& out) const {
    const SimTK::MultibodySystem& sys = model_.system();
    const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
    out.t = s.getTime();
    out.q.assign(&s.getQ()[0], &s.getQ()[0] + s.getNQ());
    out.u.assign(&s.getU()[0], &s.getU()[0] + s.getNU());
    // The mass-weighted sum over the bodies, from their cached poses and
    // velocities: Simbody's calcSystemMassCenter{Location,Velocity}InGround
    // give the same sums at about ten times the cost (20 k instructions a
    // record with Debian's checked build).
    SimTK::Vec3 com(0), vcom(0);
    double mass = 0;
    const int nb = matter.getNumBodies();
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        const SimTK::MassProperties& mp = body.getBodyMassProperties(s);
        const double m = mp.getMass();
        if (m == 0) continue;
        const SimTK::Transform& X_GB = body.getBodyTransform(s);
        const SimTK::SpatialVec& V_GB = body.getBodyVelocity(s);
        const SimTK::Vec3 r = X_GB.R() * mp.getMassCenter();  // body origin -> mass center, in ground
        com += m * (X_GB.p() + r);
        vcom += m * (V_GB[1] + SimTK::cross(V_GB[0], r));
        mass += m;
    }
    if (mass > 0) {
        com /= mass;
        vcom /= mass;
    }
    out.comX = com[0];
    out.comY = com[1];
    out.comVx = vcom[0];
    out.comVy = vcom[1];
    out.footForce.clear();
    for (const auto* f : model_.feet()) out.footForce.push_back(f->force(s));
    const std::size_t nm = model_.muscles().size();
    for (auto* v : {&out.excitation, &out.activation, &out.fiberLength, &out.fiberVelocity,
                    &out.tendonForce, &out.tendonStrain, &out.metabolicRate})
        v->resize(nm);
    for (std::size_t i = 0; i < nm; ++i) {
        const MuscleSample m = model_.muscles()[i]->sample(s);
        out.excitation[i] = m.excitation;
        out.activation[i] = m.activation;
        out.fiberLength[i] = m.fiberLength;
        out.fiberVelocity[i] = m.fiberVelocity;
        out.tendonForce[i] = m.tendonForce;
        out.tendonStrain[i] = m.tendonStrain;
        out.metabolicRate[i] = m.metabolicRate;
    }
    out.passive.clear();
    for (const auto* p : model_.passiveElements()) p->passiveMoments(s, out.passive);
    out.kneeContact.clear();
    out.outputs.clear();
    if (detail == Detail::Full) {
        for (const auto* o : model_.outputs()) o->outputValues(s, out.outputs);
        sys.realize(s, SimTK::Stage::Acceleration);
        SimTK::Vector_<SimTK::SpatialVec> reactions;
        matter.calcMobilizerReactionForces(s, reactions);
        for (std::size_t side = 0; side < shank_.size(); ++side) {
            const auto& shank = matter.getMobilizedBody(shank_[side]);
            // Reaction of the thigh on the shank at the knee, and the shank axis (ankle -> knee).
            const SimTK::Vec3 force = reactions[shank_[side]][1];
            const SimTK::Vec3 axis = shank.getBodyRotation(s) * SimTK::Vec3(0, 1, 0);
            double compression = -SimTK::dot(force, axis);
            // Muscles crossing the knee act as generalized forces in this model;
            // their tension presses the joint together along the shank.
            for (int i : kneeMuscles_[side]) compression += out.tendonForce[i];
            out.kneeContact.push_back(compression);
        }
    }
}

void StepSimulator::realizeRows(const std::vector<StepPoint>& points, StepResult& r) const {
    if (points.empty()) return;
    // A working copy of the integrator's state (its discrete variables, the
    // controls, do not change during a step), set to each row's time and y.
    SimTK::State st = r.initialState;
    std::size_t j = 0;
    r.realized.reserve(r.samples.size());
    for (const Sample& row : r.samples) {
        while (j + 1 < points.size() && points[j + 1].t < row.t) ++j;
        st.setTime(row.t);
        if (j + 1 >= points.size() || std::fabs(points[j].t - row.t) < 1e-12)
            st.updY() = points[j].y;
        else
            hermiteInto(points[j], points[j + 1], row.t, st.updY());
        model_.system().realize(st, SimTK::Stage::Dynamics);
        r.realized.emplace_back();
        record(st, Detail::Full, r.realized.back());
    }
}

StepResult StepSimulator::simulate(const Solution& sol, Detail detail) const {
    SimTK::State s;
    std::string reason;
    StepStatus status = StepStatus::Ok;
    try {
        status = initialState(sol, s, reason);
    } catch (const InputError&) {
        throw;  // excitations that do not match the model: the user's to fix
    } catch (const std::exception& e) {
        // Simbody refusing to realize a pose or parameter set (it throws on
        // NaN and on violated invariants) is a failed candidate, not a crash.
        status = StepStatus::InvalidInitialState;
        reason = std::string("the initial state cannot be realized: ") + e.what();
        const auto nl = reason.find('\n');
        if (nl != std::string::npos) reason = reason.substr(0, nl);
    }
    const double T = sol.strideDuration;
    const double target = settings_.fullStride ? T : T / 2;
    if (status != StepStatus::Ok) {
        StepResult r;
        r.status = status;
        r.reason = reason;
        r.initialState = s;
        r.finalState = s;
        r.targetTime = target;
        return r;
    }
    StepResult r = simulateFrom(s, target, detail);
    if (r.ok() && !model_.feet().empty()) {
        // A step that never lands: no sample with a foot's vertical force at
        // the contact threshold.
        const double threshold = settings_.contactThresholdBW * model_.bodyWeight();
        bool landed = false;
        for (const Sample& sample : r.samples)
            for (const auto& f : sample.footForce) landed = landed || f[1] >= threshold;
        if (!landed) {
            r.status = StepStatus::NoGroundContact;
            r.reason = "no foot touched the ground during the step (vertical force below " +
                       std::to_string(settings_.contactThresholdBW) + " BW throughout)";
        }
    }
    return r;
}

StepResult StepSimulator::simulateFrom(const SimTK::State& initial, double duration,
                                       Detail detail) const {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const double cpuStart = threadCpuSeconds();
    StepResult r;
    SimTK::State s = initial;
    r.initialState = s;
    r.finalState = s;
    r.targetTime = s.getTime() + duration;

    const SimTK::MultibodySystem& sys = model_.system();
    const double t0 = s.getTime();
    const double wanted = std::ceil(duration / settings_.sampleInterval - 1e-9) + 1;
    if (!(wanted <= kMaxSamplesPerRun))  // (also NaN) the bounds of the settings keep runs below it
        throw std::runtime_error("a simulation of " + std::to_string(duration) + " s at sample_interval " +
                                 std::to_string(settings_.sampleInterval) + " s would keep more than " +
                                 std::to_string(static_cast<long>(kMaxSamplesPerRun)) + " samples");
    const int nSamples = std::max(2, static_cast<int>(wanted));
    r.samples.reserve(nSamples);

    const Coordinate& rot = model_.coordinates()[0];
    const Coordinate& ty = model_.coordinates()[2];
    auto check = [&](const SimTK::State& st) -> bool {
        if (!allFinite(st.getY())) {
            r.status = StepStatus::NonFinite;
            r.reason = "non-finite state at t = " + std::to_string(st.getTime());
            return false;
        }
        const double height = st.getQ()[ty.q];
        const double tilt = std::fabs(st.getQ()[rot.q]) / kDeg;
        if (height < settings_.minHipHeight || tilt > settings_.maxTrunkTiltDeg) {
            r.status = StepStatus::Fell;
            r.reason = height < settings_.minHipHeight ? "hip height below the fall limit"
                                                       : "trunk tilt beyond the fall limit";
            return false;
        }
        return true;
    };
    // The step and CPU-time caps that bound every simulation, whatever the integrator.
    auto withinCaps = [&](long steps) -> bool {
        if (steps > settings_.maxSteps) {
            r.status = StepStatus::StepLimit;
            r.reason = "more than " + std::to_string(settings_.maxSteps) + " integrator steps";
            return false;
        }
        if (threadCpuSeconds() - cpuStart > settings_.maxCpuSeconds) {
            r.status = StepStatus::StepLimit;
            char cap[64];
            std::snprintf(cap, sizeof cap, "CPU-time cap of %g s", settings_.maxCpuSeconds);
            r.reason = cap;
            return false;
        }
        return true;
    };
    // An integrator's exception is a reported status; its first line is the reason.
    auto integratorFailed = [&](const std::exception& e) {
        r.status = StepStatus::IntegratorFailed;
        r.reason = e.what();
        const auto nl = r.reason.find('\n');
        if (nl != std::string::npos) r.reason = r.reason.substr(0, nl);
    };

    if (const WMethod* method = wMethodNamed(settings_.integrator)) {
        // Steps longer than the output grid: record at every accepted step
        // (the state is realized there anyway) and interpolate onto the grid.
        Ros2Integrator::Options o;
        o.accuracy = settings_.accuracy;
        o.maxStep = settings_.maxStep;
        o.method = method;
        o.smoothJacobianMaxAge = settings_.smoothJacobianSteps;
        const int fixedSteps = settings_.fixedSteps;
        if (fixedSteps > 0) {
            o.kinkHalfWidth = 0.05;
            o.smoothJacobianMaxAge = 1;  // no reuse that depends on the path's history
        }
        Ros2Integrator ros2(model_, o);
        // In flight the equations are smooth (no contact), so a longer step
        // bound may apply there; a foot counts as clear when none of its
        // points carries force or could reach the ground within two long
        // steps at its present descent speed (with 5 mm to spare).
        const double flightStep = std::max(settings_.maxStep, settings_.maxStepFlight);
        std::vector<ContactPointMotion> motions;
        auto feetClear = [&](const SimTK::State& st) {
            for (const FootGroundContact* foot : model_.feet()) {
                foot->pointMotions(st, motions);
                if (motions.empty()) return false;  // a foot that does not say
                for (const ContactPointMotion& p : motions)
                    if (p.position[1] + 2 * flightStep * std::min(0.0, p.velocity[1]) < 0.005) return false;
            }
            return true;
        };
        std::vector<Sample> recorded;
        std::vector<StepPoint> points;  // Detail::Full: y and ydot at every accepted step
        auto keepPoint = [&](const SimTK::State& st) {
            if (detail == Detail::Full) points.push_back({st.getTime(), st.getY(), st.getYDot()});
        };
        try {
            ros2.initialize(s);
            recorded.emplace_back();
            record(ros2.state(), detail, recorded.back());
            keepPoint(ros2.state());
            const double tStart = ros2.time();
            for (int k = 1; k <= fixedSteps; ++k) {
                const double tk = k == fixedSteps ? r.targetTime : tStart + (r.targetTime - tStart) * k / fixedSteps;
                ros2.fixedStepTo(tk);
                if (!withinCaps(ros2.stepsTaken())) break;
                if (!check(ros2.state())) break;
                recorded.emplace_back();
                record(ros2.state(), detail, recorded.back());
                keepPoint(ros2.state());
            }
            while (fixedSteps == 0 && ros2.time() < r.targetTime - 1e-12) {
                if (flightStep > settings_.maxStep)
                    ros2.setMaxStep(feetClear(ros2.state()) ? flightStep : settings_.maxStep);
                ros2.step(r.targetTime);
                if (!withinCaps(ros2.stepsTaken())) break;
                if (!check(ros2.state())) break;
                recorded.emplace_back();
                record(ros2.state(), detail, recorded.back());
                keepPoint(ros2.state());
            }
        } catch (const std::exception& e) {
            integratorFailed(e);
        }
        // Onto the grid t0 + k dt, up to the last recorded time.
        const double tLast = recorded.back().t;
        std::size_t j = 0;
        for (int k = 0; k < nSamples; ++k) {
            const double tk = k == nSamples - 1 ? r.targetTime : t0 + k * settings_.sampleInterval;
            if (tk > tLast + 1e-12) break;
            while (j + 1 < recorded.size() && recorded[j + 1].t < tk) ++j;
            if (j + 1 >= recorded.size() || std::fabs(recorded[j].t - tk) < 1e-12)
                r.samples.push_back(recorded[j]);
            else
                r.samples.push_back(interpolateSample(recorded[j], recorded[j + 1], tk));
            r.samples.back().t = tk;
        }
        if (detail == Detail::Full) {
            try {
                realizeRows(points, r);
            } catch (const std::exception&) {
                // A row Simbody refuses to realize (it cannot happen between two
                // finite, accepted states): the files keep the interpolated rows.
                r.realized.clear();
            }
        }
        r.endTime = ros2.time();
        r.finalState = ros2.state();
        r.integratorSteps = ros2.stepsTaken();
        r.realizations = ros2.realizations();
        r.stepsAttempted = ros2.stepsAttempted();
        r.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        return r;
    }

    if (settings_.fixedSteps > 0) {
        r.status = StepStatus::IntegratorFailed;
        r.reason = "fixed_steps needs the ros2 or ros34pw2 integrator, not " + settings_.integrator;
        return r;
    }
    auto integ = std::make_unique<SimbodyStepper>(sys, settings_, r.targetTime);
    try {
        integ->initialize(s);
        {
            const SimTK::State& st = integ->state();
            sys.realize(st, SimTK::Stage::Dynamics);
            r.samples.emplace_back();
            record(st, detail, r.samples.back());
        }
        for (int k = 1; k < nSamples; ++k) {
            const double tk = k == nSamples - 1 ? r.targetTime : t0 + k * settings_.sampleInterval;
            while (integ->state().getTime() < tk * (1 - 1e-14)) {
                integ->stepTo(tk);
                if (!withinCaps(integ->steps())) break;
                if (!check(integ->state())) break;
            }
            if (r.status != StepStatus::Ok) break;
            const SimTK::State& st = integ->state();
            sys.realize(st, SimTK::Stage::Dynamics);
            r.samples.emplace_back();
            record(st, detail, r.samples.back());
        }
    } catch (const std::exception& e) {
        integratorFailed(e);
    }
    r.endTime = integ->state().getTime();
    r.finalState = integ->state();
    r.integratorSteps = integ->steps();
    r.realizations = integ->realizations();
    r.stepsAttempted = integ->attempted();
    r.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
}

}  // namespace stride
