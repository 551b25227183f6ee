#include "contact/foot_contact.h"

#include <algorithm>
#include <limits>

#include "model/build_context.h"
#include "model/builtin_elements.h"
#include "model/runner_model.h"

namespace stride {

FootContactElement::FootContactElement(SimTK::SubsystemIndex forceSubsystem, std::string side,
                                       ContactLawParameters law, std::vector<Point> points)
    : forceSubsystem_(forceSubsystem),
      side_(std::move(side)),
      name_("foot_" + side_),
      law_(law),
      points_(std::move(points)) {}

void FootContactElement::realizeTopology(SimTK::State& s) const {
    Cache initial;
    initial.kinematics.resize(points_.size());
    initial.forces.points.resize(points_.size());
    cacheIndex_ = s.allocateLazyCacheEntry(forceSubsystem_, SimTK::Stage::Velocity,
                                           new SimTK::Value<Cache>(initial));
}

const FootContactForces& FootContactElement::forces(const SimTK::State& s) const {
    if (!s.isCacheValueRealized(forceSubsystem_, cacheIndex_)) {
        Cache& c =
            SimTK::Value<Cache>::updDowncast(s.updCacheEntry(forceSubsystem_, cacheIndex_)).upd();
        for (std::size_t i = 0; i < points_.size(); ++i) {
            const Point& p = points_[i];
            const SimTK::Vec3 r = p.body.findStationLocationInGround(s, p.station);
            const SimTK::Vec3 v = p.body.findStationVelocityInGround(s, p.station);
            c.kinematics[i] = ContactPointKinematics{r[0], r[1], v[0], v[1]};
        }
        computeFootContact(law_, c.kinematics, c.forces);
        s.markCacheValueRealized(forceSubsystem_, cacheIndex_);
    }
    return SimTK::Value<Cache>::downcast(s.getCacheEntry(forceSubsystem_, cacheIndex_))
        .get()
        .forces;
}

void FootContactElement::calcForce(const SimTK::State& s,
                                   SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const FootContactForces& f = forces(s);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const ContactPointForce& pf = f.points[i];
        if (pf.fy == 0 && pf.fx == 0) continue;
        points_[i].body.applyForceToBodyPoint(s, points_[i].station, SimTK::Vec3(pf.fx, pf.fy, 0),
                                              bodyForces);
    }
}

void FootContactElement::addImplicitJacobians(const SimTK::State& s,
                                              const SimTK::SimbodyMatterSubsystem& matter,
                                              ImplicitJacobians& jac) const {
    const FootContactForces& f = forces(s);
    const auto& kinematics =
        SimTK::Value<Cache>::downcast(s.getCacheEntry(forceSubsystem_, cacheIndex_)).get().kinematics;
    SimTK::RowVector_<SimTK::Vec3> js;
    const int nu = s.getNU();
    std::vector<double> jx(nu), jy(nu);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (f.points[i].fy <= 0) continue;
        const ContactPointJacobian d = contactPointJacobian(law_, kinematics[i]);
        matter.calcStationJacobian(s, points_[i].body.getMobilizedBodyIndex(), points_[i].station, js);
        for (int a = 0; a < nu; ++a) {
            const SimTK::Vec3& c = js[a];
            jx[a] = c[0];
            jy[a] = c[1];
        }
        // Q += J^T F: dQ/du = J^T (dF/dv) J, and with qdot = u for this tree
        // of pins and a planar joint, dQ/dq = J^T (dF/dp) J.
        for (int a = 0; a < nu; ++a) {
            const double ja[2] = {jx[a], jy[a]};
            if (ja[0] == 0 && ja[1] == 0) continue;
            for (int b = 0; b < nu; ++b) {
                const double jb[2] = {jx[b], jy[b]};
                if (jb[0] == 0 && jb[1] == 0) continue;
                double du = 0, dq = 0;
                for (int r = 0; r < 2; ++r)
                    for (int c = 0; c < 2; ++c) {
                        du += ja[r] * d.dVelocity[r][c] * jb[c];
                        dq += ja[r] * d.dPosition[r][c] * jb[c];
                    }
                jac.dQdu(a, b) += du;
                jac.dQdq(a, b) += dq;
            }
        }
    }
}

SimTK::Vec2 FootContactElement::force(const SimTK::State& s) const {
    const FootContactForces& f = forces(s);
    return SimTK::Vec2(f.fx, f.fy);
}

SimTK::Vec2 FootContactElement::pointForce(const SimTK::State& s, int i) const {
    const ContactPointForce& p = forces(s).points.at(static_cast<std::size_t>(i));
    return SimTK::Vec2(p.fx, p.fy);
}

double FootContactElement::centerOfPressureX(const SimTK::State& s) const { return forces(s).copX; }

double FootContactElement::lowestPointHeight(const SimTK::State& s) const {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Point& p : points_)
        lowest = std::min(lowest, p.body.findStationLocationInGround(s, p.station)[1]);
    return lowest;
}

void FootContactElement::outputNames(std::vector<std::string>& names) const {
    for (const Point& p : points_) {
        names.push_back(name_ + "." + p.name + ".fx");
        names.push_back(name_ + "." + p.name + ".fy");
    }
    names.push_back(name_ + ".fx");
    names.push_back(name_ + ".fy");
    names.push_back(name_ + ".cop_x");
}

void FootContactElement::outputValues(const SimTK::State& s, std::vector<double>& values) const {
    const FootContactForces& f = forces(s);
    for (const ContactPointForce& p : f.points) {
        values.push_back(p.fx);
        values.push_back(p.fy);
    }
    values.push_back(f.fx);
    values.push_back(f.fy);
    values.push_back(f.copX);
}

namespace {

// type: FootContact; one element per side. Body names in the file are base
// names ("foot"); the side's suffix ("_r") is appended.
void buildFootContact(const Config& element, BuildContext& ctx) {
    const FootContactSpec spec = readFootContactSpec(element);
    const Config pointsNode = element["points"];
    for (const std::string& side : ctx.sides(element)) {
        std::vector<FootContactElement::Point> points;
        for (std::size_t i = 0; i < spec.points.size(); ++i) {
            const ContactPointSpec& p = spec.points[i];
            const SimTK::MobilizedBody& body =
                ctx.body(pointsNode.at(i)["body"], p.body + "_" + side);
            points.push_back({p.name, body, SimTK::Vec3(p.stationX, p.stationY, 0)});
        }
        auto* foot = new FootContactElement(ctx.forces.getMySubsystemIndex(), side, spec.law,
                                            std::move(points));
        SimTK::Force::Custom handle(ctx.forces, foot);  // the subsystem owns `foot`
        (void)handle;
        ctx.model.addFoot(foot);
        ctx.model.addOutput(foot);
        ctx.model.addImplicitTerms(foot);
    }
}

}  // namespace

void registerContactElements() { registerForceElement("FootContact", buildFootContact); }

}  // namespace stride
