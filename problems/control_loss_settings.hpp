// The control-loss choice shared by the reference problems: loss, beta, lambda, R, floor.
//
// Defaults per loss when only the loss is chosen (the paper's cart-pole, section IV-A,
// beta = 1e-3):
//   huber 25, pseudohuber 25, smoothl1 0.023, l1 0.025 (the same effective L1 weight),
//   l2 1e-3 (lambda u^2, i.e. R = lambda I), l1l2 0.025 with lambda2 1e-3 (the elastic net:
//   the L1 weight of l1 plus the quadratic weight of l2); a loss of another scale by its
//   LossScale (logcosh 25).
//
//   jetddp::ControlLossSettings s;  s.loss = jetddp::LossKind::PseudoHuber;
//   double lambda = s.lambdaOrDefault()[0];   // 25
#pragma once

#include <vector>

#include "losses/elementwise_loss.hpp"
#include "losses/loss_kind.hpp"

namespace jetddp {

// The default weight of a loss on the cart-pole, pendulum and double integrator: the same
// effective L1 weight 0.025 for every sparse loss (lambda beta for the unit-well ones, lambda
// for the unit-slope ones; smooth L1 the paper's 0.023), lambda u^2 of 1e-3 for L2.
inline double defaultLambda(LossKind loss) {
  if (loss == LossKind::SmoothL1) return 0.023;
  switch (loss.scale()) {
    case LossScale::Quadratic: return 1e-3;
    case LossScale::UnitWell: return 25.0;
    case LossScale::UnitSlope: return 0.025;
  }
  return 0.0;
}

// The elastic net's default quadratic weight.
inline constexpr double kDefaultLambda2 = 1e-3;

// A problem's control loss: which, its shape and weight, its curvature model and floor.
struct ControlLossSettings {
  LossKind loss = LossKind::Huber;                   // which loss
  std::vector<double> beta = {1e-3};                 // one value or one per control
  std::vector<double> lambda;                        // empty: defaultLambda(loss)
  std::vector<double> lambda2;                       // l1l2 only; empty: kDefaultLambda2
  double hessian_floor = kDefaultHessianFloor;       // losses/elementwise_loss.hpp
  CurvatureModel curvature = CurvatureModel::Exact;  // exact or secant

  // lambda, or the loss's default when empty.
  std::vector<double> lambdaOrDefault() const {
    return lambda.empty() ? std::vector<double>{defaultLambda(loss)} : lambda;
  }
  // The elastic net's weight; empty (none) for every other loss.
  std::vector<double> lambda2OrDefault() const {
    if (!loss.takesLambda2()) return {};
    return lambda2.empty() ? std::vector<double>{kDefaultLambda2} : lambda2;
  }

  // The loss over NU controls (InvalidInput naming a bad value).
  template <int NU>
  ElementwiseLoss<NU> makeLoss() const {
    return ElementwiseLoss<NU>(loss, beta, lambdaOrDefault(), hessian_floor, curvature,
                               lambda2OrDefault());
  }
};

}  // namespace jetddp
