// Quadratic cost on the generalised velocities: c(x) = w |qd|^2, x = [q (NQ), qd (NQ)].
// Used as a terminal term ("come to rest", docs/problems.md, section 6). Exact derivatives:
//   dc/dqd = 2 w qd,  d2c/dqd2 = 2 w I. Kind: task cost.
//
//   problem.terminal.push_back(std::make_shared<jetddp::JointVelocityCost<38>>(1e3));
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/cost_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// w |qd|^2 (the file header).
template <int NQ>
class JointVelocityCost : public CostTerm<2 * NQ, 2 * NQ, NQ> {
 public:
  // The term it is.
  using Base = CostTerm<2 * NQ, 2 * NQ, NQ>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;

  // The weight w (finite, >= 0).
  explicit JointVelocityCost(double weight) : weight_(weight) {
    require(std::isfinite(weight) && weight >= 0.0,
            "JointVelocityCost: weight must be finite and >= 0, got ", weight);
  }

  CostKind kind() const override { return CostKind::Task; }
  bool nonNegative() const override { return true; }
  std::string name() const override { return "joint_velocity"; }

  double value(int, const State& x, const Control&) const override {
    return weight_ * x.template tail<NQ>().squaredNorm();
  }

  double addDerivatives(int, const State& x, const Control&, double weight,
                        Derivatives& out) const override {
    out.Lx.template tail<NQ>() += 2.0 * weight * weight_ * x.template tail<NQ>();
    out.Lxx.template bottomRightCorner<NQ, NQ>().diagonal().array() += 2.0 * weight * weight_;
    return weight_ * x.template tail<NQ>().squaredNorm();
  }

 private:
  double weight_;
};

}  // namespace jetddp
