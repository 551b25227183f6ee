// How far one simulated stride is from another (a tight-tolerance reference):
// the accuracy half of `stride bench`.
#pragma once
#include <string>

#include "simulate/measures.h"
#include "simulate/stride.h"

namespace stride {

struct StrideDifference {
    double maxAngleRmsDeg = 0;  // worst RMS over the stride of a "*_deg" column [deg]
    std::string worstAngle;
    double maxGrfRmsBW = 0;     // worst RMS of a "GRF_*" column [BW]
    std::string worstGrf;
    double speedRelative = 0;         // |a - ref| / |ref|
    double strideLengthRelative = 0;
    double cotRelative = 0;
};

// RMS differences of the stride tables (same columns, same points) and
// relative differences of speed, stride length and cost of transport. Throws
// std::invalid_argument if the tables' columns or lengths differ.
StrideDifference compareStrides(const StrideTable& a, const Measures& ma, const StrideTable& ref,
                                const Measures& mref);

}  // namespace stride
