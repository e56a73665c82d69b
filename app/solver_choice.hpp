// The solver a run uses, parsed once from its name: a DDP-family kind, or an NLopt
// gradient-based algorithm for single shooting ("lbfgs" = "nlopt:LD_LBFGS").
//
//   SolverChoice c = SolverChoice::parse("nlopt:LD_MMA");   // UsageError on a bad name
//   c.isNlopt();  c.nlopt_algorithm;  // "LD_MMA"
//   SolverChoice::parse("fddp").kind;  // SolverKind::Fddp;  c.name: the name as given
#pragma once

#include <string>

#include "app/arg_parser.hpp"
#include "core/error.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/solver_kind.hpp"

namespace jetddp {

// The solver of --solver: a DDP-family kind, or NLopt with an algorithm.
struct SolverChoice {
  std::string name = "boxfddp";  // as given: a SolverKind name, "lbfgs" or "nlopt:<ALGORITHM>"
  SolverKind kind = SolverKind::BoxFddp;  // the DDP family's (unless NLopt)
  std::string nlopt_algorithm;            // NLopt's algorithm; empty for the DDP family

  // NLopt, not the DDP family.
  bool isNlopt() const { return !nlopt_algorithm.empty(); }

  // The choice of a DDP-family kind.
  static SolverChoice of(SolverKind kind) { return {to_string(kind), kind, ""}; }

  // --solver's value; UsageError listing the solvers for an unknown one.
  static SolverChoice parse(const std::string& name) {
    SolverChoice c;
    c.name = name;
    // "nlopt:" alone names no algorithm: it is reported as an unknown solver.
    if (name == "lbfgs" || (name.rfind("nlopt:", 0) == 0 && name.size() > 6)) {
      c.nlopt_algorithm = name == "lbfgs" ? "LD_LBFGS" : name.substr(6);
      try {
        parseGradientAlgorithm(c.nlopt_algorithm);
      } catch (const InvalidInput& e) {
        throw UsageError(e.what());
      }
      return c;
    }
    try {
      c.kind = parseSolverKind(name);
    } catch (const InvalidInput& e) {
      throw UsageError(std::string(e.what()) + ", lbfgs or nlopt:<ALGORITHM>");
    }
    return c;
  }
};

}  // namespace jetddp
