// A PathCellSolver (solvers/lambda_path.hpp) for any model: the problem at a given lambda
// from a factory, solved by the DDP family, summarised like `jetddp solve` (io/summarize.hpp).
//
// A cold cell (no initial controls) uses `options` as given (its smoothing continuation
// included); a warm cell warmStartOptions(options): no smoothing, stationarity measured
// against the cold start's gradient (solver_options.hpp).
//
//   auto cells = jetddp::ddpPathCells<MyModel>(
//       [](double lambda) { return makeMyProblem(lambda); }, options, goal);
//   jetddp::PathResult path = jetddp::solveLambdaPath({10, 1, 0.1}, cells);
//   jetddp::LambdaSearch s = jetddp::searchLambda(cells, target, 1.0);
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "io/summarize.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/lambda_path.hpp"

namespace jetddp {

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
    DdpSolver<Model> solver(problem, initial.empty() ? options : warmStartOptions(options));
    const SolverResult& result = solver.solve(guess, false);
    PathCell cell;
    cell.lambda = lambda;
    cell.summary = summarize(problem, result, solver.solution(), goal, labels);
    cell.history = result.history;
    for (const auto& u : solver.solution().U)
      cell.controls.insert(cell.controls.end(), u.data(), u.data() + NU);
    return cell;
  };
}

}  // namespace jetddp
