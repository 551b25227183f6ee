// The HillMuscle elements inside the full shipped model (models/runner2d.yaml
// built by RunnerModel::buildFromFile).
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <map>
#include <set>

#include "model/runner_model.h"
#include "musclemodel/hill_muscle.h"
#include "model_fixture.h"
#include "test_muscle_support.h"

using namespace stride;
using SimTK::State;

namespace {

std::unique_ptr<RunnerModel> shippedModel() {
    return RunnerModel::buildFromFile(stride::testing::shippedModelPath());
}

// A running-like pose in user angles (rad): hip flexion, knee flexion, ankle
// dorsiflexion, MTP extension, different on the two sides.
void setPose(const RunnerModel& model, State& s) {
    for (const Coordinate& c : model.coordinates()) {
        const bool right = c.name.size() > 2 && c.name.substr(c.name.size() - 2) == "_r";
        double user = 0;
        if (c.name.rfind("hip_", 0) == 0) user = right ? 0.4 : -0.2;
        else if (c.name.rfind("knee_", 0) == 0) user = right ? 0.3 : 1.1;
        else if (c.name.rfind("ankle_", 0) == 0) user = right ? 0.1 : -0.3;
        else if (c.name.rfind("mtp_", 0) == 0) user = right ? 0.0 : 0.2;
        else continue;  // trunk coordinates stay at their defaults
        s.updQ()[c.q] = user / c.userSign;
    }
}

}  // namespace

TEST(HillMuscleInModel, EighteenMusclesOnNineChannels) {
    const auto model = shippedModel();
    ASSERT_EQ(model->muscles().size(), 18u);
    EXPECT_EQ(model->channelNames().size(), 9u);
    std::set<std::string> names;
    for (const Muscle* m : model->muscles()) {
        names.insert(m->name());
        EXPECT_EQ(m->name(), m->group() + "_" + m->side());
        EXPECT_EQ(model->channelNames()[m->channel()], m->group());
        EXPECT_DOUBLE_EQ(m->phaseShift(), m->side() == "l" ? 0.5 : 0.0);
        EXPECT_NE(dynamic_cast<const HillMuscle*>(m), nullptr);
    }
    EXPECT_EQ(names.size(), 18u);
    EXPECT_TRUE(names.count("VAS_r") && names.count("VAS_l") && names.count("GAS_l"));
    EXPECT_GE(model->defaultState().getNZ(), 36);
}

// Law (virtual work): each muscle's generalized force on every coordinate is
// F_SE (-dL_MT/dq), dL_MT/dq by central differences of mtLength; zero on the
// coordinates its path does not cross.
TEST(HillMuscleInModel, GeneralizedForceIsTendonForceTimesMinusPathSlope) {
    const auto model = shippedModel();
    const SimTK::MultibodySystem& system = model->system();
    State s = model->defaultState();
    setPose(*model, s);
    system.realize(s, SimTK::Stage::Position);
    for (const Muscle* m : model->muscles()) {  // taut tendons: 2 % strain
        m->setActivation(s, 0.5);
        m->setFiberLength(s, m->mtLength(s) - 1.02 * m->tendonSlackLength());
    }
    system.realize(s, SimTK::Stage::Dynamics);

    int checkedNonZero = 0;
    for (const Muscle* m : model->muscles()) {
        const auto* hm = dynamic_cast<const HillMuscle*>(m);
        ASSERT_NE(hm, nullptr);
        const double F = m->tendonForce(s);
        ASSERT_GT(F, 0.0) << m->name();
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(model->matter().getNumBodies(),
                                                     SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        SimTK::Vector_<SimTK::Vec3> particleForces(0);
        SimTK::Vector tau(s.getNU(), 0.0);
        model->forces().getForce(hm->forceIndex()).calcForceContribution(s, bodyForces, particleForces,
                                                                         tau);
        for (const Coordinate& c : model->coordinates()) {
            State p = s;
            const double q0 = p.getQ()[c.q], h = 1e-6;
            p.updQ()[c.q] = q0 + h;
            system.realize(p, SimTK::Stage::Position);
            const double Lp = m->mtLength(p);
            p.updQ()[c.q] = q0 - h;
            system.realize(p, SimTK::Stage::Position);
            const double Lm = m->mtLength(p);
            const double expected = -F * (Lp - Lm) / (2 * h);
            EXPECT_NEAR(tau[c.u], expected, 1e-6 * F + 1e-9) << m->name() << " on " << c.name;
            if (std::abs(expected) > 1e-3 * F) ++checkedNonZero;
        }
        for (int i = 0; i < bodyForces.size(); ++i)
            EXPECT_EQ(bodyForces[i], SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    }
    // 12 one-joint muscles x 1 + 6 two-joint muscles x 2 crossings.
    EXPECT_EQ(checkedNonZero, 24);
}

// The muscle outputs reach the model's output list.
TEST(HillMuscleInModel, MuscleOutputsAreRegistered) {
    const auto model = shippedModel();
    std::vector<std::string> names;
    for (const OutputSource* o : model->outputs()) o->outputNames(names);
    std::set<std::string> all(names.begin(), names.end());
    for (const char* n : {"VAS_r.tendon_force", "GAS_l.metabolic_rate", "ILP_r.fiber_velocity",
                          "SOL_l.activation"})
        EXPECT_TRUE(all.count(n)) << n;
}

// Anatomy check of the paths and the sign chain t = userSign q: each muscle's
// moment in user convention (flexion/dorsiflexion +) has its textbook sign.
TEST(HillMuscleInModel, MomentsHaveAnatomicalSigns) {
    const auto model = shippedModel();
    const SimTK::MultibodySystem& system = model->system();
    State s = model->defaultState();
    setPose(*model, s);
    system.realize(s, SimTK::Stage::Position);
    for (const Muscle* m : model->muscles()) {
        m->setActivation(s, 0.5);
        m->setFiberLength(s, m->mtLength(s) - 1.02 * m->tendonSlackLength());
    }
    system.realize(s, SimTK::Stage::Dynamics);
    // group -> {joint, sign of the user-convention moment}
    const std::multimap<std::string, std::pair<std::string, int>> expected = {
        {"ILP", {"hip", +1}},  {"GLU", {"hip", -1}},   {"VAS", {"knee", -1}},
        {"BF", {"knee", +1}},  {"TA", {"ankle", +1}},  {"SOL", {"ankle", -1}},
        {"RF", {"hip", +1}},   {"RF", {"knee", -1}},   {"HAM", {"hip", -1}},
        {"HAM", {"knee", +1}}, {"GAS", {"knee", +1}},  {"GAS", {"ankle", -1}}};
    int checked = 0;
    for (const Muscle* m : model->muscles()) {
        const auto* hm = dynamic_cast<const HillMuscle*>(m);
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(model->matter().getNumBodies(),
                                                     SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        SimTK::Vector_<SimTK::Vec3> particleForces(0);
        SimTK::Vector tau(s.getNU(), 0.0);
        model->forces().getForce(hm->forceIndex()).calcForceContribution(s, bodyForces, particleForces,
                                                                         tau);
        auto range = expected.equal_range(m->group());
        for (auto it = range.first; it != range.second; ++it) {
            const Coordinate& c = model->coordinate(it->second.first + "_" + m->side());
            const double userMoment = tau[c.u] * c.userSign;  // generalized force on t = userSign q
            EXPECT_GT(userMoment * it->second.second, 0.0) << m->name() << " at " << c.name;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 24);
}

namespace {
InputError buildError(const std::string& from, const std::string& to) {
    try {
        stride::testing::buildText(stride::testing::modelTextWith(from, to));
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for '" << to << "'";
    return InputError("", 0, "", "");
}
}  // namespace

// Bad muscle input in the model file names the file, the line and the key.
TEST(HillMuscleInModel, BadInputNamesFileLineAndKey) {
    using stride::testing::lineOf;
    using stride::testing::readText;
    const std::string text = readText(stride::testing::defaultModelPath());

    const std::string vasPath = "path: {coordinates: [knee], coefficients: [0.1812388";
    auto coord = buildError(vasPath, "path: {coordinates: [kneee], coefficients: [0.1812388");
    EXPECT_EQ(coord.key(), "muscles[2].path.coordinates[0]") << coord.what();
    EXPECT_EQ(coord.line(), lineOf(text, vasPath)) << coord.what();
    EXPECT_NE(coord.reason().find("kneee_r"), std::string::npos) << coord.what();

    auto pcsa = buildError("pcsa: 108.8", "pcsa: -108.8");
    EXPECT_EQ(pcsa.key(), "muscles[2].pcsa");
    EXPECT_EQ(pcsa.line(), lineOf(text, "pcsa: 108.8"));

    // A default applies to every muscle; its error points at muscle_defaults'
    // line and key (not at the first muscle's).
    auto ecc = buildError("ecc_plateau: 1.45", "ecc_plateau: 0.8");
    EXPECT_EQ(ecc.key(), "muscle_defaults.ecc_plateau");
    EXPECT_EQ(ecc.line(), lineOf(text, "ecc_plateau: 1.45"));

    auto unknown = buildError("    ft: 0.50\n    path: {coordinates: [knee]",
                              "    ft: 0.50\n    pcsa_cm2: 3\n    path: {coordinates: [knee]");
    EXPECT_EQ(unknown.key(), "muscles[2].pcsa_cm2") << unknown.what();
    EXPECT_EQ(unknown.line(), lineOf(text, "    ft: 0.50\n    path: {coordinates: [knee]") + 1) << unknown.what();
    auto unknownDefault = buildError("  vmax: 12.0", "  vmax_typo: 1\n  vmax: 12.0");
    EXPECT_EQ(unknownDefault.key(), "muscle_defaults.vmax_typo") << unknownDefault.what();
    EXPECT_EQ(unknownDefault.line(), lineOf(text, "  vmax: 12.0")) << unknownDefault.what();
}
