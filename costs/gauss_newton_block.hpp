// Gauss-Newton derivatives of a weighted squared residual that depends on a few coordinates.
//
//   c = w r^T r,  r = r(q) (M),  J = dr/dq with nonzero columns `active` only
//   dc/dq = 2 w J^T r,   d2c/dq2 ~ 2 w J^T J   (the residual's own curvature is dropped:
//   exact at r = 0 and positive semidefinite everywhere, which DDP's Q_xx needs)
// added, times `scale`, to the q-block (the first NQ tangent coordinates) of a cost
// derivative block; only the active rows and columns are touched.
//
//   jetddp::addGaussNewton<3>(J, r, active, scale * w, out.Lx, out.Lxx);
#pragma once

#include <Eigen/Core>
#include <vector>

namespace jetddp {

// Adds 2 w J'r to Lx and 2 w J'J to Lxx on the active coordinates (w = weight).
template <int M, int NQ, class Gradient, class Hessian>
void addGaussNewton(const Eigen::Matrix<double, M, NQ>& J, const Eigen::Matrix<double, M, 1>& r,
                    const std::vector<int>& active, double weight, Gradient& Lx, Hessian& Lxx) {
  for (int a : active) {
    Lx[a] += 2.0 * weight * J.col(a).dot(r);
    for (int b : active) Lxx(a, b) += 2.0 * weight * J.col(a).dot(J.col(b));
  }
}

}  // namespace jetddp
