// The Levenberg-Marquardt regularisation mu of the DDP backward pass (Q_uu + mu I, V_xx + mu I)
// and its schedule (SolverOptions): start at max(reg_init, reg_min); times reg_factor when the
// backward pass fails or the line search takes only its smallest step (or none); divided by
// reg_factor after a step longer than step_decrease_threshold; always within
// [reg_min, reg_max].
//
//   jetddp::RegularizationSchedule mu;
//   mu.reset(options);
//   while (!backwardPass(mu.value())) if (!mu.raise(options)) ...;   // at reg_max already
//   if (!mu.afterStep(alpha, options)) ...;   // no step, and no room left to raise it
#pragma once

#include <algorithm>
#include <cmath>

#include "solvers/solver_options.hpp"

namespace jetddp {

// The Levenberg-Marquardt regularisation of the file header.
class RegularizationSchedule {
 public:
  // Back to max(reg_init, reg_min).
  void reset(const SolverOptions& o) { mu_ = std::max(o.reg_init, o.reg_min); }
  // The current mu.
  double value() const { return mu_; }

  // For a failed backward pass: false when mu is at reg_max already (nothing raised).
  bool raise(const SolverOptions& o) {
    if (mu_ >= o.reg_max) return false;
    increase(o);
    return true;
  }

  // After the line search took a step of length alpha (0: none): a long step lowers mu, the
  // shortest step or none raises it. False when no step was taken with mu at reg_max.
  bool afterStep(double alpha, const SolverOptions& o) {
    const bool smallest = alpha == 0.0 || isSmallestStep(alpha, o);
    if (alpha > o.step_decrease_threshold) mu_ = std::max(mu_ / o.reg_factor, o.reg_min);
    if (!smallest) return true;
    if (alpha == 0.0 && mu_ >= o.reg_max) return false;
    increase(o);
    return true;
  }

 private:
  void increase(const SolverOptions& o) { mu_ = std::min(mu_ * o.reg_factor, o.reg_max); }
  static bool isSmallestStep(double alpha, const SolverOptions& o) {
    return alpha <= std::pow(0.5, o.line_search_steps - 1) * (1.0 + 1e-12);
  }

  double mu_ = 0.0;
};

}  // namespace jetddp
