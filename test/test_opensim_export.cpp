// The OpenSim export's geometry and motion, against Simbody and the model:
// - PlanarChain's body frames are Simbody's (the .osim joints are built from them);
// - a path's length is the planar geometry's, and the model's muscles are
//   fitted within millimetres of their lengths;
// - the full-stride motion is the step followed by its mirror image.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "model/opensim_names.h"
#include "opensim_export/path_fit.h"
#include "opensim_export/planar_chain.h"
#include "simulate/run.h"
#include "simulate/stride_motion.h"
#include "synthetic_step.h"

using namespace stride;
using namespace stride::testing;
using stride::opensim::PlanarChain;

namespace {

// The station of every body's origin and of (0.1, -0.05) in the root's frame, by Simbody.
void expectChainMatchesSimbody(const RunnerModel& m, const std::vector<double>& q) {
    SimTK::State s = m.defaultState();
    for (std::size_t i = 0; i < q.size(); ++i) s.updQ()[static_cast<int>(i)] = q[i];
    m.system().realize(s, SimTK::Stage::Position);
    const PlanarChain chain(m);
    const auto poses = chain.poses(q);
    const SimTK::Transform X_GR = m.body(chain.bodies()[0].name).getBodyTransform(s);
    for (std::size_t b = 0; b < chain.bodies().size(); ++b) {
        const SimTK::Vec3 g = m.body(chain.bodies()[b].name).findStationLocationInGround(s, SimTK::Vec3(0.1, -0.05, 0));
        const SimTK::Vec3 inRoot = ~X_GR * g;
        double x, y;
        poses[b].apply(0.1, -0.05, x, y);
        EXPECT_NEAR(x, inRoot[0], 1e-12) << chain.bodies()[b].name;
        EXPECT_NEAR(y, inRoot[1], 1e-12) << chain.bodies()[b].name;
    }
}

}  // namespace

TEST(PlanarChain, BodyFramesAreSimbodysAtAnyPose) {
    const RunnerModel& m = sharedModel();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-1.2, 1.2);
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<double> q(m.coordinates().size());
        for (double& v : q) v = angle(rng);
        expectChainMatchesSimbody(m, q);
    }
}

// Law: a path through two fixed points on the trunk and the thigh has length
// |p_trunk - R(q) p_thigh| about the hip (the hip at the trunk's origin), as
// the planar geometry gives it. The model's muscles, whose lengths are
// polynomials of the joint angles, are fitted within millimetres.
TEST(PathFit, PathLengthIsTheGeometryAndTheModelsMusclesFitWithinMillimetres) {
    const RunnerModel& m = sharedModel();
    const PlanarChain chain(m);
    const std::vector<opensim::PathPoint> truth = {{"trunk", 0.05, 0.10}, {"thigh_r", 0.03, -0.12}};
    const int hip = static_cast<int>(m.coordinate("hip_r").q);
    std::vector<double> base(m.coordinates().size(), 0.0);
    // Its length at hip angles q from the planar geometry: c^2 = a^2 + b^2 - 2ab cos(angle between).
    for (double qh : {-0.5, 0.0, 0.7}) {
        std::vector<double> q = base;
        q[hip] = qh;
        const double ax = 0.05, ay = 0.10, bx = std::cos(qh) * 0.03 + std::sin(qh) * 0.12,
                     by = std::sin(qh) * 0.03 - std::cos(qh) * 0.12;
        EXPECT_NEAR(opensim::pathLength(chain, truth, q), std::hypot(ax - bx, ay - by), 1e-12);
    }
    std::vector<std::pair<double, double>> range(m.coordinates().size(), {-0.3, 0.3});
    range[hip] = {-0.5, 1.2};
    double worst = 0;
    for (const Muscle* mu : m.muscles()) {
        if (mu->side() != "r") continue;
        const auto fit = opensim::fitMusclePath(m, chain, *mu, range, base);
        EXPECT_LT(fit.lengthRms, 0.004) << mu->name();
        EXPECT_LT(fit.momentArmRms, 0.012) << mu->name();
        EXPECT_GE(fit.points.size(), 2u);
        worst = std::max(worst, fit.lengthRms);
    }
    std::printf("worst fitted L_MT RMS over hip -29..69 deg: %.2f mm\n", 1000 * worst);
}

TEST(OpenSimNames, GaitModelNamesAndOneCoordinateEach) {
    const RunnerModel& m = sharedModel();
    EXPECT_EQ(openSimCoordinate(m, m.coordinates()[0]).valuePath(), "/jointset/ground_pelvis/pelvis_tilt/value");
    EXPECT_EQ(openSimCoordinate(m, m.coordinate("knee_r")).speedPath(), "/jointset/knee_r/knee_angle_r/speed");
    EXPECT_EQ(openSimCoordinate(m, m.coordinate("ankle_l")).coordinate, "ankle_angle_l");
    std::set<std::string> names;
    for (const auto& c : m.coordinates()) names.insert(openSimCoordinate(m, c).coordinate);
    EXPECT_EQ(names.size(), m.coordinates().size());
}

// The second half of the stride is the first with the sides swapped, half a
// stride later and one step length further forward.
TEST(StrideMotion, TheSecondHalfMirrorsTheFirst) {
    const Solution sol = Solution::loadFile(sourcePath("models/runner2d_running.yaml"));
    const SimulationRun run = simulateSolution(sol, SimulateOptions{});
    const auto frames = fullStrideMotion(*run.model, *run.simulator, run.step, sol.strideDuration);
    const std::size_t n = frames.size() / 2;
    ASSERT_EQ(frames.size(), 2 * n);
    const RunnerModel& m = *run.model;
    const int x = 1, hipR = static_cast<int>(m.coordinate("hip_r").q), hipL = static_cast<int>(m.coordinate("hip_l").q);
    const double advance = run.step.samples.back().q[x] - run.step.samples.front().q[x];
    EXPECT_GT(advance, 0.5);
    ASSERT_EQ(m.feet().size(), 2u);
    ASSERT_EQ(m.feet()[0]->side(), "r");
    for (std::size_t i = 0; i < n; i += 37) {
        EXPECT_NEAR(frames[i + n].t - frames[i].t, sol.strideDuration / 2, 1e-12);
        EXPECT_EQ(frames[i + n].q[hipL], frames[i].q[hipR]);
        EXPECT_EQ(frames[i + n].q[hipR], frames[i].q[hipL]);
        EXPECT_NEAR(frames[i + n].q[x] - frames[i].q[x], advance, 1e-12);
        EXPECT_EQ(frames[i + n].footForce[1], frames[i].footForce[0]);  // feet: r, l
    }
}
