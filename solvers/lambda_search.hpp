// The lambda that meets a sparsity target: a safeguarded search in log lambda along a
// warm-started path of solves (solvers/lambda_path.hpp).
//
// Targets:
//   ZeroFraction   the smallest lambda whose solution has at least F * N controls zero
//                  (|u - u_ref| <= beta, or exactly 0.0 with exact), N = knots-1 times nu
//   MaxTaskCost    the largest lambda whose task cost stays at most C
// A cell meets the target only when its solve converged. A ZeroFraction cell must also do its
// task: its task cost at most task_cost_bound (`--max-task-cost C` beside `--target-zeros`;
// infinite by default), and, by default (require_task_reached), the task reached where the
// problem judges it (summary task_reached: e.g. the cart-pole's final state within 0.05 of
// the goal). Why: a large enough lambda makes any share of the controls zero by giving the
// task up (a planar arm at lambda 2600: 80% zeros, 0.84 rad from its goal), and that is no
// answer. The search itself follows the zeros (more with lambda), the task check picks among
// the cells; the smallest lambda with the zeros missing its task ends the search "not met",
// saying so (a larger lambda only makes the task worse). Search:
//  1. bracket: from lambda_0 (brought into [lambda_min, lambda_max] first, stated), multiply
//     (or divide) by `expansion`, the last step landing on the bound itself, until one side
//     meets the target and the other does not, each solve warm-started from the last converged
//     one; a solve that does not converge tells neither side and the bracket goes past it;
//  2. bisect the bracket [lo, hi] at sqrt(lo hi), warm-started from the solution at the end
//     that meets the target (a warm start stays in its basin: lambda_path.hpp), until the best
//     cell meeting the target is within the tolerance (ZeroFraction: at most F + tolerance;
//     MaxTaskCost: at least C (1 - tolerance)), the bracket is narrower than a factor
//     1 + bracket_tolerance (the count jumps there: the nearest achievable), or max_solves.
// Why safeguarded: the count is not monotone in lambda on non-convex problems (a basin
// change); the bracket keeps both ends solved and the answer is always a solved, converged
// cell that meets the target, never an interpolation.
//
//   jetddp::LambdaTarget t;  t.kind = jetddp::LambdaTarget::ZeroFraction;  t.value = 0.6;
//   jetddp::LambdaSearch s = jetddp::searchLambda(cells, t, 25.0);
//   if (s.met) std::cout << s.lambda << " after " << s.solves << " solves\n";
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "solvers/lambda_path.hpp"

namespace jetddp {

// What a lambda search looks for (the file header has both kinds and the search).
struct LambdaTarget {
  // A share of zero controls, or a bound on the task cost.
  enum Kind { ZeroFraction, MaxTaskCost };
  Kind kind = ZeroFraction;  // which of the two
  double value = 0.6;        // F in [0, 1], or C >= 0
  bool exact = false;        // ZeroFraction: count exact zeros instead of |u - u_ref| <= beta
  double tolerance = 0.01;   // fraction of the controls, or relative task cost
  double bracket_tolerance = 1e-3;  // stop when hi / lo < 1 + this
  double expansion = 10.0;          // bracketing factor
  double lambda_min = 1e-8;         // the search's range of lambda
  double lambda_max = 1e8;          // (lambda_min < lambda_max)
  int max_solves = 40;              // the solve budget
  // ZeroFraction: the largest task cost a cell may have (infinite: none) ...
  double task_cost_bound = HUGE_VAL;
  // ... and whether a cell whose task the problem judges must have reached it.
  bool require_task_reached = true;

  // Throws InvalidInput naming the first field out of its range.
  void validate() const {
    if (kind == ZeroFraction)
      require(value >= 0.0 && value <= 1.0,
              "LambdaTarget: the zero fraction must be in [0, 1], got ", value);
    else
      require(std::isfinite(value) && value >= 0.0,
              "LambdaTarget: the task cost bound must be finite and >= 0, got ", value);
    require(tolerance > 0.0 && tolerance < 1.0, "LambdaTarget: tolerance must be in (0, 1), got ",
            tolerance);
    require(bracket_tolerance > 0.0, "LambdaTarget: bracket_tolerance must be > 0, got ",
            bracket_tolerance);
    require(expansion > 1.0, "LambdaTarget: expansion must be > 1, got ", expansion);
    require(lambda_min > 0.0 && lambda_min < lambda_max,
            "LambdaTarget: need 0 < lambda_min < lambda_max, got ", lambda_min, ", ", lambda_max);
    require(max_solves >= 1, "LambdaTarget: max_solves must be >= 1, got ", max_solves);
    require(task_cost_bound >= 0.0,
            "LambdaTarget: task_cost_bound must be >= 0 (infinite: none), got ", task_cost_bound);
  }

  // The measured quantity of a cell: its zero fraction or its task cost.
  double measure(const PathCell& c) const {
    if (kind == MaxTaskCost) return c.summary.task_cost;
    const double n = static_cast<double>(std::max<std::size_t>(c.summary.num_controls, 1));
    return static_cast<double>(exact ? c.summary.exact_zero_controls : c.summary.zero_controls) / n;
  }
  // Converged with the measure on the target's side (the side the search follows).
  bool reachesMeasure(const PathCell& c) const {
    if (!c.summary.converged) return false;
    return kind == MaxTaskCost ? measure(c) <= value : measure(c) >= value;
  }
  // "" when `c` does its task (always for MaxTaskCost), else why not.
  std::string taskMissed(const PathCell& c) const {
    if (kind == MaxTaskCost) return "";
    if (c.summary.task_cost > task_cost_bound)
      return concat("task cost ", c.summary.task_cost, " > ", task_cost_bound);
    if (require_task_reached && c.summary.taskJudged() && !c.summary.taskReached())
      return concat("task not reached: ", c.summary.task_measure, " ", c.summary.task_error, " > ",
                    c.summary.task_tolerance);
    return "";
  }
  // Converged, the measure on the target's side, and the task done.
  bool meets(const PathCell& c) const { return reachesMeasure(c) && taskMissed(c).empty(); }
  // The measure within the tolerance of the target (the search may stop there).
  bool closeMeasure(const PathCell& c) const {
    if (!reachesMeasure(c)) return false;
    return kind == MaxTaskCost ? measure(c) >= value * (1.0 - tolerance)
                               : measure(c) <= value + tolerance;
  }
  // Met, and close enough to the target to stop.
  bool close(const PathCell& c) const { return meets(c) && closeMeasure(c); }
  // Larger lambda moves towards meeting a zero-fraction target, away from a task-cost one.
  bool metAboveLambda() const { return kind == ZeroFraction; }
};

// How a lambda search ended: its answer (when met) and every solve it made.
struct LambdaSearch {
  bool met = false;             // a converged cell meets the target
  bool close = false;           // ... and within the tolerance (else: the nearest achievable)
  double lambda = NAN;          // the answer's lambda (NaN when not met)
  PathCell best;                // the answer's solve
  int solves = 0;               // solves made
  double time_s = 0.0;          // the search's wall time, seconds
  std::vector<PathCell> cells;  // every solve, in order
  std::string message;          // how the search ended
};

// The search of the file header: `solve` makes one cell (lambda, warm start), from lambda0.
inline LambdaSearch searchLambda(const PathCellSolver& solve, const LambdaTarget& target,
                                 double lambda0) {
  target.validate();
  require(std::isfinite(lambda0) && lambda0 > 0.0,
          "searchLambda: the starting lambda must be finite and > 0, got ", lambda0);
  const auto begin = std::chrono::steady_clock::now();
  LambdaSearch out;
  // A start outside the bounds would step away from them at once: it starts at the bound.
  std::string started;
  if (lambda0 < target.lambda_min || lambda0 > target.lambda_max) {
    const double clamped = std::clamp(lambda0, target.lambda_min, target.lambda_max);
    started = concat("; started at ", clamped, ", the search's bound nearest to ", lambda0);
    lambda0 = clamped;
  }
  // The solutions kept by lambda (the warm starts).
  auto solveAt = [&](double lambda, const std::vector<double>& start) -> const PathCell& {
    PathCell cell = solve(lambda, start);
    cell.lambda = lambda;
    cell.start = start.empty() ? "cold" : "warm";
    out.cells.push_back(std::move(cell));
    ++out.solves;
    return out.cells.back();
  };
  // The answer: among the cells meeting the target, the one with the smallest lambda
  // (ZeroFraction) or the largest (MaxTaskCost).
  auto better = [&](const PathCell& a, const PathCell& b) {
    return target.metAboveLambda() ? a.lambda < b.lambda : a.lambda > b.lambda;
  };
  auto finish = [&](const std::string& message) {
    for (const PathCell& c : out.cells)
      if (target.meets(c) && (!out.met || better(c, out.best))) {
        out.best = c;
        out.met = true;
      }
    if (out.met) {
      out.lambda = out.best.lambda;
      out.close = target.close(out.best);
    }
    double lowest = HUGE_VAL, highest = 0.0;
    int unconverged = 0, task_missed = 0;
    for (const PathCell& c : out.cells) {
      lowest = std::min(lowest, c.lambda);
      highest = std::max(highest, c.lambda);
      unconverged += c.summary.converged ? 0 : 1;
      task_missed += target.reachesMeasure(c) && !target.meets(c) ? 1 : 0;
    }
    // What was tried, so that "not met" is never a bare verdict.
    out.message =
        concat(message, " (", out.solves, out.solves == 1 ? " solve" : " solves",
               out.solves == 1 ? concat(" at lambda ", lowest)
                               : concat(" from lambda ", lowest, " to ", highest),
               unconverged == 0 ? std::string() : concat(", ", unconverged, " not converged"),
               task_missed == 0 ? std::string()
                                : concat(", ", task_missed, " with the zeros but not the task"),
               started, ")");
    out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return out;
  };

  // The end of a search whose answer has the zeros but not the task (a larger lambda would
  // only give more of the task up).
  auto taskEnd = [&](const PathCell& c) {
    return concat("the smallest lambda with the zeros, ", c.lambda, ", misses its task (",
                  target.taskMissed(c), ")");
  };

  // 1. Bracket [lo, hi]: the side towards meeting and the side away from it (by the measure
  // alone: the task check picks among the cells).
  PathCell first = solveAt(lambda0, {});
  if (target.closeMeasure(first))
    return finish(target.meets(first) ? "the starting lambda meets the target within tolerance"
                                      : taskEnd(first));
  const bool met0 = target.reachesMeasure(first);
  // Up in lambda when the start is not met and meeting lies above, or the start is met and
  // meeting lies below (the answer is then a larger lambda).
  const bool up = met0 != target.metAboveLambda();
  const double bound = up ? target.lambda_max : target.lambda_min;
  // `near`: the last cell on the start's side (an unconverged start counts as not meeting);
  // `far`: the first converged cell on the other side.
  double near = lambda0;
  double far = NAN;
  double probe = lambda0;
  std::vector<double> warm = first.controls;
  while (out.solves < target.max_solves) {
    if (probe == bound)
      return finish(met0 ? concat("every converged lambda ", up ? "up" : "down",
                                  " to the search's bound ", bound, " meets the target")
                         : concat("no lambda ", up ? "up" : "down", " to the search's bound ",
                                  bound, " meets the target"));
    probe = up ? std::min(probe * target.expansion, target.lambda_max)
               : std::max(probe / target.expansion, target.lambda_min);
    const PathCell& c = solveAt(probe, warm);
    if (!c.summary.converged) continue;  // neither side: step on from the last converged one
    warm = c.controls;
    if (target.reachesMeasure(c) != met0) {
      far = probe;
      break;
    }
    near = probe;
  }
  if (std::isnan(far)) return finish("the solve budget ran out while bracketing");
  // lo/hi in lambda; `met_end` the end that meets the target.
  double lo = std::min(near, far), hi = std::max(near, far);
  auto cellAt = [&](double lambda) -> const PathCell& {
    for (const PathCell& c : out.cells)
      if (c.lambda == lambda) return c;
    return out.cells.back();
  };

  // 2. Bisection in log lambda.
  while (out.solves < target.max_solves) {
    const double met_end = target.metAboveLambda() ? hi : lo;
    if (target.closeMeasure(cellAt(met_end)))
      return finish(target.meets(cellAt(met_end)) ? "met within tolerance"
                                                  : taskEnd(cellAt(met_end)));
    if (hi / lo < 1.0 + target.bracket_tolerance)
      return finish("the bracket closed: the nearest achievable count");
    const double mid = std::sqrt(lo * hi);
    const std::vector<double> start = cellAt(met_end).controls;
    const PathCell& c = solveAt(mid, start);
    if (target.reachesMeasure(c) == target.metAboveLambda())
      hi = mid;
    else
      lo = mid;
  }
  const double met_end = target.metAboveLambda() ? hi : lo;
  if (target.closeMeasure(cellAt(met_end)) && !target.meets(cellAt(met_end)))
    return finish(taskEnd(cellAt(met_end)));
  return finish(target.close(cellAt(met_end)) ? "met within tolerance"
                                              : "the solve budget ran out while bisecting");
}

}  // namespace jetddp
