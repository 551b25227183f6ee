#include "musclemodel/hill_config.h"

#include <cctype>
#include <cmath>
#include <sstream>

namespace stride::hill {

namespace {

// value in the open interval (lo, hi)
double openRange(const Config& c, const std::string& key, double lo, double hi) {
    const double v = c.number(key);
    if (!(v > lo && v < hi)) {
        std::ostringstream os;
        os << "must lie strictly between " << lo << " and " << hi << ", found " << v;
        c.failAt(key, os.str());
    }
    return v;
}

// A time constant [ms] = c0 + c1 FT%, given as [c0, c1]; returned in s.
double timeConstant(const Config& c, const std::string& key, double ftPercent) {
    const std::vector<double> coeff = c.numbers(key, 2);
    const double ms = coeff[0] + coeff[1] * ftPercent;
    if (!(ms > 0)) {
        std::ostringstream os;
        os << "gives a time constant of " << ms << " ms at FT = " << ftPercent
           << " %; it must be positive";
        c.failAt(key, os.str());
    }
    return 1e-3 * ms;
}

EnergeticsParameters readEnergetics(const Config& e) {
    e.allowOnly(hillEnergeticsKeys());
    EnergeticsParameters p;
    p.aerobicScale = e.positive("aerobic_scale");
    p.amFtCoeff = e.nonNegative("am_ft_coeff");
    p.amConst = e.nonNegative("am_const");
    p.amExponent = e.positive("am_exponent");
    p.amFlBase = e.inRange("am_fl_base", 0.0, 1.0);
    p.amFloor = e.nonNegative("am_floor");
    p.stCoeff = e.nonNegative("st_coeff");
    p.ftCoeff = e.nonNegative("ft_coeff");
    p.vmaxStBase = e.positive("vmax_st_base");
    p.vmaxStExponent = e.number("vmax_st_exponent");
    p.lengtheningCoeff = e.nonNegative("lengthening_coeff");
    return p;
}

bool isPlainName(const std::string& s) {
    if (s.empty()) return false;
    for (char ch : s) {
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
    }
    return true;
}

}  // namespace

const std::vector<std::string>& hillMuscleKeys() {
    static const std::vector<std::string> keys = {
        "type", "name", "sides", "pcsa", "optimal_length", "slack_length", "ft", "path",
        "specific_tension", "density", "fl_width", "fl_floor", "vmax", "a_rel_base", "a_rel_ft",
        "fv_activation_scaling", "fv_activation_factor", "fv_umberger_exponent", "ecc_plateau",
        "ecc_slope_factor", "ecc_break", "sec_strain_at_fo", "tau_act", "tau_deact",
        "activation_min", "path_length_scale", "energetics", "force_velocity", "activation_dynamics",
        "force_length", "elastic_sec"};
    return keys;
}

const std::vector<std::string>& hillEnergeticsKeys() {
    static const std::vector<std::string> keys = {
        "aerobic_scale", "am_ft_coeff", "am_const", "am_exponent", "am_fl_base", "am_floor",
        "st_coeff", "ft_coeff", "vmax_st_base", "vmax_st_exponent", "lengthening_coeff"};
    return keys;
}

HillMuscleDefinition readHillMuscle(const Config& m) {
    m.allowOnly(hillMuscleKeys());
    HillMuscleDefinition d;
    HillParameters& p = d.parameters;

    d.name = m.string("name");
    if (!isPlainName(d.name))
        m.failAt("name", "a muscle name is letters, digits and '_', found '" + d.name + "'");

    const double pcsaCm2 = m.positive("pcsa");
    const double sigmaNcm2 = m.positive("specific_tension");
    const double density = m.positive("density");
    d.pcsa = 1e-4 * pcsaCm2;
    d.specificTension = 1e4 * sigmaNcm2;
    p.maxIsometricForce = pcsaCm2 * sigmaNcm2;
    p.optimalFiberLength = m.positive("optimal_length");
    p.tendonSlackLength = m.positive("slack_length");
    p.fastTwitchFraction = m.inRange("ft", 0.0, 1.0);
    p.mass = density * d.pcsa * p.optimalFiberLength;
    const double ftPercent = 100.0 * p.fastTwitchFraction;

    p.flWidth = m.positive("fl_width");
    p.flFloor = openRange(m, "fl_floor", 0.0, 1.0);

    p.vmax = m.positive("vmax");
    p.aRel = m.number("a_rel_base") + m.number("a_rel_ft") * p.fastTwitchFraction;
    if (!(p.aRel > 0)) {
        std::ostringstream os;
        os << "a_R = a_rel_base + a_rel_ft FT = " << p.aRel << " must be positive";
        m.failAt("a_rel_base", os.str());
    }
    p.bRel = p.aRel * p.vmax;

    // Both option constants are checked when present, used when their option is on.
    if (m.has("fv_activation_factor")) m.positive("fv_activation_factor");
    if (m.has("fv_umberger_exponent")) m.number("fv_umberger_exponent");
    const std::string scaling = m.string("fv_activation_scaling");
    if (scaling == "van_soest_1993") {
        p.fvScaling = FvActivationScaling::VanSoest1993;
        p.fvActivationFactor = m.positive("fv_activation_factor");
    } else if (scaling == "umberger_2003") {
        p.fvScaling = FvActivationScaling::Umberger2003;
        p.fvUmbergerExponent = m.number("fv_umberger_exponent");
    } else if (scaling == "none") {
        p.fvScaling = FvActivationScaling::None;
    } else {
        m.failAt("fv_activation_scaling",
                 "unknown option '" + scaling + "' (van_soest_1993, umberger_2003, none)");
    }

    p.eccPlateau = m.number("ecc_plateau");
    if (!(p.eccPlateau > 1)) m.failAt("ecc_plateau", "the eccentric plateau C_ecc must exceed 1");
    p.eccSlopeFactor = m.positive("ecc_slope_factor");
    // The break point eccBreak C_ecc F_iso must lie on the eccentric branch,
    // above the isometric force F_iso and below the asymptote.
    p.eccBreak = openRange(m, "ecc_break", 1.0 / p.eccPlateau, 1.0);

    const double strainAtFo = m.positive("sec_strain_at_fo");
    const double stretchAtFo = strainAtFo * p.tendonSlackLength;
    p.tendonStiffness = p.maxIsometricForce / (stretchAtFo * stretchAtFo);

    p.tauAct = timeConstant(m, "tau_act", ftPercent);
    p.tauDeact = timeConstant(m, "tau_deact", ftPercent);
    p.activationMin = openRange(m, "activation_min", 0.0, 1.0);

    p.energetics = readEnergetics(m["energetics"]);

    // Removal-study switches (optional, default true: the full model).
    p.forceVelocity = m.boolean("force_velocity", true);
    p.activationDynamics = m.boolean("activation_dynamics", true);
    p.forceLength = m.boolean("force_length", true);
    p.elasticTendon = m.boolean("elastic_sec", true);
    // Without force-velocity an elastic SEC's CC length follows from
    // F_SE = a Fo F_iso, whose rate needs da/dt; with a = u that would be the
    // excitation's time derivative, which the element does not have.
    if (!p.forceVelocity && !p.activationDynamics && p.elasticTendon)
        m.failAt("force_velocity",
                 "force_velocity: false with activation_dynamics: false needs elastic_sec: false");

    const double lengthScale = m.positive("path_length_scale");
    const Config path = m["path"];
    path.allowOnly({"coordinates", "coefficients"});
    const Config coords = path["coordinates"];
    if (!coords.isSequence() || coords.size() < 1 ||
        coords.size() > static_cast<std::size_t>(MusclePathPolynomial::kMaxCoordinates))
        coords.fail("a path crosses one or two joints: give a list of 1 or 2 coordinate names");
    for (std::size_t i = 0; i < coords.size(); ++i) {
        const std::string c = coords.at(i).asString();
        for (const auto& seen : d.pathCoordinates)
            if (seen == c) coords.at(i).fail("coordinate '" + c + "' is listed twice");
        d.pathCoordinates.push_back(c);
    }
    const std::size_t expected = d.pathCoordinates.size() == 1 ? 3 : 6;
    const std::vector<double> coefficients = path["coefficients"].asNumbers();
    if (coefficients.size() != expected) {
        std::ostringstream os;
        os << "a path in " << d.pathCoordinates.size() << " coordinate(s) has " << expected
           << " coefficients, found " << coefficients.size();
        path.failAt("coefficients", os.str());
    }
    d.path = MusclePathPolynomial(coefficients, lengthScale);
    return d;
}

}  // namespace stride::hill
