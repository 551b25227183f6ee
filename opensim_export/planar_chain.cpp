#include "opensim_export/planar_chain.h"

#include <cmath>

namespace stride::opensim {

void Pose2::apply(double px, double py, double& gx, double& gy) const {
    const double c = std::cos(angle), s = std::sin(angle);
    gx = x + c * px - s * py;
    gy = y + s * px + c * py;
}

PlanarChain::PlanarChain(const RunnerModel& model) {
    const auto& matter = model.matter();
    for (const SegmentInfo& seg : model.segments()) {
        ChainBody b;
        b.name = seg.name;
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(seg.body);
        const SimTK::MobilizedBodyIndex parent = mb.getParentMobilizedBody().getMobilizedBodyIndex();
        for (std::size_t i = 0; i < bodies_.size(); ++i)
            if (model.segments()[i].body == parent) b.parent = static_cast<int>(i);
        if (b.parent >= 0) {
            const SimTK::Vec3 loc = mb.getDefaultInboardFrame().p();
            b.locX = loc[0];
            b.locY = loc[1];
            for (const Coordinate& c : model.coordinates())
                if (c.body == seg.body) b.q = static_cast<int>(c.q);
        }
        bodies_.push_back(b);
    }
}

int PlanarChain::index(const std::string& segment) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].name == segment) return static_cast<int>(i);
    return -1;
}

std::vector<Pose2> PlanarChain::poses(const std::vector<double>& q) const {
    std::vector<Pose2> out(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        const ChainBody& b = bodies_[i];
        if (b.parent < 0) continue;  // the root frame itself
        const Pose2& p = out[b.parent];
        Pose2& o = out[i];
        p.apply(b.locX, b.locY, o.x, o.y);
        o.angle = p.angle + q[b.q];
    }
    return out;
}

}  // namespace stride::opensim
