// The smoothing continuation of a DDP solve (beyond the paper): before the problem itself,
// solve versions of it whose sparsity-inducing losses are smoothed, each from where the last
// ended, so that the solve enters the basin of the sparse optimum (a narrow valley for the
// cart-pole swing-up: docs/sparse_convergence.md).
//
//   stages k = 0 .. S-1:  every running term smoothed (SparseControlPart::smoothed) to widths W
//   rho^k,
//                         W = SolverOptions::smoothing_width, or a sixth of each control's
//                         range when that is 0 (all controls bounded; otherwise no smoothing)
//   stage S:              the problem itself
// A stage that smooths nothing is left out, and so are the narrower ones after it.
//
// When it runs (SolverOptions{}: 5 stages for every model): unless smoothing_always, not on a
// problem whose running task costs curve at least half of the state's directions at the start
// (Lxx_ii > 0 for half the i at x0, at the first, middle or last running knot: a tracking
// cost). Why: the basins that the continuation chooses
// between come from controls coupled through the terminal cost alone (a swing-up, a reach, a
// point-to-point flight: the Hessian on the controls off the well is the terminal cost's
// Gauss-Newton term, of rank NX for N NU controls, so many firing patterns reach the goal at
// nearly the same cost). A running state cost pins every knot's controls to the path it
// tracks; there the continuation found the same optimum in 2-3x the iterations (the satellite:
// 39 -> 121 at lambda 1e-3, docs/sparse_convergence.md). A penalty active on a few coordinates
// (Valkyrie's joint limits on the joints that start beyond their 1% margin) or none (an
// inactive constraint) does not make a tracking problem.
//
// buildCostStages() makes the stages with the step subproblem each one uses (cost_stage.hpp);
// runStages() is the driver: it runs the solver's inner iteration loop once per stage, each
// stage starting at the iteration after the one that ended the last (iterations count
// towards one budget), until a stage stops the solve.
//
//   auto stages = jetddp::buildCostStages(problem, options, box);
//   jetddp::runStages(stages.size(), [&](std::size_t k, int first) { return iterate(k, first); });
#pragma once

#include <algorithm>
#include <vector>

#include "core/shooting_problem.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/loss_model.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// How one stage's inner loop ended.
struct StageOutcome {
  // Handed over to the next stage, stopped the solve, ran out of iterations, or (inside a
  // stage only: DdpSolver's support polish handing back) goes on with the stage's iterations.
  enum End { NextStage, Stopped, OutOfIterations, Resume };
  End end = Stopped;       // which
  int next_iteration = 0;  // NextStage, Resume: the iteration that comes next
};

// Runs stage k = 0, 1, ... as run_stage(k, first_iteration) -> StageOutcome until one does not
// hand over to the next; returns that outcome.
template <class RunStage>
StageOutcome runStages(std::size_t count, RunStage&& run_stage) {
  StageOutcome outcome{StageOutcome::NextStage, 1};
  for (std::size_t k = 0; k < count && outcome.end == StageOutcome::NextStage; ++k)
    outcome = run_stage(k, outcome.next_iteration);
  return outcome;
}

// Whether the running task costs curve at least half of the state's directions at x0 (zero
// controls) at the first, middle or last running knot: the problem tracks a path and the
// continuation is not needed.
template <class Model>
bool runningTaskCostsTrackTheState(const ShootingProblem<Model>& problem) {
  using Problem = ShootingProblem<Model>;
  CostDerivatives<Problem::NX, Problem::NDX, Problem::NU> d;
  const typename Problem::Control u = Problem::Control::Zero();
  const int last = std::max(problem.knots - 2, 0);
  for (int knot : {0, last / 2, last}) {
    d.setZero();
    for (const auto& term : problem.running)
      if (term->kind() == CostKind::Task) term->addDerivatives(knot, problem.x0, u, 1.0, d);
    if (2 * (d.Lxx.diagonal().array() > 0.0).count() >= d.Lxx.rows()) return true;
  }
  return false;
}

namespace detail {

// The step subproblem of a stage. A group loss (SparseControlPart::groupPart) is minimised exactly
// unless LossModel::Taylor (then a kinked loss keeps its Taylor model too: one subproblem holds
// one of them). Otherwise the first running term with a kinked part (SparseControlPart::kinkedPart)
// is, under LossModel::Exact, and under Auto when all its kinks are L1 ones (width 0) or in the
// last stage of a smoothing continuation (loss_model.hpp); further kinked terms keep their
// Taylor models. Else the box QP when the solver keeps the bounds (`box`), or Newton.
template <class Problem, class Stage>
void chooseSubproblem(const Problem& problem, LossModel model, bool after_smoothing, bool box,
                      Stage& stage) {
  stage.subproblem = box ? StepSubproblemKind::Box : StepSubproblemKind::Newton;
  if (model == LossModel::Taylor) return;
  for (std::size_t i = 0; i < stage.running.size(); ++i) {
    const auto* part = stage.running[i]->sparsePart();
    GroupLoss<Problem::NU> groups;
    if (part == nullptr || !part->groupPart(groups) || !groups.any()) continue;
    groups.weight *= problem.dt;
    stage.groups = groups;
    stage.exact_term = static_cast<int>(i);
    stage.subproblem = StepSubproblemKind::Group;
    return;
  }
  for (std::size_t i = 0; i < stage.running.size(); ++i) {
    const auto* part = stage.running[i]->sparsePart();
    KinkedLoss<Problem::NU> phi;
    if (part == nullptr || !part->kinkedPart(phi) || !phi.any()) continue;
    if (model == LossModel::Auto && !after_smoothing && (phi.width.array() > 0.0).any()) return;
    phi.slope *= problem.dt;
    stage.phi = phi;
    stage.exact_term = static_cast<int>(i);
    stage.subproblem = StepSubproblemKind::Kinked;
    return;
  }
}

}  // namespace detail

// The smoothing stages (SolverOptions::smoothing_stages), then the problem itself (last).
template <class Model>
std::vector<
    CostStage<ShootingProblem<Model>::NX, ShootingProblem<Model>::NDX, ShootingProblem<Model>::NU>>
buildCostStages(const ShootingProblem<Model>& problem, const SolverOptions& options, bool box) {
  using Problem = ShootingProblem<Model>;
  using Stage = CostStage<Problem::NX, Problem::NDX, Problem::NU>;
  using Control = typename Problem::Control;
  std::vector<Stage> stages;
  Control width = Control::Constant(options.smoothing_width);
  const bool bounded = problem.has_bounds && problem.lower.allFinite() && problem.upper.allFinite();
  if (options.smoothing_width == 0.0 && bounded)
    width = (problem.upper - problem.lower) / 6.0;  // a sixth of each control's range
  // Asked for, and (unless always) the problem does not track a path (see above).
  const bool requested = options.smoothing_stages > 0 &&
                         (options.smoothing_always || !runningTaskCostsTrackTheState(problem));
  const bool smoothing = requested && (width.array() > 0.0).all();
  for (int k = 0; smoothing && k < options.smoothing_stages; ++k) {
    Stage stage;
    bool changed = false;
    for (const auto& term : problem.running) {
      const auto* part = term->sparsePart();
      auto smoothed = part != nullptr ? part->smoothed(width) : nullptr;
      changed = changed || smoothed != nullptr;
      stage.running.push_back(smoothed ? smoothed : term);
    }
    if (!changed) break;
    stages.push_back(std::move(stage));
    width *= options.smoothing_ratio;
  }
  Stage problem_stage;
  problem_stage.running = problem.running;
  stages.push_back(std::move(problem_stage));
  for (std::size_t k = 0; k < stages.size(); ++k)
    detail::chooseSubproblem(problem, options.loss_model,
                             k + 1 == stages.size() && stages.size() > 1, box, stages[k]);
  return stages;
}

// The options for a solve of `problem` that starts from a solution of it or of a nearby
// problem (a warm start, a receding-horizon cycle, a lambda path's next cell, an
// augmented-Lagrangian inner solve): no smoothing continuation, which would lead the guess out
// of its basin again, the loss model of the cold solve's last stage, and the stationarity
// measure relative to the gradient at zero controls (the cold start's). The last stage's
// model: where the continuation runs before it (auto keeps every kinked loss exact there),
// exact; where it does not (a tracking problem, a loss that nothing smooths), the options' own.
// Why by the problem: the satellite's receding-horizon cycles took Huber exact (a kinked QP a
// knot) where its cold solve, with no continuation, takes the box QP of the smooth model:
// 40% more backward pass a cycle for a different model (docs/threads.md).
template <class Model>
SolverOptions warmStartOptions(const ShootingProblem<Model>& problem, SolverOptions options) {
  if (options.loss_model == LossModel::Auto && buildCostStages(problem, options, false).size() > 1)
    options.loss_model = LossModel::Exact;
  options.smoothing_stages = 0;
  options.stationarity_from_zero_controls = true;
  return options;
}

}  // namespace jetddp
