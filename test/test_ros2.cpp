// The linearly implicit integrator (simulate/ros2_integrator.h) and the
// derivatives it is built from:
// - each plain law's derivative equals its finite difference (contact law,
//   activation ODE, path curvature);
// - the blocks of the integrator's J equal the finite-difference Jacobian of the
//   equations of motion of the whole runner (J_uu = dudot/du, J_uz, J_zq, the
//   diagonal of J_zz), in stance, where contact makes them stiff;
// - ROS2 is second order (halving h quarters the error) for the J it is given;
// - the implicit terms are what make 1 ms steps stable: without them the same
//   method with the same steps blows up;
// - the W-methods' coefficient tables: on y' = lambda (y - g(t)) + g'(t) ROS2
//   converges at order 2 and ROS34PW2 at order 3, for the exact J and for a
//   wrong one; stiff, ROS34PW2 (stiffly accurate) stays accurate where ROS2's
//   error is first order;
// - ROS34PW2 on the runner: its errors against a tight reference fall as its
//   steps shrink, faster than ROS2's;
// - the shipped default meets the accuracy bars of the speed issue against a
//   tight RK-Merson reference (0.5 deg, 0.02 BW, 0.5 %);
// - the samples between steps converge to a tight reference as max_step
//   shrinks; max_step_flight changes nothing until both feet are clear.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "contact/contact_law.h"
#include "musclemodel/hill_physics.h"
#include "musclemodel/muscle_path.h"
#include "simulate/compare.h"
#include "simulate/ros2_integrator.h"
#include "simulate/run.h"
#include "simulate/step.h"
#include "simulate/w_method.h"
#include "model_fixture.h"
#include "synthetic_step.h"
#include "test_muscle_support.h"

using namespace stride;
using namespace stride::testing;

namespace {

// The shipped running solution (it has stance, flight and both feet loaded).
Solution runningSolution() { return Solution::loadFile(sourcePath("models/runner2d_running.yaml")); }

// The state `t` seconds into the step of the running solution, from a tight RK-Merson run.
SimTK::State stateAt(const RunnerModel& m, double t) {
    StepSimulator sim(m, settingsFor(m, {}));
    SimTK::State s;
    std::string why;
    EXPECT_EQ(sim.initialState(runningSolution(), s, why), StepStatus::Ok) << why;
    SimTK::RungeKuttaMersonIntegrator integ(m.system());
    integ.setAccuracy(1e-7);
    integ.setFinalTime(t);
    integ.initialize(s);
    while (integ.getTime() < t - 1e-12) integ.stepTo(t);
    SimTK::State out = integ.getState();
    m.system().realize(out, SimTK::Stage::Acceleration);
    return out;
}

// Central-difference Jacobian of ydot = (qdot, udot, zdot) at s.
std::vector<std::vector<double>> finiteDifferenceJacobian(const RunnerModel& m, const SimTK::State& s) {
    const int n = s.getNY();
    std::vector<std::vector<double>> J(n, std::vector<double>(n));
    SimTK::State a = s;
    const SimTK::Vector y0 = s.getY();
    for (int j = 0; j < n; ++j) {
        const double h = 1e-7 * std::max(1.0, std::fabs(y0[j]));
        a.updY() = y0;
        a.updY()[j] += h;
        m.system().realize(a, SimTK::Stage::Acceleration);
        const SimTK::Vector fp = a.getYDot();
        a.updY() = y0;
        a.updY()[j] -= h;
        m.system().realize(a, SimTK::Stage::Acceleration);
        const SimTK::Vector fm = a.getYDot();
        for (int i = 0; i < n; ++i) J[i][j] = (fp[i] - fm[i]) / (2 * h);
    }
    return J;
}

}  // namespace

TEST(ContactLawJacobian, EqualsFiniteDifferences) {
    ContactLawParameters law;
    law.stiffness = 5e7;
    law.exponent = 3;
    law.damping = 0.85;
    law.friction = 0.8;
    law.frictionVelocity = 0.05;
    for (const ContactPointKinematics p : {ContactPointKinematics{0.1, -0.004, 0.02, -0.3},
                                           ContactPointKinematics{0.0, -0.010, -0.2, 0.5},
                                           ContactPointKinematics{0.3, -0.002, 0.0, 0.0}}) {
        const ContactPointJacobian j = contactPointJacobian(law, p);
        auto force = [&](ContactPointKinematics k, int comp) {
            const ContactPointForce f = contactPointForce(law, k);
            return comp == 0 ? f.fx : f.fy;
        };
        for (int comp = 0; comp < 2; ++comp) {
            const double h = 1e-7;
            auto d = [&](double ContactPointKinematics::*v) {
                ContactPointKinematics a = p, b = p;
                a.*v += h;
                b.*v -= h;
                return (force(a, comp) - force(b, comp)) / (2 * h);
            };
            const double scale = 1e-6 * std::max(1.0, std::fabs(d(&ContactPointKinematics::y)));
            EXPECT_NEAR(j.dPosition[comp][0], d(&ContactPointKinematics::x), scale);
            EXPECT_NEAR(j.dPosition[comp][1], d(&ContactPointKinematics::y), scale);
            EXPECT_NEAR(j.dVelocity[comp][0], d(&ContactPointKinematics::xdot), scale);
            EXPECT_NEAR(j.dVelocity[comp][1], d(&ContactPointKinematics::ydot), scale);
        }
    }
    // Out of contact: no force, no derivative.
    const ContactPointJacobian free = contactPointJacobian(law, {0, 0.01, 1, -1});
    EXPECT_EQ(free.dPosition[1][1], 0.0);
    EXPECT_EQ(free.dVelocity[0][0], 0.0);
}

TEST(MuscleJacobians, ActivationSlopeAndPathCurvatureEqualFiniteDifferences) {
    const auto def = shippedMuscle("GAS");
    for (double u : {0.0, 0.3, 1.0}) {
        const double a = 0.2, h = 1e-6;
        const double fd = (hill::activationRate(def.parameters, u, a + h) -
                           hill::activationRate(def.parameters, u, a - h)) / (2 * h);
        EXPECT_NEAR(hill::activationRateSlope(def.parameters, u), fd, 1e-6);
    }
    const hill::MusclePathPolynomial& path = def.path;  // two joints: knee and ankle
    ASSERT_EQ(path.numCoordinates(), 2);
    double H[2][2];
    path.hessian(H);
    const double t[2] = {0.4, -0.1}, h = 1e-5;
    for (int k = 0; k < 2; ++k) {
        double tp[2] = {t[0], t[1]}, tm[2] = {t[0], t[1]}, gp[2], gm[2];
        tp[k] += h;
        tm[k] -= h;
        path.lengthAndGradient(tp, gp);
        path.lengthAndGradient(tm, gm);
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(H[j][k], (gp[j] - gm[j]) / (2 * h), 1e-8);
    }
}

namespace {

// The integrator's J of model `m` against the finite-difference Jacobian of
// the whole runner in stance (right foot loaded), block by block.
void expectJacobianBlocksEqualFiniteDifferences(const RunnerModel& m) {
    const SimTK::State s = stateAt(m, 0.05);
    ASSERT_GT(m.foot("r")->force(s)[1], 0.5 * m.bodyWeight());
    const int nq = s.getNQ(), nu = s.getNU(), nz = s.getNZ();
    ImplicitJacobians j;
    collectImplicitJacobians(m, s, j);
    SimTK::Matrix M;
    m.matter().calcM(s, M);
    const SimTK::Matrix Minv = M.invert();
    const auto fd = finiteDifferenceJacobian(m, s);

    // J_uu = M^-1 dQ/du: every velocity-dependent force is described (damping,
    // contact damping and friction); only the small gyroscopic terms are not.
    double maxUU = 0;
    for (int i = 0; i < nu; ++i)
        for (int k = 0; k < nu; ++k) maxUU = std::max(maxUU, std::fabs(fd[nq + i][nq + k]));
    ASSERT_GT(maxUU, 5e3);  // stiff: the reason for the implicit method
    for (int i = 0; i < nu; ++i)
        for (int k = 0; k < nu; ++k) {
            double v = 0;
            for (int l = 0; l < nu; ++l) v += Minv(i, l) * j.dQdu(l, k);
            EXPECT_NEAR(v, fd[nq + i][nq + k], 0.01 * maxUU) << "J_uu(" << i << "," << k << ")";
        }
    // J_uz = M^-1 dQ/dz: the tendon forces' dependence on L_CE (exact), or on
    // the activation where the CC length is algebraic.
    for (int i = 0; i < nu; ++i)
        for (int z = 0; z < nz; ++z) {
            double v = 0;
            for (int l = 0; l < nu; ++l) v += Minv(i, l) * j.dQdz(l, z);
            const double ref = fd[nq + i][nq + nu + z];
            EXPECT_NEAR(v, ref, 1e-4 * std::max(1.0, std::fabs(ref)) + 1e-3) << "J_uz(" << i << "," << z << ")";
        }
    // J_zq: dL_CE/dt through L_MT(q); J_zz: the diagonal.
    for (int z = 0; z < nz; ++z) {
        for (int k = 0; k < nq; ++k) {
            const double ref = fd[nq + nu + z][k];
            EXPECT_NEAR(j.dzdotDq(z, k), ref, 1e-4 * std::max(1.0, std::fabs(ref))) << "J_zq(" << z << "," << k << ")";
        }
        const double ref = fd[nq + nu + z][nq + nu + z];
        EXPECT_NEAR(j.dzdotDz[z], ref, 1e-4 * std::max(1.0, std::fabs(ref))) << "J_zz(" << z << ")";
    }
}

}  // namespace

TEST(Ros2Jacobian, BlocksEqualTheFiniteDifferenceJacobianOfTheRunner) {
    expectJacobianBlocksEqualFiniteDifferences(sharedModel());
}

// The same for each removal-study option of the muscles (study 2): the CC
// without force-velocity, a = u, no force-length, a rigid SEC.
TEST(Ros2Jacobian, BlocksStayExactForEachMuscleRemovalOption) {
    for (const char* option : {"force_velocity", "activation_dynamics", "force_length", "elastic_sec"}) {
        SCOPED_TRACE(option);
        const std::string key = std::string(option) + ":";
        const Config file = Config::loadString(
            modelTextWith(key + " true", key + " false"), defaultModelPath());
        const auto m = RunnerModel::build(file);
        expectJacobianBlocksEqualFiniteDifferences(*m);
    }
}

namespace {

// The global error at t = 1 of `method` with N fixed steps on the
// Prothero-Robinson problem y' = lambda (y - g) + g', g = sin(t) + t^2 / 2,
// y(0) = g(0) (solution g), with W = 1 - gamma h jacobian.
double linearProblemError(const WMethod& method, double lambda, double jacobian, int N) {
    auto g = [](double t) { return std::sin(t) + 0.5 * t * t; };
    auto gdot = [](double t) { return std::cos(t) + t; };
    const double h = 1.0 / N;
    double y = g(0);
    double k[kMaxWMethodStages], stage, fStage, y1, err;
    double* kp[kMaxWMethodStages];
    for (int i = 0; i < kMaxWMethodStages; ++i) kp[i] = &k[i];
    for (int n = 0; n < N; ++n) {
        const double t0 = n * h;
        auto f = [&](double alpha, const double* yy, double* out) {
            const double t = t0 + alpha * h;
            *out = lambda * (*yy - g(t)) + gdot(t);
        };
        auto solve = [&](const double* r, double* kk) { *kk = *r / (1 - method.gamma * h * jacobian); };
        const double f0 = lambda * (y - g(t0)) + gdot(t0);
        wMethodStep(method, 1, h, &y, &f0, f, solve, kp, &stage, &fStage, &y1, &err);
        y = y1;
    }
    return std::fabs(y - g(1.0));
}

// log2 of the error ratio between N and 2N steps.
double observedOrder(const WMethod& method, double lambda, double jacobian, int N) {
    return std::log2(linearProblemError(method, lambda, jacobian, N) /
                     linearProblemError(method, lambda, jacobian, 2 * N));
}

}  // namespace

TEST(WMethods, ConvergeAtTheirOrderOnALinearProblemForAnyJacobian) {
    ASSERT_EQ(wMethodNamed("ros2"), &ros2Method());
    ASSERT_EQ(wMethodNamed("ros34pw2"), &ros34pw2Method());
    EXPECT_EQ(wMethodNamed("ros3"), nullptr);
    for (const WMethod* m : {&ros2Method(), &ros34pw2Method()}) {
        SCOPED_TRACE(m->name);
        // h |lambda| <= 0.025: the non-stiff regime, where the classical order
        // shows; the exact J, and J = 0 and 3 lambda (a W-method's order
        // holds for any J).
        for (const double jacobian : {-2.0, 0.0, -6.0}) {
            const double p = observedOrder(*m, -2.0, jacobian, 80);
            EXPECT_NEAR(p, m->order, 0.25) << "J = " << jacobian;
        }
    }
    // Stiff (h |lambda| = 1e3-1e4, exact J). ROS2's error does not fall with
    // |lambda|: it is first order (the order reduction seen in stance).
    // ROS34PW2 is stiffly accurate: y1 is its last stage, whose error is
    // O(h^2 / |lambda|), far smaller.
    const double lambda = -1e5;
    const double pRos2 = observedOrder(ros2Method(), lambda, lambda, 20);
    EXPECT_NEAR(pRos2, 1.0, 0.2);
    for (const int N : {20, 40})
        EXPECT_LT(linearProblemError(ros34pw2Method(), lambda, lambda, N),
                  1e-3 * linearProblemError(ros2Method(), lambda, lambda, N)) << N;
}

TEST(WMethods, Ros34pw2EmbeddedEstimateIsSecondOrderAccurate) {
    // One step from the solution: the local error of y1 is O(h^4) and the
    // estimate (y1 minus the order-2 solution) O(h^3).
    const WMethod& m = ros34pw2Method();
    auto g = [](double t) { return std::exp(t); };
    double est[2];
    for (int i = 0; i < 2; ++i) {
        const double h = i == 0 ? 0.1 : 0.05;
        double y = g(0), k[kMaxWMethodStages], stage, fStage, y1, err;
        double* kp[kMaxWMethodStages];
        for (int s = 0; s < kMaxWMethodStages; ++s) kp[s] = &k[s];
        auto f = [](double, const double* yy, double* out) { *out = *yy; };  // y' = y
        auto solve = [&](const double* r, double* kk) { *kk = *r / (1 - m.gamma * h * 0.5); };
        const double f0 = y;
        wMethodStep(m, 1, h, &y, &f0, f, solve, kp, &stage, &fStage, &y1, &err);
        est[i] = std::fabs(err);
        EXPECT_LT(std::fabs(y1 - g(h)), 0.2 * est[i]) << h;  // the estimate bounds y1's error
    }
    EXPECT_NEAR(std::log2(est[0] / est[1]), 3.0, 0.3);
}

namespace {

// The shipped running solution's initial state and, from it, the state at T by
// RK-Merson at 1e-10 (the reference the fixed-step errors are measured from).
bool stanceReference(const RunnerModel& m, double T, SimTK::State& s0, SimTK::Vector& yRef, std::string& why) {
    StepSimulator sim(m, settingsFor(m, {}));
    if (sim.initialState(runningSolution(), s0, why) != StepStatus::Ok) return false;
    SimTK::RungeKuttaMersonIntegrator ref(m.system());
    ref.setAccuracy(1e-10);
    ref.setFinalTime(T);
    ref.initialize(s0);
    while (ref.getTime() < T - 1e-12) ref.stepTo(T);
    yRef = ref.getState().getY();
    return true;
}

// Max |q - q_ref| after integrating [0, T] with fixed steps h.
double fixedStepError(const RunnerModel& m, const SimTK::State& s0, const SimTK::Vector& yRef, double T,
                      double h, bool useJacobian, bool* failed = nullptr, int smoothJacobianSteps = 1,
                      long* smoothBuilds = nullptr, long* steps = nullptr) {
    Ros2Integrator::Options o;
    o.accuracy = 1e10;  // accept every step: fixed steps of h
    o.maxStep = h;
    o.useJacobian = useJacobian;
    o.smoothJacobianMaxAge = smoothJacobianSteps;
    Ros2Integrator integ(m, o);
    integ.initialize(s0);
    double err = 0;
    try {
        for (int k = 1; k <= static_cast<int>(std::lround(T / h)); ++k) integ.stepTo(k * h);
        const SimTK::Vector& y = integ.state().getY();
        for (int i = 0; i < s0.getNQ(); ++i) err = std::max(err, std::fabs(y[i] - yRef[i]));
        if (!std::isfinite(err)) err = INFINITY;
    } catch (const std::exception&) {
        err = INFINITY;
    }
    if (failed) *failed = !std::isfinite(err);
    if (smoothBuilds) *smoothBuilds = integ.smoothJacobianBuilds();
    if (steps) *steps = integ.stepsTaken();
    return err;
}

}  // namespace

TEST(Ros2Integrator, SecondOrderAndStableAtMillisecondStepsOnlyWithItsImplicitTerms) {
    const RunnerModel& m = sharedModel();
    const double T = 0.02;  // heel-strike into stance
    SimTK::State s0;
    SimTK::Vector yRef;
    std::string why;
    ASSERT_TRUE(stanceReference(m, T, s0, yRef, why)) << why;

    // Order 2: with steps that resolve the fastest modes (h |lambda| < 1),
    // halving h divides the error by about 4. At 1 ms the stiff modes have
    // h |lambda| ~ 10-30 and the observed order drops towards 1 (the usual
    // order reduction of Rosenbrock methods), but the error stays small.
    const double e1 = fixedStepError(m, s0, yRef, T, 1e-3, true);
    const double f1 = fixedStepError(m, s0, yRef, T, 2e-5, true);
    const double f2 = fixedStepError(m, s0, yRef, T, 1e-5, true);
    EXPECT_LT(e1, 1e-2);  // rad or m, after 20 steps of stance
    EXPECT_GT(f1 / f2, 3.0) << f1 << " " << f2;
    EXPECT_LT(f1 / f2, 5.0) << f1 << " " << f2;
    // The same two-stage method with J = 0 (Heun's) at 1 ms: the contact and
    // MTP damping modes (1e4 1/s) are far outside its stability region.
    bool explicitFailed = false;
    const double eExplicit = fixedStepError(m, s0, yRef, T, 1e-3, false, &explicitFailed);
    EXPECT_TRUE(explicitFailed || eExplicit > 100 * e1) << eExplicit << " vs " << e1;
}

// A W-method keeps its order with any J: reusing the smooth terms (muscles,
// joints) for N steps, with the contact terms rebuilt at every step, leaves
// ros2 second order where the steps resolve the fast modes, and stable at
// 1 ms through heel-strike (about as accurate for N = 4), even when the smooth
// terms are never rebuilt after the first step. The smooth terms are built once
// per N accepted steps (no rejections at fixed steps).
TEST(Ros2Integrator, StaysSecondOrderWhenItReusesTheSmoothJacobianTerms) {
    const RunnerModel& m = sharedModel();
    const double T = 0.02;  // heel-strike into stance
    SimTK::State s0;
    SimTK::Vector yRef;
    std::string why;
    ASSERT_TRUE(stanceReference(m, T, s0, yRef, why)) << why;

    const double fresh = fixedStepError(m, s0, yRef, T, 1e-3, true);
    for (int n : {4, 1000}) {
        bool failed = false;
        long builds = 0, steps = 0;
        const double e1 = fixedStepError(m, s0, yRef, T, 1e-3, true, &failed, n, &builds, &steps);
        ASSERT_FALSE(failed) << "N = " << n;
        EXPECT_EQ(builds, (steps + n - 1) / n) << "N = " << n;
        // Measured at 1 ms: 5.6e-3 fresh, N = 4 within 2x, never rebuilt 1.3e-2.
        EXPECT_LT(e1, (n == 4 ? 2 : 4) * fresh) << "N = " << n << ": " << e1 << " vs " << fresh;
        const double f1 = fixedStepError(m, s0, yRef, T, 2e-5, true, nullptr, n);
        const double f2 = fixedStepError(m, s0, yRef, T, 1e-5, true, nullptr, n);
        EXPECT_GT(f1 / f2, 3.0) << "N = " << n << ": " << f1 << " " << f2;
        EXPECT_LT(f1 / f2, 5.0) << "N = " << n << ": " << f1 << " " << f2;
    }
}

// The speed issue's accuracy bars, on the shipped solution with the model
// file's default (ros2), against RK-Merson at 1e-7.
TEST(Ros2Integrator, ShippedDefaultMeetsTheAccuracyBarsAgainstATightReference) {
    const RunnerModel& m = sharedModel();
    const Solution sol = runningSolution();
    const SimulationSettings fast = settingsFor(m, {});
    ASSERT_EQ(fast.integrator, "ros2");
    SimulateOptions tight;
    tight.integrator = "rk_merson";
    tight.accuracy = 1e-7;
    StepSimulator a(m, fast), b(m, settingsFor(m, tight));
    const StepResult ra = a.simulate(sol), rb = b.simulate(sol);
    ASSERT_TRUE(ra.ok()) << ra.reason;
    ASSERT_TRUE(rb.ok()) << rb.reason;
    const StrideTable ta = buildStrideTable(m, ra, sol.strideDuration, false);
    const StrideTable tb = buildStrideTable(m, rb, sol.strideDuration, false);
    const Measures ma = computeMeasures(m, ra, sol.strideDuration, false, ta, {});
    const Measures mb = computeMeasures(m, rb, sol.strideDuration, false, tb, {});
    const StrideDifference d = compareStrides(ta, ma, tb, mb);
    EXPECT_LT(d.maxAngleRmsDeg, 0.5) << d.worstAngle;
    EXPECT_LT(d.maxGrfRmsBW, 0.02) << d.worstGrf;
    EXPECT_LT(d.speedRelative, 0.005);
    EXPECT_LT(d.strideLengthRelative, 0.005);
    EXPECT_LT(d.cotRelative, 0.005);
    // And it is the cheaper one: fewer derivative evaluations by far.
    EXPECT_LT(4 * ra.realizations, rb.realizations);
}

// The points' motions a foot reports (what the flight step bound reads) are
// its contact points': the lowest is lowestPointHeight, and a loaded foot has
// a point below the ground.
TEST(FootContactPointMotions, AreItsContactPoints) {
    const RunnerModel& m = sharedModel();
    const SimTK::State s = stateAt(m, 0.03);  // right foot in stance
    for (const FootGroundContact* foot : m.feet()) {
        std::vector<ContactPointMotion> points;
        foot->pointMotions(s, points);
        ASSERT_EQ(static_cast<int>(points.size()), foot->numPoints());
        double lowest = INFINITY;
        for (const auto& p : points) lowest = std::min(lowest, p.position[1]);
        EXPECT_EQ(lowest, foot->lowestPointHeight(s)) << foot->side();
        if (foot->force(s)[1] > 0) EXPECT_LT(lowest, 0.0) << foot->side();
    }
}

// max_step_flight: until the first step at which both feet are clear of the
// ground the steps are those of max_step alone (the samples are identical);
// after it, fewer steps; and the shipped step still meets the bars (the test
// above runs the model file's settings, which set it).
TEST(Ros2FlightStep, ChangesNothingWhileAFootIsOnTheGroundAndSavesStepsInFlight) {
    const RunnerModel& m = sharedModel();
    // A step whose first sample is already in stance (the default solution
    // starts a millisecond before its heel loads, so its flight steps begin at 0).
    const Solution sol = Solution::loadFile(sourcePath("test/data/running_loaded_start.yaml"));
    SimulationSettings plain = settingsFor(m, {});
    plain.maxStepFlight = 0;
    SimulationSettings flight = plain;
    flight.maxStepFlight = 3 * plain.maxStep;
    const StepResult a = StepSimulator(m, plain).simulate(sol);
    const StepResult b = StepSimulator(m, flight).simulate(sol);
    ASSERT_TRUE(a.ok()) << a.reason;
    ASSERT_TRUE(b.ok()) << b.reason;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    std::size_t firstAirborne = a.samples.size();
    for (std::size_t k = 0; k < a.samples.size() && firstAirborne == a.samples.size(); ++k) {
        bool loaded = false;
        for (const auto& f : a.samples[k].footForce) loaded = loaded || f[1] > 0;
        if (!loaded) firstAirborne = k;
    }
    ASSERT_LT(firstAirborne, a.samples.size()) << "the step has no flight phase";
    ASSERT_GT(firstAirborne, a.samples.size() / 2);
    for (std::size_t k = 0; k < firstAirborne; ++k) {
        ASSERT_EQ(a.samples[k].q, b.samples[k].q) << "t = " << a.samples[k].t;
        ASSERT_EQ(a.samples[k].footForce, b.samples[k].footForce) << "t = " << a.samples[k].t;
    }
    EXPECT_LT(b.integratorSteps, a.integratorSteps);
}

namespace {

const double kStanceSpan = 0.1;  // [s]

// RMS over the samples of the GRF (both feet, both components) [BW] and of the
// joint angles [deg] against a reference with the same sample times.
void sampleErrors(const RunnerModel& m, const StepResult& r, const StepResult& ref, double& grfBW,
                  double& angleDeg) {
    double g = 0, a = 0;
    int ng = 0, na = 0;
    const std::size_t n = std::min(r.samples.size(), ref.samples.size());
    for (std::size_t k = 0; k < n; ++k) {
        const Sample& x = r.samples[k];
        const Sample& y = ref.samples[k];
        EXPECT_NEAR(x.t, y.t, 1e-12);
        for (std::size_t f = 0; f < x.footForce.size(); ++f)
            for (int c = 0; c < 2; ++c, ++ng) {
                const double e = (x.footForce[f][c] - y.footForce[f][c]) / m.bodyWeight();
                g += e * e;
            }
        for (const Coordinate& c : m.coordinates())
            if (c.isAngle) {
                const double e = (x.q[c.q] - y.q[c.q]) * 180 / SimTK::Pi;
                a += e * e;
                ++na;
            }
    }
    grfBW = std::sqrt(g / std::max(ng, 1));
    angleDeg = std::sqrt(a / std::max(na, 1));
}

// The first 100 ms of the shipped step (heel-strike, loading and mid-stance)
// by RK-Merson at 1e-9, computed once, and its initial state.
struct StanceReference {
    SimTK::State s0;
    StepResult ref;
};
const StanceReference& stanceReference() {
    static const StanceReference r = [] {
        const RunnerModel& m = sharedModel();
        StanceReference out;
        StepSimulator probe(m, settingsFor(m, {}));
        std::string why;
        EXPECT_EQ(probe.initialState(runningSolution(), out.s0, why), StepStatus::Ok) << why;
        SimulateOptions tight;
        tight.integrator = "rk_merson";
        tight.accuracy = 1e-9;
        out.ref = StepSimulator(m, settingsFor(m, tight)).simulateFrom(out.s0, kStanceSpan);
        return out;
    }();
    return r;
}

}  // namespace

// The samples between ros2's steps (linear between its steps) approach the
// dense output of a tight reference as the steps shrink.
TEST(Ros2Sampling, SamplesBetweenStepsConvergeToTheReferenceAsMaxStepShrinks) {
    const RunnerModel& m = sharedModel();
    const StanceReference& sr = stanceReference();
    const StepResult& ref = sr.ref;
    ASSERT_TRUE(ref.ok()) << ref.reason;
    double grf[3], angle[3];
    const double maxStep[3] = {4e-3, 2e-3, 1e-3};
    for (int i = 0; i < 3; ++i) {
        SimulateOptions o;
        o.maxStep = maxStep[i];
        SimulationSettings set = settingsFor(m, o);
        set.maxStepFlight = 0;
        const StepResult r = StepSimulator(m, set).simulateFrom(sr.s0, kStanceSpan);
        ASSERT_TRUE(r.ok()) << r.reason;
        ASSERT_EQ(r.samples.size(), ref.samples.size());
        sampleErrors(m, r, ref, grf[i], angle[i]);
    }
    // Measured: GRF 0.052, 0.026, 0.013 BW and angles 0.090, 0.047, 0.037 deg
    // (first order in stance, where the stiff contact modes reduce the order;
    // the angles level off where the accuracy, not max_step, sets the steps).
    const std::string all = "GRF " + std::to_string(grf[0]) + " " + std::to_string(grf[1]) + " " +
                            std::to_string(grf[2]) + ", angles " + std::to_string(angle[0]) + " " +
                            std::to_string(angle[1]) + " " + std::to_string(angle[2]);
    EXPECT_LT(grf[1], 0.75 * grf[0]) << all;
    EXPECT_LT(grf[2], 0.75 * grf[1]) << all;
    EXPECT_LT(angle[1], 0.75 * angle[0]) << all;
    EXPECT_LT(angle[2], angle[1]) << all;
    EXPECT_LT(grf[2], 0.02) << all;
}

// ROS34PW2 in fixed steps (every step accepted) through the same 100 ms: its
// GRF and angle errors fall at least as the square of the step (ROS2's GRF
// error halves with the step), and at 1 ms its GRF error is well below ROS2's.
TEST(Ros34pw2, ErrorsFallAtLeastQuadraticallyAsTheStepShrinks) {
    const RunnerModel& m = sharedModel();
    const StanceReference& sr = stanceReference();
    ASSERT_TRUE(sr.ref.ok()) << sr.ref.reason;
    double grf[3], angle[3];
    const double step[3] = {2e-3, 1e-3, 5e-4};
    for (int i = 0; i < 3; ++i) {
        SimulateOptions o;
        o.integrator = "ros34pw2";
        o.accuracy = 1e10;  // accept every step
        o.maxStep = step[i];
        SimulationSettings set = settingsFor(m, o);
        set.maxStepFlight = 0;
        const StepResult r = StepSimulator(m, set).simulateFrom(sr.s0, kStanceSpan);
        ASSERT_TRUE(r.ok()) << r.reason;
        ASSERT_EQ(r.samples.size(), sr.ref.samples.size());
        // Four stages, three of them new realizations, and one at the new
        // state (the first steps are shorter: the step doubles from 0.1 ms).
        EXPECT_GE(r.integratorSteps, std::lround(kStanceSpan / step[i]));
        EXPECT_EQ(r.realizations, 4 * r.integratorSteps + 1);
        sampleErrors(m, r, sr.ref, grf[i], angle[i]);
    }
    const std::string all = "GRF " + std::to_string(grf[0]) + " " + std::to_string(grf[1]) + " " +
                            std::to_string(grf[2]) + ", angles " + std::to_string(angle[0]) + " " +
                            std::to_string(angle[1]) + " " + std::to_string(angle[2]);
    EXPECT_LT(grf[1], 0.3 * grf[0]) << all;
    EXPECT_LT(grf[2], 0.3 * grf[1]) << all;
    EXPECT_LT(angle[1], 0.3 * angle[0]) << all;
    EXPECT_LT(angle[2], 0.3 * angle[1]) << all;
    // Measured: GRF 0.0054, 0.0013, 0.00027 BW, angles 0.033, 0.0080, 0.0017
    // deg; ROS2 at 1 ms: 0.013 BW (the test above).
    EXPECT_LT(grf[1], 0.005) << all;
}

TEST(CompareStrides, IdenticalIsZeroAndAnOffsetIsItsRms) {
    StrideTable t;
    t.pct = {0, 50, 100};
    t.add("knee_flexion_r_deg", {10, 20, 30});
    t.add("GRF_y_r_bw", {0, 2, 0});
    Measures m;
    m.speed = 3;
    m.strideLength = 2.4;
    m.costOfTransport = 4;
    StrideDifference d = compareStrides(t, m, t, m);
    EXPECT_EQ(d.maxAngleRmsDeg, 0);
    EXPECT_EQ(d.maxGrfRmsBW, 0);
    StrideTable u = t;
    u.columns[0] = {11, 21, 31};      // +1 deg everywhere: RMS 1
    u.columns[1] = {0, 2.3, 0};       // one point off by 0.3: RMS 0.3/sqrt(3)
    Measures n = m;
    n.speed = 3.03;
    d = compareStrides(u, n, t, m);
    EXPECT_NEAR(d.maxAngleRmsDeg, 1.0, 1e-12);
    EXPECT_EQ(d.worstAngle, "knee_flexion_r_deg");
    EXPECT_NEAR(d.maxGrfRmsBW, 0.3 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(d.speedRelative, 0.01, 1e-12);
    StrideTable other = t;
    other.names[0] = "hip_flexion_r_deg";
    EXPECT_THROW(compareStrides(other, m, t, m), std::invalid_argument);
}
