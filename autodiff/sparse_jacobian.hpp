// Value and Jacobian of a function of many coordinates that depends on only a few of them,
// with Jets seeded on those few, in chunks of W (like Ceres' DynamicAutoDiffCostFunction).
//
//   r = f(q)  (M values),  q in R^NQ,  J = dr/dq (M x NQ)
// Only the columns listed in `active` are computed (and written); the caller knows the
// others are zero, e.g. a frame of a kinematic tree moves with its chain's coordinates only:
// 16 of Valkyrie's 38 for the palm, 12 for a foot, i.e. two Jet<double, 8> passes instead of
// one Jet<double, 38> pass with mostly zero derivatives. No heap allocation.
//
//   auto f = [&](const auto* q) { return tree.linkPose(link, q).p; };   // q: double or Jet
//   Eigen::Vector3d p;  Eigen::Matrix<double, 3, 38> J;
//   jetddp::sparseJacobian<3, 38>(f, q, tree.chainCoordinates(link), p, J);
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace jetddp {

// r = f(q) and the active columns of J = dr/dq, W coordinates per Jet pass (file header).
template <int M, int NQ, int W = 8, class F>
void sparseJacobian(const F& f, const Eigen::Matrix<double, NQ, 1>& q,
                    const std::vector<int>& active, Eigen::Matrix<double, M, 1>& value,
                    Eigen::Matrix<double, M, NQ>& J) {
  using Jet = ceres::Jet<double, W>;
  if (active.empty()) {
    value = f(q.data());
    return;
  }
  Eigen::Matrix<Jet, NQ, 1> qj;
  for (int i = 0; i < NQ; ++i) qj[i] = Jet(q[i]);
  const int n = static_cast<int>(active.size());
  for (int start = 0; start < n; start += W) {
    const int width = std::min(W, n - start);
    for (int k = 0; k < width; ++k) qj[active[start + k]].v[k] = 1.0;
    const Eigen::Matrix<Jet, M, 1> r = f(qj.data());
    for (int k = 0; k < width; ++k) {
      const int c = active[start + k];
      for (int m = 0; m < M; ++m) J(m, c) = r[m].v[k];
      qj[c].v[k] = 0.0;
    }
    if (start == 0)
      for (int m = 0; m < M; ++m) value[m] = r[m].a;
  }
}

}  // namespace jetddp
