// Counting zero controls, the sparsity measure of the paper.
//
//   countZeroControls(U, beta):  number of (t, i) with |u_t,i| <= beta_i  (paper's criterion)
//   countSmallControls(U, tol):  number of (t, i) with |u_t,i| <= tol      (comparable across beta;
//                                                                          1e-2 in the public
//                                                                          scripts)
//   inZeroWell(u, c, beta):      center - beta <= u <= center + beta (the same, about a reference)
//   std::size_t z = jetddp::countZeroControls(traj.U, loss.beta());
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

namespace jetddp {

// Whether control u lies in the zero well about its reference: |u - center| <= beta, compared
// in u with the well's edges center -/+ beta rounded as losses/kinked_loss.hpp places its
// breakpoints. Why not |u - center| <= beta: the exact solvers set a control on the edge
// center + beta, and with center != 0 (a quadrotor's hover thrust) (center + beta) - center
// may exceed beta by an ulp, so a control on the edge would count as outside the well.
inline bool inZeroWell(double u, double center, double beta) {
  return u >= center - beta && u <= center + beta;
}

// The (t, i) with |u_t,i| <= beta_i.
template <int NU>
std::size_t countZeroControls(const std::vector<Eigen::Matrix<double, NU, 1>>& U,
                              const Eigen::Matrix<double, NU, 1>& beta) {
  std::size_t count = 0;
  for (const auto& u : U)
    for (int i = 0; i < NU; ++i) count += std::abs(u[i]) <= beta[i] ? 1 : 0;
  return count;
}

// The (t, i) with |u_t,i| <= tolerance.
template <int NU>
std::size_t countSmallControls(const std::vector<Eigen::Matrix<double, NU, 1>>& U,
                               double tolerance) {
  std::size_t count = 0;
  for (const auto& u : U)
    for (int i = 0; i < NU; ++i) count += std::abs(u[i]) <= tolerance ? 1 : 0;
  return count;
}

}  // namespace jetddp
