// L2 loss: l(x) = x^2,  l'(x) = 2x,  l''(x) = 2.   (beta is not used)
//
// As a control cost lambda * sum_i u_i^2 is the same as R = lambda I. Not sparse: no zero
// criterion, no kink, nothing to smooth.
//   double v = jetddp::L2Loss::value(0.5, 1.0);   // 0.25
#pragma once

#include "losses/loss_traits.hpp"

namespace jetddp {

struct L2Loss : LossTraits {
  static constexpr const char* kName = "l2";
  static constexpr LossScale kScale = LossScale::Quadratic;
  static constexpr bool kSparse = false;
  static double value(double x, double /*beta*/) { return x * x; }
  static double gradient(double x, double /*beta*/) { return 2.0 * x; }
  static double hessian(double /*x*/, double /*beta*/) { return 2.0; }
};

}  // namespace jetddp
