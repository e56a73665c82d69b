// L2 loss: l(x) = x^2,  l'(x) = 2x,  l''(x) = 2.   (beta is not used)
//
// As a control cost lambda * sum_i u_i^2 is the same as R = lambda I. Not sparse: no zero
// criterion, no kink, nothing to smooth.
//   double v = jetddp::L2Loss::value(0.5, 1.0);   // 0.25
#pragma once

#include "losses/loss_traits.hpp"

namespace jetddp {

// The L2 loss of the file header (no sparsity).
struct L2Loss : LossTraits {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "l2";
  // lambda x^2: the quadratic scale.
  static constexpr LossScale kScale = LossScale::Quadratic;
  // No zeros of its own.
  static constexpr bool kSparse = false;
  // l(x; beta).
  static double value(double x, double /*beta*/) { return x * x; }
  // l'(x; beta).
  static double gradient(double x, double /*beta*/) { return 2.0 * x; }
  // l''(x; beta).
  static double hessian(double /*x*/, double /*beta*/) { return 2.0; }
};

}  // namespace jetddp
