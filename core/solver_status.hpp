// Why a solver stopped, and what it did on the way.
//
// Every solver returns a SolverResult: a status (never a bare bool), a human-readable
// message, the iteration count and one IterationRecord per iteration (cost, feasibility
// gap, regularisation, step length, stopping measure, wall time). A solver never reports
// Converged when its cost or trajectory holds a NaN or an infinity.
//
//   jetddp::SolverResult r = solver.solve();
//   if (!r.converged()) std::cerr << to_string(r.status) << ": " << r.message << "\n";
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace jetddp {

// How a solve ended: the truth of its last iteration (to_string gives the JSON names).
enum class SolverStatus {
  Converged,            // a stopping rule fired with the stationarity measure below its tolerance
  MaxIterations,        // the iteration budget ran out first
  LineSearchFailed,     // no step length decreased the merit with regularisation at its cap
  RegularizationLimit,  // Q_uu stayed non positive definite up to the largest regularisation
  NonFinite,            // NaN or infinity in the cost, the rollout or the derivatives
  StoppedByCallback,    // the user's callback asked to stop
  TimeLimit,            // the wall-time budget (SolverOptions::max_time_s) ran out first
  RoundoffLimited,      // (NLopt) no further progress possible in floating point
  Stalled,              // a stopping rule fired but the projected gradient is not small
  Infeasible,           // (augmented Lagrangian) constraints still violated at the largest penalty
  Failed,               // (NLopt) any other failure, with NLopt's code in the message
                        // (keep Failed last: isSolverStatusName walks the enum up to it)
};

// "converged", "max_iterations", "line_search_failed", "regularization_limit",
// "non_finite", "stopped_by_callback", "time_limit", "roundoff_limited", "stalled", "infeasible",
// "failed".
std::string to_string(SolverStatus status);
// True when `name` is to_string of some status (e.g. a status column read back from a file).
bool isSolverStatusName(const std::string& name);

// One row of iterations.csv: what one iteration did and where it left the solve.
struct IterationRecord {
  int iteration = 0;                  // 1, 2, ... (smoothing stages included)
  double cost = 0.0;                  // J after the iteration's step
  double gap = 0.0;                   // feasibility: sum of |f(x_t, u_t) (-) x_{t+1}|_1 (+ x0 gap)
  double regularization = 0.0;        // mu used in the backward pass
  double step_length = 0.0;           // accepted alpha (0 when no step was taken)
  double expected_improvement = 0.0;  // model decrease for the full step
  double stop_measure = 0.0;          // the quantity compared with the gradient tolerance
  // The stationarity measure (below) of the trajectory the iteration started from (NaN while
  // gaps are open: the measure is of the single-shooting cost).
  double stationarity = 0.0;
  double step_expected = 0.0;  // model decrease of the accepted step (0: none taken)
  double step_actual = 0.0;    // actual cost decrease of the accepted step
  double time_s = 0.0;         // wall time since the solve started
  // The support after the iteration (solvers/support_tracker.hpp): controls exactly at the
  // sparse loss's zero, within its beta (exact zeros included), at a bound (not within beta),
  // and how many changed state during the iteration.
  int zeros_exact = 0;        // u - u_ref == 0.0
  int zeros_within_beta = 0;  // |u - u_ref| <= beta
  int at_bound = 0;           // on a bound and not within beta
  int support_changes = 0;    // controls whose state changed in the iteration
  // The smoothing continuation's stage the iteration belongs to, 1 .. smoothing_stages (its
  // losses smoothed); 0: the problem itself (every iteration of a solve without smoothing).
  int smoothing_stage = 0;
  // The constraint violation after the iteration (infinity norm of |h| and max(0, g): the
  // augmented-Lagrangian solver's inner iterations); 0 for a problem without constraints.
  double constraint_violation = 0.0;
  // The augmented Lagrangian's outer iteration the inner iteration belongs to, 1 ..; 0 for a
  // problem without constraints.
  int outer_iteration = 0;
};

// f(name, &IterationRecord::member) for the per-iteration columns, in their order: the one
// list behind iterations.csv (io/run_summary.cpp) and the Python history and callback records.
template <class F>
void forEachIterationField(F&& f) {
  f("iteration", &IterationRecord::iteration);
  f("cost", &IterationRecord::cost);
  f("gap", &IterationRecord::gap);
  f("regularization", &IterationRecord::regularization);
  f("step_length", &IterationRecord::step_length);
  f("expected_improvement", &IterationRecord::expected_improvement);
  f("stop_measure", &IterationRecord::stop_measure);
  f("time_s", &IterationRecord::time_s);
  f("stationarity", &IterationRecord::stationarity);
  f("zeros_within_beta", &IterationRecord::zeros_within_beta);
  f("zeros_exact", &IterationRecord::zeros_exact);
  f("at_bound", &IterationRecord::at_bound);
  f("support_changes", &IterationRecord::support_changes);
  f("smoothing_stage", &IterationRecord::smoothing_stage);
  f("constraint_violation", &IterationRecord::constraint_violation);
  f("outer_iteration", &IterationRecord::outer_iteration);
}

// Where a DDP-family solve spent its wall time (seconds, summed over the iterations): the
// derivatives along the trajectory (dynamics Jets and cost blocks, every knot), the backward
// passes (regularisation retries included), the line search's rollouts and the stationarity
// measure; the rest (support tracking, records, the log) is wall_time_s less their sum.
// NLopt's solver leaves them 0.
struct SolvePhaseTimes {
  double derivatives_s = 0.0;   // dynamics Jets and cost blocks at every knot
  double backward_s = 0.0;      // the backward passes with their step subproblems
  double line_search_s = 0.0;   // the rollouts of the line search
  double stationarity_s = 0.0;  // the projected gradient's costate recursion
  int backward_passes = 0;      // with the regularisation's retries
  int rollouts = 0;             // line-search trials (SolverResult::evaluations less the first)
  int side_by_side = 0;  // trials rolled out two side by side on one thread (line_search.hpp)
};

// What a solve returns: how it ended and why, its cost and measures, and its history.
struct SolverResult {
  SolverStatus status = SolverStatus::MaxIterations;  // how it ended
  std::string message;  // why, with the numbers the stopping rule compared
  int iterations = 0;   // DDP iterations (NLopt: evaluations of the objective)
  int evaluations = 0;  // cost evaluations: rollouts (DDP line search) or objective calls
  double cost = 0.0;    // J at the returned trajectory
  double gap = 0.0;     // its feasibility (IterationRecord::gap); 0 for single shooting
  // The first-order stationarity measure, one meaning for every solver: the projected
  // gradient of J(u) relative to its value at the initial controls (dimensionless), at the
  // final trajectory for converged and stalled stops, at the last evaluated one otherwise; NaN
  // when none was evaluated (open gaps, no iteration). The DDP family's Converged status is
  // tested with it (DdpSolver); NLopt's with gradient_norm against its absolute
  // gradient_tolerance (NloptOptions), as its message says.
  double stationarity = NAN;
  // The infinity norm of the projected gradient of J(u) (a bound the gradient pushes against
  // counts as satisfied), in cost units per control unit.
  double gradient_norm = NAN;
  double wall_time_s = 0.0;  // the whole solve, seconds
  // Constraints (solvers/augmented_lagrangian.hpp): the largest violation at the solution
  // (infinity norm of |h| and max(0, g)), the largest multiplier |lambda| and the outer
  // iterations; 0, 0 and 0 for a problem without constraints.
  double constraint_violation = 0.0;     // the largest violation at the solution
  double multiplier_norm = 0.0;          // the largest |lambda|
  int outer_iterations = 0;              // the augmented Lagrangian's outer iterations
  SolvePhaseTimes phases;                // where the time went
  std::vector<IterationRecord> history;  // one record per iteration

  // The status is Converged (the only status that claims a solution).
  bool converged() const { return status == SolverStatus::Converged; }
};

}  // namespace jetddp
