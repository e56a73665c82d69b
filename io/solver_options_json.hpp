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
#include "solvers/augmented_lagrangian_options.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/solver_option_fields.hpp"

namespace jetddp {

// The DDP family's settings: every SolverOptions field by name.
inline void writeSolverOptions(JsonWriter& w, const SolverOptions& options) {
  forEachSolverOption([&](const char* name, auto member) {
    using Value = std::decay_t<decltype(options.*member)>;
    if constexpr (std::is_same_v<Value, bool>)
      w.field(name, options.*member);
    else if constexpr (std::is_integral_v<Value>)
      w.field(name, static_cast<long long>(options.*member));
    else
      w.field(name, static_cast<double>(options.*member));
  });
}
// The same as a JSON object of its own.
inline std::string solverOptionsJson(const SolverOptions& options) {
  JsonWriter w;
  writeSolverOptions(w, options);
  return w.str();
}

// A problem with constraints: the inner solves' SolverOptions and, under
// "augmented_lagrangian", the outer loop's settings.
inline std::string solverOptionsJson(const SolverOptions& options,
                                     const AugmentedLagrangianOptions& al) {
  JsonWriter outer;
  outer.field("max_outer_iterations", al.max_outer_iterations)
      .field("constraint_tolerance", al.constraint_tolerance)
      .field("penalty_initial", al.penalty_initial)
      .field("penalty_scale", al.penalty_scale)
      .field("penalty_max", al.penalty_max)
      .field("violation_decrease", al.violation_decrease)
      .field("multiplier_max", al.multiplier_max)
      .field("warm_max_iterations", al.warm_max_iterations);
  std::string nested;
  for (char c : outer.str()) nested += c == '\n' ? std::string("\n  ") : std::string(1, c);
  JsonWriter w;
  writeSolverOptions(w, options);
  w.rawField("augmented_lagrangian", nested);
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
