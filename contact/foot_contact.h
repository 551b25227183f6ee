// The FootContact force element: one per foot, the contact law of
// contact_law.h at each of the foot's points (heel and MTP on the rear foot,
// toe tip on the toes), applied at the points themselves.
#pragma once
#include <Simbody.h>

#include <string>
#include <vector>

#include "contact/contact_law.h"
#include "model/elements.h"
#include "model/implicit_terms.h"
#include "model/outputs.h"

namespace stride {

class FootContactElement : public SimTK::Force::Custom::Implementation,
                           public FootGroundContact,
                           public OutputSource,
                           public ImplicitTermsSource {
public:
    struct Point {
        std::string name;  // "heel"
        SimTK::MobilizedBody body;
        SimTK::Vec3 station;  // in the body frame [m]
    };

    // `forceSubsystem` owns the element's cache entry.
    FootContactElement(SimTK::SubsystemIndex forceSubsystem, std::string side,
                       ContactLawParameters law, std::vector<Point> points);

    // Name used in outputs: "foot_r".
    const std::string& name() const { return name_; }
    const ContactLawParameters& law() const { return law_; }
    // All point forces, totals and CoP at a State realized to at least Velocity.
    const FootContactForces& forces(const SimTK::State& s) const;

    // FootGroundContact
    const std::string& side() const override { return side_; }
    int numPoints() const override { return static_cast<int>(points_.size()); }
    const std::string& pointName(int i) const override { return points_.at(i).name; }
    SimTK::Vec2 force(const SimTK::State& s) const override;
    SimTK::Vec2 pointForce(const SimTK::State& s, int i) const override;
    double centerOfPressureX(const SimTK::State& s) const override;
    double lowestPointHeight(const SimTK::State& s) const override;
    void pointMotions(const SimTK::State& s, std::vector<ContactPointMotion>& out) const override;

    // OutputSource: "<name>.<point>.fx", "<name>.<point>.fy" per point, then
    // "<name>.fx", "<name>.fy", "<name>.cop_x" (NaN without load).
    void outputNames(std::vector<std::string>& names) const override;
    void outputValues(const SimTK::State& s, std::vector<double>& values) const override;

    // ImplicitTermsSource: J_P^T (dF/dv) J_P and J_P^T (dF/dp) J_P over the
    // loaded points, J_P the point's (x, y) station Jacobian.
    void addImplicitJacobians(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter,
                              ImplicitJacobians& j) const override;

    // Force::Custom::Implementation
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    // Not conservative (damping, friction): reported as zero.
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    struct Cache {
        std::vector<ContactPointKinematics> kinematics;
        FootContactForces forces;
    };

    void pointJacobian(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter, std::size_t i,
                       std::vector<double>& jx, std::vector<double>& jy) const;

    SimTK::SubsystemIndex forceSubsystem_;
    std::string side_, name_;
    ContactLawParameters law_;
    std::vector<Point> points_;
    // Lazy, valid from Stage::Velocity: the forces depend on q and u only.
    mutable SimTK::CacheEntryIndex cacheIndex_;
};

}  // namespace stride
