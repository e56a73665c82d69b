#include "io/run_summary.hpp"

#include <algorithm>
#include <sstream>

#include "core/version.hpp"
#include "io/json_writer.hpp"

namespace jetddp {

std::string summaryJson(const SolveSummary& s) {
  JsonWriter w;
  w.field("problem", s.problem)
      .field("solver", s.solver)
      .field("loss", s.loss)
      .field("beta", s.beta)
      .field("lambda", s.lambda)
      .field("curvature", s.curvature)
      .field("integrator", s.integrator)
      .field("init", s.init)
      .field("knots", s.knots)
      .field("dt", s.dt)
      .field("clamp", s.clamp)
      .field("status", s.status)
      .field("message", s.message)
      .field("converged", s.converged)
      .field("iterations", s.iterations)
      .field("evaluations", s.evaluations)
      .field("stationarity", s.stationarity)
      .field("gradient_norm", s.gradient_norm)
      .field("cost", s.cost)
      .field("task_cost", s.task_cost)
      .field("control_cost", s.control_cost)
      .field("final_state_error", s.final_state_error)
      .field("final_state", s.final_state)
      .field("goal", s.goal)
      .field("task_measure", s.task_measure)
      .field("task_error", s.task_error)
      .field("task_tolerance", s.task_tolerance)
      .rawField("task_reached", s.taskJudged() ? (s.taskReached() ? "true" : "false") : "null")
      .field("zero_controls", s.zero_controls)
      .field("zero_controls_tol", s.zero_controls_tol)
      .field("exact_zero_controls", s.exact_zero_controls)
      .field("zero_tolerance", s.zero_tolerance)
      .field("num_controls", s.num_controls)
      .field("max_abs_control", s.max_abs_control)
      .field("support_changes_last_10", s.support_changes_recent)
      .field("support_unchanged_iterations", s.support_unchanged_iterations)
      .field("bounds_violation", s.bounds_violation)
      .field("constraints", s.constraints)
      .field("constraint_violation", s.constraint_violation)
      .field("constraint_tolerance", s.constraint_tolerance)
      .field("multiplier_norm", s.multiplier_norm)
      .field("outer_iterations", s.outer_iterations)
      .field("umin", s.umin)
      .field("umax", s.umax)
      .field("control_reference", s.control_reference)
      .field("solve_time_s", s.solve_time_s)
      .field("time_per_iteration_s", s.time_per_iteration_s)
      .field("state_names", s.state_names)
      .field("control_names", s.control_names);
  for (const auto& [name, values] : s.extras) {
    if (values.size() == 1)
      w.field(name, values[0]);
    else
      w.field(name, values);
  }
  for (const auto& [name, values] : s.name_extras) w.field(name, values);
  // Indented one level further, as a member of this object.
  std::string options;
  for (char c : s.solver_options_json)
    options += c == '\n' ? std::string("\n  ") : std::string(1, c);
  w.rawField("solver_options", options).field("version", kVersion);
  return w.str() + "\n";
}

// A readable list: a constant one as its value with a count, a long one elided in the middle
// (the JSON and CSV files keep every value).
static std::string list(const std::vector<double>& v) {
  std::ostringstream out;
  out.precision(6);
  constexpr std::size_t kShown = 4;
  const bool constant =
      v.size() > 2 && std::all_of(v.begin(), v.end(), [&](double x) { return x == v[0]; });
  if (constant) {
    out << v[0] << " x " << v.size();
    return out.str();
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v.size() > 3 * kShown && i == kShown) {
      out << ", ... (" << v.size() << " values)";
      i = v.size() - kShown - 1;
      continue;
    }
    out << (i ? ", " : "") << v[i];
  }
  return out.str();
}

std::string summaryText(const SolveSummary& s) {
  std::ostringstream out;
  out.precision(6);
  const double pct = s.num_controls ? 100.0 * s.zero_controls / s.num_controls : 0.0;
  out << "JetDDP " << s.solver << " on " << s.problem << " (" << s.knots << " knots, dt " << s.dt
      << " s, " << s.integrator << ")\n"
      << "  loss           " << s.loss << ", beta [" << list(s.beta) << "], lambda ["
      << list(s.lambda) << "], " << s.curvature << " curvature"
      << (s.clamp ? ", controls clamped" : "") << "\n"
      << "  status         " << s.status << ": " << s.message << "\n"
      << "  iterations     " << s.iterations << " (" << s.evaluations << " cost evaluations) in "
      << s.solve_time_s << " s (" << s.time_per_iteration_s * 1e6 << " us per iteration)\n"
      << "  stationarity   " << s.stationarity << " relative to the start (projected gradient "
      << s.gradient_norm << ")\n"
      << "  cost           " << s.cost << " (task " << s.task_cost << ", control " << s.control_cost
      << ")\n"
      << "  final state    [" << list(s.final_state) << "], error " << s.final_state_error
      << " from goal [" << list(s.goal) << "]\n";
  if (s.taskJudged())
    out << "  task           " << (s.taskReached() ? "reached: " : "missed: ") << s.task_measure
        << " " << s.task_error << (s.taskReached() ? " <= " : " > ") << s.task_tolerance << "\n";
  out << "  zero controls  " << s.zero_controls << " of " << s.num_controls << " (" << pct
      << "%) with |u| <= beta; " << s.zero_controls_tol << " with |u| <= " << s.zero_tolerance
      << "; " << s.exact_zero_controls << " exactly 0\n"
      << "  pattern        " << s.support_changes_recent << " zero or bound changes in the last "
      << SolveSummary::kRecentIterations << " iterations; unchanged for the last "
      << s.support_unchanged_iterations << "\n"
      << "  max |u|        " << s.max_abs_control;
  if (!s.umin.empty())
    out << " within [" << list(s.umin) << "] .. [" << list(s.umax) << "], bounds violation "
        << s.bounds_violation;
  out << "\n";
  if (!s.constraints.empty()) {
    out << "  constraints    ";
    for (std::size_t i = 0; i < s.constraints.size(); ++i)
      out << (i ? ", " : "") << s.constraints[i];
    out << "\n                 violation " << s.constraint_violation
        << (s.constraint_violation <= s.constraint_tolerance ? " <= " : " > ")
        << s.constraint_tolerance << ", largest multiplier " << s.multiplier_norm << ", "
        << s.outer_iterations << " outer iterations\n";
  }
  for (const auto& [name, values] : s.extras) {
    std::string label = "  " + name;
    label.resize(std::max<std::size_t>(label.size() + 1, 17), ' ');
    out << label << list(values) << "\n";
  }
  for (const auto& [name, values] : s.name_extras) {
    std::string label = "  " + name;
    label.resize(std::max<std::size_t>(label.size() + 1, 17), ' ');
    out << label;
    if (values.size() > 30) {
      out << values.size() << " names (in the JSON summary)\n";
      continue;
    }
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
    out << "\n";
  }
  return out.str();
}

std::string iterationsCsv(const std::vector<IterationRecord>& history) {
  std::ostringstream out;
  out.precision(17);
  const char* separator = "";
  forEachIterationField([&](const char* name, auto) {
    out << separator << name;
    separator = ",";
  });
  out << '\n';
  for (const auto& r : history) {
    separator = "";
    forEachIterationField([&](const char*, auto field) {
      out << separator << r.*field;
      separator = ",";
    });
    out << '\n';
  }
  return out.str();
}

}  // namespace jetddp
