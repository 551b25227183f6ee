// A muscle-tendon path as a second-order polynomial of the one or two joint
// angles it crosses (model.md 6.2), in user convention (hip flexion +, knee
// flexion +, ankle dorsiflexion +) and radians:
//   one joint:  L = c0 + c1 t1 + c2 t1^2
//   two joints: L = c0 + c1 t1 + c2 t2 + c3 t1^2 + c4 t2^2 + c5 t1 t2
// The moment arm about angle t_j is r_j = -dL/dt_j (virtual work).
#pragma once

#include <array>
#include <vector>

namespace stride::hill {

class MusclePathPolynomial {
public:
    static constexpr int kMaxCoordinates = 2;

    MusclePathPolynomial() = default;
    // 3 coefficients for one angle, 6 for two; every coefficient is multiplied
    // by lengthScale (the polynomials are fitted to a model of another size).
    // Throws std::invalid_argument on a count that matches neither.
    MusclePathPolynomial(const std::vector<double>& coefficients, double lengthScale);

    int numCoordinates() const { return numCoordinates_; }
    // Scaled coefficients.
    const std::array<double, 6>& coefficients() const { return c_; }

    // L_MT [m] at user angles t (t[1] ignored for one angle).
    double length(const double* t) const;
    // L_MT and dL/dt_j, j < numCoordinates().
    double lengthAndGradient(const double* t, double* gradient) const;
    // d2L/dt_j dt_k (constant for a second-order polynomial), j, k < numCoordinates().
    void hessian(double h[kMaxCoordinates][kMaxCoordinates]) const;
    // r_j = -dL/dt_j [m].
    double momentArm(const double* t, int j) const;

private:
    int numCoordinates_ = 0;
    std::array<double, 6> c_{};
};

}  // namespace stride::hill
