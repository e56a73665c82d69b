// L2 loss: l(x) = x^2,  l'(x) = 2x,  l''(x) = 2.   (beta is not used)
//
// As a control cost lambda * sum_i u_i^2 is the same as R = lambda I (spec section 2).
//   double v = jetddp::L2Loss::value(0.5, 1.0);   // 0.25
#pragma once

namespace jetddp {

struct L2Loss {
  static double value(double x, double /*beta*/) { return x * x; }
  static double gradient(double x, double /*beta*/) { return 2.0 * x; }
  static double hessian(double /*x*/, double /*beta*/) { return 2.0; }
};

}  // namespace jetddp
