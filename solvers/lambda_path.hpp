// Lambda paths: one problem solved for a sequence of sparse-loss weights lambda_1 .. lambda_n,
// each solve warm-started from its neighbour's solution.
//
// The sweep: lambda_1 cold (the problem's own initial guess, with its smoothing continuation),
// lambda_k from the solution kept at lambda_{k-1}. With both_directions a second sweep runs
// back, lambda_n cold and lambda_k from the solution kept at lambda_{k+1}; each cell keeps the
// lower-cost of its solves (`start` says which). Why both: the swing-up's sparse optimum
// changes basin along lambda, and a warm start stays in its neighbour's basin; measured on
// the cart-pole (Huber, beta 1e-3, 25 lambdas 1e-2 .. 1e2, docs/lambda_paths.md) the sweep
// from large to small lambda finds every cell within 0.1% of its cold solve or below it (down
// to -58%), the sweep upwards stays in dense basins (11-150% above).
//
// The path is type-erased: a PathCellSolver solves the problem at one lambda from given
// initial controls (empty: cold) and returns its summary and controls; ddpPathCells()
// (solvers/path_cells.hpp) makes one for any model, the program one for its problems.
//
//   jetddp::PathResult path = jetddp::solveLambdaPath({100, 10, 1}, cells, {true, nullptr});
//   for (const auto& c : path.cells) std::cout << c.lambda << " " << c.summary.cost << "\n";
#pragma once

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

// One solve at one lambda.
struct PathCell {
  double lambda = 0.0;           // the cell's lambda
  std::string start;             // "cold", "forward" (from lambda_{k-1}), "backward" (lambda_{k+1})
  SolveSummary summary;          // status, iterations, costs, zeros, final error, time
  std::vector<double> controls;  // U, knot-major (the next cell's warm start)
  // The solution's states X, knot-major (knots x nx values), and the DDP family's feedback
  // gains K_t, knot-major, each nu x ndx row-major (empty for NLopt); nx, nu, ndx their sizes.
  std::vector<double> states;  // X
  std::vector<double> gains;   // K_t
  int nx = 0;                  // the sizes of the two
  int nu = 0;                  // (controls)
  int ndx = 0;                 // (tangent dimension)
  int solves = 1;              // solves this cell took (2 with both directions)
  // A warm start the solve left exactly as it was: the neighbour's solution priced at this
  // lambda (it may still be converged there), not a solution of its own.
  bool repriced = false;
  std::vector<IterationRecord> history;         // the solver's iterations
  std::function<std::string()> trajectory_csv;  // the trajectory.csv text (may be empty)
  std::string scene_json;  // the model's scene.json text (view/scene.hpp); empty: none
};

// One solve at lambda from the initial controls (empty: cold).
using PathCellSolver =
    std::function<PathCell(double lambda, const std::vector<double>& initial_controls)>;

// How a path is swept.
struct PathOptions {
  bool both_directions = false;  // sweep back too and keep each lambda's lower-cost solve
  // Called after every solve with the cells done so far and the total to do.
  std::function<void(const PathCell&, int done, int total)> progress;
};

// A swept path.
struct PathResult {
  std::vector<PathCell> cells;  // in the order of the lambdas given
  int solves = 0;               // solves made
  double time_s = 0.0;          // wall time of the whole path
};

namespace detail {
// The better of two solves of one cell: a finite cost below the other's.
inline bool betterCell(const PathCell& a, const PathCell& b) {
  if (!std::isfinite(b.summary.cost)) return std::isfinite(a.summary.cost);
  return std::isfinite(a.summary.cost) && a.summary.cost < b.summary.cost;
}
}  // namespace detail

// The warm-started path over `lambdas` (file header), each cell made by solve.
inline PathResult solveLambdaPath(const std::vector<double>& lambdas, const PathCellSolver& solve,
                                  const PathOptions& options = {}) {
  require(!lambdas.empty(), "solveLambdaPath: needs at least one lambda");
  for (double l : lambdas)
    require(std::isfinite(l) && l >= 0.0, "solveLambdaPath: lambda must be finite and >= 0, got ",
            l);
  const auto begin = std::chrono::steady_clock::now();
  const int n = static_cast<int>(lambdas.size());
  const int total = options.both_directions && n > 1 ? 2 * n : n;
  PathResult out;
  auto run = [&](int k, const std::vector<double>& start, const char* how) {
    PathCell cell = solve(lambdas[static_cast<std::size_t>(k)], start);
    cell.lambda = lambdas[static_cast<std::size_t>(k)];
    cell.start = how;
    cell.repriced = !start.empty() && cell.controls == start;
    ++out.solves;
    if (options.progress) options.progress(cell, out.solves, total);
    return cell;
  };
  for (int k = 0; k < n; ++k)
    out.cells.push_back(k == 0 ? run(0, {}, "cold") : run(k, out.cells.back().controls, "forward"));
  if (options.both_directions && n > 1) {
    for (int k = n - 1; k >= 0; --k) {
      PathCell& kept = out.cells[static_cast<std::size_t>(k)];
      PathCell back = k == n - 1
                          ? run(k, {}, "cold")
                          : run(k, out.cells[static_cast<std::size_t>(k) + 1].controls, "backward");
      back.solves = kept.solves + 1;
      kept.solves += 1;
      if (detail::betterCell(back, kept)) kept = std::move(back);
    }
  }
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return out;
}

}  // namespace jetddp
