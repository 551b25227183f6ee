#include "opensim_export/path_fit.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stride::opensim {

namespace {

constexpr double kFd = 1e-5;  // [rad] central differences for moment arms

// L_MT of the model at coordinates q (Simbody realizes the muscle's path).
double modelLength(const RunnerModel& model, const Muscle& muscle, SimTK::State& s, const std::vector<double>& q) {
    for (std::size_t i = 0; i < q.size(); ++i) s.updQ()[static_cast<int>(i)] = q[i];
    model.system().realize(s, SimTK::Stage::Position);
    return muscle.mtLength(s);
}

struct GridPoint {
    std::vector<double> q;
    double length = 0;
    std::vector<double> momentArm;  // dL/dq per crossed coordinate
};

struct Problem {
    const PlanarChain* chain;
    std::vector<int> bodies;  // chain body of each path point
    std::vector<int> coords;
    std::vector<GridPoint> grid;

    std::vector<PathPoint> points(const std::vector<double>& x) const {
        std::vector<PathPoint> p(bodies.size());
        for (std::size_t i = 0; i < bodies.size(); ++i)
            p[i] = {chain->bodies()[bodies[i]].name, x[2 * i], x[2 * i + 1]};
        return p;
    }
    // Squared errors of lengths and of moment arms, summed over the grid.
    void errors(const std::vector<double>& x, double& sumL2, double& sumR2) const {
        const auto pts = points(x);
        sumL2 = sumR2 = 0;
        for (const GridPoint& g : grid) {
            sumL2 += std::pow(pathLength(*chain, pts, g.q) - g.length, 2);
            for (std::size_t j = 0; j < coords.size(); ++j) {
                std::vector<double> qp = g.q, qm = g.q;
                qp[coords[j]] += kFd;
                qm[coords[j]] -= kFd;
                const double r = (pathLength(*chain, pts, qp) - pathLength(*chain, pts, qm)) / (2 * kFd);
                sumR2 += std::pow(r - g.momentArm[j], 2);
            }
        }
    }
    double cost(const std::vector<double>& x) const {
        double l2, r2;
        errors(x, l2, r2);
        return (l2 + r2) / static_cast<double>(grid.size());
    }
};

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
    return static_cast<const Problem*>(data)->cost(x);
}

}  // namespace

double pathLength(const PlanarChain& chain, const std::vector<PathPoint>& points, const std::vector<double>& q) {
    const auto poses = chain.poses(q);
    double length = 0, px = 0, py = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        double gx, gy;
        poses[chain.index(points[i].body)].apply(points[i].x, points[i].y, gx, gy);
        if (i > 0) length += std::hypot(gx - px, gy - py);
        px = gx;
        py = gy;
    }
    return length;
}

PathFit fitMusclePath(const RunnerModel& model, const PlanarChain& chain, const Muscle& muscle,
                      const std::vector<std::pair<double, double>>& range, const std::vector<double>& base) {
    SimTK::State s = model.defaultState();
    const auto& bodies = chain.bodies();

    // The coordinates the length depends on, proximal first (parents precede children).
    Problem prob;
    prob.chain = &chain;
    std::vector<int> crossed;  // chain bodies whose pin the muscle crosses
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].q < 0) continue;
        std::vector<double> qp = base, qm = base;
        qp[bodies[b].q] += 0.1;
        qm[bodies[b].q] -= 0.1;
        if (std::fabs(modelLength(model, muscle, s, qp) - modelLength(model, muscle, s, qm)) > 1e-7) {
            crossed.push_back(static_cast<int>(b));
            prob.coords.push_back(bodies[b].q);
        }
    }
    if (crossed.empty()) throw std::runtime_error("muscle " + muscle.name() + ": its length depends on no joint");
    prob.bodies.push_back(bodies[crossed.front()].parent);
    for (std::size_t i = 0; i < crossed.size(); ++i) {
        if (bodies[crossed[i]].parent != prob.bodies.back())
            throw std::runtime_error("muscle " + muscle.name() + ": the joints it crosses are not one chain");
        prob.bodies.push_back(crossed[i]);
    }

    // The grid: 31 points on one coordinate, 11 x 11 on two, 7^n beyond.
    const std::size_t n = prob.coords.size();
    const int per = n == 1 ? 31 : n == 2 ? 11 : 7;
    std::size_t total = 1;
    for (std::size_t j = 0; j < n; ++j) total *= per;
    double lmin = std::numeric_limits<double>::infinity(), lmax = -lmin;
    for (std::size_t k = 0; k < total; ++k) {
        GridPoint g;
        g.q = base;
        std::size_t rest = k;
        for (std::size_t j = 0; j < n; ++j) {
            const auto [lo, hi] = range[prob.coords[j]];
            g.q[prob.coords[j]] = lo + (hi - lo) * static_cast<double>(rest % per) / (per - 1);
            rest /= per;
        }
        g.length = modelLength(model, muscle, s, g.q);
        for (int qi : prob.coords) {
            std::vector<double> qp = g.q, qm = g.q;
            qp[qi] += kFd;
            qm[qi] -= kFd;
            g.momentArm.push_back((modelLength(model, muscle, s, qp) - modelLength(model, muscle, s, qm)) / (2 * kFd));
        }
        lmin = std::min(lmin, g.length);
        lmax = std::max(lmax, g.length);
        prob.grid.push_back(std::move(g));
    }

    // Multi-start local fits: each point starts 4 cm in front of or behind the
    // bone, 8 cm from the joint it borders; the best fit wins.
    const std::size_t np = prob.bodies.size(), nx = 2 * np;
    std::vector<double> best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (unsigned signs = 0; signs < (1u << np); ++signs) {
        std::vector<double> x(nx);
        for (std::size_t i = 0; i < np; ++i) {
            const double side = (signs >> i) & 1u ? 0.04 : -0.04;
            if (i == 0) {  // origin: on the parent, above the first crossed joint
                const ChainBody& j = bodies[crossed.front()];
                x[0] = j.locX + side;
                x[1] = j.locY + 0.08;
            } else {  // via points and insertion: on a crossed body, below its joint
                x[2 * i] = side;
                x[2 * i + 1] = -0.08;
            }
        }
        nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(nx));
        opt.set_lower_bounds(std::vector<double>(nx, -0.6));
        opt.set_upper_bounds(std::vector<double>(nx, 0.6));
        opt.set_min_objective(objective, &prob);
        opt.set_xtol_abs(1e-7);
        opt.set_maxeval(4000);
        double f = 0;
        try {
            opt.optimize(x, f);
        } catch (const std::exception&) {
            f = prob.cost(x);  // NLopt's roundoff stop keeps its best point
        }
        if (f < bestCost) {
            bestCost = f;
            best = x;
        }
    }

    PathFit fit;
    fit.points = prob.points(best);
    fit.coordinates = prob.coords;
    double l2, r2;
    prob.errors(best, l2, r2);
    fit.lengthRms = std::sqrt(l2 / static_cast<double>(prob.grid.size()));
    fit.momentArmRms = std::sqrt(r2 / static_cast<double>(prob.grid.size() * n));
    fit.lengthRange = lmax - lmin;
    return fit;
}

}  // namespace stride::opensim
