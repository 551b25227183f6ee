// OpenSim names of the model's coordinates: the joint and coordinate names of
// OpenSim's gait models (gait10dof18musc; mtp_angle from gait2392) where such a
// model has the coordinate, so that storage files and exported models read in
// OpenSim's tools as they would for its own models. Values are Simbody's q,
// which is OpenSim's coordinate value (both rotate about +z with x forward,
// y up): hip flexion +, knee_angle NEGATIVE in flexion, ankle dorsiflexion +,
// MTP extension +, pelvis_tilt + when the trunk leans back.
#pragma once
#include <string>

#include "model/build_context.h"

namespace stride {

class RunnerModel;

struct OpenSimCoordinate {
    std::string joint;       // e.g. "knee_r", "ground_pelvis"
    std::string coordinate;  // e.g. "knee_angle_r", "pelvis_tilt"
    double rangeMin = 0, rangeMax = 0;  // OpenSim's range [rad or m]
    // "/jointset/<joint>/<coordinate>/value" (or "/speed").
    std::string valuePath() const { return "/jointset/" + joint + "/" + coordinate + "/value"; }
    std::string speedPath() const { return "/jointset/" + joint + "/" + coordinate + "/speed"; }
};

// The root's three coordinates map to ground_pelvis (pelvis_tilt, pelvis_tx,
// pelvis_ty); the pins hip, knee, ankle, mtp to hip_flexion, knee_angle,
// ankle_angle, mtp_angle with the side suffix; any other pin keeps its own
// name as joint and coordinate (ranges: -180..180 deg).
OpenSimCoordinate openSimCoordinate(const RunnerModel& model, const Coordinate& c);

}  // namespace stride
