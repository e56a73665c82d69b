// Test helper: solver settings for checks against exact answers. FDDP (no bounds in the
// backward pass), no initial regularisation, stopping tolerances near round-off and no
// smoothing continuation, unlike SolverOptions' defaults (BoxFDDP, 1e-5 / 1e-6, regularisation
// 0.1, 5 smoothing stages).
//
//   jetddp::SolverOptions o = jetddp::tightOptions();   o.kind = jetddp::SolverKind::Ilqr;
#pragma once

#include "solvers/solver_options.hpp"

namespace jetddp {

inline SolverOptions tightOptions() {
  SolverOptions o;
  o.kind = SolverKind::Fddp;
  o.gradient_tolerance = 1e-9;
  o.cost_tolerance = 1e-12;
  o.reg_init = 1e-9;
  o.smoothing_stages = 0;  // the problem itself from the first iteration
  return o;
}

}  // namespace jetddp
