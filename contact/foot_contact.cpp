#include "contact/foot_contact.h"

#include <algorithm>
#include <limits>

#include "model/build_context.h"
#include "model/runner_model.h"
#include "model/state_values.h"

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
            updStateValue<Cache>(s.updCacheEntry(forceSubsystem_, cacheIndex_));
        // findStationLocation/VelocityInGround's formulas, with each body's
        // pose and velocity fetched once for its points (each fetch is a
        // checked, dynamic_cast-ing accessor in Debian's Simbody).
        SimTK::MobilizedBodyIndex body;
        const SimTK::Transform* X_GB = nullptr;
        const SimTK::SpatialVec* V_GB = nullptr;
        for (std::size_t i = 0; i < points_.size(); ++i) {
            const Point& p = points_[i];
            if (!X_GB || p.body.getMobilizedBodyIndex() != body) {
                body = p.body.getMobilizedBodyIndex();
                X_GB = &p.body.getBodyTransform(s);
                V_GB = &p.body.getBodyVelocity(s);
            }
            const SimTK::Vec3 station = X_GB->R() * p.station;
            const SimTK::Vec3 r = X_GB->p() + station;
            const SimTK::Vec3 v = (*V_GB)[1] + (*V_GB)[0] % station;
            c.kinematics[i] = ContactPointKinematics{r[0], r[1], v[0], v[1]};
        }
        computeFootContact(law_, c.kinematics, c.forces);
        s.markCacheValueRealized(forceSubsystem_, cacheIndex_);
    }
    return stateValue<Cache>(s.getCacheEntry(forceSubsystem_, cacheIndex_)).forces;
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

// The (x, y) rows of a point's station Jacobian. In this planar tree every
// mobilizer is a pin about z or the planar joint (rotation about z, then x
// and y along its parent frame), so a column is z x (P - O) for a rotation
// about the mobilizer's origin O, or the translation axis: a few operations
// per ancestor instead of Simbody's general calcStationJacobian. Any other
// mobilizer falls back to that.
void FootContactElement::pointJacobian(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter,
                                       std::size_t i, std::vector<double>& jx, std::vector<double>& jy) const {
    std::fill(jx.begin(), jx.end(), 0.0);
    std::fill(jy.begin(), jy.end(), 0.0);
    const Point& p = points_[i];
    const SimTK::Vec3 P = p.body.findStationLocationInGround(s, p.station);
    for (SimTK::MobilizedBody b = p.body; !b.isGround(); b = b.getParentMobilizedBody()) {
        const int u0 = b.getFirstUIndex(s);
        const bool pin = SimTK::MobilizedBody::Pin::isInstanceOf(b);
        const bool planar = SimTK::MobilizedBody::Planar::isInstanceOf(b);
        if (!pin && !planar) {
            SimTK::RowVector_<SimTK::Vec3> js;
            matter.calcStationJacobian(s, p.body.getMobilizedBodyIndex(), p.station, js);
            for (int a = 0; a < static_cast<int>(jx.size()); ++a) {
                jx[a] = js[a][0];
                jy[a] = js[a][1];
            }
            return;
        }
        // The mobilizer's frame M: origin and z axis in ground.
        const SimTK::Transform X_GM = b.getBodyTransform(s) * b.getOutboardFrame(s);
        const SimTK::Vec3 r = P - X_GM.p();
        const SimTK::Vec3 z = X_GM.R().z();
        const SimTK::Vec3 v = SimTK::cross(z, r);  // per unit rotation rate
        jx[u0] += v[0];
        jy[u0] += v[1];
        if (planar) {  // translations along the parent's inboard frame F
            const SimTK::Transform X_GF = b.getParentMobilizedBody().getBodyTransform(s) * b.getInboardFrame(s);
            jx[u0 + 1] += X_GF.R().x()[0];
            jy[u0 + 1] += X_GF.R().x()[1];
            jx[u0 + 2] += X_GF.R().y()[0];
            jy[u0 + 2] += X_GF.R().y()[1];
        }
    }
}

void FootContactElement::addImplicitJacobians(const SimTK::State& s,
                                              const SimTK::SimbodyMatterSubsystem& matter,
                                              ImplicitJacobians& jac) const {
    const FootContactForces& f = forces(s);
    const auto& kinematics =
        stateValue<Cache>(s.getCacheEntry(forceSubsystem_, cacheIndex_)).kinematics;
    const int nu = s.getNU();
    std::vector<double> jx(nu), jy(nu);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (f.points[i].fy <= 0) continue;
        const ContactPointJacobian d = contactPointJacobian(law_, kinematics[i]);
        pointJacobian(s, matter, i, jx, jy);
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

void FootContactElement::pointMotions(const SimTK::State& s, std::vector<ContactPointMotion>& out) const {
    out.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const Point& p = points_[i];
        const SimTK::Vec3 r = p.body.findStationLocationInGround(s, p.station);
        const SimTK::Vec3 v = p.body.findStationVelocityInGround(s, p.station);
        out[i] = {SimTK::Vec2(r[0], r[1]), SimTK::Vec2(v[0], v[1])};
    }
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

namespace {
// This module's element types, registered when the library that holds it is
// loaded (before main, or when a plugin is opened), as a plugin registers its
// own: the model builder finds them by type name and calls no module.
const bool kRegistered = [] {
    registerForceElement("FootContact", buildFootContact);
    return true;
}();
}  // namespace

}  // namespace stride
