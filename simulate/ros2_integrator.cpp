#include "simulate/ros2_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride {

namespace {
// Steps between refreshes of the mass matrix in W.
const int kMassMatrixInterval = 10;
// LU with partial pivoting of a small dense matrix, in place (nu is about 11:
// a library call would cost more in overhead than the arithmetic).
void luFactor(DenseMatrix& a, std::vector<int>& pivot) {
    const int n = a.rows();
    pivot.resize(n);
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (std::fabs(a(i, k)) > std::fabs(a(p, k))) p = i;
        pivot[k] = p;
        if (p != k)
            for (int j = 0; j < n; ++j) std::swap(a(k, j), a(p, j));
        const double d = a(k, k);
        if (d == 0) continue;  // singular: the solve gives non-finite values, the step is rejected
        for (int i = k + 1; i < n; ++i) {
            const double l = a(i, k) / d;
            a(i, k) = l;
            if (l == 0) continue;
            for (int j = k + 1; j < n; ++j) a(i, j) -= l * a(k, j);
        }
    }
}

void luSolve(const DenseMatrix& lu, const std::vector<int>& pivot, double* x) {
    const int n = lu.rows();
    for (int k = 0; k < n; ++k) {
        if (pivot[k] != k) std::swap(x[k], x[pivot[k]]);
        for (int i = k + 1; i < n; ++i) x[i] -= lu(i, k) * x[k];
    }
    for (int i = n - 1; i >= 0; --i) {
        double s = x[i];
        for (int j = i + 1; j < n; ++j) s -= lu(i, j) * x[j];
        x[i] = s / lu(i, i);
    }
}

}  // namespace

void collectImplicitJacobians(const RunnerModel& model, const SimTK::State& s, ImplicitJacobians& j) {
    j.resize(s.getNQ(), s.getNU(), s.getNZ());
    for (const ImplicitTermsSource* e : model.implicitTerms()) e->addImplicitJacobians(s, model.matter(), j);
}

struct Ros2Integrator::Work {
    int nq = 0, nu = 0, nz = 0, ny = 0;
    bool qdotIsU = false;          // J_qu = I (pins and planar joints)
    SimTK::Matrix simbodyM;        // calcM's output
    DenseMatrix M;                 // mass matrix, refreshed every kMassMatrixInterval steps
    int stepsSinceMassMatrix = 1 << 30;
    ImplicitJacobians J;           // the elements' terms
    DenseMatrix A;                 // see factor(); its LU after factor()
    std::vector<int> pivot;
    DenseMatrix EB, P;             // E B (nu x nz), E B F (nu x nq)
    std::vector<double> B;         // (1 - g h D)^-1
    std::vector<double> ku;
    std::vector<double> y0, f0, y1, stage, fStage, err;
    std::vector<double> k[kMaxWMethodStages];  // the stages' increments
    double* kp[kMaxWMethodStages] = {};
    double factoredH = -1;         // h of the current factorization
    bool jacobianValid = false;    // J built at the current state
    // With Options::smoothJacobianMaxAge > 1: the sources split into the foot
    // contacts and the rest, whose sum is kept for that many steps.
    std::vector<const ImplicitTermsSource*> contactSources, smoothSources;
    ImplicitJacobians smoothJ;
    int smoothAge = 1 << 30;       // accepted steps since smoothJ was built
};

Ros2Integrator::Ros2Integrator(const RunnerModel& model, Options options)
    : model_(model), opt_(options), w_(std::make_unique<Work>()) {}

Ros2Integrator::~Ros2Integrator() = default;

void Ros2Integrator::initialize(const SimTK::State& initial) {
    state_ = initial;
    Work& w = *w_;
    w.nq = state_.getNQ();
    w.nu = state_.getNU();
    w.nz = state_.getNZ();
    w.ny = state_.getNY();
    w.M.resize(w.nu, w.nu);
    w.stepsSinceMassMatrix = 1 << 30;
    w.J.resize(w.nq, w.nu, w.nz);
    w.A.resize(w.nu, w.nu);
    w.EB.resize(w.nu, w.nz);
    w.P.resize(w.nu, w.nq);
    w.B.assign(w.nz, 0.0);
    w.ku.assign(w.nu, 0.0);
    for (auto* v : {&w.y0, &w.f0, &w.y1, &w.stage, &w.fStage, &w.err}) v->assign(w.ny, 0.0);
    for (int i = 0; i < kMaxWMethodStages; ++i) {
        w.k[i].assign(w.ny, 0.0);
        w.kp[i] = w.k[i].data();
    }
    steps_ = attempted_ = realizations_ = smoothBuilds_ = 0;
    w.contactSources.clear();
    w.smoothSources.clear();
    for (const ImplicitTermsSource* e : model_.implicitTerms())
        (dynamic_cast<const FootGroundContact*>(e) ? w.contactSources : w.smoothSources).push_back(e);
    w.smoothJ.resize(w.nq, w.nu, w.nz);
    w.J.kinkHalfWidth = w.smoothJ.kinkHalfWidth = opt_.kinkHalfWidth;
    w.smoothAge = 1 << 30;
    h_ = std::min(opt_.maxStep, 1e-4);
    realize();
    // qdot = u holds for pins and planar joints; then dq/du is the identity.
    w.qdotIsU = w.nq == w.nu;
    for (int i = 0; w.qdotIsU && i < w.nq; ++i)
        w.qdotIsU = std::fabs(state_.getQDot()[i] - state_.getU()[i]) <=
                    1e-12 * (1 + std::fabs(state_.getU()[i]));
    w.jacobianValid = false;
}

void Ros2Integrator::realize() {
    model_.system().realize(state_, SimTK::Stage::Acceleration);
    ++realizations_;
}

void Ros2Integrator::buildJacobian() {
    Work& w = *w_;
    const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
    // M changes slowly with the pose; a W-method tolerates the stale copy
    // (it only makes J_uu = M^-1 C approximate), and calcM costs as much as
    // a third of a realization.
    if (w.stepsSinceMassMatrix >= kMassMatrixInterval) {
        matter.calcM(state_, w.simbodyM);
        for (int i = 0; i < w.nu; ++i)
            for (int j = 0; j < w.nu; ++j) w.M(i, j) = w.simbodyM(i, j);
        w.stepsSinceMassMatrix = 0;
    }
    if (!opt_.useJacobian) {
        w.J.setZero();
    } else if (opt_.smoothJacobianMaxAge <= 1) {
        w.J.setZero();
        for (const ImplicitTermsSource* e : model_.implicitTerms()) e->addImplicitJacobians(state_, matter, w.J);
    } else {
        if (w.smoothAge >= opt_.smoothJacobianMaxAge) {
            w.smoothJ.setZero();
            for (const ImplicitTermsSource* e : w.smoothSources) e->addImplicitJacobians(state_, matter, w.smoothJ);
            w.smoothAge = 0;
            ++smoothBuilds_;
        }
        w.J = w.smoothJ;
        for (const ImplicitTermsSource* e : w.contactSources) e->addImplicitJacobians(state_, matter, w.J);
    }
    if (!w.qdotIsU) {  // without dq/du = I the position terms have no place in W
        w.J.dQdq.setZero();
        w.J.dzdotDq.setZero();
    }
    w.jacobianValid = true;
    w.factoredH = -1;
}

// With W = I - g h J and J = [[0, I, 0], [M^-1 K, M^-1 C, M^-1 E], [F, 0, D]]
// (K = dQ/dq, C = dQ/du, E = dQ/dz, F = dzdot/dq, D diagonal), eliminating
// k_q = r_q + g h k_u and k_z = B (r_z + g h F k_q), B = (I - g h D)^-1, gives
//   A k_u = M r_u + g h K r_q + g h E B r_z + (g h)^2 E B F r_q,
//   A = M - g h C - (g h)^2 K - (g h)^3 E B F.
void Ros2Integrator::factor(double h) {
    Work& w = *w_;
    if (w.factoredH == h) return;
    const double gh = opt_.method->gamma * h;
    for (int z = 0; z < w.nz; ++z) w.B[z] = 1.0 / (1.0 - gh * w.J.dzdotDz[z]);
    for (int i = 0; i < w.nu; ++i)
        for (int z = 0; z < w.nz; ++z) w.EB(i, z) = w.J.dQdz(i, z) * w.B[z];
    // P = E B F, summed over the z that couple (sparse: two per muscle).
    w.P.setZero();
    for (int z = 0; z < w.nz; ++z)
        for (int i = 0; i < w.nu; ++i) {
            const double eb = w.EB(i, z);
            if (eb == 0) continue;
            for (int k = 0; k < w.nq; ++k) w.P(i, k) += eb * w.J.dzdotDq(z, k);
        }
    for (int i = 0; i < w.nu; ++i)
        for (int j = 0; j < w.nu; ++j) {
            double a = w.M(i, j) - gh * w.J.dQdu(i, j);
            if (w.qdotIsU) a -= gh * gh * w.J.dQdq(i, j) + gh * gh * gh * w.P(i, j);
            w.A(i, j) = a;
        }
    luFactor(w.A, w.pivot);
    w.factoredH = h;
}

void Ros2Integrator::solve(const double* r, double h, double* k) {
    Work& w = *w_;
    const double gh = opt_.method->gamma * h;
    const double* rq = r;
    const double* ru = r + w.nq;
    const double* rz = r + w.nq + w.nu;
    for (int i = 0; i < w.nu; ++i) {
        double s = 0;
        const double* m = w.M.row(i);
        for (int j = 0; j < w.nu; ++j) s += m[j] * ru[j];
        double e = 0;
        for (int z = 0; z < w.nz; ++z) e += w.EB(i, z) * rz[z];
        s += gh * e;
        if (w.qdotIsU) {
            const double* kq = w.J.dQdq.row(i);
            for (int j = 0; j < w.nq; ++j) s += (gh * kq[j] + gh * gh * w.P(i, j)) * rq[j];
        }
        w.ku[i] = s;
    }
    luSolve(w.A, w.pivot, w.ku.data());
    for (int i = 0; i < w.nu; ++i) k[w.nq + i] = w.ku[i];
    for (int i = 0; i < w.nq; ++i) k[i] = rq[i] + (w.qdotIsU ? gh * w.ku[i] : 0.0);
    for (int z = 0; z < w.nz; ++z) {
        double s = 0;
        const double* f = w.J.dzdotDq.row(z);
        for (int j = 0; j < w.nq; ++j) s += f[j] * k[j];
        k[w.nq + w.nu + z] = w.B[z] * (rz[z] + gh * s);
    }
}

// The step-size factor's root: the local error estimate is O(h^order).
double Ros2Integrator::controllerRoot(double norm) const {
    return opt_.method->order == 2 ? std::sqrt(norm) : std::pow(norm, 1.0 / opt_.method->order);
}

double Ros2Integrator::errorNorm(const double* err, const double* y0, const double* y1) const {
    const Work& w = *w_;
    double worst = 0;
    for (int i = 0; i < w.ny; ++i) {
        double weight = 1.0;
        if (i >= w.nq + w.nu)
            weight = std::max({std::fabs(y0[i]), std::fabs(y1[i]), opt_.zFloor});
        else if (i >= w.nq)
            weight = opt_.speedScale;
        const double e = std::fabs(err[i]) / (opt_.accuracy * weight);
        if (!(e <= worst)) worst = e;  // NaN propagates as "worse"
    }
    return worst;
}

void Ros2Integrator::fixedStepTo(double t) {
    if (t > time()) advance(t, 1, true);
}

void Ros2Integrator::advance(double tEnd, int stepLimit, bool fixed) {
    Work& w = *w_;
    int taken = 0;
    const double slack = 1e-13 * std::max(1.0, std::fabs(tEnd));
    while (state_.getTime() < tEnd - slack && taken < stepLimit) {
        const double t0 = state_.getTime();
        double h = fixed ? tEnd - t0 : std::min({h_, opt_.maxStep, tEnd - t0});
        // Do not leave a sliver: stretch the step to tEnd.
        if (tEnd - t0 - h < 0.05 * h) h = tEnd - t0;
        if (!w.jacobianValid) buildJacobian();
        const SimTK::Vector& y = state_.getY();
        const SimTK::Vector& ydot = state_.getYDot();
        for (int i = 0; i < w.ny; ++i) {
            w.y0[i] = y[i];
            w.f0[i] = ydot[i];
        }
        bool accepted = false, rejected = false;
        while (!accepted) {
            if (h < opt_.minStep)
                throw std::runtime_error(std::string(opt_.method->name) + " step size fell below " +
                                         std::to_string(opt_.minStep) + " s at t = " + std::to_string(t0));
            ++attempted_;
            factor(h);
            const bool last = t0 + h >= tEnd - slack;
            // A stage at the step's end is at exactly tEnd when the step ends there.
            auto f = [&](double alpha, const double* stage, double* out) {
                SimTK::Vector& ys = state_.updY();
                for (int i = 0; i < w.ny; ++i) ys[i] = stage[i];
                state_.setTime(last && alpha == 1.0 ? tEnd : t0 + alpha * h);
                realize();
                const SimTK::Vector& fs = state_.getYDot();
                for (int i = 0; i < w.ny; ++i) out[i] = fs[i];
            };
            auto solveW = [&](const double* r, double* k) { solve(r, h, k); };
            wMethodStep(*opt_.method, w.ny, h, w.y0.data(), w.f0.data(), f, solveW, w.kp, w.stage.data(),
                        w.fStage.data(), w.y1.data(), w.err.data());
            const double norm = fixed ? 0.0 : errorNorm(w.err.data(), w.y0.data(), w.y1.data());
            if (fixed) {
                for (int i = 0; i < w.ny; ++i)
                    if (!std::isfinite(w.y1[i]))
                        throw std::runtime_error(std::string(opt_.method->name) +
                                                 " fixed step: non-finite state at t = " + std::to_string(t0));
            }
            if (norm <= 1.0) {
                accepted = true;
                SimTK::Vector& yn = state_.updY();
                for (int i = 0; i < w.ny; ++i) yn[i] = w.y1[i];
                state_.setTime(last ? tEnd : t0 + h);
                realize();
                // J is rebuilt at every step, its contact terms always: a whole J
                // one step old costs GRF accuracy (0.0171 -> 0.0181 BW on the
                // shipped step, 0.0227 at five steps old).
                w.jacobianValid = false;
                ++w.stepsSinceMassMatrix;
                w.smoothAge = rejected ? 1 << 30 : w.smoothAge + 1;
                ++steps_;
                ++taken;
                const double grow = norm > 0 ? 0.9 / controllerRoot(norm) : 2.0;
                // Keep h_ when the step was cut short by tEnd.
                if (h >= 0.99 * std::min(h_, opt_.maxStep) || grow < 1)
                    h_ = h * std::min(2.0, std::max(0.2, grow));
            } else {
                rejected = true;
                const double shrink = std::isfinite(norm) ? 0.9 / controllerRoot(norm) : 0.25;
                h *= std::max(0.2, std::min(0.9, shrink));
                h_ = h;
            }
        }
    }
}

}  // namespace stride
