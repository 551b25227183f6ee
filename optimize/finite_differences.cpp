#include "optimize/finite_differences.h"

#include <stdexcept>

namespace stride {

PointValues pointValuesOf(const Evaluation& e, bool constrained) {
    PointValues v;
    v.objective = constrained ? sanitizedCost(e.cost - e.penalty) : sanitizedCost(e.cost);
    v.equalities = e.equalities;
    v.inequalities = e.inequalities;
    v.status = e.status;
    v.evaluation = e;
    return v;
}

namespace {
// All values of a point as one vector: objective, equalities, inequalities.
std::vector<double> flat(const PointValues& p) {
    std::vector<double> v{p.objective};
    v.insert(v.end(), p.equalities.begin(), p.equalities.end());
    v.insert(v.end(), p.inequalities.begin(), p.inequalities.end());
    return v;
}
}  // namespace

Stencil makeStencil(const std::vector<double>& x, const FiniteDifferenceOptions& o) {
    if (!(o.step > 0 && o.step <= 0.25)) throw std::invalid_argument("finite-difference step must lie in (0, 0.25]");
    Stencil s;
    s.points.push_back(x);
    const double h = o.step;
    for (std::size_t i = 0; i < x.size(); ++i) {
        auto at = [&](double d) {
            std::vector<double> p = x;
            p[i] = x[i] + d;
            s.points.push_back(std::move(p));
        };
        const bool upOk = x[i] + h <= 1.0, downOk = x[i] - h >= 0.0;
        const int dir = upOk ? 1 : -1;
        s.direction.push_back(dir);
        if (!o.central) {
            s.scheme.push_back(0);
            at(dir * h);
        } else if (upOk && downOk) {
            s.scheme.push_back(1);
            at(h);
            at(-h);
        } else {
            s.scheme.push_back(2);
            at(dir * h);
            at(2 * dir * h);
        }
    }
    return s;
}

GradientResult differenceStencil(const Stencil& s, const std::vector<Evaluation>& results,
                                 const FiniteDifferenceOptions& o, bool constrained,
                                 const std::function<std::vector<Evaluation>(const std::vector<std::vector<double>>&)>& retry) {
    if (results.size() != s.points.size()) throw std::logic_error("finite differences: one result per point");
    GradientResult g;
    g.evaluations = results.size();
    g.at = pointValuesOf(results[0], constrained);
    const std::size_t n = s.direction.size();
    const std::vector<double> f0 = flat(g.at);
    const std::size_t m = f0.size();
    std::vector<std::vector<double>> d(m, std::vector<double>(n, 0.0));  // value x variable
    const double h = o.step;
    auto ok = [&](std::size_t k) { return results[k].status == 0; };
    for (std::size_t k = 1; k < results.size(); ++k) g.failedPoints += ok(k) ? 0 : 1;

    std::vector<std::size_t> retryVars;
    if (g.at.status == 0) {
        const std::size_t per = o.central ? 2 : 1;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t k1 = 1 + per * i, k2 = k1 + 1;
            const double dir = s.direction[i];
            std::vector<double> f1, f2;
            if (ok(k1)) f1 = flat(pointValuesOf(results[k1], constrained));
            if (per == 2 && ok(k2)) f2 = flat(pointValuesOf(results[k2], constrained));
            for (std::size_t j = 0; j < m; ++j) {
                double v = 0;
                switch (s.scheme[i]) {
                    case 0:  // one-sided, first order
                        if (!f1.empty()) v = (f1[j] - f0[j]) / (dir * h);
                        break;
                    case 1:  // central; a failed side falls back on the other
                        if (!f1.empty() && !f2.empty()) v = (f1[j] - f2[j]) / (2 * h);
                        else if (!f1.empty()) v = (f1[j] - f0[j]) / h;
                        else if (!f2.empty()) v = (f0[j] - f2[j]) / h;
                        break;
                    default:  // one-sided, second order, on the inner side
                        if (!f1.empty() && !f2.empty()) v = (-3 * f0[j] + 4 * f1[j] - f2[j]) / (2 * dir * h);
                        else if (!f1.empty()) v = (f1[j] - f0[j]) / (dir * h);
                        break;
                }
                d[j][i] = v;
            }
            if (s.scheme[i] == 0 && f1.empty()) retryVars.push_back(i);
        }
    }
    // Forward steps whose simulation failed: the other side, where it is in the box.
    if (!retryVars.empty() && retry) {
        std::vector<std::vector<double>> pts;
        std::vector<std::size_t> vars;
        for (std::size_t i : retryVars) {
            const double dir = -s.direction[i];
            std::vector<double> p = s.points[0];
            p[i] += dir * h;
            if (p[i] < 0 || p[i] > 1) continue;
            pts.push_back(std::move(p));
            vars.push_back(i);
        }
        if (!pts.empty()) {
            const std::vector<Evaluation> r = retry(pts);
            g.evaluations += r.size();
            for (std::size_t k = 0; k < r.size(); ++k) {
                if (r[k].status != 0) continue;
                const std::vector<double> f1 = flat(pointValuesOf(r[k], constrained));
                const double dir = -s.direction[vars[k]];
                for (std::size_t j = 0; j < m; ++j) d[j][vars[k]] = (f1[j] - f0[j]) / (dir * h);
            }
        }
    }
    g.objectiveGradient = d[0];
    const std::size_t ne = g.at.equalities.size();
    for (std::size_t j = 0; j < ne; ++j) g.equalityJacobian.push_back(d[1 + j]);
    for (std::size_t j = 1 + ne; j < m; ++j) g.inequalityJacobian.push_back(d[j]);
    return g;
}

GradientResult finiteDifferenceGradient(BatchEvaluator& evaluator, const std::vector<double>& x,
                                        const FiniteDifferenceOptions& o, bool constrained) {
    const Stencil s = makeStencil(x, o);
    std::vector<Evaluation> results;
    evaluator.evaluate(s.points, results);
    return differenceStencil(s, results, o, constrained, [&](const std::vector<std::vector<double>>& pts) {
        std::vector<Evaluation> r;
        evaluator.evaluate(pts, r);
        return r;
    });
}

}  // namespace stride
