// L1 loss: l(x) = |x|,  l'(x) = sign(x) (0 at x = 0, the subgradient of least norm),
// l''(x) = 0.   (beta is not used, but for the zero criterion |u| <= beta)
//
// Zero curvature everywhere: a DDP solver keeps its kink exact (kink: slope lambda, width 0;
// solvers/kinked_qp.hpp) or needs the Hessian floor of ElementwiseLoss. Smoothed, it is the
// smooth L1 loss of the stage's width.
//   double g = jetddp::L1Loss::gradient(-2.0, 1.0);   // -1
#pragma once

#include "losses/loss_traits.hpp"

namespace jetddp {

// The L1 loss of the file header.
struct L1Loss : LossTraits {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "l1";
  // l(x; beta).
  static double value(double x, double /*beta*/) { return x < 0.0 ? -x : x; }
  // l'(x; beta).
  static double gradient(double x, double /*beta*/) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
  }
  // l''(x; beta).
  static double hessian(double /*x*/, double /*beta*/) { return 0.0; }
  // Its exact nonsmooth part (LossTraits::kink).
  static std::optional<KinkShape> kink(double lambda, double /*beta*/) {
    return KinkShape{lambda, 0.0};
  }
  // The continuation's version of width w (LossTraits::smoothed).
  static std::optional<SmoothedShape> smoothed(double lambda, double beta, double width) {
    return SmoothedShape{"smoothl1", width > 0.0 ? width : beta, lambda};
  }
};

}  // namespace jetddp
