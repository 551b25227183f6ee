#include "stability/return_map.h"

#include <cmath>

#include "stability/parallel.h"

namespace stride::stability {

Vector Linearization::residual() const {
    Vector r(point.size());
    for (std::size_t i = 0; i < point.size(); ++i) r[i] = image[i] - point[i];
    return r;
}

Linearization linearize(const std::vector<ReturnMap>& maps, const Vector& x0, const Vector& steps) {
    if (maps.empty()) throw std::invalid_argument("linearize: no map");
    if (steps.size() != x0.size())
        throw std::invalid_argument("linearize: " + std::to_string(steps.size()) + " steps for " +
                                    std::to_string(x0.size()) + " variables");
    for (double h : steps)
        if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("linearize: a step is not positive");
    const int n = static_cast<int>(x0.size());
    // Point 0 is x0; points 2j+1 and 2j+2 are x0 + h_j e_j and x0 - h_j e_j.
    std::vector<Vector> points(2 * n + 1, x0);
    for (int j = 0; j < n; ++j) {
        points[2 * j + 1][j] += steps[j];
        points[2 * j + 2][j] -= steps[j];
    }
    std::vector<Vector> images(points.size());
    parallelFor(points.size(), static_cast<int>(maps.size()), [&](int worker, std::size_t k) {
        images[k] = maps[worker](points[k]);
        if (images[k].size() != x0.size())
            throw std::logic_error("linearize: the map returned " + std::to_string(images[k].size()) +
                                   " values for " + std::to_string(x0.size()) + " variables");
    });
    Linearization L;
    L.point = x0;
    L.image = images[0];
    L.steps = steps;
    L.evaluations = static_cast<int>(points.size());
    L.jacobian = Matrix(n, n);
    for (int j = 0; j < n; ++j) {
        // Each column uses the step actually represented in floating point.
        const double span = points[2 * j + 1][j] - points[2 * j + 2][j];
        for (int i = 0; i < n; ++i) L.jacobian(i, j) = (images[2 * j + 1][i] - images[2 * j + 2][i]) / span;
    }
    return L;
}

std::vector<Vector> iterate(const ReturnMap& map, const Vector& x0, int steps, std::string* failure) {
    std::vector<Vector> orbit{x0};
    for (int k = 0; k < steps; ++k) {
        try {
            orbit.push_back(map(orbit.back()));
        } catch (const MapFailure& e) {
            if (failure) *failure = e.what();
            break;
        }
    }
    return orbit;
}

}  // namespace stride::stability
