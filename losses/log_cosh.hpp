// Log-cosh loss (beyond the paper), shape beta > 0, with r = x / beta:
//   l   = beta^2 log cosh(r)     = beta^2 log1p(2 sinh(r / 2)^2)        (|r| < 20: no cancellation)
//                                = beta^2 (|r| - log 2 + log1p(exp(-2 |r|)))  (else: no overflow)
//   l'  = beta tanh(r)
//   l'' = 1 - tanh(r)^2          (= sech^2 r, in (0, 1])
// Like pseudo-Huber: x^2 / 2 near 0, slope -> beta sign(x) for |x| >> beta, smooth everywhere
// with positive curvature; its curvature falls off exponentially rather than as |x|^-3, so the
// transition from the quadratic well to the L1 slope is sharper. lambda beta is its L1 weight
// (LossScale::UnitWell). The DDP family uses its Taylor model; smoothed, beta widens like
// pseudo-Huber's. Added in one file to show how a loss is added (docs/extending.md).
//   double g = jetddp::LogCoshLoss::gradient(1.0, 1e-3);   // ~ 1e-3
#pragma once

#include <cmath>

#include "losses/loss_traits.hpp"

namespace jetddp {

// The log-cosh loss of the file header.
struct LogCoshLoss : UnitWellLossTraits<LogCoshLoss> {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "logcosh";
  // l(x; beta).
  static double value(double x, double beta) {
    const double a = std::abs(x / beta);
    // cosh(a) - 1 = 2 sinh(a / 2)^2 keeps the x^2 / 2 of small a exact; for large a cosh would
    // overflow (past a ~ 710), and the two forms agree to round-off at a = 20.
    if (a < 20.0) {
      const double s = std::sinh(0.5 * a);
      return beta * beta * std::log1p(2.0 * s * s);
    }
    return beta * beta * (a - kLog2 + std::log1p(std::exp(-2.0 * a)));
  }
  // l'(x; beta).
  static double gradient(double x, double beta) { return beta * std::tanh(x / beta); }
  // l''(x; beta).
  static double hessian(double x, double beta) {
    const double t = std::tanh(x / beta);
    return 1.0 - t * t;
  }

 private:
  static constexpr double kLog2 = 0.69314718055994530942;
};

}  // namespace jetddp
