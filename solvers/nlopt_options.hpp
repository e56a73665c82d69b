// Settings of the NLopt single-shooting solver (solvers/nlopt_shooting.hpp), and the check
// of an algorithm name.
//
//   jetddp::NloptOptions o;  o.algorithm = "LD_LBFGS";  o.max_evaluations = 2000;
//   o.validate();                                        // InvalidInput naming the field
//   nlopt_algorithm a = jetddp::parseGradientAlgorithm("LD_MMA");
#pragma once

#include <nlopt.h>

#include <string>

#include "core/error.hpp"

namespace jetddp {

struct NloptOptions {
  std::string algorithm = "LD_LBFGS";
  int max_evaluations = 5000;
  // NLopt's own stopping rule can fire on a stall; a stop is reported as converged only
  // when the projected gradient (inf-norm, per control) is also below this.
  double gradient_tolerance = 1e-5;
  double ftol_rel = 1e-10;
  double ftol_abs = 0.0;
  double xtol_rel = 0.0;
  int lbfgs_memory = 20;  // L-BFGS pairs kept; 0: NLopt's heuristic (slow for large n)

  void validate() const {
    require(max_evaluations > 0, "NloptOptions: max_evaluations must be > 0, got ",
            max_evaluations);
    require(gradient_tolerance >= 0.0, "NloptOptions: gradient_tolerance must be >= 0, got ",
            gradient_tolerance);
    require(ftol_rel >= 0.0 && ftol_abs >= 0.0 && xtol_rel >= 0.0,
            "NloptOptions: tolerances must be >= 0");
    require(lbfgs_memory >= 0, "NloptOptions: lbfgs_memory must be >= 0, got ", lbfgs_memory);
  }
};

// NLopt's algorithm by name ("LD_LBFGS"); InvalidInput for unknown or derivative-free names.
inline nlopt_algorithm parseGradientAlgorithm(const std::string& name) {
  const int code = nlopt_algorithm_from_string(name.c_str());
  require(code >= 0, "unknown NLopt algorithm '", name,
          "': expected a name such as LD_LBFGS, LD_MMA, LD_SLSQP, LD_TNEWTON_PRECOND_RESTART");
  const std::string canonical = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(code));
  const bool gradient_based = canonical.rfind("LD_", 0) == 0 || canonical.rfind("GD_", 0) == 0;
  require(gradient_based, "NLopt algorithm '", name,
          "' is derivative-free; single shooting uses the exact gradient: choose an LD_ "
          "algorithm (e.g. LD_LBFGS)");
  return static_cast<nlopt_algorithm>(code);
}

}  // namespace jetddp
