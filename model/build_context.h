// What a force-element factory sees while the System is built from the model
// file: the subsystems, the named bodies and coordinates, the controls, and
// the model it registers its reporting objects with.
#pragma once
#include "model/simbody_build_check.h"
#include <Simbody.h>

#include <map>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/registry.h"

namespace stride {

class ControlsElement;
class RunnerModel;

// A generalized coordinate of the tree. The user-convention angle (hip
// flexion +, knee flexion +, ankle dorsiflexion +, MTP extension +) is
// userSign * q.
struct Coordinate {
    std::string name;       // Simbody-side name, e.g. "knee_r"
    std::string userName;   // e.g. "knee_flexion_r"
    SimTK::MobilizedBodyIndex body;
    int mobilizerQ = 0;     // index of q (and u) within its mobilizer
    SimTK::QIndex q;
    SimTK::UIndex u;
    double userSign = 1.0;
    bool isAngle = true;
};

class BuildContext {
public:
    BuildContext(SimTK::MultibodySystem& system, SimTK::SimbodyMatterSubsystem& matter,
                 SimTK::GeneralForceSubsystem& forces, RunnerModel& model,
                 const ControlsElement& controls)
        : system(system), matter(matter), forces(forces), model(model), controls(controls) {}

    SimTK::MultibodySystem& system;
    SimTK::SimbodyMatterSubsystem& matter;
    SimTK::GeneralForceSubsystem& forces;
    RunnerModel& model;  // register muscles, contacts, outputs here
    const ControlsElement& controls;
    double bodyMass = 0;  // [kg]
    double gravity = 0;   // [m/s^2], magnitude, along -y

    // Lookups that fail with an InputError at `where` when the name is unknown.
    const SimTK::MobilizedBody& body(const Config& where, const std::string& name) const;
    const Coordinate& coordinate(const Config& where, const std::string& name) const;
    // A station (point fixed on a body) given as "[x, y]" in the body frame.
    SimTK::Vec3 station(const Config& where, const std::string& key) const;

    // Sides an element applies to: its `sides:` key (default [r, l]).
    std::vector<std::string> sides(const Config& element) const;

    std::map<std::string, SimTK::MobilizedBody> bodies;    // by segment name, e.g. "thigh_r"
    std::map<std::string, Coordinate> coordinates;         // by Simbody-side name
};

// A force-element factory: reads its YAML node (already checked to have the
// registered `type:`), adds its Force(s) to ctx.forces and registers its
// reporting objects with ctx.model. It must reject bad input with InputError.
using ForceElementFactory = void(const Config& element, BuildContext& ctx);
using ForceElementRegistry = Registry<ForceElementFactory>;

// Register a force element type (call from a module's register function or a plugin).
inline void registerForceElement(const std::string& type, ForceElementRegistry::Factory f) {
    ForceElementRegistry::instance().add(type, std::move(f));
}

}  // namespace stride
