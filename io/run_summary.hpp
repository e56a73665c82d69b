// The summary of one solve: what `jetddp solve` prints and writes as summary.json, for any
// model (io/summarize.hpp fills it from a problem and a solver's result).
//
// JSON field names are a public contract: problem, solver, loss, beta, lambda, status,
// converged, iterations, stationarity, gradient_norm, cost, task_cost, control_cost,
// final_state_error, zero_controls, zero_controls_tol, exact_zero_controls, num_controls,
// max_abs_control, support_changes_last_10, support_unchanged_iterations, solve_time_s,
// state_names, control_names, and more (summaryJson lists them all).
//
//   jetddp::SolveSummary s = jetddp::summarize(problem, result, solver.solution(), goal, labels);
//   std::cout << jetddp::summaryText(s);
//   jetddp::writeFileAtomically(dir / "summary.json", jetddp::summaryJson(s));
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/solver_status.hpp"

namespace jetddp {

struct SolveSummary {
  std::string problem, solver, loss, curvature, integrator;
  std::string init = "rollout";  // the initial guess (rollout, hold, interpolate or a file)
  std::vector<double> beta, lambda;
  int knots = 0;
  double dt = 0.0;
  bool clamp = false;
  std::string status, message;
  bool converged = false;
  int iterations = 0;
  int evaluations = 0;
  double cost = 0.0, task_cost = 0.0, control_cost = 0.0;
  // The stationarity measure a converged status was tested with and the projected gradient's
  // infinity norm (SolverResult; NaN: none evaluated).
  double stationarity = 0.0, gradient_norm = 0.0;
  double final_state_error = 0.0;
  std::vector<double> final_state, goal;
  std::size_t zero_controls = 0, zero_controls_tol = 0, exact_zero_controls = 0, num_controls = 0;
  double zero_tolerance = 1e-2;
  // How settled the sparsity pattern was at the end (solvers/support_tracker.hpp; from the
  // history): controls that changed their zero or bound state in the last kRecentIterations
  // iterations (summed), and the iterations at the end in which none did.
  static constexpr int kRecentIterations = 10;
  int support_changes_recent = 0;
  int support_unchanged_iterations = 0;
  double max_abs_control = 0.0;
  double bounds_violation = 0.0;  // largest amount by which a control leaves its box
  std::vector<double> umin, umax;
  std::vector<double> control_reference;  // the loss's u_ref (zeros count |u - u_ref|)
  double solve_time_s = 0.0, time_per_iteration_s = 0.0;
  std::vector<std::string> state_names, control_names;
  // Problem-specific fields (name, values), e.g. the satellite's thruster impulses.
  std::vector<std::pair<std::string, std::vector<double>>> extras;
  std::vector<std::pair<std::string, std::vector<std::string>>> name_extras;  // e.g. joint names
};

std::string summaryJson(const SolveSummary& s);
std::string summaryText(const SolveSummary& s);
std::string iterationsCsv(const std::vector<IterationRecord>& history);

}  // namespace jetddp
