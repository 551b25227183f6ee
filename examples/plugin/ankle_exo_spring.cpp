// AnkleExoSpring: a passive ankle exoskeleton, one linear rotational spring per
// ankle acting on the dorsiflexion angle theta (user convention, + = toes up):
//
//   M = -k (theta - theta0)                          [N m], + dorsiflexing
//
// Model file entry (under `forces:`; the model names this plugin in `plugins:`):
//   - {type: AnkleExoSpring, sides: [r, l], stiffness: 80, rest_angle_deg: 5}
// Outputs (outputs.sto): ankle_exo_<side>.moment [N m], + dorsiflexing.
//
// The pattern of every stride force element (docs/extending.md): a
// SimTK::Force::Custom::Implementation that adds its generalized force in
// calcForce, a factory that reads and checks its YAML entry and adds it to the
// force subsystem, and a registration under its `type:` name.
#include "model/build_context.h"
#include "model/outputs.h"
#include "model/runner_model.h"

namespace {

using stride::BuildContext;
using stride::Config;
using stride::Coordinate;

class AnkleExoSpring : public SimTK::Force::Custom::Implementation, public stride::OutputSource {
public:
    AnkleExoSpring(const std::string& side, Coordinate ankle, double stiffness, double restAngle)
        : name_("ankle_exo_" + side), ankle_(std::move(ankle)), k_(stiffness), theta0_(restAngle) {}

    // The moment on the user angle: depends on q only, so it is valid at any
    // State realized to Stage::Position (the simulation reads it at Dynamics).
    double moment(const SimTK::State& s) const {
        const double theta = ankle_.userSign * s.getQ()[ankle_.q];
        return -k_ * (theta - theta0_);
    }

    // Simbody: a moment M along the user angle is userSign * M on the mobility u.
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        mobilityForces[ankle_.u] += ankle_.userSign * moment(s);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const double d = ankle_.userSign * s.getQ()[ankle_.q] - theta0_;
        return 0.5 * k_ * d * d;
    }
    // A spring: Simbody may compute it once per Position stage.
    bool dependsOnlyOnPositions() const override { return true; }

    // stride: the columns this element adds to outputs.sto.
    void outputNames(std::vector<std::string>& names) const override { names.push_back(name_ + ".moment"); }
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override {
        values.push_back(moment(s));
    }

private:
    std::string name_;
    Coordinate ankle_;
    double k_, theta0_;  // [N m/rad], [rad]
};

// Reads the entry (bad input is an InputError naming file, line and key),
// adds one spring per side to the System and registers its outputs.
void buildAnkleExoSpring(const Config& element, BuildContext& ctx) {
    element.allowOnly({"type", "sides", "stiffness", "rest_angle_deg"});
    const double k = element.nonNegative("stiffness");
    const double theta0 = element.number("rest_angle_deg", 0.0) * SimTK::Pi / 180;
    for (const std::string& side : ctx.sides(element)) {
        auto* spring = new AnkleExoSpring(side, ctx.coordinate(element, "ankle_" + side), k, theta0);
        SimTK::Force::Custom(ctx.forces, spring);  // the force subsystem owns `spring`
        ctx.model.addOutput(spring);
    }
}

// Runs when stride loads the plugin (dlopen), before any model is built.
const bool registered = [] {
    stride::registerForceElement("AnkleExoSpring", buildAnkleExoSpring);
    return true;
}();

}  // namespace
