// Runs one named solver on a problem and summarises the outcome (used by solve and compare).
//
//   SolveRun run = runSolver(problem, goal, settings, "lbfgs", "euler");
//   std::cout << summaryText(run.summary);
#pragma once

#include <algorithm>
#include <atomic>
#include <vector>
#include <string>

#include "app/problem_extras.hpp"
#include "app/run_settings.hpp"
#include "app/summary.hpp"
#include "losses/sparsity.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/nlopt_shooting.hpp"

namespace jetddp {

template <int NX, int NU>
struct SolveRun {
  SolveSummary summary;
  SolverResult result;
  Trajectory<NX, NU> trajectory;
};

// Optional: `start` is an initial control sequence (knots - 1 controls, e.g. a neighbouring
// grid cell's solution; empty: zeros); `stop`, when it becomes true, ends a DDP-family solve
// after its current iteration (status stopped_by_callback).
template <class Problem>
SolveRun<Problem::NX, Problem::NU> runSolver(const Problem& problem,
                                             const typename Problem::State& goal,
                                             const RunSettings& c, const std::string& solver,
                                             const std::string& integrator,
                                             const std::vector<typename Problem::Control>& start = {},
                                             const std::atomic<bool>* stop = nullptr) {
  using Model = typename Problem::Model;
  SolveRun<Problem::NX, Problem::NU> run;
  Trajectory<Problem::NX, Problem::NU> guess(problem.knots);
  require(start.empty() || start.size() == guess.U.size(), "initial controls: got ", start.size(),
          ", expected ", guess.U.size());
  if (!start.empty()) guess.U = start;
  const std::string algorithm = nloptAlgorithmOf(solver);
  if (algorithm.empty()) {
    SolverOptions options = c.options;
    options.kind = parseSolverKind(solver);
    DdpSolver<Model> ddp(problem, options);
    if (stop != nullptr) ddp.setCallback([stop](const IterationRecord&) { return !stop->load(); });
    run.result = ddp.solve(guess, false);
    run.trajectory = ddp.solution();
  } else {
    NloptOptions options = c.nlopt;
    options.algorithm = algorithm;
    NloptShootingSolver<Model> nlopt(problem, options);
    run.result = nlopt.solve(guess);
    run.trajectory = nlopt.solution();
  }
  const auto& traj = run.trajectory;
  const SolverResult& result = run.result;
  const auto breakdown = problem.breakdown(traj);
  const auto loss = c.control.makeLoss<Problem::NU>();

  SolveSummary& s = run.summary;
  s.problem = c.problem;
  s.solver = solver;
  s.loss = to_string(c.control.loss);
  s.curvature = to_string(c.control.curvature);
  s.beta = c.control.beta;
  s.lambda = c.control.lambdaOrDefault();
  s.integrator = integrator;
  s.knots = problem.knots;
  s.dt = problem.dt;
  s.clamp = c.options.clamp_controls;
  s.status = to_string(result.status);
  s.message = result.message;
  s.converged = result.converged();
  s.iterations = result.iterations;
  s.evaluations = result.evaluations;
  s.cost = result.cost;
  s.task_cost = breakdown.task;
  s.control_cost = breakdown.control;
  s.final_state_error = Problem::StateSpace::difference(goal, traj.X.back()).norm();
  for (int i = 0; i < Problem::NX; ++i) {
    s.final_state.push_back(traj.X.back()[i]);
    s.goal.push_back(goal[i]);
  }
  s.zero_controls = countZeroControls(traj.U, loss.beta());
  s.zero_controls_tol = countSmallControls(traj.U, c.zero_tol);
  s.zero_tolerance = c.zero_tol;
  s.num_controls = traj.U.size() * Problem::NU;
  for (const auto& u : traj.U) {
    s.max_abs_control = std::max(s.max_abs_control, u.cwiseAbs().maxCoeff());
    if (problem.has_bounds)
      s.bounds_violation = std::max({s.bounds_violation, (problem.lower - u).maxCoeff(),
                                     (u - problem.upper).maxCoeff()});
  }
  for (int i = 0; i < Problem::NU && problem.has_bounds; ++i) {
    s.umin.push_back(problem.lower[i]);
    s.umax.push_back(problem.upper[i]);
  }
  s.solve_time_s = result.wall_time_s;
  s.time_per_iteration_s = result.iterations ? result.wall_time_s / result.iterations : 0.0;
  SummaryExtras extras = problemExtras(problem, traj, goal);
  s.extras = std::move(extras.numbers);
  s.name_extras = std::move(extras.names);
  return run;
}

}  // namespace jetddp
