// The solver settings of the paper's public cart-pole configuration, shared by the solver
// tests: initial regularisation 0.1, up to 1000 iterations, gradient tolerance 1e-5, a
// relative cost tolerance of 1e-6 (tighter than the configs' 1e-4, which stops early) and no
// smoothing continuation (tightOptions).
#pragma once

#include "solvers/solver_options.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {

inline SolverOptions cartPoleOptions(SolverKind kind) {
  SolverOptions o = tightOptions();
  o.kind = kind;
  o.reg_init = 0.1;
  o.max_iterations = 1000;
  o.gradient_tolerance = 1e-5;
  o.cost_tolerance = 1e-6;
  return o;
}

}  // namespace jetddp
