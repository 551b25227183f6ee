// Eigen only here: Eigen and `using namespace SimTK` do not mix in one
// translation unit (docs/simbody-notes.md), and this module's headers stay free of both.
#include "stability/floquet.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::stability {

FloquetAnalysis floquetAnalysis(const Matrix& J, const Vector& scales) {
    const int n = J.rows;
    if (J.cols != n) throw std::invalid_argument("floquetAnalysis: the Jacobian is not square");
    if (static_cast<int>(scales.size()) != n)
        throw std::invalid_argument("floquetAnalysis: one scale per variable is needed");
    for (double s : scales)
        if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("floquetAnalysis: a scale is not positive");
    FloquetAnalysis out;
    if (n == 0) return out;
    // Scaled Jacobian D^-1 J D (D = diag(scales)): similar to J, so the same
    // eigenvalues; its eigenvectors are those of J in units of the scales.
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            if (!std::isfinite(J(i, j))) throw std::invalid_argument("floquetAnalysis: the Jacobian is not finite");
            A(i, j) = J(i, j) * scales[j] / scales[i];
        }
    Eigen::EigenSolver<Eigen::MatrixXd> solver(A, true);
    if (solver.info() != Eigen::Success) throw std::runtime_error("floquetAnalysis: the eigen-solver did not converge");
    const Eigen::VectorXcd values = solver.eigenvalues();
    const Eigen::MatrixXcd vectors = solver.eigenvectors();
    for (int k = 0; k < n; ++k) {
        Multiplier m;
        m.value = values[k];
        int big = 0;
        for (int i = 1; i < n; ++i)
            if (std::abs(vectors(i, k)) > std::abs(vectors(big, k))) big = i;
        const std::complex<double> norm = vectors(big, k);
        m.vector.resize(n);
        for (int i = 0; i < n; ++i) m.vector[i] = norm != 0.0 ? vectors(i, k) / norm : vectors(i, k);
        out.multipliers.push_back(std::move(m));
    }
    std::stable_sort(out.multipliers.begin(), out.multipliers.end(), [](const Multiplier& a, const Multiplier& b) {
        if (a.modulus() != b.modulus()) return a.modulus() > b.modulus();
        return a.value.imag() > b.value.imag();
    });
    out.maxModulus = out.multipliers.front().modulus();
    return out;
}

std::vector<Component> mainComponents(const Multiplier& m, double minRelative, int maxCount) {
    double largest = 0;
    for (const auto& c : m.vector) largest = std::max(largest, std::abs(c));
    std::vector<Component> out;
    if (largest == 0) return out;
    for (std::size_t i = 0; i < m.vector.size(); ++i) {
        const double mag = std::abs(m.vector[i]) / largest;
        if (mag < minRelative) continue;
        // Degrees rounded to 0.1, in (-180, 180], without a negative zero.
        double phase = std::round(std::arg(m.vector[i]) * 1800.0 / M_PI) / 10.0 + 0.0;
        if (phase <= -180.0) phase += 360.0;
        out.push_back({static_cast<int>(i), mag, phase});
    }
    std::stable_sort(out.begin(), out.end(), [](const Component& a, const Component& b) { return a.magnitude > b.magnitude; });
    if (static_cast<int>(out.size()) > maxCount) out.resize(maxCount);
    return out;
}

}  // namespace stride::stability
