// A plugin for test_plugins.cpp, built as a MODULE library and loaded at run
// time: a constant generalized force on one coordinate,
//   - {type: TestPluginMoment, coordinate: knee_r, moment: 3.5}
// reported as output "test_plugin.<coordinate>.moment".
#include "model/build_context.h"
#include "model/outputs.h"
#include "model/runner_model.h"

namespace {

class ConstantMoment : public SimTK::Force::Custom::Implementation, public stride::OutputSource {
public:
    ConstantMoment(stride::Coordinate c, double moment) : c_(std::move(c)), moment_(moment) {}
    void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        mobilityForces[c_.u] += moment_;
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void outputNames(std::vector<std::string>& names) const override {
        names.push_back("test_plugin." + c_.name + ".moment");
    }
    void outputValues(const SimTK::State&, std::vector<double>& values) const override { values.push_back(moment_); }

private:
    stride::Coordinate c_;
    double moment_;
};

const bool registered = [] {
    stride::registerForceElement("TestPluginMoment", [](const stride::Config& c, stride::BuildContext& ctx) {
        c.allowOnly({"type", "coordinate", "moment"});
        auto* e = new ConstantMoment(ctx.coordinate(c["coordinate"], c.string("coordinate")), c.number("moment"));
        SimTK::Force::Custom(ctx.forces, e);
        ctx.model.addOutput(e);
    });
    return true;
}();

}  // namespace
