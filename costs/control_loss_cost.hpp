// The control cost of the paper (section II), as one cost term:
//
//   c(u) = e^T R e + sum_i lambda_i l(e_i; beta_i),   e = u - u_ref,   R = diag(r) >= 0
//   dc/du = 2 R e + lambda . l'(e),   d2c/du2 = 2 R + diag(max(lambda l'', floor))
// u_ref (default 0) is the control that costs nothing: zero for thrusters that only push,
// the hover thrust for a quadrotor (sparse deviations from hover).
//
// The loss is any registered one (losses/loss_registry.hpp) with its Hessian floor; R may be
// zero (the sparse runs of the paper use R = 0). Kind: control cost. A sparse loss is the
// term's sparse part (core/sparse_control_part.hpp): its kink kept exact, its zero criterion
// and its smoothed copy come from the loss's traits (losses/loss_traits.hpp).
//
//   jetddp::ElementwiseLoss<1> huber(jetddp::LossKind::Huber, {1e-3}, {25.0});
//   auto c = std::make_shared<jetddp::ControlLossCost<4, 4, 1>>(Eigen::Matrix<double,1,1>::Zero(),
//   huber);
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "losses/elementwise_loss.hpp"

namespace jetddp {

// The control cost of the file header, one term: e'Re + the loss of e = u - u_ref.
template <int NX, int NDX, int NU>
class ControlLossCost : public CostTerm<NX, NDX, NU>, public SparseControlPart<NX, NDX, NU> {
 public:
  // The term it is.
  using Base = CostTerm<NX, NDX, NU>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;

  // R's diagonal (>= 0), the loss, u_ref (the control that costs nothing).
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
  // The loss part.
  const ElementwiseLoss<NU>& loss() const { return loss_; }
  // R's diagonal.
  const Control& R() const { return r_; }
  // u_ref.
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

  // A sparse loss (every registered one but l2) is this term's sparse part.
  const SparseControlPart<NX, NDX, NU>* sparsePart() const override {
    return loss_.kind().sparse() ? this : nullptr;
  }
  // The loss's kink (LossTraits::kink: L1, SmoothL1, Huber, the elastic net), per control;
  // the others are smooth and keep their Taylor model.
  bool kinkedPart(KinkedLoss<NU>& phi) const override {
    return loss_.kind().visit([&](auto loss) {
      for (int i = 0; i < NU; ++i) {
        const auto kink = decltype(loss)::kink(loss_.lambda()[i], loss_.beta()[i]);
        if (!kink) return false;
        phi.width[i] = kink->width;
        phi.slope[i] = kink->slope;
      }
      phi.center = reference_;
      return true;
    });
  }
  // A control counts as zero when |u - u_ref| <= beta (the loss's beta).
  bool zeroCriterion(Control& beta, Control& center) const override {
    beta = loss_.beta();
    center = reference_;
    return true;
  }
  // The loss's smoothed shape per control (LossTraits::smoothed: L1 becomes SmoothL1 of that
  // width, the elastic net SmoothL1 plus lambda2 in R; the wells widen with their slope kept).
  std::shared_ptr<const Base> smoothed(const Control& width) const override {
    if ((width.array() <= 0.0).all()) return nullptr;
    std::vector<double> beta(NU), lambda(NU);
    const char* name = loss_.kind().visit([&](auto loss) -> const char* {
      const char* smoothed_loss = nullptr;
      for (int i = 0; i < NU; ++i) {
        const auto s = decltype(loss)::smoothed(loss_.lambda()[i], loss_.beta()[i], width[i]);
        if (!s) return nullptr;
        beta[i] = s->beta;
        lambda[i] = s->lambda;
        smoothed_loss = s->loss;
      }
      return smoothed_loss;
    });
    if (name == nullptr) return nullptr;
    return std::make_shared<ControlLossCost>(
        Control(r_ + loss_.lambda2()),
        ElementwiseLoss<NU>(parseLossKind(name), beta, lambda, loss_.hessianFloor(),
                            loss_.curvatureModel()),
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
