// The runner model: a Simbody System built from a YAML model file.
// Nothing numeric about the model lives in C++: every value comes from the file.
#pragma once
#include "model/simbody_build_check.h"
#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "model/build_context.h"
#include "model/controls.h"
#include "model/elements.h"
#include "model/implicit_terms.h"
#include "model/outputs.h"

namespace stride {

struct SegmentInfo {
    std::string name;  // e.g. "thigh_r"
    double mass = 0;   // [kg]
    SimTK::MobilizedBodyIndex body;
};

class RunnerModel {
public:
    // Build from a parsed model file; bad input throws InputError.
    static std::unique_ptr<RunnerModel> build(const Config& modelFile);
    static std::unique_ptr<RunnerModel> buildFromFile(const std::string& path) {
        return build(Config::loadFile(path));
    }

    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    const Config& config() const { return config_; }  // the model file it was built from

    SimTK::MultibodySystem& system() { return *system_; }
    const SimTK::MultibodySystem& system() const { return *system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return *matter_; }
    const SimTK::GeneralForceSubsystem& forces() const { return *forces_; }
    SimTK::SubsystemIndex forceSubsystemIndex() const { return forces_->getMySubsystemIndex(); }
    // The default State, realized to Stage::Model.
    const SimTK::State& defaultState() const { return defaultState_; }

    double bodyMass() const { return bodyMass_; }
    double gravity() const { return gravity_; }
    double bodyWeight() const { return bodyMass_ * gravity_; }

    // Coordinates in q order (equal to u order for this tree of pins and a planar joint).
    const std::vector<Coordinate>& coordinates() const { return coordinates_; }
    const Coordinate& coordinate(const std::string& name) const;  // throws std::out_of_range
    const std::vector<SegmentInfo>& segments() const { return segments_; }
    const SimTK::MobilizedBody& body(const std::string& segment) const;
    // The trunk's shoulder point (arm-swing force, stick figures), in the trunk frame.
    SimTK::Vec3 shoulderStation() const { return shoulder_; }

    const ControlsElement& controls() const { return *controls_; }
    const std::vector<const Muscle*>& muscles() const { return muscles_; }
    const std::vector<std::string>& channelNames() const { return channels_; }  // muscle groups
    const std::vector<const FootGroundContact*>& feet() const { return feet_; }
    const FootGroundContact* foot(const std::string& side) const;
    const std::vector<const OutputSource*>& outputs() const { return outputs_; }
    const std::vector<const PassiveMomentSource*>& passiveElements() const { return passive_; }
    // Elements that describe their stiff terms to the linearly implicit integrator.
    const std::vector<const ImplicitTermsSource*>& implicitTerms() const { return implicit_; }

    // Registration, used by element factories during build().
    // A muscle's group gets an excitation channel the first time it is seen.
    int channelFor(const std::string& group);
    void addMuscle(const Muscle* m) { muscles_.push_back(m); }
    void addFoot(const FootGroundContact* f) { feet_.push_back(f); }
    void addOutput(const OutputSource* o) { outputs_.push_back(o); }
    void addPassive(const PassiveMomentSource* p) { passive_.push_back(p); }
    void addImplicitTerms(const ImplicitTermsSource* e) { implicit_.push_back(e); }

private:
    RunnerModel() = default;
    // build() without its translation of Simbody's and yaml-cpp's exceptions.
    static std::unique_ptr<RunnerModel> buildUnchecked(const Config& modelFile);
    std::string name_, file_;
    Config config_;
    std::unique_ptr<SimTK::MultibodySystem> system_;
    std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
    std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
    SimTK::State defaultState_;
    double bodyMass_ = 0, gravity_ = 0;
    std::vector<Coordinate> coordinates_;
    std::vector<SegmentInfo> segments_;
    std::map<std::string, SimTK::MobilizedBody> bodies_;
    SimTK::Vec3 shoulder_{0};
    const ControlsElement* controls_ = nullptr;
    std::vector<const Muscle*> muscles_;
    std::vector<std::string> channels_;
    std::vector<const FootGroundContact*> feet_;
    std::vector<const OutputSource*> outputs_;
    std::vector<const PassiveMomentSource*> passive_;
    std::vector<const ImplicitTermsSource*> implicit_;
};

}  // namespace stride
