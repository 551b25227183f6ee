// The two-component Hill muscle of model.md section 6 as plain, stateless
// functions (no Simbody): activation dynamics (He et al. 1991), the
// contractile component of van Soest & Bobbert (1993) with an eccentric branch
// and a linear continuation, the quadratic series elastic component, and the
// energetics of Umberger et al. (2003) with the 2010 changes.
//
// Conventions: SI units; lengths in m, forces in N, velocities in m/s with
// lengthening positive; normalized fibre length lce = L_CE / Lo.
#pragma once

namespace stride::hill {

enum class FvActivationScaling {
    None,          // no activation dependence of the force-velocity curve
    VanSoest1993,  // b_R -> b_R min(1, factor a)   ("FACTOR")
    Umberger2003,  // a_R -> a_R a^exponent         (exponent -0.3 in Umberger et al. 2003)
};

// The constants of the energetics model (model.md 6.6), all from the model file.
struct EnergeticsParameters {
    double aerobicScale = 0;      // S: 1.5 aerobic, 1.0 anaerobic
    double amFtCoeff = 0;         // h_AM = (amFtCoeff FT% + amConst) A^amExponent
    double amConst = 0;
    double amExponent = 0;
    double amFlBase = 0;          // h_AM *= amFlBase + (1 - amFlBase) F_iso when lce > 1
    double amFloor = 0;           // basal rate [W/kg]: h_AM >= amFloor
    double stCoeff = 0;           // alpha_ST = stCoeff / vmax_ST
    double ftCoeff = 0;           // alpha_FT = ftCoeff / vmax_FT
    double vmaxStBase = 0;        // vmax_ST = vmaxStBase^vmaxStExponent vmax
    double vmaxStExponent = 0;
    double lengtheningCoeff = 0;  // alpha_L = lengtheningCoeff alpha_ST
};

// Everything one muscle needs, with the derived values already computed
// (hill_config.h derives them from the model file). Zero means "not set".
struct HillParameters {
    double maxIsometricForce = 0;   // Fo [N]
    double optimalFiberLength = 0;  // Lo [m]
    double tendonSlackLength = 0;   // Ls [m]
    double flWidth = 0;             // W
    double flFloor = 0;             // eps: F_iso >= eps
    double vmax = 0;                // [Lo/s]
    double aRel = 0;                // a_R, unscaled
    double bRel = 0;                // b_R = a_R vmax [1/s], from the unscaled a_R
    double eccPlateau = 0;          // C_ecc: the eccentric force tends to C_ecc F_iso
    double eccSlopeFactor = 0;      // S_f: eccentric/concentric slope ratio dF/dv at v = 0
    double eccBreak = 0;            // linear continuation beyond eccBreak C_ecc F_iso
    FvActivationScaling fvScaling = FvActivationScaling::VanSoest1993;
    double fvActivationFactor = 0;  // VanSoest1993: b_R min(1, factor a)
    double fvUmbergerExponent = 0;  // Umberger2003: a_R a^exponent
    double tauAct = 0;              // [s]
    double tauDeact = 0;            // [s]
    double activationMin = 0;       // a_min, the floor of a where the CC divides by it
    double tendonStiffness = 0;     // k_SE [N/m^2]: F_SE = k_SE (L_SE - Ls)^2
    double fastTwitchFraction = 0;  // FT in [0, 1]
    double mass = 0;                // muscle mass [kg] (energetics)
    EnergeticsParameters energetics;
    // Removal-study switches (study 2; model file keys force_velocity,
    // activation_dynamics, force_length, elastic_sec). All true: the full model.
    bool forceVelocity = true;       // false: F_CE = a Fo F_iso at any CC velocity
    bool activationDynamics = true;  // false: a = u (activationRate is 0, the state unused)
    bool forceLength = true;         // false: F_iso = 1 at any length
    bool elasticTendon = true;       // false: rigid SEC, L_SE = Ls, L_CE = L_MT - Ls
};

// Force-length F_iso(lce) = max(eps, 1 - ((lce - 1)/W)^2), lce = L_CE/Lo
// (1 when p.forceLength is false).
double forceLength(const HillParameters& p, double lce);
// dF_iso/dlce (0 on the floor).
double forceLengthSlope(const HillParameters& p, double lce);

// He et al. (1991): da/dt = (u - a)(c1 u + c2), c2 = 1/tau_deact,
// c1 = 1/tau_act - c2. No clamping: callers keep u in [0, 1]. 0 when
// p.activationDynamics is false (a = u; the muscle ignores its state).
double activationRate(const HillParameters& p, double u, double a);
// d(da/dt)/da = -(c1 u + c2) [1/s]: the 1x1 Jacobian of the activation ODE.
double activationRateSlope(const HillParameters& p, double u);

// SEC: F_SE = k_SE (L_MT - L_CE - Ls)^2 when taut, else 0 [N].
double tendonForce(const HillParameters& p, double mtLength, double fiberLength);
// dF_SE/dL_CE at fixed L_MT [N/m] (<= 0).
double tendonForceFiberSlope(const HillParameters& p, double mtLength, double fiberLength);
// (L_MT - L_CE - Ls)/Ls (negative when slack).
double tendonStrain(const HillParameters& p, double mtLength, double fiberLength);

// The CC velocity dL_CE/dt [m/s] (+ lengthening) at which the CC carries the
// force F_CE = F_SE (no parallel element) at activation a and length L_CE:
// concentric hyperbola for f <= F_iso, eccentric hyperbola up to the break
// point f_b = eccBreak C_ecc F_iso, straight line beyond it with the value and
// slope of the break point, f = F_SE / (max(a, a_min) Fo). Finite for every
// finite input with F_SE >= 0.
double fiberVelocity(const HillParameters& p, double tendonForce, double activation,
                     double fiberLength);

// The inverse of fiberVelocity: the CC force F_CE [N] at CC velocity v
// (+ lengthening), activation a and length L_CE, floored at 0 (shortening
// faster than the unloaded CC). Used by the rigid-SEC model, where v is the
// path's velocity. With p.forceVelocity false: a Fo F_iso for every v.
double fiberForce(const HillParameters& p, double fiberVelocity, double activation,
                  double fiberLength);
struct FiberForcePartials {
    double force = 0;         // F_CE [N]
    double dVelocity = 0;     // dF/dv at fixed L_CE and a [N s/m]
    double dFiberLength = 0;  // dF/dL_CE at fixed v and a [N/m]
};
// Exact (forward-mode automatic differentiation of fiberForce).
FiberForcePartials fiberForcePartials(const HillParameters& p, double fiberVelocity, double activation,
                                      double fiberLength);

// Partial derivatives of fiberVelocity, exact (forward-mode automatic
// differentiation of the same code path, so they cannot drift from it).
struct FiberVelocityPartials {
    double velocity = 0;     // dL_CE/dt [m/s]
    double dForce = 0;       // d v / d F_SE at fixed L_CE and a [m/(s N)]
    double dFiberLength = 0; // d v / d L_CE at fixed F_SE and a [1/s]
};
FiberVelocityPartials fiberVelocityPartials(const HillParameters& p, double tendonForce,
                                            double activation, double fiberLength);
// The same partials for an integrator's Jacobian, continuous across the
// force-velocity kink at v = 0 (F_SE = a Fo F_iso, where dv/dF jumps from
// the concentric to the eccentric branch's slope): within +-halfWidth F_iso of
// the kink, the partials at the window's two edges blended linearly in the
// force. Outside the window they are fiberVelocityPartials exactly; the
// velocity itself is never changed (only what a W-method's matrix is built
// from, which any matrix serves without loss of order).
FiberVelocityPartials fiberVelocityPartialsAcrossKink(const HillParameters& p, double tendonForce,
                                                      double activation, double fiberLength,
                                                      double halfWidth);

// d(dL_CE/dt)/dL_CE at fixed L_MT and a, through both F_SE(L_MT, L_CE) and
// F_iso(L_CE): the 1x1 Jacobian an implicit treatment of L_CE needs [1/s].
double fiberVelocityLengthJacobian(const HillParameters& p, double mtLength, double activation,
                                   double fiberLength);
// The same with the partials blended across the kink (halfWidth as above).
double fiberVelocityLengthJacobianAcrossKink(const HillParameters& p, double mtLength, double activation,
                                             double fiberLength, double halfWidth);

// The L_CE at which the CC is isometric: F_SE(L_MT, L_CE) = a Fo F_iso(L_CE),
// a floored at a_min as in fiberVelocity, so its velocity there is 0.
struct IsometricSolution {
    double fiberLength = 0;  // NaN when !found
    bool found = false;
    int evaluations = 0;     // residual evaluations used
};
// Bracket: the root has F_SE <= a Fo, so it lies in
// [L_MT - Ls - sqrt(a Fo / k_SE), L_MT - Ls]; the residual is >= 0 at the
// lower end and < 0 at the upper one. A 32-cell scan from the short end picks
// the first sign change (the shortest stable root: up to three roots exist
// near the force-length floor), then bisection to 1e-12 Lo. Bounded work;
// fails (NaN) when L_MT - Ls <= 0, on non-finite input, or when even a fibre of
// (almost) zero length cannot tension the SEC enough.
IsometricSolution isometricFiberLength(const HillParameters& p, double mtLength,
                                       double activation);

// The CC without force-velocity and with an elastic SEC: its length is the
// isometric root of F_SE(L_MT - L_CE) = a Fo F_iso(L_CE) at every instant, and
// its velocity the root's rate, from the implicit function theorem:
// v = (k_T dL_MT/dt - Fo F_iso da/dt) / (k_T + a Fo dF_iso/dL_CE), k_T the
// SEC stiffness dF_SE/dL_SE (series springs). `activation` is floored at a_min
// as everywhere (da/dt counts only above the floor).
struct IsometricFiberMotion {
    bool found = false;
    double fiberLength = 0, fiberVelocity = 0, force = 0;  // NaN when !found
    double dForceDmtLength = 0;      // dF/dL_MT [N/m]
    double dForceDactivation = 0;    // dF/da [N]
    double dVelocityDmtLength = 0;   // dv/dL_MT [1/s] (central difference of the root)
    double dVelocityDmtVelocity = 0; // dv/d(dL_MT/dt) [-]
};
// The root: Newton's method from the short end of isometricFiberLength's
// bracket (the root itself when F_iso = 1 there), the bracketing solver when
// Newton does not converge to a stable root inside the bracket. The start
// depends on L_MT and a only, so the force is a smooth function of the state.
IsometricFiberMotion isometricFiberMotion(const HillParameters& p, double mtLength, double mtVelocity,
                                          double activation, double activationRate);

// Umberger et al. (2003) energetics with the 2010 changes, per model.md 6.6.
struct MetabolicRates {
    double effectiveExcitation = 0;    // A
    double activationMaintenance = 0;  // h_AM [W/kg], floored at amFloor
    double shortening = 0;             // h_S [W/kg] (0 when lengthening)
    double lengthening = 0;            // h_L [W/kg] (0 when shortening)
    double work = 0;                   // w = -F_CE v / m [W/kg], signed; only max(0, w) counts
    double total = 0;                  // E_dot [W] = [(h_AM + h_S + h_L) S + max(0, w)] m
};
MetabolicRates metabolicRates(const HillParameters& p, double excitation, double activation,
                              double fiberLength, double fiberVelocity, double fiberForce);

}  // namespace stride::hill
