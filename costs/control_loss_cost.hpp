// The control cost of the spec, as one cost term:
//
//   c(u) = u^T R u + sum_i lambda_i l(u_i; beta_i)       R = diag(r) >= 0
//   dc/du = 2 R u + lambda . l'(u),   d2c/du2 = 2 R + diag(max(lambda l'', floor))
//
// The loss is one of losses/ (L2, L1, SmoothL1, Huber, PseudoHuber) with its Hessian floor;
// R may be zero (the sparse runs of the paper use R = 0). Kind: control cost.
//
//   jetddp::ElementwiseLoss<1> huber(jetddp::LossKind::Huber, {1e-3}, {25.0});
//   auto c = std::make_shared<jetddp::ControlLossCost<4, 4, 1>>(Eigen::Matrix<double,1,1>::Zero(), huber);
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "losses/elementwise_loss.hpp"

namespace jetddp {

template <int NX, int NDX, int NU>
class ControlLossCost : public CostTerm<NX, NDX, NU> {
 public:
  using Base = CostTerm<NX, NDX, NU>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;

  ControlLossCost(const Control& r_diagonal, ElementwiseLoss<NU> loss)
      : r_(r_diagonal), loss_(std::move(loss)) {
    for (int i = 0; i < NU; ++i)
      require(std::isfinite(r_[i]) && r_[i] >= 0.0, "ControlLossCost: R[", i,
              "] must be finite and >= 0, got ", r_[i]);
  }

  CostKind kind() const override { return CostKind::Control; }
  bool nonNegative() const override { return true; }  // R >= 0, lambda >= 0, losses >= 0
  std::string name() const override { return "control_" + to_string(loss_.kind()); }
  const ElementwiseLoss<NU>& loss() const { return loss_; }
  const Control& R() const { return r_; }

  double value(int, const State&, const Control& u) const override {
    return u.dot(r_.cwiseProduct(u)) + loss_.value(u);
  }

  double addDerivatives(int, const State&, const Control& u, double weight,
                        Derivatives& out) const override {
    out.Lu.noalias() += weight * (2.0 * r_.cwiseProduct(u) + loss_.gradient(u));
    out.Luu.diagonal().noalias() += weight * (2.0 * r_ + loss_.hessianDiagonal(u));
    return u.dot(r_.cwiseProduct(u)) + loss_.value(u);
  }

 private:
  Control r_;
  ElementwiseLoss<NU> loss_;
};

}  // namespace jetddp
