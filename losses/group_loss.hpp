// A group-sparsity loss on one knot's controls: G(u) = sum_g lambda_g ||u_g - c_g||_2 over
// disjoint groups g of controls (thrusters that fire together, the joints of a limb); the
// controls in no group pay nothing here. Its zeros are whole groups exactly at c_g.
//
//   group[i]   the group of control i (-1: none), groups numbered 0 .. num_groups - 1
//   weight[g]  lambda_g >= 0;   center  c (per control)
//
//   jetddp::GroupLoss<4> G;  G.group << 0, 0, 1, 1;  G.num_groups = 2;  G.weight << 2, 1, 0, 0;
//   double v = G.value(u);
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace jetddp {

// sum_g w_g ||u_g - c_g|| over N controls in groups (the file header).
template <int N>
struct GroupLoss {
  using Vec = Eigen::Matrix<double, N, 1>;                                  // one value per control
  Eigen::Matrix<int, N, 1> group = Eigen::Matrix<int, N, 1>::Constant(-1);  // -1: in none
  Vec weight = Vec::Zero();  // per group, the first num_groups entries
  Vec center = Vec::Zero();  // c, per control
  int num_groups = 0;        // groups 0 .. num_groups - 1

  // Some group has a positive weight.
  bool any() const { return num_groups > 0 && (weight.head(num_groups).array() > 0.0).any(); }

  // ||u_g - c_g|| of every group (first num_groups entries).
  Vec groupNorms(const Vec& u) const {
    Vec squares = Vec::Zero();
    for (int i = 0; i < N; ++i)
      if (group[i] >= 0) squares[group[i]] += (u[i] - center[i]) * (u[i] - center[i]);
    return squares.cwiseSqrt();
  }

  // The loss at u.
  double value(const Vec& u) const {
    const Vec norms = groupNorms(u);
    double sum = 0.0;
    for (int g = 0; g < num_groups; ++g) sum += weight[g] * norms[g];
    return sum;
  }
};

}  // namespace jetddp
