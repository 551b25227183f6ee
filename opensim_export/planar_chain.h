// The runner's tree as plain planar kinematics (x forward, y up, rotation
// about z), read from the Simbody System: what OpenSim path points need,
// without realizing a State.
#pragma once
#include <string>
#include <vector>

#include "model/runner_model.h"

namespace stride::opensim {

struct ChainBody {
    std::string name;       // segment name, e.g. "shank_r"
    int parent = -1;        // index into PlanarChain::bodies (-1: the root, on ground)
    double locX = 0, locY = 0;  // joint centre in the parent's frame [m]
    int q = -1;             // the pin's q index (-1: the root's planar joint)
};

struct Pose2 {
    double angle = 0, x = 0, y = 0;  // body frame in the root frame
    void apply(double px, double py, double& gx, double& gy) const;  // station -> root frame
};

class PlanarChain {
public:
    explicit PlanarChain(const RunnerModel& model);
    const std::vector<ChainBody>& bodies() const { return bodies_; }
    int index(const std::string& segment) const;  // -1 if absent
    // Frames of every body in the root's frame at coordinates q (Simbody order).
    std::vector<Pose2> poses(const std::vector<double>& q) const;

private:
    std::vector<ChainBody> bodies_;  // parents before children
};

}  // namespace stride::opensim
