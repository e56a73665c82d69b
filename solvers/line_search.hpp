// The DDP forward pass and its backtracking line search on alpha = 1, 1/2, ...:
//
//   x^_0 = x0,  u^_t = u_t + alpha k_t + K_t (x^_t (-) x_t)  (projected onto the bounds when
//   the solver clamps),  x^_{t+1} = f(x^_t, u^_t) (+) (alpha - 1) fbar_{t+1}
//
// with the gaps fbar kept open by (1 - alpha) (FDDP; a feasible trajectory and a full step
// close them), accepted by the expected-improvement rule of Crocoddyl's FDDP (Mastalli et al.
// 2020, "Crocoddyl: an efficient and versatile framework for multi-contact optimal control"):
//
//   expected = alpha (d1 + alpha d2 / 2),  d1 = dg + dv,  d2 = dq - 2 dv,
//   dv = sum fbar.V_xx (x^ - x);   accept when actual > armijo_fraction * expected
//   (expected > 0; with a negligible slope d1 the cost may not rise beyond round-off), or
//   actual > negative_step_factor * expected (expected <= 0: closing gaps may cost).
// On a feasible trajectory with a non-negative cost a trial is abandoned as soon as its
// partial cost rules it out. The accepted trial becomes the trajectory (swapped, no copy).
//
// Trials in pairs (threads >= 2, SolverOptions::threads): a rollout is a recursion over the
// knots and cannot be split, but two step lengths can be tried at once. Where the knots'
// derivatives split over threads (heavy knots, KnotLoop) and a rollout takes at least 5
// thread_min_work_s (100 us by default; the first one is timed: the satellite's 1400 knots,
// 0.3 ms, not its 100-knot MPC window's 23 us or the cart-pole's 7 us), alpha and alpha / 2
// are rolled out together, on two threads, and examined in that order: the step taken is the one
// the serial search takes, bit for bit, and `evaluations` counts the trials the rule examined (not
// the second of a pair whose first was accepted), so it does not depend on the thread count either.
//
//   jetddp::LineSearch<Model> ls(problem.knots, options.threads, options.thread_min_work_s);
//   const auto step = ls.search(problem, stage, backward, derivatives, traj, cost, feasible,
//                               clamp, nonnegative, dg, dq, options);
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/inline.hpp"
#include "core/knot_parallel.hpp"
#include "solvers/backward_pass.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// An accepted step (alpha 0: none), its cost decrease and the model's prediction of it.
struct LineSearchStep {
  double alpha = 0.0;     // the step length
  double decrease = 0.0;  // J before minus J after
  double expected = 0.0;  // the model's decrease for that step
};

// The forward pass and its backtracking of the file header, trial buffers made once.
template <class Model>
class LineSearch {
 public:
  // N states and N - 1 controls.
  using TrajectoryType = TrajectoryOf<Model>;

  // Buffers for a problem of this many knots; threads and min_work_s as SolverOptions::threads
  // and thread_min_work_s (file header: trials in pairs).
  explicit LineSearch(int knots, int threads = 1, double min_work_s = KnotLoop::kDefaultMinWork)
      : trials_{TrajectoryType(knots), TrajectoryType(knots)},
        threads_(resolvedKnotThreads(threads)),
        min_work_s_(min_work_s) {}

  // Backtracks from alpha = 1 for line_search_steps trials. On acceptance `traj`, `cost` (and
  // `feasible` after a full step) are the trial's.
  LineSearchStep search(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                        const BackwardPass<Model>& backward,
                        const TrajectoryDerivatives<Model>& derivatives, TrajectoryType& traj,
                        double& cost, bool& feasible, bool clamp, bool nonnegative_cost, double dg,
                        double dq, const SolverOptions& options) {
    LineSearchStep step;
    // A kinked step kept within its pieces (step_subproblem.hpp): the feedback may not carry a
    // control across a breakpoint either.
    const bool within_pieces =
        stage.subproblem == StepSubproblemKind::Kinked && options.steps_within_pieces;
    const auto trial = [&](int j, double alpha) {
      // On a feasible trajectory the expected decrease is known before the rollout, and
      // with a non-negative cost a partial sum above the acceptance bound rejects the step.
      const double model_decrease = alpha * (dg + 0.5 * alpha * dq);
      const double reject_above = feasible && nonnegative_cost && model_decrease > 0.0
                                      ? cost - options.armijo_fraction * model_decrease
                                      : INFINITY;
      Trial& out = outcomes_[j];
      out.cost = forwardPass(problem, stage, backward, derivatives, traj, trials_[j], out.dv,
                             feasible, clamp, within_pieces, alpha, reject_above);
    };
    double alpha = 1.0;
    for (int i = 0; i < options.line_search_steps;) {
      const int count = pairs_ && i + 1 < options.line_search_steps ? 2 : 1;
      rollOut(count, alpha, trial, derivatives.splitsKnots());
      for (int j = 0; j < count; ++j, ++i, alpha *= 0.5) {
        ++evaluations_;
        const Trial& out = outcomes_[j];
        if (!std::isfinite(out.cost)) continue;
        const double d1 = dg + out.dv, d2 = dq - 2.0 * out.dv;
        const double expected = alpha * (d1 + 0.5 * alpha * d2);
        const double actual = cost - out.cost;
        if (acceptable(expected, actual, d1, cost, options)) {
          std::swap(traj.X, trials_[j].X);
          std::swap(traj.U, trials_[j].U);
          step.decrease = actual;
          step.alpha = alpha;
          step.expected = expected;
          cost = out.cost;
          // A full step closes every gap: the rollout is then the true nonlinear one.
          if (alpha == 1.0) feasible = true;
          return step;
        }
      }
    }
    return step;
  }

  // Rollouts since resetEvaluations().
  int evaluations() const { return evaluations_; }
  // Sets the cost-evaluation count (a new solve starts at its first rollout).
  void resetEvaluations(int count) { evaluations_ = count; }

 private:
  static constexpr double kNegligibleSlope = 1e-12;
  // A rollout pairs when it takes this many times thread_min_work_s. Why not once: measured
  // in bench_mpc, the satellite's 100-knot window (rollouts of about 23 us) was 7% slower per
  // cycle with pairs (p50 2.48 -> 2.66 ms); the 1400-knot solve (0.3 ms) gains.
  static constexpr double kPairWork = 5.0;

  // A trial's outcome: its cost (infinity: rejected) and dv.
  struct Trial {
    double cost = INFINITY;
    double dv = 0.0;
  };

  // trial(j, alpha / 2^j) for j < count: one trial on the calling thread (the first complete
  // one timed, to decide whether pairs pay), two on two threads. knots_split: the derivatives'
  // knot loop splits (its knots are heavy enough, KnotLoop). Why pairs need it too: the
  // second trial reads this iteration's gains on the other core and, when it is taken,
  // leaves the trajectory there, cache lines that the next backward pass writes and reads
  // back; on cheap knots that costs more than the rollout saves (the cart-pole at 6400
  // knots, rollouts of 130 us: 2.0 against 1.4 ms per iteration with pairs, bench_scaling).
  template <class RunTrial>
  void rollOut(int count, double alpha, const RunTrial& trial, bool knots_split) {
    if (count == 1) {
      if (decided_) return trial(0, alpha);
      const auto start = std::chrono::steady_clock::now();
      trial(0, alpha);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // A trial abandoned early (its partial cost ruled it out) does not measure a rollout.
      if (!std::isfinite(outcomes_[0].cost)) return;
      decided_ = true;
      pairs_ = threads_ >= 2 && knots_split && seconds >= kPairWork * min_work_s_;
      return;
    }
    // Two blocks of one trial each, on two threads (knot_parallel.hpp: one thread inside a
    // parallel region or without OpenMP; an exception rethrown on the caller).
    forEachKnotBlock(2, 2, [&](int begin, int end) {
      for (int j = begin; j < end; ++j) trial(j, j == 0 ? alpha : 0.5 * alpha);
    });
  }

  static bool acceptable(double expected, double actual, double d1, double cost,
                         const SolverOptions& options) {
    if (expected > 0.0) {
      if (std::abs(d1) < kNegligibleSlope)
        return actual > -kNegligibleSlope * std::max(1.0, std::abs(cost));
      return actual > options.armijo_fraction * expected;
    }
    return actual > options.negative_step_factor * expected;
  }

  // Rolls out the step of length alpha into `trial`; returns its cost, or infinity on a
  // blow-up or once the partial cost exceeds reject_above. Sets dv.
  JETDDP_FLATTEN static double forwardPass(const ShootingProblem<Model>& problem,
                                           const CostStageOf<Model>& stage,
                                           const BackwardPass<Model>& backward,
                                           const TrajectoryDerivatives<Model>& derivatives,
                                           const TrajectoryType& traj, TrajectoryType& trial,
                                           double& dv, bool feasible, bool clamp,
                                           bool within_pieces, double alpha, double reject_above) {
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    const bool close_gaps = feasible || alpha == 1.0;
    double cost = 0.0;
    dv = 0.0;
    using Space = typename ModelTraits<Model>::StateSpace;
    StateOf<Model> x_next = problem.x0;
    for (int t = 0; t <= last; ++t) {
      trial.X[t] = close_gaps ? x_next
                              : StateOf<Model>(Space::integrate(
                                    x_next, TangentOf<Model>((alpha - 1.0) * derivatives.gap(t))));
      const TangentOf<Model> dx = Space::difference(traj.X[t], trial.X[t]);
      if (!feasible) dv += derivatives.gap(t).dot(backward.Vxx(t) * dx);
      if (t == last) break;
      const auto& d = backward.step(t);
      ControlOf<Model> u = traj.U[t] + alpha * d.k + d.K * dx;
      if (clamp) u = problem.clamp(u);
      if (within_pieces) u = u.cwiseMax(d.step_lower).cwiseMin(d.step_upper);
      trial.U[t] = u;
      cost += stageRunningCost(problem, stage, t, trial.X[t], u);
      x_next = problem.model.step(trial.X[t], u, dt);
      if (!(cost <= reject_above) || !x_next.allFinite()) return INFINITY;
    }
    cost += problem.terminalCost(trial.X[last]);
    return cost <= reject_above ? cost : INFINITY;
  }

  TrajectoryType trials_[2];  // the trial trajectories (the second: a pair's alpha / 2)
  Trial outcomes_[2];
  int threads_;
  double min_work_s_;
  bool decided_ = false;  // whether the first rollout has been timed
  bool pairs_ = false;    // trials in pairs (file header)
  int evaluations_ = 0;
};

}  // namespace jetddp
