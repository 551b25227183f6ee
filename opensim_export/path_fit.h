// Fitting an OpenSim path (straight lines through one point per body, no
// wrapping) to a muscle's length function L_MT(q): least squares on the
// lengths and the moment arms (dL/dq) over a grid of the coordinates the
// muscle crosses.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "model/elements.h"
#include "opensim_export/planar_chain.h"

namespace stride::opensim {

struct PathPoint {
    std::string body;     // segment name
    double x = 0, y = 0;  // station in the body's frame [m]
};

struct PathFit {
    std::vector<PathPoint> points;  // origin, via points, insertion
    std::vector<int> coordinates;   // q indices the muscle crosses, proximal first
    double lengthRms = 0;           // [m] fitted minus model L_MT over the grid
    double momentArmRms = 0;        // [m] fitted minus model dL/dq, every coordinate
    double lengthRange = 0;         // [m] max - min of the model's L_MT over the grid
};

// `range[q]` is the interval of coordinate q the grid spans; `base` the pose
// of the coordinates the muscle does not cross. Throws std::runtime_error if
// the muscle's length depends on no coordinate or on bodies that are not one
// chain.
PathFit fitMusclePath(const RunnerModel& model, const PlanarChain& chain, const Muscle& muscle,
                      const std::vector<std::pair<double, double>>& range, const std::vector<double>& base);

// Length of a path at coordinates q.
double pathLength(const PlanarChain& chain, const std::vector<PathPoint>& points, const std::vector<double>& q);

}  // namespace stride::opensim
