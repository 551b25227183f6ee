// The runner model as a whole: its size, its mass, conservation of energy in
// the bare skeleton, left-right mirror symmetry, the muscle path fits, and
// clear errors for bad model files.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/table.h"
#include "model/model_summary.h"
#include "model_fixture.h"

using namespace stride;
using namespace stride::testing;

TEST(Model, DefaultModelHasElevenCoordinatesAndFiftyEightStates) {
    auto m = RunnerModel::buildFromFile(defaultModelPath());
    EXPECT_EQ(m->coordinates().size(), 11u);
    EXPECT_EQ(m->muscles().size(), 18u);
    EXPECT_EQ(m->channelNames().size(), 9u);
    EXPECT_EQ(m->defaultState().getNY(), 58);
    EXPECT_EQ(m->feet().size(), 2u);
}

TEST(Model, TotalMassIsBodyMass) {
    // de Leva's segment masses add to 0.9999 of body mass (model.md 2).
    auto m = RunnerModel::buildFromFile(defaultModelPath());
    EXPECT_NEAR(totalMass(*m), 61.0, 0.01);
    // Simbody sees the same mass.
    SimTK::State s = m->defaultState();
    m->system().realize(s, SimTK::Stage::Position);
    EXPECT_NEAR(m->matter().calcSystemMass(s), totalMass(*m), 1e-12);
}

// The bare skeleton (gravity only: no muscles, passive torques, damping or
// contact) is conservative: kinetic + potential energy stays constant.
TEST(Model, SkeletonWithoutDissipationConservesEnergy) {
    Config c = Config::loadFile(defaultModelPath());
    YAML::Node root = YAML::Clone(c.node());
    root.remove("forces");
    root.remove("muscles");
    auto m = RunnerModel::build(Config(root, std::make_shared<const std::string>("bare.yaml"), ""));
    ASSERT_EQ(m->muscles().size(), 0u);
    SimTK::State s = m->defaultState();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-0.6, 0.6), speed(-3, 3);
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = angle(rng);
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = speed(rng);
    m->system().realize(s, SimTK::Stage::Velocity);
    const double e0 = m->system().calcEnergy(s);
    SimTK::RungeKuttaMersonIntegrator integ(m->system());
    integ.setAccuracy(1e-10);
    integ.initialize(s);
    integ.stepTo(0.5);
    const SimTK::State& s1 = integ.getState();
    m->system().realize(s1, SimTK::Stage::Velocity);
    const double e1 = m->system().calcEnergy(s1);
    const double ke = m->matter().calcKineticEnergy(s1);
    EXPECT_GT(ke, 1.0);  // it really moved
    EXPECT_NEAR(e1, e0, 1e-6 * std::fabs(e0) + 1e-6);
}

// Swapping the legs of a state (and of its excitations) swaps the legs of its
// derivatives: the model is left-right symmetric (a 2-D model, both legs in one
// plane). Excitations are constant in time so that u_left = u_right.
TEST(Model, MirroredStateGivesMirroredDerivatives) {
    auto m = RunnerModel::buildFromFile(defaultModelPath());
    const auto& sys = m->system();
    SimTK::State s = m->defaultState();
    ControlValues& cv = m->controls().upd(s);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(0, 1);
    for (int ch = 0; ch < cv.channels; ++ch) {
        const double e = 0.05 + 0.9 * uni(rng);
        for (int k = 0; k < ControlValues::kNodes; ++k) cv.nodes[ch * ControlValues::kNodes + k] = e;
    }
    cv.mtpStiffness = 40;
    // A running-like pose with the right foot in the ground and the left in the air.
    auto setAngle = [&](SimTK::State& st, const std::string& n, double deg) {
        const Coordinate& c = m->coordinate(n);
        st.updQ()[c.q] = deg * SimTK::Pi / 180 / c.userSign;
    };
    setAngle(s, "hip_r", 25);
    setAngle(s, "knee_r", 15);
    setAngle(s, "ankle_r", 5);
    setAngle(s, "hip_l", -10);
    setAngle(s, "knee_l", 70);
    setAngle(s, "ankle_l", -15);
    setAngle(s, "mtp_l", 10);
    s.updQ()[m->coordinates()[0].q] = -0.1;
    s.updQ()[m->coordinates()[2].q] = 0.78;  // right heel about 2 cm in the ground
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = uni(rng) * 2 - 1;
    sys.realize(s, SimTK::Stage::Position);
    for (const Muscle* mu : m->muscles()) {
        mu->setActivation(s, 0.02 + 0.9 * uni(rng));
        mu->setFiberLength(s, mu->optimalFiberLength() * (0.8 + 0.4 * uni(rng)));
    }
    // The mirror: swap every sided coordinate, speed and muscle state.
    auto mirrorName = [](const std::string& n) {
        std::string out = n;
        if (out.size() > 2 && out.substr(out.size() - 2) == "_r") out[out.size() - 1] = 'l';
        else if (out.size() > 2 && out.substr(out.size() - 2) == "_l") out[out.size() - 1] = 'r';
        return out;
    };
    SimTK::State mir = s;
    for (const auto& c : m->coordinates()) {
        const Coordinate& o = m->coordinate(mirrorName(c.name));
        mir.updQ()[o.q] = s.getQ()[c.q];
        mir.updU()[o.u] = s.getU()[c.u];
    }
    std::map<std::string, const Muscle*> muscles;
    for (const Muscle* mu : m->muscles()) muscles[mu->name()] = mu;
    for (const Muscle* mu : m->muscles()) {
        const Muscle* o = muscles.at(mirrorName(mu->name()));
        o->setActivation(mir, mu->activation(s));
        o->setFiberLength(mir, mu->fiberLength(s));
    }
    sys.realize(s, SimTK::Stage::Acceleration);
    sys.realize(mir, SimTK::Stage::Acceleration);
    // Contact must be active for the test to mean something.
    ASSERT_GT(m->foot("r")->force(s)[1], 10.0);
    for (const auto& c : m->coordinates()) {
        const Coordinate& o = m->coordinate(mirrorName(c.name));
        EXPECT_NEAR(mir.getUDot()[o.u], s.getUDot()[c.u], 1e-9 * (1 + std::fabs(s.getUDot()[c.u])))
            << c.name;
    }
    for (const Muscle* mu : m->muscles()) {
        const Muscle* o = muscles.at(mirrorName(mu->name()));
        EXPECT_NEAR(o->fiberVelocity(mir), mu->fiberVelocity(s), 1e-12) << mu->name();
        EXPECT_NEAR(o->tendonForce(mir), mu->tendonForce(s), 1e-9) << mu->name();
    }
}

// The shipped path polynomials reproduce the sampled gait10dof18musc path
// lengths (scaled to 1.66 m) within the fit's stated maximum error.
TEST(Model, MusclePathPolynomialsMatchTheSampledGeometry) {
    auto m = RunnerModel::buildFromFile(defaultModelPath());
    const Table samples = readCsv(sourcePath("data/geometry/mtlength_samples_gait10dof18musc_2015.csv"));
    const std::map<std::string, std::string> column = {
        {"ILP", "iliopsoas_r"}, {"GLU", "glut_max_r"}, {"VAS", "vasti_r"},  {"BF", "bifemsh_r"},
        {"TA", "tib_ant_r"},    {"SOL", "soleus_r"},   {"RF", "rect_fem_r"}, {"HAM", "hamstrings_r"},
        {"GAS", "gastroc_r"}};
    const double scale = 0.922222;
    SimTK::State s = m->defaultState();
    const double d2r = SimTK::Pi / 180;
    const auto hip = samples.column("hip_flex_deg"), knee = samples.column("knee_flex_deg"),
               ankle = samples.column("ankle_dorsi_deg");
    for (const Muscle* mu : m->muscles()) {
        if (mu->side() != "r") continue;
        const auto len = samples.column(column.at(mu->group()));
        double worst = 0;
        for (std::size_t i = 0; i < samples.numRows(); ++i) {
            s.updQ()[m->coordinate("hip_r").q] = hip[i] * d2r;
            s.updQ()[m->coordinate("knee_r").q] = -knee[i] * d2r;
            s.updQ()[m->coordinate("ankle_r").q] = ankle[i] * d2r;
            m->system().realize(s, SimTK::Stage::Position);
            worst = std::max(worst, std::fabs(mu->mtLength(s) - scale * len[i]));
        }
        EXPECT_LT(worst, 0.010 * scale) << mu->name();  // the fits' max errors are <= 9.2 mm
    }
}

// --- bad input: one clear error naming the file, the line and the key ---

namespace {
InputError buildError(const std::string& text) {
    try {
        buildText(text);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "the model built without error";
    return InputError("", 0, "", "");
}
}  // namespace

TEST(ModelBadInput, MissingKey) {
    const std::string text = modelTextWith("    izz: 0.1485\n", "");
    auto e = buildError(text);
    EXPECT_EQ(e.file(), "model.yaml");
    EXPECT_EQ(e.key(), "segments.thigh.izz");
    EXPECT_EQ(e.line(), lineOf(text, "  thigh:") + 1);
}

TEST(ModelBadInput, WrongType) {
    const std::string text = modelTextWith("mass: 9.016", "mass: heavy");
    auto e = buildError(text);
    EXPECT_EQ(e.key(), "segments.thigh.mass");
    EXPECT_EQ(e.line(), lineOf(text, "mass: heavy"));
}

TEST(ModelBadInput, NegativeMass) {
    const std::string text = modelTextWith("mass: 2.934", "mass: -2.934");
    auto e = buildError(text);
    EXPECT_EQ(e.key(), "segments.shank.mass");
    EXPECT_EQ(e.line(), lineOf(text, "mass: -2.934"));
    EXPECT_NE(e.reason().find("positive"), std::string::npos);
}

TEST(ModelBadInput, NonFiniteNumber) {
    // NaN, both infinities in YAML's spellings, and a literal that overflows.
    for (const std::string value : {".nan", ".inf", "-.Inf", "+.INF", "1e999"}) {
        const std::string text = modelTextWith("izz: 0.0357", "izz: " + value);
        auto e = buildError(text);
        EXPECT_EQ(e.key(), "segments.shank.izz") << value;
        EXPECT_EQ(e.line(), lineOf(text, "izz: " + value)) << value;
    }
    // Inside a list and in a muscle (merged with muscle_defaults), too.
    const std::string inList = modelTextWith("com: [0.0, -0.1826]", "com: [0.0, .nan]");
    EXPECT_EQ(buildError(inList).key(), "segments.shank.com[1]");
    const std::string inMuscle = modelTextWith("slack_length: 0.1070", "slack_length: .inf");
    EXPECT_EQ(buildError(inMuscle).line(), lineOf(inMuscle, "slack_length: .inf"));
}

// Found by fuzz/fuzz_model: factors a rigid body cannot have reached Simbody,
// whose exception escaped as a crash of `stride model check`.
TEST(ModelBadInput, OutOfPlaneInertiaFactorsARigidBodyCannotHave) {
    for (const std::string factors : {"[12.0, 0.2]", "[0.3, 0.2]", "[0.2, 1.5]"}) {
        const std::string text = modelTextWith("out_of_plane_inertia_factors: [1.0, 0.2]",
                                               "out_of_plane_inertia_factors: " + factors);
        auto e = buildError(text);
        EXPECT_EQ(e.key(), "out_of_plane_inertia_factors") << factors;
        EXPECT_EQ(e.line(), lineOf(text, "out_of_plane_inertia_factors: " + factors));
        EXPECT_NE(e.reason().find("triangle inequality"), std::string::npos) << e.reason();
    }
}

TEST(ModelBadInput, UnknownElementType) {
    const std::string text = modelTextWith("type: JointDamping", "type: JointDampner");
    auto e = buildError(text);
    EXPECT_EQ(e.line(), lineOf(text, "JointDampner"));
    EXPECT_NE(e.reason().find("unknown"), std::string::npos);
    EXPECT_NE(e.reason().find("JointDamping"), std::string::npos);  // lists the known types
}

TEST(ModelBadInput, UnknownMuscleType) {
    const std::string text = modelTextWith("  - name: SOL ", "  - type: Hill3Element\n    name: SOL ");
    auto e = buildError(text);
    EXPECT_EQ(e.line(), lineOf(text, "Hill3Element"));
}

TEST(ModelBadInput, PolynomialWithWrongNumberOfCoefficients) {
    const std::string text = modelTextWith("coefficients: [0.1812388, 0.05184006, -0.007432425]",
                                           "coefficients: [0.1812388, 0.05184006]");
    auto e = buildError(text);
    EXPECT_EQ(e.line(), lineOf(text, "coefficients: [0.1812388, 0.05184006]"));
    EXPECT_NE(e.key().find("coefficients"), std::string::npos) << e.key();
}

TEST(ModelBadInput, UnknownTopLevelKeyIsATypo) {
    const std::string text = modelTextWith("energetics:\n  resting_rate", "energetic:\n  resting_rate");
    auto e = buildError(text);
    EXPECT_EQ(e.key(), "energetic");
}
