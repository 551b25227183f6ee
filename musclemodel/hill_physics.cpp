#include "musclemodel/hill_physics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::hill {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A forward-mode dual number: value and one directional derivative. The
// force-velocity law is written once as a template over the scalar type, so
// its derivatives follow every branch of the double version exactly.
struct Dual {
    double v = 0, d = 0;
    Dual() = default;
    Dual(double value, double deriv = 0) : v(value), d(deriv) {}
};
inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
inline Dual operator-(Dual a) { return {-a.v, -a.d}; }
inline Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline Dual operator/(Dual a, Dual b) {
    return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}

inline double valueOf(double x) { return x; }
inline double valueOf(const Dual& x) { return x.v; }

template <class T>
T forceLengthT(const HillParameters& p, const T& lce) {
    if (!p.forceLength) return T(1.0);
    const T x = (lce - T(1.0)) / T(p.flWidth);
    const T f = T(1.0) - x * x;
    return valueOf(f) > p.flFloor ? f : T(p.flFloor);
}

// The force-velocity curve's constants at one activation and length.
template <class T>
struct FvCurve {
    T Fiso, aR;
    double bR = 0;
    // Eccentric hyperbola v/(-Lo) = c1 / (f + c2) + c3 and its break point.
    T c1, c2, c3, fBreak;
};

template <class T>
FvCurve<T> fvCurveT(const HillParameters& p, double a, const T& fiberLength) {
    FvCurve<T> c;
    const T lce = fiberLength / T(p.optimalFiberLength);
    c.Fiso = forceLengthT(p, lce);
    c.aR = T(p.aRel);
    c.bR = p.bRel;
    switch (p.fvScaling) {
        case FvActivationScaling::VanSoest1993:
            c.bR *= std::min(1.0, p.fvActivationFactor * a);
            break;
        case FvActivationScaling::Umberger2003:
            c.aR = c.aR * T(std::pow(a, p.fvUmbergerExponent));
            break;
        case FvActivationScaling::None:
            break;
    }
    // Beyond optimal length a_R shrinks with F_iso so that the unloaded
    // shortening velocity stays vmax Lo (van Soest & Bobbert 1993).
    if (valueOf(lce) > 1.0) c.aR = c.aR * c.Fiso;
    // Eccentric hyperbola through v = 0 at f = F_iso with 1/S_f of the
    // concentric dv/df there (S_f times the dF/dv), asymptote C_ecc F_iso.
    const double C = p.eccPlateau;
    const double k = 1.0 - C;
    const T D = T(p.eccSlopeFactor) * (c.Fiso + c.aR);
    c.c1 = T(c.bR * k * k) * c.Fiso * c.Fiso / D;
    c.c2 = T(-C) * c.Fiso;
    c.c3 = T(-c.bR * k) * c.Fiso / D;
    c.fBreak = T(p.eccBreak * C) * c.Fiso;
    return c;
}

template <class T>
T fiberVelocityT(const HillParameters& p, const T& tendonForce, double activation,
                 const T& fiberLength) {
    const double a = std::max(activation, p.activationMin);
    const double Lo = p.optimalFiberLength;
    const FvCurve<T> c = fvCurveT(p, a, fiberLength);
    const T f = tendonForce / T(a * p.maxIsometricForce);
    if (valueOf(f) <= valueOf(c.Fiso)) {
        return T(-Lo) * ((c.Fiso + c.aR) * T(c.bR) / (f + c.aR) - T(c.bR));
    }
    if (valueOf(f) <= valueOf(c.fBreak)) {
        return T(-Lo) * (c.c1 / (f + c.c2) + c.c3);
    }
    // Straight line with the break point's value and slope: any force gives a
    // finite velocity.
    const T gap = c.fBreak + c.c2;
    const T vBreak = T(-Lo) * (c.c1 / gap + c.c3);
    const T slope = T(Lo) * c.c1 / (gap * gap);
    return vBreak + slope * (f - c.fBreak);
}

// fiberVelocityT solved for the force, branch by branch.
template <class T>
T fiberForceT(const HillParameters& p, const T& velocity, double activation, const T& fiberLength) {
    const double a = std::max(activation, p.activationMin);
    const double Lo = p.optimalFiberLength;
    const T scale(a * p.maxIsometricForce);
    const FvCurve<T> c = fvCurveT(p, a, fiberLength);
    if (!p.forceVelocity) return scale * c.Fiso;
    const T w = -velocity / T(Lo);  // shortening velocity [1/s]
    if (valueOf(velocity) <= 0) {
        // f + a_R = (F_iso + a_R) b_R / (b_R + w); no pull beyond the unloaded speed.
        const T f = (c.Fiso + c.aR) * T(c.bR) / (T(c.bR) + w) - c.aR;
        return valueOf(f) > 0 ? scale * f : T(0.0);
    }
    const T gap = c.fBreak + c.c2;
    const T vBreak = T(-Lo) * (c.c1 / gap + c.c3);
    if (valueOf(velocity) <= valueOf(vBreak)) return scale * (c.c1 / (w - c.c3) - c.c2);
    const T slope = T(Lo) * c.c1 / (gap * gap);
    return scale * (c.fBreak + (velocity - vBreak) / slope);
}

}  // namespace

double forceLength(const HillParameters& p, double lce) { return forceLengthT(p, lce); }

double forceLengthSlope(const HillParameters& p, double lce) {
    return forceLengthT(p, Dual(lce, 1.0)).d;
}

double activationRate(const HillParameters& p, double u, double a) {
    if (!p.activationDynamics) return 0.0;
    const double c2 = 1.0 / p.tauDeact;
    const double c1 = 1.0 / p.tauAct - c2;
    return (u - a) * (c1 * u + c2);
}

double activationRateSlope(const HillParameters& p, double u) {
    if (!p.activationDynamics) return 0.0;
    const double c2 = 1.0 / p.tauDeact;
    const double c1 = 1.0 / p.tauAct - c2;
    return -(c1 * u + c2);
}

double tendonForce(const HillParameters& p, double mtLength, double fiberLength) {
    const double stretch = mtLength - fiberLength - p.tendonSlackLength;
    return stretch > 0 ? p.tendonStiffness * stretch * stretch : 0.0;
}

double tendonForceFiberSlope(const HillParameters& p, double mtLength, double fiberLength) {
    const double stretch = mtLength - fiberLength - p.tendonSlackLength;
    return stretch > 0 ? -2.0 * p.tendonStiffness * stretch : 0.0;
}

double tendonStrain(const HillParameters& p, double mtLength, double fiberLength) {
    return (mtLength - fiberLength - p.tendonSlackLength) / p.tendonSlackLength;
}

double fiberVelocity(const HillParameters& p, double tendonForce, double activation,
                     double fiberLength) {
    return fiberVelocityT<double>(p, tendonForce, activation, fiberLength);
}

double fiberForce(const HillParameters& p, double fiberVelocity, double activation,
                  double fiberLength) {
    return fiberForceT<double>(p, fiberVelocity, activation, fiberLength);
}

FiberForcePartials fiberForcePartials(const HillParameters& p, double fiberVelocity, double activation,
                                      double fiberLength) {
    const Dual byVelocity = fiberForceT<Dual>(p, Dual(fiberVelocity, 1.0), activation, Dual(fiberLength, 0.0));
    const Dual byLength = fiberForceT<Dual>(p, Dual(fiberVelocity, 0.0), activation, Dual(fiberLength, 1.0));
    FiberForcePartials out;
    out.force = byVelocity.v;
    out.dVelocity = byVelocity.d;
    out.dFiberLength = byLength.d;
    return out;
}

FiberVelocityPartials fiberVelocityPartials(const HillParameters& p, double tendonForce,
                                            double activation, double fiberLength) {
    FiberVelocityPartials out;
    const Dual byForce =
        fiberVelocityT<Dual>(p, Dual(tendonForce, 1.0), activation, Dual(fiberLength, 0.0));
    const Dual byLength =
        fiberVelocityT<Dual>(p, Dual(tendonForce, 0.0), activation, Dual(fiberLength, 1.0));
    out.velocity = byForce.v;
    out.dForce = byForce.d;
    out.dFiberLength = byLength.d;
    return out;
}

FiberVelocityPartials fiberVelocityPartialsAcrossKink(const HillParameters& p, double tendonForce,
                                                      double activation, double fiberLength,
                                                      double halfWidth) {
    const double a = std::max(activation, p.activationMin);
    const double kink = a * p.maxIsometricForce * forceLength(p, fiberLength / p.optimalFiberLength);
    const double lo = kink * (1 - halfWidth), hi = kink * (1 + halfWidth);
    if (!p.forceVelocity || !(halfWidth > 0) || !(tendonForce > lo && tendonForce < hi))
        return fiberVelocityPartials(p, tendonForce, activation, fiberLength);
    const FiberVelocityPartials below = fiberVelocityPartials(p, lo, activation, fiberLength);
    const FiberVelocityPartials above = fiberVelocityPartials(p, hi, activation, fiberLength);
    const double w = (tendonForce - lo) / (hi - lo);
    FiberVelocityPartials out = fiberVelocityPartials(p, tendonForce, activation, fiberLength);
    out.dForce = (1 - w) * below.dForce + w * above.dForce;
    out.dFiberLength = (1 - w) * below.dFiberLength + w * above.dFiberLength;
    return out;
}

double fiberVelocityLengthJacobian(const HillParameters& p, double mtLength, double activation,
                                   double fiberLength) {
    return fiberVelocityLengthJacobianAcrossKink(p, mtLength, activation, fiberLength, 0.0);
}

double fiberVelocityLengthJacobianAcrossKink(const HillParameters& p, double mtLength, double activation,
                                             double fiberLength, double halfWidth) {
    const double F = tendonForce(p, mtLength, fiberLength);
    const FiberVelocityPartials d = fiberVelocityPartialsAcrossKink(p, F, activation, fiberLength, halfWidth);
    return d.dFiberLength + d.dForce * tendonForceFiberSlope(p, mtLength, fiberLength);
}

IsometricSolution isometricFiberLength(const HillParameters& p, double mtLength,
                                       double activation) {
    IsometricSolution out;
    out.fiberLength = kNaN;
    if (!std::isfinite(mtLength) || !std::isfinite(activation)) return out;
    const double a = std::max(activation, p.activationMin);
    const double Fo = p.maxIsometricForce;
    const double Lo = p.optimalFiberLength;

    // Residual: SEC force minus the isometric CC force. Decreasing in L_CE
    // through the SEC; stable roots are where it crosses from + to -.
    auto residual = [&](double L) {
        ++out.evaluations;
        return tendonForce(p, mtLength, L) - a * Fo * forceLength(p, L / Lo);
    };

    const double hi = mtLength - p.tendonSlackLength;  // SEC just slack: residual < 0
    if (!(hi > 0)) return out;
    // At F_SE = a Fo the residual is >= 0 since F_iso <= 1.
    const double shortest = 1e-9 * Lo;  // keep the fibre length positive
    const double lo = std::max(hi - std::sqrt(a * Fo / p.tendonStiffness), shortest);
    if (!(lo < hi)) return out;

    double gLo = residual(lo);
    if (!(gLo > 0)) {
        // Unclamped, the residual at lo is a Fo (1 - F_iso) >= 0 up to round-off,
        // so lo itself is the root (F_iso = 1 there). Clamped, even the shortest
        // fibre cannot load the SEC enough: no root.
        if (lo > shortest && gLo > -1e-9 * a * Fo) {
            out.fiberLength = lo;
            out.found = true;
        }
        return out;
    }

    constexpr int kCells = 32;
    double left = lo, right = hi, gLeft = gLo, gRight = 0;
    bool bracketed = false;
    for (int i = 1; i <= kCells; ++i) {
        const double x = (i == kCells) ? hi : lo + (hi - lo) * i / kCells;
        const double g = residual(x);
        if (!std::isfinite(g)) return out;
        if (g <= 0) {
            right = x;
            gRight = g;
            bracketed = true;
            break;
        }
        left = x;
        gLeft = g;
    }
    if (!bracketed) return out;  // cannot happen for finite parameters (residual(hi) < 0)

    const double tolerance = 1e-12 * Lo;
    for (int it = 0; it < 200 && right - left > tolerance; ++it) {
        const double mid = 0.5 * (left + right);
        const double g = residual(mid);
        if (g > 0) {
            left = mid;
            gLeft = g;
        } else {
            right = mid;
            gRight = g;
        }
    }
    // A last secant step within the final bracket.
    const double denom = gLeft - gRight;
    double root = denom > 0 ? left + (right - left) * gLeft / denom : 0.5 * (left + right);
    root = std::min(std::max(root, left), right);
    out.fiberLength = root;
    out.found = true;
    return out;
}

namespace {
// Newton on F_SE(L_MT - L) - a Fo F_iso(L) from `guess`; NaN unless it
// converges to a stable root (residual decreasing) within the bracket of
// isometricFiberLength.
double isometricRootNear(const HillParameters& p, double mtLength, double activation, double guess) {
    if (!std::isfinite(guess) || !std::isfinite(mtLength)) return kNaN;
    const double a = std::max(activation, p.activationMin);
    const double Fo = p.maxIsometricForce, Lo = p.optimalFiberLength;
    const double hi = mtLength - p.tendonSlackLength;
    const double lo = hi - std::sqrt(a * Fo / p.tendonStiffness);
    double L = guess;
    for (int it = 0; it < 8; ++it) {
        if (!(L > lo - 1e-9 * Lo && L < hi)) return kNaN;
        const double R = tendonForce(p, mtLength, L) - a * Fo * forceLength(p, L / Lo);
        const double dR = tendonForceFiberSlope(p, mtLength, L) - a * Fo * forceLengthSlope(p, L / Lo) / Lo;
        if (!(dR < 0)) return kNaN;
        const double step = R / dR;
        L -= step;
        if (std::fabs(step) < 1e-13 * Lo) return L > 0 && L < hi ? L : kNaN;
    }
    return kNaN;
}

IsometricFiberMotion isometricMotionAt(const HillParameters& p, double mtLength, double mtVelocity,
                                       double activation, double activationRate) {
    IsometricFiberMotion out;
    out.fiberLength = out.fiberVelocity = out.force = kNaN;
    const double shortEnd = mtLength - p.tendonSlackLength -
                            std::sqrt(std::max(activation, p.activationMin) * p.maxIsometricForce / p.tendonStiffness);
    double L = isometricRootNear(p, mtLength, activation, shortEnd);
    if (!std::isfinite(L)) {
        const IsometricSolution root = isometricFiberLength(p, mtLength, activation);
        if (!root.found) return out;
        // Polished by Newton to machine precision, so that the root does not
        // depend on the path that found it (the forces must be smooth in the state).
        const double polished = isometricRootNear(p, mtLength, activation, root.fiberLength);
        L = std::isfinite(polished) ? polished : root.fiberLength;
    }
    const double Lo = p.optimalFiberLength, Fo = p.maxIsometricForce;
    const bool floored = activation <= p.activationMin;
    const double a = std::max(activation, p.activationMin);
    const double kT = -tendonForceFiberSlope(p, mtLength, L);
    const double Fiso = forceLength(p, L / Lo);
    const double dFisoDL = forceLengthSlope(p, L / Lo) / Lo;
    const double den = kT + a * Fo * dFisoDL;  // > 0 at the stable root
    const double adot = floored ? 0.0 : activationRate;
    out.found = true;
    out.fiberLength = L;
    out.force = tendonForce(p, mtLength, L);
    out.fiberVelocity = (kT * mtVelocity - Fo * Fiso * adot) / den;
    out.dForceDmtLength = kT * a * Fo * dFisoDL / den;
    out.dForceDactivation = floored ? 0.0 : kT * Fo * Fiso / den;
    out.dVelocityDmtVelocity = kT / den;
    return out;
}
}  // namespace

IsometricFiberMotion isometricFiberMotion(const HillParameters& p, double mtLength, double mtVelocity,
                                          double activation, double activationRate) {
    IsometricFiberMotion out = isometricMotionAt(p, mtLength, mtVelocity, activation, activationRate);
    if (!out.found) return out;
    const double h = 1e-6 * p.optimalFiberLength;
    const IsometricFiberMotion up =
        isometricMotionAt(p, mtLength + h, mtVelocity, activation, activationRate);
    const IsometricFiberMotion down =
        isometricMotionAt(p, mtLength - h, mtVelocity, activation, activationRate);
    out.dVelocityDmtLength = (up.found && down.found) ? (up.fiberVelocity - down.fiberVelocity) / (2 * h) : 0.0;
    return out;
}

MetabolicRates metabolicRates(const HillParameters& p, double excitation, double activation,
                              double fiberLength, double fiberVelocity, double fiberForce) {
    const EnergeticsParameters& e = p.energetics;
    MetabolicRates r;
    const double u = excitation, a = activation;
    // max(0, .): a numerically slightly negative state must not give pow() a NaN.
    const double A = std::max(0.0, u > a ? u : 0.5 * (u + a));
    r.effectiveExcitation = A;

    const double lce = fiberLength / p.optimalFiberLength;
    const double Fiso = forceLength(p, lce);
    const bool beyondOptimal = lce > 1.0;
    const double ftPercent = 100.0 * p.fastTwitchFraction;

    double hAM = (e.amFtCoeff * ftPercent + e.amConst) * std::pow(A, e.amExponent);
    if (beyondOptimal) hAM *= e.amFlBase + (1.0 - e.amFlBase) * Fiso;
    r.activationMaintenance = std::max(e.amFloor, hAM);

    const double vbar = fiberVelocity / p.optimalFiberLength;  // [Lo/s], shortening < 0
    const double vmaxST = std::pow(e.vmaxStBase, e.vmaxStExponent) * p.vmax;
    const double vmaxFT = p.vmax;
    const double alphaST = e.stCoeff / vmaxST;
    const double alphaFT = e.ftCoeff / vmaxFT;
    const double lengthScale = beyondOptimal ? Fiso : 1.0;
    if (vbar <= 0) {
        double hST = -alphaST * vbar * A * A * lengthScale;
        hST = std::min(hST, alphaST * vmaxST * A * A);  // the ST fibres cannot shorten faster
        const double hFT = -alphaFT * vbar * A * A * p.fastTwitchFraction * lengthScale;
        r.shortening = hST * (1.0 - p.fastTwitchFraction) + hFT;
    } else {
        const double alphaL = e.lengtheningCoeff * alphaST;
        r.lengthening = alphaL * vbar * A * lengthScale;
    }

    r.work = -fiberForce * fiberVelocity / p.mass;
    r.total = ((r.activationMaintenance + r.shortening + r.lengthening) * e.aerobicScale +
               std::max(0.0, r.work)) *
              p.mass;
    return r;
}

}  // namespace stride::hill
