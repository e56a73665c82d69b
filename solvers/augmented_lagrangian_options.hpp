// The outer loop's settings of the augmented-Lagrangian solver (solvers/augmented_lagrangian.hpp);
// the inner solves take SolverOptions.
//
//   jetddp::AugmentedLagrangianOptions al;
//   al.constraint_tolerance = 1e-8;   // the violation `converged` needs
//   jetddp::AugmentedLagrangianSolver<Model> solver(problem, options, al);
#pragma once

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace jetddp {

// The outer loop's settings, each checked by validate().
struct AugmentedLagrangianOptions {
  int max_outer_iterations = 30;  // inner solves at most
  // The largest violation `converged` allows: infinity norm of |h| and max(0, g), in the
  // constraints' own units.
  double constraint_tolerance = 1e-6;
  // rho of every constraint term at the first inner solve; 0: Birgin and Martinez's rule
  // (ALGENCAN's, op. cit. section 12.8), which weighs the cost against the violation at the
  // initial guess: rho_1 = clip(10 max(1, |J(U_0)|) / max(1, 1/2 sum |violation|^2), 1e-8, 1e8)
  // (the violation per row: |h| or max(0, g), over every knot).
  double penalty_initial = 0.0;
  double penalty_scale = 10.0;       // rho's factor when a term's violation did not fall enough
  double penalty_max = 1e8;          // rho's cap (beyond it the inner problems are ill-conditioned)
  double violation_decrease = 0.25;  // "enough": below this fraction of the last violation
  double multiplier_max = 1e10;      // the safeguard: |lambda| is clipped here
  // The iteration budget of a warm-started inner solve after the first (which has
  // SolverOptions::max_iterations) while the last one left the constraints violated: inexact
  // inner solves, as in ALTRO, so that an inner solve still re-settling a marginal control's
  // zero does not hold up the multiplier updates. Once the violation is within tolerance the
  // next inner solve has SolverOptions::max_iterations to converge.
  int warm_max_iterations = 200;

  // Throws InvalidInput naming the first bad field.
  void validate() const {
    require(max_outer_iterations >= 1,
            "AugmentedLagrangianOptions: max_outer_iterations must be >= 1, got ",
            max_outer_iterations);
    require(std::isfinite(constraint_tolerance) && constraint_tolerance > 0.0,
            "AugmentedLagrangianOptions: constraint_tolerance must be finite and > 0, got ",
            constraint_tolerance);
    require(std::isfinite(penalty_initial) && penalty_initial >= 0.0,
            "AugmentedLagrangianOptions: penalty_initial must be finite and >= 0 (0: automatic), "
            "got ",
            penalty_initial);
    require(std::isfinite(penalty_scale) && penalty_scale > 1.0,
            "AugmentedLagrangianOptions: penalty_scale must be finite and > 1, got ",
            penalty_scale);
    require(std::isfinite(penalty_max) && penalty_max >= std::max(penalty_initial, 1e-8),
            "AugmentedLagrangianOptions: penalty_max must be finite and >= penalty_initial (",
            penalty_initial, ") and 1e-8, got ", penalty_max);
    require(violation_decrease > 0.0 && violation_decrease < 1.0,
            "AugmentedLagrangianOptions: violation_decrease must be in (0, 1), got ",
            violation_decrease);
    require(warm_max_iterations >= 1,
            "AugmentedLagrangianOptions: warm_max_iterations must be >= 1, got ",
            warm_max_iterations);
    require(std::isfinite(multiplier_max) && multiplier_max > 0.0,
            "AugmentedLagrangianOptions: multiplier_max must be finite and > 0, got ",
            multiplier_max);
  }
};

}  // namespace jetddp
