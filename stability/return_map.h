// Return maps and their linearization, independent of any model: a map
// R^n -> R^n (the state at one crossing of a Poincare section to the state at
// the next), its Jacobian by central finite differences with a step per
// variable, and the map's residual at the point of linearization.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::stability {

using Vector = std::vector<double>;

// A return map. It throws MapFailure where the image is undefined (the
// simulation fell before the next crossing, for instance).
using ReturnMap = std::function<Vector(const Vector&)>;

class MapFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A dense matrix, row-major (row i = output variable i).
struct Matrix {
    int rows = 0, cols = 0;
    std::vector<double> data;
    Matrix() = default;
    Matrix(int r, int c) : rows(r), cols(c), data(static_cast<std::size_t>(r) * c, 0.0) {}
    double& operator()(int i, int j) { return data[static_cast<std::size_t>(i) * cols + j]; }
    double operator()(int i, int j) const { return data[static_cast<std::size_t>(i) * cols + j]; }
};

struct Linearization {
    Vector point;     // x0
    Vector image;     // P(x0)
    Vector steps;     // finite-difference step h_j of each variable
    Matrix jacobian;  // dP_i/dx_j ~ (P(x0 + h_j e_j) - P(x0 - h_j e_j)) / (2 h_j)
    int evaluations = 0;
    // P(x0) - x0: zero at a fixed point (a periodic gait).
    Vector residual() const;
};

// Linearizes `maps[0]` at x0. `maps` holds one copy of the same map per worker
// thread (each may own a simulator); the 2n + 1 evaluations run in parallel,
// one map per thread, and the result does not depend on the thread count.
// Throws std::invalid_argument for a non-positive or non-finite step, or steps
// and x0 of different sizes; rethrows the MapFailure of the lowest index.
Linearization linearize(const std::vector<ReturnMap>& maps, const Vector& x0, const Vector& steps);

// The orbit x0, P(x0), P(P(x0)), ... for `steps` iterations (stops early, with
// the orbit so far, at a MapFailure; `failure` then gets its message).
std::vector<Vector> iterate(const ReturnMap& map, const Vector& x0, int steps,
                            std::string* failure = nullptr);

}  // namespace stride::stability
