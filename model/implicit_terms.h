// What a force element may tell the linearly implicit integrator about its
// stiff terms (simulate/ros2_integrator.h). Optional: an element that does not
// implement it is integrated explicitly, which is still correct (the method
// keeps its order for any Jacobian approximation) but may force small steps or
// cost accuracy if the element is stiff.
#pragma once
#include <Simbody.h>

#include <algorithm>
#include <vector>

namespace stride {

// A small dense row-major matrix with cheap element access (SimTK::Matrix
// goes through a helper object for every element, which the integrator's
// inner loops cannot afford).
class DenseMatrix {
public:
    void resize(int rows, int cols) {
        rows_ = rows;
        cols_ = cols;
        data_.assign(static_cast<std::size_t>(rows) * cols, 0.0);
    }
    void setZero() { std::fill(data_.begin(), data_.end(), 0.0); }
    int rows() const { return rows_; }
    int cols() const { return cols_; }
    double& operator()(int i, int j) { return data_[static_cast<std::size_t>(i) * cols_ + j]; }
    double operator()(int i, int j) const { return data_[static_cast<std::size_t>(i) * cols_ + j]; }
    const double* row(int i) const { return data_.data() + static_cast<std::size_t>(i) * cols_; }

private:
    int rows_ = 0, cols_ = 0;
    std::vector<double> data_;
};

// Partial derivatives of the equations of motion, in Simbody's global q, u
// and z order. Q are the generalized forces an element applies (mobility
// forces, or body forces mapped through the Jacobians).
struct ImplicitJacobians {
    DenseMatrix dQdu;              // nu x nu
    DenseMatrix dQdq;              // nu x nq
    DenseMatrix dQdz;              // nu x nz
    DenseMatrix dzdotDq;           // nz x nq
    std::vector<double> dzdotDz;   // nz: the diagonal of d(zdot)/dz
    // Half-width (a fraction) of a window around each element's kinks in
    // which its terms are blended to stay continuous; 0 (the default) gives
    // the exact partials. The fixed-step mode sets it, so that the integrated
    // step is a smooth function of the inputs (simulate/settings.h).
    double kinkHalfWidth = 0;

    void resize(int nq, int nu, int nz);
    void setZero();
};

class ImplicitTermsSource {
public:
    virtual ~ImplicitTermsSource() = default;
    // Add this element's terms at a State realized to Stage::Dynamics.
    // Geometric terms (changes of the kinematic Jacobians themselves) may be
    // left out where they are small against the element's stiffness.
    virtual void addImplicitJacobians(const SimTK::State& s,
                                      const SimTK::SimbodyMatterSubsystem& matter,
                                      ImplicitJacobians& j) const = 0;
};

}  // namespace stride
