// The model_changes operations (optimize/model_changes.h) as laws of the built
// model: scaled PCSA and specific tension change Fo by their product and the
// muscle mass with PCSA; FT moves a_R and the activation time constants; the
// SEC keeps its strain at Fo; `restore` brings back another model file's
// values; `passive_range` shifts the terms that limit a joint's range; named
// transforms apply a list from a file. Bad input names file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/config.h"
#include "model/runner_model.h"
#include "musclemodel/hill_muscle.h"
#include "optimize/model_changes.h"
#include "passive/riener_edrich.h"
#include "simulate/solution.h"
#include "model_fixture.h"

using namespace stride;
using namespace stride::testing;

namespace {

// The changes of `text` (a `changes:` list) written as if in the file `where`
// (their relative file names resolve against it; the file need not exist).
YAML::Node changed(const Config& model, const std::string& text, const std::string& where) {
    return applyModelChanges(model, Config::loadString("changes: " + text + "\n", where)["changes"]);
}

std::unique_ptr<RunnerModel> buildTree(const Config& model, const YAML::Node& tree) {
    return RunnerModel::build(model.derived(tree, ""));
}

const hill::HillParameters& hillOf(const RunnerModel& m, std::size_t i) {
    const auto* h = dynamic_cast<const HillMuscle*>(m.muscles()[i]);
    if (!h) throw std::logic_error("not a HillMuscle");
    return h->parameters();
}

// A file in the source tree's models/ folder (not written): relative names
// in changes "written there" resolve like those of models/transforms.yaml.
std::string inModels(const std::string& name) { return sourcePath("models/" + name); }

InputError errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted";
    return InputError("", 0, "", "");
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

RienerEdrichParameters passiveOf(const Config& model, const YAML::Node& tree) {
    const Config root = model.derived(tree, "");
    const Config forces = root["forces"];
    for (std::size_t i = 0; i < forces.size(); ++i)
        if (forces.at(i).string("type") == "RienerEdrichPassive") return readRienerEdrichParameters(forces.at(i));
    throw std::logic_error("no RienerEdrichPassive element");
}

}  // namespace

// Fo = PCSA sigma changes by the product of the factors; the muscle mass
// (rho PCSA Lo) by the PCSA factor; a_R = a_rel_base + a_rel_ft FT and
// tau = c0 + c1 FT% follow FT; vmax scales b_R = a_R vmax; the SEC carries Fo
// at the same strain (k_SE = Fo / (strain Ls)^2), and Lo, Ls, W do not move.
TEST(ModelChanges, ScaledMuscleParametersFollowTheirLaws) {
    const Config model = Config::loadFile(defaultModelPath());
    const YAML::Node tree = changed(
        model, "[{muscles: [HAM, SOL], scale: {pcsa: 0.9, specific_tension: 0.7, ft: 0.5, vmax: 0.75}}]",
        "experiment.yaml");
    const auto young = RunnerModel::build(model);
    const auto old = buildTree(model, tree);
    const Config d = model["muscle_defaults"];
    const double aBase = d.number("a_rel_base"), aFt = d.number("a_rel_ft");
    const std::vector<double> tauAct = d.numbers("tau_act", 2), tauDeact = d.numbers("tau_deact", 2);
    ASSERT_EQ(young->muscles().size(), old->muscles().size());
    int changedCount = 0;
    for (std::size_t i = 0; i < young->muscles().size(); ++i) {
        const Muscle* y = young->muscles()[i];
        const Muscle* o = old->muscles()[i];
        const hill::HillParameters& py = hillOf(*young, i);
        const hill::HillParameters& po = hillOf(*old, i);
        const bool isChanged = y->group() == "HAM" || y->group() == "SOL";
        changedCount += isChanged;
        const double fPcsa = isChanged ? 0.9 : 1, fSigma = isChanged ? 0.7 : 1, fFt = isChanged ? 0.5 : 1,
                     fVmax = isChanged ? 0.75 : 1;
        EXPECT_NEAR(o->pcsa(), fPcsa * y->pcsa(), 1e-15) << y->name();
        EXPECT_NEAR(o->maxIsometricForce(), fPcsa * fSigma * y->maxIsometricForce(), 1e-9) << y->name();
        EXPECT_NEAR(o->mass(), fPcsa * y->mass(), 1e-12) << y->name();
        EXPECT_NEAR(po.fastTwitchFraction, fFt * py.fastTwitchFraction, 1e-15) << y->name();
        EXPECT_NEAR(po.aRel, aBase + aFt * po.fastTwitchFraction, 1e-12) << y->name();
        EXPECT_NEAR(po.tauAct, 1e-3 * (tauAct[0] + tauAct[1] * 100 * po.fastTwitchFraction), 1e-12) << y->name();
        EXPECT_NEAR(po.tauDeact, 1e-3 * (tauDeact[0] + tauDeact[1] * 100 * po.fastTwitchFraction), 1e-12);
        if (isChanged) {
            EXPECT_LT(po.aRel, py.aRel);
            EXPECT_GT(po.tauAct, py.tauAct);  // c1 < 0: fewer fast fibres, slower activation
        }
        EXPECT_NEAR(po.vmax, fVmax * py.vmax, 1e-12) << y->name();
        EXPECT_NEAR(po.bRel, po.aRel * po.vmax, 1e-12) << y->name();
        // The SEC stretched by the same strain carries Fo in both models.
        const double strain = d.number("sec_strain_at_fo"), lce = po.optimalFiberLength;
        const double lmt = lce + (1 + strain) * po.tendonSlackLength;
        EXPECT_NEAR(hill::tendonForce(po, lmt, lce), o->maxIsometricForce(), 1e-6 * o->maxIsometricForce());
        EXPECT_NEAR(hill::tendonStrain(po, lmt, lce), strain, 1e-12);
        EXPECT_EQ(po.optimalFiberLength, py.optimalFiberLength);
        EXPECT_EQ(po.tendonSlackLength, py.tendonSlackLength);
        EXPECT_EQ(po.flWidth, py.flWidth);
    }
    EXPECT_EQ(changedCount, 4);  // r and l of two groups
}

// The shipped aging transform (models/transforms.yaml, study 3): Fo -30 %,
// PCSA -20 %, FT x 0.7, vmax 12 -> 9.6, on every muscle; force-length and SEC
// strain at Fo unchanged; only the hip passive moment changes.
TEST(ModelChanges, AgingTransformOfTheShippedFile) {
    const Config model = Config::loadFile(defaultModelPath());
    const YAML::Node tree =
        changed(model, "[{transform: aging, file: ../models/transforms.yaml}]", sourcePath("studies/x.yaml"));
    const auto young = RunnerModel::build(model);
    const auto old = buildTree(model, tree);
    for (std::size_t i = 0; i < young->muscles().size(); ++i) {
        const Muscle* y = young->muscles()[i];
        const Muscle* o = old->muscles()[i];
        EXPECT_NEAR(o->maxIsometricForce() / y->maxIsometricForce(), 0.7, 1e-12) << y->name();
        EXPECT_NEAR(o->pcsa() / y->pcsa(), 0.8, 1e-12) << y->name();
        EXPECT_NEAR(o->mass() / y->mass(), 0.8, 1e-12) << y->name();
        EXPECT_NEAR(hillOf(*old, i).fastTwitchFraction, 0.7 * hillOf(*young, i).fastTwitchFraction, 1e-12);
        EXPECT_NEAR(hillOf(*old, i).vmax, 9.6, 1e-12) << y->name();
        EXPECT_EQ(hillOf(*old, i).flWidth, hillOf(*young, i).flWidth);
        EXPECT_EQ(hillOf(*old, i).optimalFiberLength, hillOf(*young, i).optimalFiberLength);
    }
    const RienerEdrichParameters py = passiveOf(model, model.node()), po = passiveOf(model, tree);
    const RienerEdrichAngles phi = {20, 30, 5};
    EXPECT_NE(po.value(PassiveJoint::Hip, phi), py.value(PassiveJoint::Hip, phi));
    EXPECT_EQ(po.value(PassiveJoint::Knee, phi), py.value(PassiveJoint::Knee, phi));
    EXPECT_EQ(po.value(PassiveJoint::Ankle, phi), py.value(PassiveJoint::Ankle, phi));
}

// restore: the named muscles take the other model file's values of the named
// keys (written per muscle even where that file has them as defaults); the
// other muscles and parameters keep the change.
TEST(ModelChanges, RestoreBringsBackAnotherModelsValues) {
    const Config model = Config::loadFile(defaultModelPath());
    const YAML::Node tree = changed(model,
                                    "[{transform: aging, file: transforms.yaml},\n"
                                    " {muscles: [HAM, SOL, GAS], restore: [pcsa, specific_tension], from: runner2d.yaml}]",
                                    inModels("experiment.yaml"));
    const auto young = RunnerModel::build(model);
    const auto strong = buildTree(model, tree);
    for (std::size_t i = 0; i < young->muscles().size(); ++i) {
        const Muscle* y = young->muscles()[i];
        const Muscle* s = strong->muscles()[i];
        const std::string g = y->group();
        const bool restored = g == "HAM" || g == "SOL" || g == "GAS";
        EXPECT_NEAR(s->maxIsometricForce() / y->maxIsometricForce(), restored ? 1.0 : 0.7, 1e-12) << y->name();
        EXPECT_NEAR(s->mass() / y->mass(), restored ? 1.0 : 0.8, 1e-12) << y->name();
        EXPECT_NEAR(hillOf(*strong, i).vmax, 9.6, 1e-12) << y->name();  // not restored
    }
}

TEST(ModelChanges, RestoreErrorsNameFileLineAndKey) {
    const Config model = Config::loadFile(defaultModelPath());
    const std::string dir = makeTempDir("restore");
    const std::string exp = dir + "/experiment.yaml";
    writeText(dir + "/fewer.yaml", modelTextWith("- name: GAS ", "- name: GAX "));
    const std::string text = "changes:\n  - {muscles: [GAS], restore: [pcsa], from: fewer.yaml}\n";
    InputError e = errorOf([&] { applyModelChanges(model, Config::loadString(text, exp)["changes"]); });
    EXPECT_EQ(e.file(), exp);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "changes[0].from");
    EXPECT_NE(std::string(e.what()).find("no muscle 'GAS'"), std::string::npos) << e.what();

    e = errorOf([&] { changed(model, "[{muscles: [HAM], restore: [pcsaa], from: fewer.yaml}]", exp); });
    EXPECT_EQ(e.key(), "changes[0].restore[0]");
    EXPECT_NE(std::string(e.what()).find("pcsaa"), std::string::npos);
    e = errorOf([&] { changed(model, "[{muscles: [HAM], restore: [pcsa], from: missing.yaml}]", exp); });
    EXPECT_EQ(e.key(), "changes[0].from");
    EXPECT_EQ(e.file(), exp);
    EXPECT_NE(std::string(e.what()).find(dir + "/missing.yaml"), std::string::npos) << e.what();
    e = errorOf([&] { changed(model, "[{muscles: [HAM], restore: [pcsa]}]", exp); });
    EXPECT_NE(std::string(e.what()).find("from"), std::string::npos);
    e = errorOf([&] { changed(model, "[{muscles: [HAM], restore: [pcsa], set: {ft: 0.3}, from: fewer.yaml}]", exp); });
    EXPECT_EQ(e.key(), "changes[0].set");
    e = errorOf([&] { changed(model, "[{muscles: [XYZ], restore: [pcsa], from: fewer.yaml}]", exp); });
    EXPECT_EQ(e.key(), "changes[0].muscles[0]");
    std::filesystem::remove_all(dir);
}

// passive_range: the hip term that limits flexion (negative moment growing
// with flexion) reaches at phi what it reached at phi + 8 deg, the extension
// limit at phi what it reached at phi - 13 deg; so the changed hip moment at
// phi equals the original's at phi + 8 deep in flexion (where the flexion
// term dominates) and at phi - 13 deep in extension. The terms are found by
// their coefficients, not their order.
TEST(ModelChanges, PassiveRangeShiftsTheLimitingTermsOfTheHip) {
    const std::string flexTerm = "        - {sign: -1, c0: 1.3403, hip: 0.0305,  knee: -0.0226}\n";
    const std::string extTerm = "        - {sign: 1,  c0: 1.4655, hip: -0.0750, knee: -0.0034}\n";
    const std::string swapped = modelTextWith(extTerm + flexTerm, flexTerm + extTerm);
    for (const std::string& text : {readText(defaultModelPath()), swapped}) {
        const Config model = Config::loadString(text, "model.yaml");
        const YAML::Node tree =
            changed(model, "[{passive_range: {joint: hip, flexion_deg: -8, extension_deg: -13}}]", "e.yaml");
        buildTree(model, tree);  // a valid model
        const RienerEdrichParameters before = passiveOf(model, model.node()), after = passiveOf(model, tree);
        const auto& tb = before.moment[0].terms;
        const auto& ta = after.moment[0].terms;
        ASSERT_EQ(tb.size(), 2u);
        for (std::size_t k = 0; k < tb.size(); ++k) {
            const RangeLimit limit = rangeLimitOf(tb[k], PassiveJoint::Hip);
            ASSERT_TRUE(limit == RangeLimit::Positive || limit == RangeLimit::Negative);
            const double dphi = limit == RangeLimit::Positive ? 8 : -13;
            for (double hip : {-30.0, 0.0, 40.0})
                EXPECT_NEAR(ta[k].value({hip, 30, 0}), tb[k].value({hip + dphi, 30, 0}),
                            1e-12 * std::fabs(tb[k].value({hip + dphi, 30, 0})));
        }
        for (double knee : {0.0, 20.0}) {
            for (double hip = 70; hip <= 100; hip += 10) {
                const double m = before.value(PassiveJoint::Hip, {hip + 8, knee, 0});
                EXPECT_LT(m, -15);
                EXPECT_NEAR(after.value(PassiveJoint::Hip, {hip, knee, 0}), m, 0.005 * std::fabs(m)) << hip;
            }
            for (double hip = -40; hip >= -50; hip -= 5) {
                const double m = before.value(PassiveJoint::Hip, {hip - 13, knee, 0});
                EXPECT_GT(m, 100);
                EXPECT_NEAR(after.value(PassiveJoint::Hip, {hip, knee, 0}), m, 0.005 * std::fabs(m)) << hip;
            }
        }
        // Applied twice, the shifts add.
        const YAML::Node twice = changed(model,
                                         "[{passive_range: {joint: hip, flexion_deg: -8}},"
                                         " {passive_range: {joint: hip, flexion_deg: -8}}]",
                                         "e.yaml");
        const RienerEdrichParameters p2 = passiveOf(model, twice);
        for (std::size_t k = 0; k < tb.size(); ++k)
            if (rangeLimitOf(tb[k], PassiveJoint::Hip) == RangeLimit::Positive)
                EXPECT_NEAR(p2.moment[0].terms[k].value({50, 0, 0}), tb[k].value({66, 0, 0}), 1e-9);
    }
}

TEST(ModelChanges, PassiveRangeErrorsNameTheKey) {
    const Config model = Config::loadFile(defaultModelPath());
    auto keyOf = [&](const std::string& text) {
        return errorOf([&] { changed(model, text, "e.yaml"); }).key();
    };
    EXPECT_EQ(keyOf("[{passive_range: {joint: elbow, flexion_deg: -8}}]"), "changes[0].passive_range.joint");
    EXPECT_EQ(keyOf("[{passive_range: {joint: ankle, flexion_deg: -8}}]"), "changes[0].passive_range.flexion_deg");
    EXPECT_EQ(keyOf("[{passive_range: {joint: hip}}]"), "changes[0].passive_range");
    EXPECT_EQ(keyOf("[{passive_range: {joint: hip, flexion_deg: x}}]"), "changes[0].passive_range.flexion_deg");
    EXPECT_EQ(keyOf("[{passive_range: {joint: hip, flexion_deg: -8}, muscles: all}]"), "changes[0].muscles");
    // A term that grows in the direction it pushes is no range limit.
    const Config odd = Config::loadString(
        modelTextWith("{sign: 1,  c0: 1.4655, hip: -0.0750", "{sign: 1,  c0: 1.4655, hip: 0.0750"), "model.yaml");
    const InputError e = errorOf(
        [&] { changed(odd, "[{passive_range: {joint: hip, flexion_deg: -8}}]", "e.yaml"); });
    EXPECT_EQ(e.key(), "changes[0].passive_range.joint");
    EXPECT_NE(std::string(e.what()).find("term 0"), std::string::npos) << e.what();
    // Ankle: its ends are plantarflexion and dorsiflexion.
    const YAML::Node ankle = changed(model, "[{passive_range: {joint: ankle, dorsiflexion_deg: -5}}]", "e.yaml");
    const RienerEdrichParameters a0 = passiveOf(model, model.node()), a1 = passiveOf(model, ankle);
    // phi_A is plantarflexion: at 30 deg dorsiflexion the dorsiflexion limit dominates.
    EXPECT_NEAR(a1.value(PassiveJoint::Ankle, {0, 0, -30}), a0.value(PassiveJoint::Ankle, {0, 0, -35}),
                0.02 * std::fabs(a0.value(PassiveJoint::Ankle, {0, 0, -35})));
}

// Named transforms: unknown names list the known ones, a missing file is
// reported at `file`, a mistake inside a transform at the transforms file's
// own line, a transform that uses itself is refused.
TEST(ModelChanges, TransformErrorsNameFileLineAndKey) {
    const Config model = Config::loadFile(defaultModelPath());
    const std::string dir = makeTempDir("transforms");
    const std::string exp = dir + "/experiment.yaml", tf = dir + "/t.yaml";
    const std::string tfText =
        "good: [{muscles: all, scale: {pcsa: 0.5}}]\n"
        "bad:\n"
        "  - {muscles: [XYZ], set: {pcsa: 1}}\n"
        "loop: [{transform: loop2, file: t.yaml}]\n"
        "loop2: [{transform: loop, file: t.yaml}]\n";
    writeText(tf, tfText);
    InputError e = errorOf([&] { changed(model, "[{transform: nope, file: t.yaml}]", exp); });
    EXPECT_EQ(e.file(), exp);
    EXPECT_EQ(e.key(), "changes[0].transform");
    EXPECT_NE(std::string(e.what()).find("good, bad, loop, loop2"), std::string::npos) << e.what();
    e = errorOf([&] { changed(model, "[{transform: good, file: none.yaml}]", exp); });
    EXPECT_EQ(e.key(), "changes[0].file");
    e = errorOf([&] { changed(model, "[{transform: good}]", exp); });
    EXPECT_EQ(e.file(), exp);
    e = errorOf([&] { changed(model, "[{transform: bad, file: t.yaml}]", exp); });
    EXPECT_EQ(e.file(), tf);
    EXPECT_EQ(e.line(), lineOf(tfText, "- {muscles: [XYZ]"));
    EXPECT_EQ(e.key(), "bad[0].muscles[0]");
    e = errorOf([&] { changed(model, "[{transform: loop, file: t.yaml}]", exp); });
    EXPECT_NE(std::string(e.what()).find("uses itself"), std::string::npos) << e.what();
    e = errorOf([&] { changed(model, "[{muscles: all}]", exp); });
    EXPECT_NE(std::string(e.what()).find("set, scale or restore"), std::string::npos) << e.what();
    // A good one applies.
    const auto half = buildTree(model, changed(model, "[{transform: good, file: t.yaml}]", exp));
    const auto full = RunnerModel::build(model);
    EXPECT_NEAR(half->muscles()[0]->pcsa(), 0.5 * full->muscles()[0]->pcsa(), 1e-15);
    std::filesystem::remove_all(dir);
}

// The shipped study 3 experiments: their change lists (paths relative to
// studies/study3/) apply to the default model; older is Fo x 0.7 everywhere,
// strengthened the same but HAM, SOL and GAS at their young Fo.
TEST(ModelChanges, StudyThreeExperimentsChangeTheModelAsDocumented) {
    const Config model = Config::loadFile(defaultModelPath());
    const auto young = RunnerModel::build(model);
    for (const char* run : {"older", "strengthened"}) {
        const Config experiment = Config::loadFile(sourcePath(std::string("studies/study3/") + run + ".yaml"));
        EXPECT_EQ(resolvePath(experiment.string("model"), experiment.file()),
                  sourcePath("studies/study3/../../models/runner2d.yaml"));
        const auto m = buildTree(model, applyModelChanges(model, experiment["model_changes"]));
        for (std::size_t i = 0; i < young->muscles().size(); ++i) {
            const std::string g = young->muscles()[i]->group();
            const bool restored = std::string(run) == "strengthened" && (g == "HAM" || g == "SOL" || g == "GAS");
            EXPECT_NEAR(m->muscles()[i]->maxIsometricForce() / young->muscles()[i]->maxIsometricForce(),
                        restored ? 1.0 : 0.7, 1e-12)
                << run << " " << g;
            EXPECT_NEAR(hillOf(*m, i).vmax, 9.6, 1e-12);
        }
    }
}
