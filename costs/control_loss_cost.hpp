// The control cost of the spec, as one cost term:
//
//   c(u) = e^T R e + sum_i lambda_i l(e_i; beta_i),   e = u - u_ref,   R = diag(r) >= 0
//   dc/du = 2 R e + lambda . l'(e),   d2c/du2 = 2 R + diag(max(lambda l'', floor))
// u_ref (default 0) is the control that costs nothing: zero for thrusters that only push,
// the hover thrust for a quadrotor (sparse deviations from hover).
//
// The loss is one of losses/ (L2, L1, SmoothL1, Huber, PseudoHuber) with its Hessian floor;
// R may be zero (the sparse runs of the paper use R = 0). Kind: control cost.
//
//   jetddp::ElementwiseLoss<1> huber(jetddp::LossKind::Huber, {1e-3}, {25.0});
//   auto c = std::make_shared<jetddp::ControlLossCost<4, 4, 1>>(Eigen::Matrix<double,1,1>::Zero(),
//   huber);
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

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

  ControlLossCost(const Control& r_diagonal, ElementwiseLoss<NU> loss,
                  const Control& reference = Control::Zero())
      : r_(r_diagonal), loss_(std::move(loss)), reference_(reference) {
    for (int i = 0; i < NU; ++i) {
      require(std::isfinite(r_[i]) && r_[i] >= 0.0, "ControlLossCost: R[", i,
              "] must be finite and >= 0, got ", r_[i]);
      require(std::isfinite(reference_[i]), "ControlLossCost: reference[", i,
              "] must be finite, got ", reference_[i]);
    }
  }

  CostKind kind() const override { return CostKind::Control; }
  bool nonNegative() const override { return true; }  // R >= 0, lambda >= 0, losses >= 0
  std::string name() const override { return "control_" + to_string(loss_.kind()); }
  const ElementwiseLoss<NU>& loss() const { return loss_; }
  const Control& R() const { return r_; }
  const Control& reference() const { return reference_; }

  double value(int, const State&, const Control& u) const override {
    const Control e = u - reference_;
    return e.dot(r_.cwiseProduct(e)) + loss_.value(e);
  }

  double addDerivatives(int, const State&, const Control& u, double weight,
                        Derivatives& out) const override {
    const Control e = u - reference_;
    out.Lu.noalias() += weight * (2.0 * r_.cwiseProduct(e) + loss_.gradient(e));
    out.Luu.diagonal().noalias() += weight * (2.0 * r_ + loss_.hessianDiagonal(e));
    return e.dot(r_.cwiseProduct(e)) + loss_.value(e);
  }

  // L1, SmoothL1 and Huber are kinked losses (losses/kinked_loss.hpp); L2 and PseudoHuber
  // are smooth and keep their Taylor model.
  bool kinkedPart(KinkedLoss<NU>& phi) const override {
    const LossKind k = loss_.kind();
    const bool l1 = k == LossKind::L1 || k == LossKind::L1L2;
    if (!l1 && k != LossKind::SmoothL1 && k != LossKind::Huber) return false;
    for (int i = 0; i < NU; ++i) {
      const double lambda = loss_.lambda()[i], beta = loss_.beta()[i];
      phi.width[i] = l1 ? 0.0 : beta;
      phi.slope[i] = k == LossKind::Huber ? lambda * beta : lambda;
    }
    phi.center = reference_;
    return true;
  }
  bool zeroCriterion(Control& beta, Control& center) const override {
    if (loss_.kind() == LossKind::L2) return false;
    beta = loss_.beta();
    center = reference_;
    return true;
  }
  // L1 becomes SmoothL1 of that width (the elastic net: SmoothL1 plus lambda2 in R); SmoothL1
  // widens its well; Huber and PseudoHuber widen beta and scale lambda by beta / beta' so that
  // their slope lambda beta far from zero stays.
  std::shared_ptr<const Base> smoothed(const Control& width) const override {
    const LossKind k = loss_.kind();
    if (k == LossKind::L2 || (width.array() <= 0.0).all()) return nullptr;
    std::vector<double> beta(NU), lambda(NU);
    for (int i = 0; i < NU; ++i) {
      const double b = loss_.beta()[i], l = loss_.lambda()[i];
      const bool l1 = k == LossKind::L1 || k == LossKind::L1L2;
      const double wide = l1 ? width[i] : std::max(b, width[i]);
      beta[i] = wide > 0.0 ? wide : b;
      const bool keeps_slope = k == LossKind::Huber || k == LossKind::PseudoHuber;
      lambda[i] = keeps_slope ? l * b / beta[i] : l;
    }
    const LossKind kind = k == LossKind::L1 || k == LossKind::L1L2 ? LossKind::SmoothL1 : k;
    return std::make_shared<ControlLossCost>(
        Control(r_ + loss_.lambda2()),
        ElementwiseLoss<NU>(kind, beta, lambda, loss_.hessianFloor(), loss_.curvatureModel()),
        reference_);
  }
  double addSmoothDerivatives(int, const State&, const Control& u, double weight,
                              Derivatives& out) const override {
    // The smooth part: e^T R e, and the elastic net's lambda2 e^2.
    const Control e = u - reference_;
    const Control r = r_ + loss_.lambda2();
    out.Lu.noalias() += weight * 2.0 * r.cwiseProduct(e);
    out.Luu.diagonal().noalias() += weight * 2.0 * r;
    return e.dot(r_.cwiseProduct(e)) + loss_.value(e);
  }

 private:
  Control r_;
  ElementwiseLoss<NU> loss_;
  Control reference_;
};

}  // namespace jetddp
