// L1 loss: l(x) = |x|,  l'(x) = sign(x) (0 at x = 0, the subgradient of least norm),
// l''(x) = 0.   (beta is not used)
//
// Zero curvature everywhere: a DDP solver needs the Hessian floor of ElementwiseLoss (or
// other control costs) to keep Q_uu positive definite.
//   double g = jetddp::L1Loss::gradient(-2.0, 1.0);   // -1
#pragma once

namespace jetddp {

struct L1Loss {
  static double value(double x, double /*beta*/) { return x < 0.0 ? -x : x; }
  static double gradient(double x, double /*beta*/) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
  }
  static double hessian(double /*x*/, double /*beta*/) { return 0.0; }
};

}  // namespace jetddp
