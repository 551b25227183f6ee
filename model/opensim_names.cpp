#include "model/opensim_names.h"

#include <map>

#include "model/runner_model.h"

namespace stride {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

struct KnownPin {
    const char* coordinate;
    double minDeg, maxDeg;  // OpenSim gait2392/gait10dof18musc ranges
};

const std::map<std::string, KnownPin>& knownPins() {
    static const std::map<std::string, KnownPin> pins = {
        {"hip", {"hip_flexion", -120, 120}},
        {"knee", {"knee_angle", -120, 10}},
        {"ankle", {"ankle_angle", -40, 30}},
        {"mtp", {"mtp_angle", -30, 30}},
    };
    return pins;
}

}  // namespace

OpenSimCoordinate openSimCoordinate(const RunnerModel& model, const Coordinate& c) {
    OpenSimCoordinate o;
    const bool root = !model.segments().empty() && c.body == model.segments().front().body;
    if (root) {
        o.joint = "ground_pelvis";
        static const char* names[] = {"pelvis_tilt", "pelvis_tx", "pelvis_ty"};
        static const double lo[] = {-90 * kDeg, -10, -1}, hi[] = {90 * kDeg, 10, 2};
        const int k = c.mobilizerQ < 3 ? c.mobilizerQ : 0;
        o.coordinate = names[k];
        o.rangeMin = lo[k];
        o.rangeMax = hi[k];
        return o;
    }
    o.joint = c.name;
    const auto underscore = c.name.rfind('_');
    const std::string base = underscore == std::string::npos ? c.name : c.name.substr(0, underscore);
    const std::string side = underscore == std::string::npos ? "" : c.name.substr(underscore);
    const auto it = knownPins().find(base);
    if (it == knownPins().end()) {
        o.coordinate = c.name;
        o.rangeMin = -kPi;
        o.rangeMax = kPi;
        return o;
    }
    o.coordinate = it->second.coordinate + side;
    o.rangeMin = it->second.minDeg * kDeg;
    o.rangeMax = it->second.maxDeg * kDeg;
    return o;
}

}  // namespace stride
