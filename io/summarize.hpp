// The summary of a solve of any model: the fields of summary.json from a problem, a solver's
// result and its trajectory.
//
//   cost, task_cost, control_cost   from the problem's terms (ShootingProblem::breakdown)
//   final_state_error               |difference(goal, x_N)| on the model's state space
//   task_error, task_reached        the final state error, within labels.task_tolerance
//   loss, beta, lambda, curvature   from the problem's first ControlLossCost (else "none")
//   zero_controls                   |u - u_ref| <= beta (the paper's criterion; u_ref the
//                                   loss's reference, 0 unless set), zero_controls_tol with
//                                   the fixed tolerance, exact_zero_controls u - u_ref == 0.0
//   bounds                          max |u|, largest bound violation, the box
//   support_changes_last_10, support_unchanged_iterations
//                                   from the result's history (IterationRecord::support_changes)
//   state_names, control_names      from the model (core/model_names.hpp)
//   constraints, constraint_violation  the problem's constraint terms and their violation at
//                                   the trajectory; multiplier_norm, outer_iterations from the
//                                   result (solvers/augmented_lagrangian.hpp)
// Problem-specific fields go into `extras` / `name_extras` afterwards.
//
//   jetddp::RunLabels labels;  labels.problem = "unicycle";  labels.solver = "boxfddp";
//   jetddp::SolveSummary s = jetddp::summarize(problem, result, solver.solution(), goal, labels);
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/model_names.hpp"
#include "core/shooting_problem.hpp"
#include "core/solver_status.hpp"
#include "costs/control_loss_cost.hpp"
#include "io/run_summary.hpp"
#include "losses/sparsity.hpp"

namespace jetddp {

// What the summary says that the problem and result do not: names, tolerances, settings.
struct RunLabels {
  std::string problem = "custom";  // the problem's name in the summary
  std::string solver;              // e.g. "boxfddp", "lbfgs"
  std::string integrator;          // e.g. "euler"; "" when the model integrates itself
  double zero_tolerance = 1e-2;    // zero_controls_tol counts |u - u_ref| <= this
  bool clamp = false;              // the forward pass clamped the controls
  // The settings the solve ran with, a JSON object (io/solver_options_json.hpp); "{}": unknown.
  std::string solver_options_json = "{}";
  // The final state error at which the task counts as reached (SolveSummary::task_tolerance);
  // NaN: not judged.
  double task_tolerance = NAN;
  // The violation the constraints were held to (AugmentedLagrangianOptions::
  // constraint_tolerance); NaN: the problem has none.
  double constraint_tolerance = NAN;
};

namespace detail {
// One value when all are equal (a per-control setting given once), else all of them.
template <class Vector>
std::vector<double> compactValues(const Vector& v) {
  std::vector<double> out(v.data(), v.data() + v.size());
  if (!out.empty() && std::all_of(out.begin(), out.end(), [&](double x) { return x == out[0]; }))
    out.resize(1);
  return out;
}
}  // namespace detail

// The summary of one solve of problem (its trajectory traj, its goal).
template <class Problem>
SolveSummary summarize(const Problem& problem, const SolverResult& result,
                       const Trajectory<Problem::NX, Problem::NU>& traj,
                       const typename Problem::State& goal, const RunLabels& labels) {
  constexpr int NX = Problem::NX, NDX = Problem::NDX, NU = Problem::NU;
  using Control = typename Problem::Control;
  require(traj.knots() == problem.knots, "summarize: the trajectory has ", traj.knots(),
          " knots, expected ", problem.knots);
  SolveSummary s;
  s.problem = labels.problem;
  s.solver = labels.solver;
  s.integrator = labels.integrator;
  s.clamp = labels.clamp;
  s.solver_options_json = labels.solver_options_json;
  s.knots = problem.knots;
  s.dt = problem.dt;
  s.loss = "none";
  s.curvature = "exact";

  Control beta = Control::Zero(), reference = Control::Zero();
  for (const auto& term : problem.running) {
    const auto* control = dynamic_cast<const ControlLossCost<NX, NDX, NU>*>(term.get());
    if (control == nullptr) continue;
    s.loss = to_string(control->loss().kind());
    s.curvature = to_string(control->loss().curvatureModel());
    s.beta = detail::compactValues(control->loss().beta());
    s.lambda = detail::compactValues(control->loss().lambda());
    beta = control->loss().beta();
    reference = control->reference();
    s.control_reference = detail::compactValues(reference);
    break;
  }

  s.status = to_string(result.status);
  s.message = result.message;
  s.converged = result.converged();
  s.iterations = result.iterations;
  s.evaluations = result.evaluations;
  s.stationarity = result.stationarity;
  s.gradient_norm = result.gradient_norm;
  s.cost = result.cost;
  const auto breakdown = problem.breakdown(traj);
  s.task_cost = breakdown.task;
  s.control_cost = breakdown.control;
  s.final_state_error = Problem::StateSpace::difference(goal, traj.X.back()).norm();
  s.task_error = s.final_state_error;
  s.task_tolerance = labels.task_tolerance;
  for (int i = 0; i < NX; ++i) {
    s.final_state.push_back(traj.X.back()[i]);
    s.goal.push_back(goal[i]);
  }
  s.zero_tolerance = labels.zero_tolerance;
  s.num_controls = traj.U.size() * NU;
  for (const auto& u : traj.U) {
    for (int i = 0; i < NU; ++i) {
      const double e = std::abs(u[i] - reference[i]);
      s.zero_controls += inZeroWell(u[i], reference[i], beta[i]) ? 1 : 0;
      s.zero_controls_tol += e <= labels.zero_tolerance ? 1 : 0;
      s.exact_zero_controls += e == 0.0 ? 1 : 0;
    }
    s.max_abs_control = std::max(s.max_abs_control, u.cwiseAbs().maxCoeff());
    if (problem.has_bounds)
      s.bounds_violation = std::max(
          {s.bounds_violation, (problem.lower - u).maxCoeff(), (u - problem.upper).maxCoeff()});
  }
  for (const auto* list : {&problem.constraints, &problem.terminal_constraints})
    for (const auto& c : *list)
      s.constraints.push_back(c->name() + " (" + to_string(c->type()) + ", " +
                              (list == &problem.constraints ? "running" : "terminal") + ")");
  s.constraint_violation = problem.constraintViolation(traj);
  s.constraint_tolerance = labels.constraint_tolerance;
  s.multiplier_norm = result.multiplier_norm;
  s.outer_iterations = result.outer_iterations;
  for (int i = 0; i < NU && problem.has_bounds; ++i) {
    s.umin.push_back(problem.lower[i]);
    s.umax.push_back(problem.upper[i]);
  }
  const auto& history = result.history;
  for (std::size_t k = history.size(); k-- > 0;) {
    if (history[k].support_changes != 0) break;
    ++s.support_unchanged_iterations;
  }
  for (std::size_t k = history.size(), n = 0;
       k-- > 0 && n < static_cast<std::size_t>(SolveSummary::kRecentIterations); ++n)
    s.support_changes_recent += history[k].support_changes;
  s.solve_time_s = result.wall_time_s;
  s.time_per_iteration_s = result.iterations ? result.wall_time_s / result.iterations : 0.0;
  s.state_names = stateNamesOf(problem.model);
  s.control_names = controlNamesOf(problem.model);
  return s;
}

}  // namespace jetddp
