// A PathCellSolver (solvers/lambda_path.hpp) for any model: the problem at a given lambda
// from a factory, solved by the DDP family, summarised like `jetddp solve` (io/summarize.hpp),
// with its whole solution (states, controls, gains, the trajectory.csv text).
//
// A cold cell (no initial controls) uses `options` as given (its smoothing continuation
// included); a warm cell warmStartOptions(problem, options): no smoothing, stationarity measured
// against the cold start's gradient (smoothing_continuation.hpp).
//
//   auto cells = jetddp::ddpPathCells<MyModel>(
//       [](double lambda) { return makeMyProblem(lambda); }, options, goal);
//   jetddp::PathResult path = jetddp::solveLambdaPath({10, 1, 0.1}, cells);
//   jetddp::LambdaSearch s = jetddp::searchLambda(cells, target, 1.0);
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "io/solver_options_json.hpp"
#include "io/summarize.hpp"
#include "io/trajectory_csv.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/lambda_path.hpp"

namespace jetddp {

// The path cells of a user's model: factory(lambda) makes the problem, a DDP solve makes each cell
// (file header).
template <class Model>
PathCellSolver ddpPathCells(std::function<ShootingProblem<Model>(double lambda)> factory,
                            const SolverOptions& options,
                            const typename ShootingProblem<Model>::State& goal,
                            RunLabels labels = {}) {
  using Problem = ShootingProblem<Model>;
  constexpr int NU = Problem::NU;
  labels.solver = to_string(options.kind);
  return [factory = std::move(factory), options, goal, labels](double lambda,
                                                               const std::vector<double>& initial) {
    const Problem problem = factory(lambda);
    Trajectory<Problem::NX, NU> guess(problem.knots);
    const std::size_t controls = guess.U.size();
    require(initial.empty() || initial.size() == controls * NU,
            "ddpPathCells: initial controls: got ", initial.size(), " values, expected ",
            controls * NU);
    for (std::size_t t = 0; t < controls && !initial.empty(); ++t)
      for (int i = 0; i < NU; ++i) guess.U[t][i] = initial[t * NU + i];
    const SolverOptions used = initial.empty() ? options : warmStartOptions(problem, options);
    DdpSolver<Model> solver(problem, used);
    const SolverResult& result = solver.solve(guess, false);
    RunLabels cell_labels = labels;
    cell_labels.solver_options_json = solverOptionsJson(used);
    PathCell cell;
    cell.lambda = lambda;
    cell.summary = summarize(problem, result, solver.solution(), goal, cell_labels);
    cell.history = result.history;
    // The whole solution, as a run folder holds it.
    auto solution = std::make_shared<const Trajectory<Problem::NX, NU>>(solver.solution());
    cell.nx = Problem::NX;
    cell.nu = NU;
    cell.ndx = Problem::NDX;
    for (const auto& x : solution->X)
      cell.states.insert(cell.states.end(), x.data(), x.data() + Problem::NX);
    for (const auto& u : solution->U)
      cell.controls.insert(cell.controls.end(), u.data(), u.data() + NU);
    for (int t = 0; t + 1 < problem.knots; ++t) {
      const auto& K = solver.feedbackGain(t);
      for (int i = 0; i < K.rows(); ++i)
        for (int j = 0; j < K.cols(); ++j) cell.gains.push_back(K(i, j));
    }
    cell.trajectory_csv = [solution, dt = problem.dt, states = stateNamesOf(problem.model),
                           controls = controlNamesOf(problem.model)] {
      return trajectoryCsv(*solution, dt, states, controls);
    };
    return cell;
  };
}

}  // namespace jetddp
