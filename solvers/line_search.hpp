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
//   jetddp::LineSearch<Model> ls(problem.knots);
//   const auto step = ls.search(problem, stage, backward, derivatives, traj, cost, feasible,
//                               clamp, nonnegative, dg, dq, options);
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/inline.hpp"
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

  // Buffers for a problem of this many knots.
  explicit LineSearch(int knots) : trial_(knots) {}

  // Backtracks from alpha = 1 for line_search_steps trials. On acceptance `traj`, `cost` (and
  // `feasible` after a full step) are the trial's.
  LineSearchStep search(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                        const BackwardPass<Model>& backward,
                        const TrajectoryDerivatives<Model>& derivatives, TrajectoryType& traj,
                        double& cost, bool& feasible, bool clamp, bool nonnegative_cost, double dg,
                        double dq, const SolverOptions& options) {
    LineSearchStep step;
    double alpha = 1.0;
    // A kinked step kept within its pieces (step_subproblem.hpp): the feedback may not carry a
    // control across a breakpoint either.
    const bool within_pieces =
        stage.subproblem == StepSubproblemKind::Kinked && options.steps_within_pieces;
    for (int i = 0; i < options.line_search_steps; ++i, alpha *= 0.5) {
      // On a feasible trajectory the expected decrease is known before the rollout, and
      // with a non-negative cost a partial sum above the acceptance bound rejects the step.
      const double model_decrease = alpha * (dg + 0.5 * alpha * dq);
      const double reject_above = feasible && nonnegative_cost && model_decrease > 0.0
                                      ? cost - options.armijo_fraction * model_decrease
                                      : INFINITY;
      const double trial_cost = forwardPass(problem, stage, backward, derivatives, traj, feasible,
                                            clamp, within_pieces, alpha, reject_above);
      if (!std::isfinite(trial_cost)) continue;
      const double d1 = dg + dv_, d2 = dq - 2.0 * dv_;
      const double expected = alpha * (d1 + 0.5 * alpha * d2);
      const double actual = cost - trial_cost;
      if (acceptable(expected, actual, d1, cost, options)) {
        std::swap(traj.X, trial_.X);
        std::swap(traj.U, trial_.U);
        step.decrease = actual;
        step.alpha = alpha;
        step.expected = expected;
        cost = trial_cost;
        // A full step closes every gap: the rollout is then the true nonlinear one.
        if (alpha == 1.0) feasible = true;
        return step;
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

  static bool acceptable(double expected, double actual, double d1, double cost,
                         const SolverOptions& options) {
    if (expected > 0.0) {
      if (std::abs(d1) < kNegligibleSlope)
        return actual > -kNegligibleSlope * std::max(1.0, std::abs(cost));
      return actual > options.armijo_fraction * expected;
    }
    return actual > options.negative_step_factor * expected;
  }

  // Rolls out the step of length alpha into trial_; returns its cost, or infinity on a
  // blow-up or once the partial cost exceeds reject_above. Sets dv_.
  JETDDP_FLATTEN double forwardPass(const ShootingProblem<Model>& problem,
                                    const CostStageOf<Model>& stage,
                                    const BackwardPass<Model>& backward,
                                    const TrajectoryDerivatives<Model>& derivatives,
                                    const TrajectoryType& traj, bool feasible, bool clamp,
                                    bool within_pieces, double alpha, double reject_above) {
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    const bool close_gaps = feasible || alpha == 1.0;
    ++evaluations_;
    double cost = 0.0;
    dv_ = 0.0;
    using Space = typename ModelTraits<Model>::StateSpace;
    StateOf<Model> x_next = problem.x0;
    for (int t = 0; t <= last; ++t) {
      trial_.X[t] = close_gaps ? x_next
                               : StateOf<Model>(Space::integrate(
                                     x_next, TangentOf<Model>((alpha - 1.0) * derivatives.gap(t))));
      const TangentOf<Model> dx = Space::difference(traj.X[t], trial_.X[t]);
      if (!feasible) dv_ += derivatives.gap(t).dot(backward.Vxx(t) * dx);
      if (t == last) break;
      const auto& d = backward.step(t);
      ControlOf<Model> u = traj.U[t] + alpha * d.k + d.K * dx;
      if (clamp) u = problem.clamp(u);
      if (within_pieces) u = u.cwiseMax(d.step_lower).cwiseMin(d.step_upper);
      trial_.U[t] = u;
      cost += stageRunningCost(problem, stage, t, trial_.X[t], u);
      x_next = problem.model.step(trial_.X[t], u, dt);
      if (!(cost <= reject_above) || !x_next.allFinite()) return INFINITY;
    }
    cost += problem.terminalCost(trial_.X[last]);
    return cost <= reject_above ? cost : INFINITY;
  }

  TrajectoryType trial_;
  double dv_ = 0.0;
  int evaluations_ = 0;
};

}  // namespace jetddp
