// Huber loss, shape beta > 0:
//   |x| <= beta:  l = x^2 / 2,                 l' = x,              l'' = 1
//   |x| >  beta:  l = beta (|x| - beta / 2),   l' = beta sign(x),   l'' = 0
// Huber = beta * SmoothL1: the same shape scaled so the quadratic well has unit curvature;
// its L1 slope is beta, so small beta needs a large lambda for sparsity (docs/problems.md, section
// 4).
//   double g = jetddp::HuberLoss::gradient(3.0, 1.0);   // 1
// Kept exact by the DDP family as slope lambda beta, width beta (losses/kinked_loss.hpp);
// smoothed, beta widens and lambda shrinks so that the slope lambda beta stays.
#pragma once

#include "losses/loss_traits.hpp"

namespace jetddp {

// The Huber loss of the file header.
struct HuberLoss : UnitWellLossTraits<HuberLoss> {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "huber";
  // l(x; beta).
  static double value(double x, double beta) {
    // min(|x|, beta) (|x| - min / 2) is both pieces, bit for bit (a - a / 2 is exact), with no
    // branch: which piece a control is on varies along the knots, and in the rollouts the
    // mispredicted branch cost more than the arithmetic (bench_cartpole_solvers).
    const double a = x < 0.0 ? -x : x;
    const double m = a < beta ? a : beta;
    return m * (a - 0.5 * m);
  }
  // l'(x; beta).
  static double gradient(double x, double beta) {
    if (x > beta) return beta;
    if (x < -beta) return -beta;
    return x;
  }
  // l''(x; beta).
  static double hessian(double x, double beta) { return (x <= beta && x >= -beta) ? 1.0 : 0.0; }
  // Its exact nonsmooth part (LossTraits::kink).
  static std::optional<KinkShape> kink(double lambda, double beta) {
    return KinkShape{lambda * beta, beta};
  }
};

}  // namespace jetddp
