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
    const T x = (lce - T(1.0)) / T(p.flWidth);
    const T f = T(1.0) - x * x;
    return valueOf(f) > p.flFloor ? f : T(p.flFloor);
}

template <class T>
T fiberVelocityT(const HillParameters& p, const T& tendonForce, double activation,
                 const T& fiberLength) {
    const double a = std::max(activation, p.activationMin);
    const double Lo = p.optimalFiberLength;
    const T lce = fiberLength / T(Lo);
    const T Fiso = forceLengthT(p, lce);

    T aR(p.aRel);
    double bR = p.bRel;
    switch (p.fvScaling) {
        case FvActivationScaling::VanSoest1993:
            bR *= std::min(1.0, p.fvActivationFactor * a);
            break;
        case FvActivationScaling::Umberger2003:
            aR = aR * T(std::pow(a, p.fvUmbergerExponent));
            break;
        case FvActivationScaling::None:
            break;
    }
    // Beyond optimal length a_R shrinks with F_iso so that the unloaded
    // shortening velocity stays vmax Lo (van Soest & Bobbert 1993).
    if (valueOf(lce) > 1.0) aR = aR * Fiso;

    const T f = tendonForce / T(a * p.maxIsometricForce);
    if (valueOf(f) <= valueOf(Fiso)) {
        return T(-Lo) * ((Fiso + aR) * T(bR) / (f + aR) - T(bR));
    }

    // Eccentric hyperbola through v = 0 at f = F_iso with 1/S_f of the
    // concentric dv/df there (S_f times the dF/dv), asymptote C_ecc F_iso.
    const double C = p.eccPlateau;
    const double k = 1.0 - C;
    const T D = T(p.eccSlopeFactor) * (Fiso + aR);
    const T c1 = T(bR * k * k) * Fiso * Fiso / D;
    const T c2 = T(-C) * Fiso;
    const T c3 = T(-bR * k) * Fiso / D;
    const T fBreak = T(p.eccBreak * C) * Fiso;
    if (valueOf(f) <= valueOf(fBreak)) {
        return T(-Lo) * (c1 / (f + c2) + c3);
    }
    // Straight line with the break point's value and slope: any force gives a
    // finite velocity.
    const T gap = fBreak + c2;
    const T vBreak = T(-Lo) * (c1 / gap + c3);
    const T slope = T(Lo) * c1 / (gap * gap);
    return vBreak + slope * (f - fBreak);
}

}  // namespace

double forceLength(const HillParameters& p, double lce) { return forceLengthT(p, lce); }

double forceLengthSlope(const HillParameters& p, double lce) {
    return forceLengthT(p, Dual(lce, 1.0)).d;
}

double activationRate(const HillParameters& p, double u, double a) {
    const double c2 = 1.0 / p.tauDeact;
    const double c1 = 1.0 / p.tauAct - c2;
    return (u - a) * (c1 * u + c2);
}

double activationRateSlope(const HillParameters& p, double u) {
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

double fiberVelocityLengthJacobian(const HillParameters& p, double mtLength, double activation,
                                   double fiberLength) {
    const double F = tendonForce(p, mtLength, fiberLength);
    const FiberVelocityPartials d = fiberVelocityPartials(p, F, activation, fiberLength);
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
