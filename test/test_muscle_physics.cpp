// The Hill muscle's plain physics functions (model.md 6.3-6.6), tested without a
// System. Parameters are the shipped model file's (VAS unless a test says).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "musclemodel/hill_physics.h"
#include "musclemodel/muscle_path.h"
#include "test_muscle_support.h"

using namespace stride::hill;
using stride::testing::shippedMuscle;

namespace {

HillParameters vasti() { return shippedMuscle("VAS").parameters; }

// Tendon force that makes f = F_SE / (a Fo) equal `f`.
double forceFor(const HillParameters& p, double f, double a) {
    return f * std::max(a, p.activationMin) * p.maxIsometricForce;
}

// dv/dF_SE by a central difference.
double dvdF(const HillParameters& p, double F, double a, double L, double h) {
    return (fiberVelocity(p, F + h, a, L) - fiberVelocity(p, F - h, a, L)) / (2 * h);
}

}  // namespace

// Law: at L_CE = Lo the force-length factor is 1, so the isometric CC force at
// a = 1 is a Fo F_iso = Fo, and carrying exactly Fo needs zero velocity.
TEST(MusclePhysics, IsometricForceAtOptimalLengthIsFo) {
    const HillParameters p = vasti();
    EXPECT_DOUBLE_EQ(forceLength(p, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(1.0 * p.maxIsometricForce * forceLength(p, 1.0), p.maxIsometricForce);
    EXPECT_NEAR(fiberVelocity(p, p.maxIsometricForce, 1.0, p.optimalFiberLength), 0.0, 1e-14);
    // The isometric root at L_MT = Lo + 1.04 Ls (SEC at 4 % strain carries Fo) is Lo.
    const double mt = p.optimalFiberLength + 1.04 * p.tendonSlackLength;
    const IsometricSolution iso = isometricFiberLength(p, mt, 1.0);
    ASSERT_TRUE(iso.found);
    EXPECT_NEAR(iso.fiberLength, p.optimalFiberLength, 1e-9 * p.optimalFiberLength);
}

// Law: F_iso = max(eps, 1 - ((lce - 1)/W)^2).
TEST(MusclePhysics, ForceLengthParabolaAndFloor) {
    const HillParameters p = vasti();
    const double W = p.flWidth;
    EXPECT_NEAR(forceLength(p, 1.0 + 0.5 * W), 0.75, 1e-12);
    EXPECT_NEAR(forceLength(p, 1.0 - 0.5 * W), 0.75, 1e-12);
    EXPECT_DOUBLE_EQ(forceLength(p, 1.0 + 1.5 * W), p.flFloor);
    EXPECT_DOUBLE_EQ(forceLength(p, 0.0), p.flFloor);
    EXPECT_NEAR(forceLengthSlope(p, 1.0 + 0.5 * W), -1.0 / W, 1e-12);
    EXPECT_DOUBLE_EQ(forceLengthSlope(p, 1.0 + 1.5 * W), 0.0);
}

// Law: v = 0 at f = F_iso (every length and activation); v = -vmax Lo at f = 0
// with a = 1, lce = 1; for lce > 1 a_R -> a_R F_iso keeps the unloaded speed
// at vmax Lo; FACTOR scales it by min(1, 3.33 a).
TEST(MusclePhysics, ForceVelocityEndpoints) {
    const HillParameters p = vasti();
    const double Lo = p.optimalFiberLength;
    for (double lce : {0.6, 0.9, 1.0, 1.15, 1.4}) {
        for (double a : {0.005, 0.05, 0.2, 0.6, 1.0}) {
            const double F = forceFor(p, forceLength(p, lce), a);
            EXPECT_NEAR(fiberVelocity(p, F, a, lce * Lo), 0.0, 1e-12) << lce << " " << a;
        }
    }
    EXPECT_NEAR(fiberVelocity(p, 0.0, 1.0, Lo), -p.vmax * Lo, 1e-12);
    EXPECT_NEAR(fiberVelocity(p, 0.0, 1.0, 1.2 * Lo), -p.vmax * Lo, 1e-12);
    // Below lce = 1 the unloaded speed falls with F_iso: -vmax Lo F_iso.
    EXPECT_NEAR(fiberVelocity(p, 0.0, 1.0, 0.8 * Lo), -p.vmax * Lo * forceLength(p, 0.8), 1e-12);
    ASSERT_EQ(p.fvScaling, FvActivationScaling::VanSoest1993);
    const double a = 0.1;
    EXPECT_NEAR(fiberVelocity(p, 0.0, a, Lo), -p.vmax * Lo * std::min(1.0, p.fvActivationFactor * a),
                1e-12);
}

// Law (Umberger's option): a_R -> a_R a^exponent, so the unloaded speed at
// lce = 1 is -vmax Lo a^-exponent.
TEST(MusclePhysics, UmbergerActivationScalingOption) {
    HillParameters p = vasti();
    p.fvScaling = FvActivationScaling::Umberger2003;
    p.fvUmbergerExponent = -0.3;
    const double Lo = p.optimalFiberLength;
    EXPECT_NEAR(fiberVelocity(p, 0.0, 0.2, Lo), -p.vmax * Lo * std::pow(0.2, 0.3), 1e-12);
    p.fvScaling = FvActivationScaling::None;
    EXPECT_NEAR(fiberVelocity(p, 0.0, 0.2, Lo), -p.vmax * Lo, 1e-12);
}

// Law: the eccentric branch is continuous at v = 0 and its dF/dv there is S_f
// times the concentric one, i.e. (dv/dF)_concentric = S_f (dv/dF)_eccentric.
TEST(MusclePhysics, EccentricBranchContinuousWithSlopeRatio) {
    const HillParameters p = vasti();
    for (double lce : {0.8, 1.0, 1.2}) {
        for (double a : {0.1, 1.0}) {
            const double L = lce * p.optimalFiberLength;
            const double F0 = forceFor(p, forceLength(p, lce), a);
            const double h = 1e-7 * F0;
            const double v0 = fiberVelocity(p, F0, a, L);
            const double conc = (v0 - fiberVelocity(p, F0 - h, a, L)) / h;
            const double ecc = (fiberVelocity(p, F0 + h, a, L) - v0) / h;
            EXPECT_NEAR(v0, 0.0, 1e-12);
            EXPECT_NEAR(fiberVelocity(p, F0 * (1 + 1e-12), a, L), 0.0, 1e-9);
            EXPECT_NEAR(conc / ecc, p.eccSlopeFactor, 1e-4 * p.eccSlopeFactor) << lce << " " << a;
        }
    }
}

// Law: along the eccentric hyperbola the force tends to C_ecc F_iso as the
// lengthening speed grows (checked with the break point moved to the asymptote).
TEST(MusclePhysics, EccentricForceApproachesPlateau) {
    HillParameters p = vasti();
    p.eccBreak = 1.0 - 1e-12;
    const double Lo = p.optimalFiberLength, a = 1.0;
    const double Fiso = forceLength(p, 1.0);
    const double plateau = p.eccPlateau * Fiso;
    double previous = Fiso;
    for (double vbar : {0.5, 5.0, 50.0, 500.0, 5000.0}) {
        // f(v) by bisection on [F_iso, plateau): v increases with f.
        double lo = Fiso, hi = plateau * (1 - 1e-14);
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (fiberVelocity(p, forceFor(p, mid, a), a, Lo) < vbar * Lo ? lo : hi) = mid;
        }
        EXPECT_GT(lo, previous);
        EXPECT_LT(lo, plateau);
        previous = lo;
    }
    EXPECT_LT(plateau - previous, 1e-3 * Fiso);
}

// Law: beyond f_b = eccBreak C_ecc F_iso the curve is the straight line with
// the value and slope of the break point; every force gives a finite velocity.
TEST(MusclePhysics, LinearContinuationBeyondBreakPoint) {
    const HillParameters p = vasti();
    for (double lce : {0.8, 1.0, 1.3}) {
        for (double a : {0.02, 1.0}) {
            const double L = lce * p.optimalFiberLength;
            const double fb = p.eccBreak * p.eccPlateau * forceLength(p, lce);
            const double Fb = forceFor(p, fb, a);
            const double h = 1e-6 * Fb;
            const double below = fiberVelocity(p, Fb - h, a, L);
            const double at = fiberVelocity(p, Fb, a, L);
            const double above = fiberVelocity(p, Fb + h, a, L);
            // value and slope continuous at the break
            EXPECT_NEAR(below, at - h * fiberVelocityPartials(p, Fb - h, a, L).dForce,
                        1e-6 * std::abs(at));
            const double slopeBelow = fiberVelocityPartials(p, Fb * (1 - 1e-12), a, L).dForce;
            const double slopeAbove = fiberVelocityPartials(p, Fb * (1 + 1e-12), a, L).dForce;
            EXPECT_NEAR(slopeAbove, slopeBelow, 1e-6 * slopeBelow);
            EXPECT_NEAR((above - at) / h, slopeBelow, 1e-5 * slopeBelow);
            // straight beyond: second differences vanish
            const double v1 = fiberVelocity(p, 1.5 * Fb, a, L), v2 = fiberVelocity(p, 2.0 * Fb, a, L),
                         v3 = fiberVelocity(p, 2.5 * Fb, a, L);
            EXPECT_NEAR(v3 - 2 * v2 + v1, 0.0, 1e-9 * std::abs(v3));
            EXPECT_NEAR(v2 - at, slopeAbove * (Fb), 1e-9 * std::abs(v2));
            EXPECT_TRUE(std::isfinite(fiberVelocity(p, 1e3 * Fb, a, L)));
        }
    }
}

// Law: the velocity rises monotonically with the tendon force over all three
// branches (concentric, eccentric, linear).
TEST(MusclePhysics, VelocityMonotoneInForce) {
    const HillParameters p = vasti();
    for (double a : {0.01, 0.3, 1.0}) {
        double previous = -1e300;
        for (int i = 0; i <= 400; ++i) {
            const double F = forceFor(p, 2.0 * i / 400.0, a);
            const double v = fiberVelocity(p, F, a, p.optimalFiberLength);
            EXPECT_GT(v, previous) << i;
            previous = v;
        }
    }
}

// Law: the analytic (automatic-differentiation) derivatives of dL_CE/dt equal
// central finite differences, in all branches and on both limbs of F_iso.
TEST(MusclePhysics, VelocityDerivativesMatchFiniteDifferences) {
    const HillParameters p = vasti();
    const double Lo = p.optimalFiberLength, Ls = p.tendonSlackLength;
    int checked = 0;
    for (double lce : {0.7, 0.95, 1.1, 1.3}) {
        for (double a : {0.03, 0.4, 1.0}) {
            const double L = lce * Lo;
            const double Fiso = forceLength(p, lce);
            // concentric, eccentric hyperbola, linear continuation
            for (double f : {0.3 * Fiso, 0.9 * Fiso, 1.1 * Fiso, 1.3 * Fiso, 1.6 * Fiso}) {
                const double F = forceFor(p, f, a);
                const FiberVelocityPartials d = fiberVelocityPartials(p, F, a, L);
                const double hF = 1e-6 * F, hL = 1e-7 * Lo;
                const double fdL =
                    (fiberVelocity(p, F, a, L + hL) - fiberVelocity(p, F, a, L - hL)) / (2 * hL);
                EXPECT_NEAR(d.dForce, dvdF(p, F, a, L, hF), 1e-5 * std::abs(d.dForce));
                EXPECT_NEAR(d.dFiberLength, fdL, 1e-5 * std::abs(fdL) + 1e-9);
                // Through the SEC at fixed L_MT: choose L_MT that gives this F.
                const double mt = L + Ls + std::sqrt(F / p.tendonStiffness);
                const double J = fiberVelocityLengthJacobian(p, mt, a, L);
                const double vPlus = fiberVelocity(p, tendonForce(p, mt, L + hL), a, L + hL);
                const double vMinus = fiberVelocity(p, tendonForce(p, mt, L - hL), a, L - hL);
                const double fdJ = (vPlus - vMinus) / (2 * hL);
                EXPECT_NEAR(J, fdJ, 1e-5 * std::abs(fdJ)) << lce << " " << a << " " << f;
                EXPECT_LT(J, 0.0);  // the L_CE equation is stable at fixed L_MT
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, 60);
}

// Law: F_SE = k_SE (L_MT - L_CE - Ls)^2 with k_SE = Fo / (0.04 Ls)^2: Fo at 4 %
// strain, zero when slack.
TEST(MusclePhysics, SeriesElasticForceAtFourPercentStrain) {
    for (const char* name : {"VAS", "SOL", "ILP"}) {
        const HillParameters p = shippedMuscle(name).parameters;
        const double L = 0.9 * p.optimalFiberLength;
        const double mt = L + 1.04 * p.tendonSlackLength;
        EXPECT_NEAR(tendonForce(p, mt, L), p.maxIsometricForce, 1e-9 * p.maxIsometricForce);
        EXPECT_NEAR(tendonStrain(p, mt, L), 0.04, 1e-12);
        EXPECT_DOUBLE_EQ(tendonForce(p, L + 0.99 * p.tendonSlackLength, L), 0.0);
        EXPECT_NEAR(tendonForce(p, L + 1.02 * p.tendonSlackLength, L), 0.25 * p.maxIsometricForce,
                    1e-9 * p.maxIsometricForce);
    }
}

// Law: with u constant, da/dt = (u - a)(c1 u + c2) is linear in a with time
// constant tau(u) = 1/(c1 u + c2): tau_act at u = 1, tau_deact at u = 0. We
// integrate the ODE (RK4, 10 us steps) and compare the time to 63.21 % of the
// step (1 - 1/e) with tau(u) to 0.5 %, and check tau_act = 80 - 0.47 FT% ms.
TEST(MusclePhysics, ActivationStepResponseTimeConstants) {
    const HillParameters p = vasti();
    EXPECT_NEAR(p.tauAct, 1e-3 * (80.0 - 0.47 * 100 * p.fastTwitchFraction), 1e-15);
    EXPECT_NEAR(p.tauDeact, 1e-3 * (90.0 - 0.56 * 100 * p.fastTwitchFraction), 1e-15);
    auto riseTime = [&](double u, double a0) {
        const double target = a0 + (u - a0) * (1.0 - std::exp(-1.0));
        const double dt = 1e-5;
        double a = a0, t = 0;
        for (int i = 0; i < 100000; ++i) {
            const double k1 = activationRate(p, u, a);
            const double k2 = activationRate(p, u, a + 0.5 * dt * k1);
            const double k3 = activationRate(p, u, a + 0.5 * dt * k2);
            const double k4 = activationRate(p, u, a + dt * k3);
            const double next = a + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            if ((next - target) * (a - target) <= 0)  // crossed: interpolate
                return t + dt * (target - a) / (next - a);
            a = next;
            t += dt;
        }
        return -1.0;
    };
    const double c2 = 1.0 / p.tauDeact, c1 = 1.0 / p.tauAct - c2;
    EXPECT_NEAR(riseTime(1.0, 0.0), p.tauAct, 5e-3 * p.tauAct);
    EXPECT_NEAR(riseTime(0.0, 1.0), p.tauDeact, 5e-3 * p.tauDeact);
    EXPECT_NEAR(riseTime(0.5, 0.0), 1.0 / (c1 * 0.5 + c2), 5e-3 / (c1 * 0.5 + c2));
    EXPECT_DOUBLE_EQ(activationRate(p, 0.4, 0.4), 0.0);
}

// Law: at the isometric root F_SE = a Fo F_iso(L_CE), so the CC velocity is 0;
// with no root (L_MT below Ls) the result is NaN, never a hang.
TEST(MusclePhysics, IsometricRootGivesZeroVelocity) {
    for (const char* name : {"VAS", "SOL", "ILP", "GLU", "BF"}) {
        const HillParameters p = shippedMuscle(name).parameters;
        const double Lo = p.optimalFiberLength, Ls = p.tendonSlackLength;
        for (double mtOverLo : {0.3, 0.7, 1.0, 1.3, 1.6, 2.5}) {
            for (double a : {0.0, 0.01, 0.05, 0.3, 1.0}) {
                const double mt = Ls + mtOverLo * Lo;
                const IsometricSolution iso = isometricFiberLength(p, mt, a);
                ASSERT_TRUE(iso.found) << name << " " << mtOverLo << " " << a;
                EXPECT_LT(iso.evaluations, 150);
                const double F = tendonForce(p, mt, iso.fiberLength);
                const double aEff = std::max(a, p.activationMin);
                const double cc = aEff * p.maxIsometricForce * forceLength(p, iso.fiberLength / Lo);
                EXPECT_NEAR(F, cc, 1e-8 * p.maxIsometricForce);
                EXPECT_NEAR(fiberVelocity(p, F, a, iso.fiberLength), 0.0, 1e-7 * Lo)
                    << name << " " << mtOverLo << " " << a;
                EXPECT_GT(iso.fiberLength, 0.0);
                EXPECT_LT(iso.fiberLength, mt - Ls);
            }
        }
        const IsometricSolution none = isometricFiberLength(p, 0.9 * Ls, 1.0);
        EXPECT_FALSE(none.found);
        EXPECT_TRUE(std::isnan(none.fiberLength));
        EXPECT_TRUE(std::isnan(isometricFiberLength(p, std::nan(""), 1.0).fiberLength));
    }
}

// Law: r_j = -dL/dt_j; the polynomial's gradient equals central differences of
// its length, for every shipped path (one and two coordinates).
TEST(MusclePhysics, MomentArmsAreMinusPathGradient) {
    for (const char* name : {"ILP", "GLU", "VAS", "BF", "TA", "SOL", "RF", "HAM", "GAS"}) {
        const MusclePathPolynomial path = shippedMuscle(name).path;
        for (double t1 : {-0.6, 0.0, 0.5, 1.4}) {
            for (double t2 : {-0.7, 0.0, 1.1}) {
                double t[2] = {t1, t2};
                double g[2] = {0, 0};
                const double L = path.lengthAndGradient(t, g);
                EXPECT_DOUBLE_EQ(L, path.length(t));
                for (int j = 0; j < path.numCoordinates(); ++j) {
                    const double h = 1e-6;
                    double tp[2] = {t1, t2}, tm[2] = {t1, t2};
                    tp[j] += h;
                    tm[j] -= h;
                    const double fd = (path.length(tp) - path.length(tm)) / (2 * h);
                    EXPECT_NEAR(path.momentArm(t, j), -fd, 1e-9) << name << " " << j;
                    EXPECT_DOUBLE_EQ(path.momentArm(t, j), -g[j]);
                }
            }
        }
    }
    // Knee extensor: a positive knee-flexion moment arm is impossible (the
    // vasti shorten as the knee extends): r_knee < 0 for flexion.
    const MusclePathPolynomial vas = shippedMuscle("VAS").path;
    double t[2] = {0.5, 0};
    EXPECT_LT(vas.momentArm(t, 0), 0.0);
}

// The shipped paths, scaled by path_length_scale, reproduce the sampled path
// lengths of the source model (also scaled) to within the fit's residual.
TEST(MusclePhysics, ShippedPathsMatchSampledGeometry) {
    const std::string csv =
        std::string(STRIDE_SOURCE_DIR) + "/data/geometry/mtlength_samples_gait10dof18musc_2015.csv";
    std::ifstream in(csv);
    ASSERT_TRUE(in) << "the project ships " << csv;
    const std::vector<std::pair<std::string, std::string>> muscles = {
        {"ILP", "iliopsoas_r"}, {"GLU", "glut_max_r"}, {"VAS", "vasti_r"},
        {"BF", "bifemsh_r"},    {"TA", "tib_ant_r"},   {"SOL", "soleus_r"},
        {"RF", "rect_fem_r"},   {"HAM", "hamstrings_r"}, {"GAS", "gastroc_r"}};
    std::string line;
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> cells;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (header.empty()) {
            header = cells;
            continue;
        }
        std::vector<double> r;
        for (const auto& c : cells) r.push_back(std::stod(c));
        rows.push_back(r);
    }
    ASSERT_GT(rows.size(), 100u);
    const double deg = M_PI / 180;
    for (const auto& [name, column] : muscles) {
        const auto def = shippedMuscle(name);
        std::size_t col = 0;
        while (col < header.size() && header[col] != column) ++col;
        ASSERT_LT(col, header.size()) << column;
        double worst = 0;
        for (const auto& r : rows) {
            auto angle = [&](const std::string& joint) {
                return joint == "hip" ? r[0] * deg : joint == "knee" ? r[1] * deg : r[2] * deg;
            };
            double t[2] = {angle(def.pathCoordinates[0]),
                           def.pathCoordinates.size() > 1 ? angle(def.pathCoordinates[1]) : 0.0};
            const double scale = 0.922222;  // as in the model file
            worst = std::max(worst, std::abs(def.path.length(t) - scale * r[col]));
        }
        EXPECT_LT(worst, 0.010) << name;  // the quadratic fits leave up to 9 mm (hamstrings)
    }
}

namespace {
struct EnergeticsCase {
    double u, a, lce, vbar, force;
};
}  // namespace

// Law: every heat rate and the total are >= 0, the total is at least the basal
// S am_floor m, and negative mechanical work is not counted.
TEST(MuscleEnergetics, RatesNonNegative) {
    for (const char* name : {"VAS", "SOL", "RF"}) {
        const HillParameters p = shippedMuscle(name).parameters;
        const EnergeticsParameters& e = p.energetics;
        const double Lo = p.optimalFiberLength, Fo = p.maxIsometricForce;
        for (double u : {0.0, 0.3, 1.0})
            for (double a : {0.0, 0.3, 1.0})
                for (double lce : {0.6, 1.0, 1.3, 1.8})
                    for (double vbar : {-20.0, -5.0, -1.0, 0.0, 1.0, 5.0})
                        for (double F : {0.0, 0.5 * Fo, Fo}) {
                            const MetabolicRates r = metabolicRates(p, u, a, lce * Lo, vbar * Lo, F);
                            EXPECT_GE(r.activationMaintenance, e.amFloor);
                            EXPECT_GE(r.shortening, 0.0);
                            EXPECT_GE(r.lengthening, 0.0);
                            EXPECT_GE(r.total, e.aerobicScale * e.amFloor * p.mass * (1 - 1e-12));
                            const double heat =
                                (r.activationMaintenance + r.shortening + r.lengthening) *
                                e.aerobicScale * p.mass;
                            EXPECT_NEAR(r.total, heat + std::max(0.0, r.work) * p.mass, 1e-9 * r.total);
                            if (vbar > 0 && F > 0) {
                                EXPECT_LT(r.work, 0.0);  // lengthening: negative work ...
                                EXPECT_NEAR(r.total, heat, 1e-12 * heat);  // ... not recovered
                            }
                        }
    }
}

// Law: at u = a = 0 only the basal rate remains: h_AM = am_floor (1 W/kg),
// no shortening or lengthening heat at v = 0, E_dot = S am_floor m.
TEST(MuscleEnergetics, BasalFloorAtRest) {
    const HillParameters p = vasti();
    const EnergeticsParameters& e = p.energetics;
    ASSERT_DOUBLE_EQ(e.amFloor, 1.0);
    const MetabolicRates r = metabolicRates(p, 0.0, 0.0, p.optimalFiberLength, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(r.activationMaintenance, 1.0);
    EXPECT_DOUBLE_EQ(r.shortening, 0.0);
    EXPECT_DOUBLE_EQ(r.lengthening, 0.0);
    EXPECT_NEAR(r.total, e.aerobicScale * 1.0 * p.mass, 1e-12);
}

// Law: an isometric contraction (v = 0) does no mechanical work and has no
// shortening/lengthening heat: E_dot = S h_AM m with
// h_AM = (1.28 FT% + 25) A^0.6 (lce <= 1), A = u when u > a.
TEST(MuscleEnergetics, IsometricContractionDoesNoWork) {
    const HillParameters p = vasti();
    const EnergeticsParameters& e = p.energetics;
    const MetabolicRates r =
        metabolicRates(p, 0.8, 0.5, p.optimalFiberLength, 0.0, 0.7 * p.maxIsometricForce);
    EXPECT_DOUBLE_EQ(r.work, 0.0);
    EXPECT_DOUBLE_EQ(r.shortening, 0.0);
    EXPECT_DOUBLE_EQ(r.lengthening, 0.0);
    EXPECT_DOUBLE_EQ(r.effectiveExcitation, 0.8);
    const double hAM = (1.28 * 100 * p.fastTwitchFraction + 25.0) * std::pow(0.8, 0.6);
    EXPECT_NEAR(r.activationMaintenance, hAM, 1e-12);
    EXPECT_NEAR(r.total, e.aerobicScale * hAM * p.mass, 1e-12);
    // u <= a: A = (u + a)/2
    EXPECT_DOUBLE_EQ(metabolicRates(p, 0.2, 0.6, p.optimalFiberLength, 0, 0).effectiveExcitation, 0.4);
}

// Law (Umberger 2010): lengthening heat h_L = alpha_L v_bar A with
// alpha_L = 0.3 alpha_ST, alpha_ST = 100 / vmax_ST, vmax_ST = 0.05^0.3 vmax;
// not the 2003 model's 4 alpha_ST.
TEST(MuscleEnergetics, LengtheningHeatUses2010Coefficient) {
    const HillParameters p = vasti();
    ASSERT_DOUBLE_EQ(p.energetics.lengtheningCoeff, 0.3);
    const double vbar = 2.0, A = 0.5;
    const MetabolicRates r =
        metabolicRates(p, A, A, 0.9 * p.optimalFiberLength, vbar * p.optimalFiberLength, 1000.0);
    const double alphaST = 100.0 / (std::pow(0.05, 0.3) * 12.0);
    EXPECT_NEAR(r.lengthening, 0.3 * alphaST * vbar * A, 1e-12);
    EXPECT_GT(std::abs(r.lengthening - 4.0 * alphaST * vbar * A), 1.0);
    EXPECT_DOUBLE_EQ(r.shortening, 0.0);
    // Beyond optimal length the lengthening heat scales with F_iso.
    const double lce = 1.2;
    const MetabolicRates longer =
        metabolicRates(p, A, A, lce * p.optimalFiberLength, vbar * p.optimalFiberLength, 1000.0);
    EXPECT_NEAR(longer.lengthening, 0.3 * alphaST * vbar * A * forceLength(p, lce), 1e-12);
}

// Law: shortening heat h_S = (1 - FT) min(alpha_ST |v| A^2, alpha_ST vmax_ST A^2)
// + FT alpha_FT |v| A^2, alpha_FT = 153 / vmax; the whole rate (both terms, the
// ST one before its cap) scaled by F_iso when lce > 1, h_AM by (0.4 + 0.6 F_iso).
TEST(MuscleEnergetics, ShorteningHeatCapAndLengthScaling) {
    const HillParameters p = vasti();
    const double FT = p.fastTwitchFraction, Lo = p.optimalFiberLength;
    const double vmaxST = std::pow(0.05, 0.3) * p.vmax;
    const double alphaST = 100.0 / vmaxST, alphaFT = 153.0 / p.vmax;
    const double A = 0.7;
    for (double vbar : {-1.0, -4.0, -8.0, -15.0}) {
        const MetabolicRates r = metabolicRates(p, A, A, Lo, vbar * Lo, 500.0);
        const double st = std::min(-alphaST * vbar, alphaST * vmaxST) * A * A;
        EXPECT_NEAR(r.shortening, (1 - FT) * st - FT * alphaFT * vbar * A * A, 1e-10) << vbar;
        EXPECT_NEAR(r.work, -500.0 * vbar * Lo / p.mass, 1e-10);
        EXPECT_GT(r.work, 0.0);
    }
    const double lce = 1.25, Fiso = forceLength(p, lce), vbar = -3.0;
    const MetabolicRates r = metabolicRates(p, A, A, lce * Lo, vbar * Lo, 500.0);
    const double st = std::min(-alphaST * vbar * Fiso, alphaST * vmaxST) * A * A;
    EXPECT_NEAR(r.shortening, (1 - FT) * st - FT * alphaFT * vbar * A * A * Fiso, 1e-10);
    const double hAM = (1.28 * 100 * FT + 25.0) * std::pow(A, 0.6) * (0.4 + 0.6 * Fiso);
    EXPECT_NEAR(r.activationMaintenance, std::max(1.0, hAM), 1e-10);
}
