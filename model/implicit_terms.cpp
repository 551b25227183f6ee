#include "model/implicit_terms.h"

namespace stride {

void ImplicitJacobians::resize(int nq, int nu, int nz) {
    dQdu.resize(nu, nu);
    dQdq.resize(nu, nq);
    dQdz.resize(nu, nz);
    dzdotDq.resize(nz, nq);
    dzdotDz.assign(nz, 0.0);
}

void ImplicitJacobians::setZero() {
    dQdu.setZero();
    dQdq.setZero();
    dQdz.setZero();
    dzdotDq.setZero();
    std::fill(dzdotDz.begin(), dzdotDz.end(), 0.0);
}

}  // namespace stride
