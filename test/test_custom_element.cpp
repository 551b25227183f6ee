// A user-defined force element, written and registered outside the core, then
// built from YAML: a linear rotational spring at each ankle (a passive ankle
// exoskeleton), M = -k (theta - theta0) on the dorsiflexion angle: one small
// class, one registration. The same element as a plugin built out of the tree
// is examples/plugin (docs/extending.md).
#include <gtest/gtest.h>

#include "model/build_context.h"
#include "model_fixture.h"

namespace {

using namespace stride;

class AnkleExoSpring : public SimTK::Force::Custom::Implementation {
public:
    AnkleExoSpring(Coordinate ankle, double stiffness, double restAngle)
        : ankle_(std::move(ankle)), k_(stiffness), theta0_(restAngle) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        const double theta = ankle_.userSign * s.getQ()[ankle_.q];  // dorsiflexion +
        // A moment M on the user angle is userSign * M on q.
        mobilityForces[ankle_.u] += ankle_.userSign * (-k_ * (theta - theta0_));
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const double d = ankle_.userSign * s.getQ()[ankle_.q] - theta0_;
        return 0.5 * k_ * d * d;
    }

private:
    Coordinate ankle_;
    double k_, theta0_;
};

void registerAnkleExoSpring() {
    registerForceElement("AnkleExoSpring", [](const Config& c, BuildContext& ctx) {
        c.allowOnly({"type", "sides", "stiffness", "rest_angle_deg"});
        const double k = c.nonNegative("stiffness");
        const double theta0 = c.number("rest_angle_deg", 0.0) * SimTK::Pi / 180;
        for (const auto& side : ctx.sides(c))
            SimTK::Force::Custom(ctx.forces,
                                 new AnkleExoSpring(ctx.coordinate(c, "ankle_" + side), k, theta0));
    });
}

}  // namespace

TEST(CustomElement, UserElementIsBuiltFromYamlAndActsOnTheAnkle) {
    registerAnkleExoSpring();
    const std::string text = stride::testing::modelTextWith(
        "forces:\n", "forces:\n  - {type: AnkleExoSpring, sides: [r], stiffness: 200, rest_angle_deg: 5}\n");
    auto with = stride::testing::buildText(text);
    auto without = RunnerModel::buildFromFile(stride::testing::defaultModelPath());
    // Same pose in both models; the difference of the generalized forces is the spring alone.
    auto generalizedForces = [](const RunnerModel& m) {
        SimTK::State s = m.defaultState();
        const Coordinate& ankle = m.coordinate("ankle_r");
        s.updQ()[m.coordinates()[2].q] = 1.5;  // feet well above the ground
        s.updQ()[ankle.q] = 20 * SimTK::Pi / 180 / ankle.userSign;  // 20 deg dorsiflexion
        m.system().realize(s, SimTK::Stage::Dynamics);
        return SimTK::Vector(m.system().getMobilityForces(s, SimTK::Stage::Dynamics));  // every element
    };
    const SimTK::Vector fw = generalizedForces(*with), fo = generalizedForces(*without);
    const Coordinate& ankle = with->coordinate("ankle_r");
    const double expected = ankle.userSign * (-200 * (20 - 5) * SimTK::Pi / 180);  // on q
    EXPECT_NEAR(fw[ankle.u] - fo[ankle.u], expected, 1e-9);
    // Only the right ankle is touched.
    for (int i = 0; i < fw.size(); ++i)
        if (i != ankle.u) EXPECT_NEAR(fw[i], fo[i], 1e-9) << "u " << i;
}

TEST(CustomElement, UnknownKeyOfAUserElementIsReportedWithItsLine) {
    registerAnkleExoSpring();
    const std::string text = stride::testing::modelTextWith(
        "forces:\n", "forces:\n  - {type: AnkleExoSpring, stiffnes: 200}\n");
    try {
        stride::testing::buildText(text);
        FAIL() << "built";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), stride::testing::lineOf(text, "stiffnes"));
        EXPECT_NE(e.key().find("stiffnes"), std::string::npos);
    }
}
