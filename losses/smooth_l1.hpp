// Smooth L1 loss, shape beta > 0:
//   |x| <= beta:  l = x^2 / (2 beta),   l' = x / beta,    l'' = 1 / beta
//   |x| >  beta:  l = |x| - beta / 2,   l' = sign(x),     l'' = 0
// Value and slope are continuous at |x| = beta; the curvature jumps from 1/beta to 0.
// Small beta approaches L1 (slope 1 outside a narrow quadratic well).
//   double v = jetddp::SmoothL1Loss::value(0.1, 1.0);   // 0.005
// Kept exact by the DDP family as slope lambda, width beta (losses/kinked_loss.hpp); smoothed,
// its well widens to the stage's width.
#pragma once

#include <algorithm>

#include "losses/loss_traits.hpp"

namespace jetddp {

// The smooth L1 loss of the file header.
struct SmoothL1Loss : LossTraits {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "smoothl1";
  // l(x; beta).
  static double value(double x, double beta) {
    const double a = x < 0.0 ? -x : x;
    return a <= beta ? 0.5 * x * x / beta : a - 0.5 * beta;
  }
  // l'(x; beta).
  static double gradient(double x, double beta) {
    if (x > beta) return 1.0;
    if (x < -beta) return -1.0;
    return x / beta;
  }
  // l''(x; beta).
  static double hessian(double x, double beta) {
    return (x <= beta && x >= -beta) ? 1.0 / beta : 0.0;
  }
  // Its exact nonsmooth part (LossTraits::kink).
  static std::optional<KinkShape> kink(double lambda, double beta) {
    return KinkShape{lambda, beta};
  }
  // The continuation's version of width w (LossTraits::smoothed).
  static std::optional<SmoothedShape> smoothed(double lambda, double beta, double width) {
    return SmoothedShape{kName, std::max(beta, width), lambda};
  }
};

}  // namespace jetddp
