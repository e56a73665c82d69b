// Soft joint limits of a kinematic tree: a quadratic penalty outside the limits shrunk by a
// safety fraction of the range on each side (docs/problems.md, section 6: 1%).
//
//   lo' = lo + s (hi - lo),  hi' = hi - s (hi - lo)          (coordinates with finite limits)
//   c(x) = w sum_i [ max(0, q_i - hi'_i)^2 + max(0, lo'_i - q_i)^2 ]
//   dc/dq_i = 2 w (max(0, q_i - hi') - max(0, lo' - q_i))     continuous
//   d2c/dq_i^2 = 2 w outside [lo', hi'], 0 inside            (one-sided at the kink; analytic)
// x = [q (NQ), qd (NQ)]. Kind: task cost.
//
//   auto limits = std::make_shared<jetddp::JointLimitCost<38>>(*tree, 1e3, 0.01);
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "models/kinematic_tree.hpp"

namespace jetddp {

// The soft joint limits of the file header.
template <int NQ>
class JointLimitCost : public CostTerm<2 * NQ, 2 * NQ, NQ> {
 public:
  // The term it is.
  using Base = CostTerm<2 * NQ, 2 * NQ, NQ>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;
  // q (NQ).
  using Coordinates = Eigen::Matrix<double, NQ, 1>;

  // The tree's limits shrunk by safety_fraction of each range; the weight w.
  JointLimitCost(const KinematicTree& tree, double weight, double safety_fraction = 0.01)
      : weight_(weight) {
    require(tree.coordinates() == NQ, "JointLimitCost: the tree has ", tree.coordinates(),
            " coordinates, expected ", NQ);
    require(std::isfinite(weight) && weight >= 0.0,
            "JointLimitCost: weight must be finite and >= 0, got ", weight);
    require(safety_fraction >= 0.0 && safety_fraction < 0.5,
            "JointLimitCost: safety fraction must be in [0, 0.5), got ", safety_fraction);
    for (int i = 0; i < NQ; ++i) {
      lo_[i] = -INFINITY;
      hi_[i] = INFINITY;
      if (!tree.limited(i)) continue;
      const double margin = safety_fraction * (tree.upper(i) - tree.lower(i));
      lo_[i] = tree.lower(i) + margin;
      hi_[i] = tree.upper(i) - margin;
    }
  }

  CostKind kind() const override { return CostKind::Task; }
  bool nonNegative() const override { return true; }
  std::string name() const override { return "joint_limits"; }
  // lo' per coordinate (-inf: none).
  const Coordinates& lower() const { return lo_; }
  // hi' per coordinate (+inf: none).
  const Coordinates& upper() const { return hi_; }

  double value(int, const State& x, const Control&) const override {
    double sum = 0.0;
    for (int i = 0; i < NQ; ++i) {
      const double e = excess(i, x[i]);
      sum += e * e;
    }
    return weight_ * sum;
  }

  double addDerivatives(int, const State& x, const Control&, double weight,
                        Derivatives& out) const override {
    double sum = 0.0;
    for (int i = 0; i < NQ; ++i) {
      const double e = excess(i, x[i]);
      if (e == 0.0) continue;  // inside: no gradient, no curvature
      sum += e * e;
      out.Lx[i] += 2.0 * weight * weight_ * e;
      out.Lxx(i, i) += 2.0 * weight * weight_;
    }
    return weight_ * sum;
  }

 private:
  // Signed distance outside [lo', hi']: > 0 above, < 0 below, 0 inside.
  double excess(int i, double q) const {
    if (q > hi_[i]) return q - hi_[i];
    if (q < lo_[i]) return q - lo_[i];
    return 0.0;
  }

  Coordinates lo_, hi_;
  double weight_;
};

}  // namespace jetddp
