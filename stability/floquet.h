// Floquet multipliers of a periodic orbit: the eigenvalues of the Jacobian of
// its return map at the fixed point. The orbit is (linearly) stable when every
// multiplier lies inside the unit circle; a multiplier's eigenvector says
// which variables its mode moves.
#pragma once
#include <complex>
#include <vector>

#include "stability/return_map.h"

namespace stride::stability {

struct Multiplier {
    std::complex<double> value;
    // The eigenvector in scaled variables x_j / scale_j, normalized so that its
    // largest component is 1 (real).
    std::vector<std::complex<double>> vector;
    double modulus() const { return std::abs(value); }
};

struct FloquetAnalysis {
    std::vector<Multiplier> multipliers;  // by modulus, largest first (conjugates: +imag first)
    double maxModulus = 0;
    bool stable() const { return maxModulus < 1; }
};

// Eigen-decomposition of the square matrix J. `scales` (one positive number
// per variable, e.g. the finite-difference steps) make variables of different
// units comparable in the eigenvectors; the eigenvalues do not depend on them.
// Throws std::invalid_argument for a non-square or non-finite J or bad scales,
// std::runtime_error if the eigen-solver does not converge.
FloquetAnalysis floquetAnalysis(const Matrix& J, const Vector& scales);

// The variables that dominate an eigenvector: those whose |component| is at
// least `minRelative` of the largest, at most `maxCount`, largest first.
struct Component {
    int index = 0;        // variable index
    double magnitude = 0; // |component| (the largest is 1)
    double phaseDeg = 0;  // arg(component) in degrees, rounded to 0.1, in (-180, 180] (0 or 180: real)
};
std::vector<Component> mainComponents(const Multiplier& m, double minRelative = 0.25, int maxCount = 5);

}  // namespace stride::stability
