#include "musclemodel/muscle_path.h"

#include <stdexcept>
#include <string>

namespace stride::hill {

MusclePathPolynomial::MusclePathPolynomial(const std::vector<double>& coefficients,
                                           double lengthScale) {
    if (coefficients.size() == 3) {
        numCoordinates_ = 1;
    } else if (coefficients.size() == 6) {
        numCoordinates_ = 2;
    } else {
        throw std::invalid_argument("a path polynomial has 3 (one angle) or 6 (two angles) "
                                    "coefficients, not " +
                                    std::to_string(coefficients.size()));
    }
    for (std::size_t i = 0; i < coefficients.size(); ++i) c_[i] = lengthScale * coefficients[i];
}

double MusclePathPolynomial::length(const double* t) const {
    if (numCoordinates_ == 1) return c_[0] + t[0] * (c_[1] + c_[2] * t[0]);
    const double t1 = t[0], t2 = t[1];
    return c_[0] + c_[1] * t1 + c_[2] * t2 + c_[3] * t1 * t1 + c_[4] * t2 * t2 + c_[5] * t1 * t2;
}

double MusclePathPolynomial::lengthAndGradient(const double* t, double* gradient) const {
    if (numCoordinates_ == 1) {
        gradient[0] = c_[1] + 2.0 * c_[2] * t[0];
    } else {
        gradient[0] = c_[1] + 2.0 * c_[3] * t[0] + c_[5] * t[1];
        gradient[1] = c_[2] + 2.0 * c_[4] * t[1] + c_[5] * t[0];
    }
    return length(t);
}

void MusclePathPolynomial::hessian(double h[kMaxCoordinates][kMaxCoordinates]) const {
    if (numCoordinates_ == 1) {
        h[0][0] = 2.0 * c_[2];
        h[0][1] = h[1][0] = h[1][1] = 0.0;
    } else {
        h[0][0] = 2.0 * c_[3];
        h[1][1] = 2.0 * c_[4];
        h[0][1] = h[1][0] = c_[5];
    }
}

double MusclePathPolynomial::momentArm(const double* t, int j) const {
    double gradient[kMaxCoordinates] = {0, 0};
    lengthAndGradient(t, gradient);
    return -gradient[j];
}

}  // namespace stride::hill
