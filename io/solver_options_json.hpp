// The settings a solve ran with, as the JSON object summary.json records under
// "solver_options": every SolverOptions field by its name (solvers/solver_option_fields.hpp,
// the names --solver-options and Python's solver_options= take), or the NloptOptions fields.
// A run folder then says how it was solved, and the object can be given back:
// `jetddp solve --solver-options max_iterations=200,...` sets the same fields.
//
//   jetddp::RunLabels labels;  labels.solver_options_json = jetddp::solverOptionsJson(options);
//   -> {"max_iterations": 200, "gradient_tolerance": 1e-05, ..., "settle_support": true, ...}
#pragma once

#include <string>
#include <type_traits>

#include "io/json_writer.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/solver_option_fields.hpp"

namespace jetddp {

// The DDP family's settings: every SolverOptions field by name.
inline std::string solverOptionsJson(const SolverOptions& options) {
  JsonWriter w;
  forEachSolverOption([&](const char* name, auto member) {
    using Value = std::decay_t<decltype(options.*member)>;
    if constexpr (std::is_same_v<Value, bool>)
      w.field(name, options.*member);
    else if constexpr (std::is_integral_v<Value>)
      w.field(name, static_cast<long long>(options.*member));
    else
      w.field(name, static_cast<double>(options.*member));
  });
  return w.str();
}

// NLopt's settings: the algorithm and its stopping rules.
inline std::string solverOptionsJson(const NloptOptions& options) {
  JsonWriter w;
  w.field("algorithm", options.algorithm)
      .field("max_evaluations", options.max_evaluations)
      .field("gradient_tolerance", options.gradient_tolerance)
      .field("ftol_rel", options.ftol_rel)
      .field("ftol_abs", options.ftol_abs)
      .field("xtol_rel", options.xtol_rel)
      .field("lbfgs_memory", options.lbfgs_memory);
  return w.str();
}

}  // namespace jetddp
