// Pseudo-Huber loss, shape beta > 0, with s = sqrt(1 + (x / beta)^2):
//   l = beta^2 (s - 1),   l' = x / s,   l'' = 1 / s^3
//   (the paper's l'' = beta^4 s / (beta^2 + x^2)^2 simplifies to 1 / s^3)
// Smooth everywhere: quadratic x^2 / 2 near 0, slope -> beta * sign(x) for |x| >> beta,
// curvature > 0 but tending to 0.
//   double h = jetddp::PseudoHuberLoss::hessian(0.0, 1e-3);   // 1
// Smooth: the DDP family uses its Taylor model; smoothed, beta widens and lambda shrinks so
// that the slope lambda beta stays.
#pragma once

#include <cmath>

#include "losses/loss_traits.hpp"

namespace jetddp {

// The pseudo-Huber loss of the file header.
struct PseudoHuberLoss : UnitWellLossTraits<PseudoHuberLoss> {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "pseudohuber";
  // l(x; beta).
  static double value(double x, double beta) {
    const double r = x / beta;
    // beta^2 (sqrt(1 + r^2) - 1) written as beta^2 r^2 / (sqrt(1 + r^2) + 1): no cancellation
    // for |x| << beta.
    return beta * beta * r * r / (std::sqrt(1.0 + r * r) + 1.0);
  }
  // l'(x; beta).
  static double gradient(double x, double beta) {
    const double r = x / beta;
    return x / std::sqrt(1.0 + r * r);
  }
  // l''(x; beta).
  static double hessian(double x, double beta) {
    const double r = x / beta;
    const double s = std::sqrt(1.0 + r * r);
    return 1.0 / (s * s * s);
  }
};

}  // namespace jetddp
