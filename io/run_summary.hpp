// The summary of one solve: what `jetddp solve` prints and writes as summary.json, for any
// model (io/summarize.hpp fills it from a problem and a solver's result).
//
// JSON field names are a public contract: problem, solver, loss, beta, lambda, status,
// converged, iterations, stationarity, gradient_norm, cost, task_cost, control_cost,
// final_state_error, task_error, task_tolerance, task_reached, zero_controls, zero_controls_tol,
// exact_zero_controls, num_controls, max_abs_control, support_changes_last_10,
// support_unchanged_iterations, solve_time_s, state_names, control_names, version, solver_options,
// constraints, constraint_violation, constraint_tolerance, multiplier_norm, outer_iterations,
// and more (summaryJson lists them all).
//
//   jetddp::SolveSummary s = jetddp::summarize(problem, result, solver.solution(), goal, labels);
//   std::cout << jetddp::summaryText(s);
//   jetddp::writeFileAtomically(dir / "summary.json", jetddp::summaryJson(s));
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/solver_status.hpp"

namespace jetddp {

// One solve as the program reports it (summaryText, summaryJson): the problem and solver, how
// it ended, its costs, the task, the zeros and the pattern, the bounds and constraints.
struct SolveSummary {
  std::string problem;           // the problem's name (cartpole, satellite, a user's)
  std::string solver;            // boxfddp, fddp, ..., lbfgs, nlopt:<ALGORITHM>
  std::string loss;              // the control loss (huber, l1, ...)
  std::string curvature;         // the loss's curvature model (exact, secant)
  std::string integrator;        // euler, rk4, ... or the model's own step
  std::string init = "rollout";  // the initial guess (rollout, hold, interpolate or a file)
  std::vector<double> beta;      // the loss's beta, per control (one value: every control)
  std::vector<double> lambda;    // the loss's weight, per control (one value: every control)
  int knots = 0;                 // N (N - 1 control intervals)
  double dt = 0.0;               // seconds per interval
  bool clamp = false;            // the forward pass clamped the controls (--clamp)
  std::string status;            // to_string(SolverStatus)
  std::string message;           // why the solve ended
  bool converged = false;        // status == converged
  int iterations = 0;            // SolverResult::iterations
  int evaluations = 0;           // SolverResult::evaluations
  double cost = 0.0;             // J = task_cost + control_cost
  double task_cost = 0.0;        // the state (task) terms of J
  double control_cost = 0.0;     // the control terms of J
  // The stationarity measure a converged status was tested with and the projected gradient's
  // infinity norm (SolverResult; NaN: none evaluated).
  double stationarity = 0.0;        // SolverResult::stationarity
  double gradient_norm = 0.0;       // SolverResult::gradient_norm
  double final_state_error = 0.0;   // |x_N (-) goal| on the state manifold
  std::vector<double> final_state;  // x_N
  std::vector<double> goal;         // the problem's goal state (empty: none)
  // Whether the task was reached: `task_error` (the problem's measure, named by task_measure:
  // the final state's distance from the goal unless the problem says otherwise, e.g.
  // Valkyrie's palm error) within `task_tolerance`. NaN tolerance: not judged (a user's
  // model that sets none).
  std::string task_measure = "final state error";
  double task_error = 0.0;      // the task's measure at the solution
  double task_tolerance = NAN;  // within it the task counts as reached; NaN: not judged
  // Whether the task was judged at all (a tolerance given).
  bool taskJudged() const { return !std::isnan(task_tolerance); }
  // Judged, and the error within the tolerance.
  bool taskReached() const { return taskJudged() && task_error <= task_tolerance; }
  std::size_t zero_controls = 0;        // |u - u_ref| <= beta
  std::size_t zero_controls_tol = 0;    // |u - u_ref| <= zero_tolerance
  std::size_t exact_zero_controls = 0;  // u - u_ref == 0.0
  std::size_t num_controls = 0;         // (N - 1) nu
  double zero_tolerance = 1e-2;         // --zero-tol
  // How settled the sparsity pattern was at the end (solvers/support_tracker.hpp; from the
  // history): controls that changed their zero or bound state in the last kRecentIterations
  // iterations (summed), and the iterations at the end in which none did.
  static constexpr int kRecentIterations = 10;
  int support_changes_recent = 0;        // changes in the last kRecentIterations iterations
  int support_unchanged_iterations = 0;  // iterations at the end without a change
  double max_abs_control = 0.0;          // the largest |u| over every knot and control
  double bounds_violation = 0.0;         // largest amount by which a control leaves its box
  std::vector<double> umin;              // the control bounds (empty: unbounded)
  std::vector<double> umax;              // (one per control)
  // Constraints (core/constraint_term.hpp): their names ("track_limit (inequality, running)"),
  // the largest violation at the solution (infinity norm of |h| and max(0, g)), the tolerance
  // the solve was held to, the largest multiplier and the augmented-Lagrangian outer
  // iterations; none, 0, NaN, 0 and 0 for a problem without constraints.
  std::vector<std::string> constraints;    // "name (type, running | terminal)"
  double constraint_violation = 0.0;       // the largest, at the solution
  double constraint_tolerance = NAN;       // the violation converged allows; NaN: no constraints
  double multiplier_norm = 0.0;            // the largest |lambda|
  int outer_iterations = 0;                // of the augmented Lagrangian
  std::vector<double> control_reference;   // the loss's u_ref (zeros count |u - u_ref|)
  double solve_time_s = 0.0;               // the solve's wall time, seconds
  double time_per_iteration_s = 0.0;       // solve_time_s / iterations
  std::vector<std::string> state_names;    // the model's names (x0, x1, ... when it has none)
  std::vector<std::string> control_names;  // (u0, u1, ... when it has none)
  // The settings the solve ran with, a JSON object (io/solver_options_json.hpp): every
  // SolverOptions field by name (NLopt: NloptOptions'); "{}" when not known.
  std::string solver_options_json = "{}";
  // Problem-specific fields (name, values), e.g. the satellite's thruster impulses.
  std::vector<std::pair<std::string, std::vector<double>>> extras;
  std::vector<std::pair<std::string, std::vector<std::string>>> name_extras;  // e.g. joint names
};

// summary.json: every field by its contract name.
std::string summaryJson(const SolveSummary& s);
// The readable summary `jetddp solve` prints.
std::string summaryText(const SolveSummary& s);
// iterations.csv: a header and one row per record (forEachIterationField's columns).
std::string iterationsCsv(const std::vector<IterationRecord>& history);

}  // namespace jetddp
