// Settings of the NLopt single-shooting solver (solvers/nlopt_shooting.hpp), and the check
// of an algorithm name.
//
//   jetddp::NloptOptions o;  o.algorithm = "LD_LBFGS";  o.max_evaluations = 2000;
//   o.validate();                                        // InvalidInput naming the field
//   nlopt_algorithm a = jetddp::parseGradientAlgorithm("LD_MMA");
#pragma once

#include <nlopt.h>

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace jetddp {

// How the NLopt single-shooting solver runs (file header).
struct NloptOptions {
  std::string algorithm = "LD_LBFGS";  // NLopt's name: LD_LBFGS, LD_SLSQP, LD_MMA, ...
  int max_evaluations = 5000;          // objective evaluations at most
  // NLopt's own stopping rule can fire on a stall; a stop is reported as converged only
  // when the projected gradient (inf-norm, per control) is also below this.
  double gradient_tolerance = 1e-5;
  double ftol_rel = 1e-10;  // NLopt's relative function tolerance
  double ftol_abs = 0.0;    // its absolute one (0: off)
  double xtol_rel = 0.0;    // its relative step tolerance (0: off)
  int lbfgs_memory = 20;    // L-BFGS pairs kept; 0: NLopt's heuristic (slow for large n)
  // A problem with constraints (LD_SLSQP; LD_MMA and LD_CCSAQ for inequalities only): NLopt's
  // tolerance per constraint row, and the violation a converged status allows.
  double constraint_tolerance = 1e-6;

  // Throws InvalidInput naming the first bad field.
  void validate() const {
    require(max_evaluations > 0, "NloptOptions: max_evaluations must be > 0, got ",
            max_evaluations);
    require(std::isfinite(gradient_tolerance) && gradient_tolerance >= 0.0,
            "NloptOptions: gradient_tolerance must be finite and >= 0, got ", gradient_tolerance);
    require(std::isfinite(constraint_tolerance) && constraint_tolerance > 0.0,
            "NloptOptions: constraint_tolerance must be finite and > 0, got ",
            constraint_tolerance);
    require(ftol_rel >= 0.0 && ftol_abs >= 0.0 && xtol_rel >= 0.0,
            "NloptOptions: tolerances must be >= 0");
    // NLopt allocates the pairs up front (2 m n doubles): a million pairs on the cart-pole
    // alone is 3 GB and crashes inside the library.
    require(lbfgs_memory >= 0 && lbfgs_memory <= 1000,
            "NloptOptions: lbfgs_memory must be in 0..1000, got ", lbfgs_memory);
  }
};

// The gradient-based local algorithms that work as the solver configures them (bounds, no
// subsidiary optimiser). The others are refused: LD_AUGLAG* and the MLSL family need a
// subsidiary optimiser (without one NLopt crashes), GD_STOGO* and LD_LBFGS_NOCEDAL are not in
// Debian's build (NLopt rejects them at run time).
inline const char* const* supportedGradientAlgorithms() {
  static const char* const names[] = {"LD_LBFGS",
                                      "LD_MMA",
                                      "LD_CCSAQ",
                                      "LD_SLSQP",
                                      "LD_TNEWTON",
                                      "LD_TNEWTON_RESTART",
                                      "LD_TNEWTON_PRECOND",
                                      "LD_TNEWTON_PRECOND_RESTART",
                                      "LD_VAR1",
                                      "LD_VAR2",
                                      nullptr};
  return names;
}

// NLopt's algorithm by name ("LD_LBFGS"); InvalidInput for unknown, derivative-free or
// unsupported names, listing the supported ones.
inline nlopt_algorithm parseGradientAlgorithm(const std::string& name) {
  std::string supported;
  for (const char* const* n = supportedGradientAlgorithms(); *n != nullptr; ++n) {
    if (name == *n) return static_cast<nlopt_algorithm>(nlopt_algorithm_from_string(*n));
    supported += (supported.empty() ? "" : ", ") + std::string(*n);
  }
  const int code = nlopt_algorithm_from_string(name.c_str());
  require(code >= 0, "unknown NLopt algorithm '", name, "': expected one of ", supported);
  const std::string canonical = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(code));
  const bool gradient_based = canonical.rfind("LD_", 0) == 0 || canonical.rfind("GD_", 0) == 0;
  require(gradient_based, "NLopt algorithm '", name,
          "' is derivative-free; single shooting uses the exact gradient: choose one of ",
          supported);
  throw InvalidInput(concat("NLopt algorithm '", name,
                            "' needs a subsidiary optimiser or is not in this NLopt build: "
                            "choose one of ",
                            supported));
}

}  // namespace jetddp
