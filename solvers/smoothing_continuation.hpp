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
// buildCostStages() makes the stages with the step subproblem each one uses (cost_stage.hpp);
// runStages() is the driver: it runs the solver's inner iteration loop once per stage, each
// stage starting at the iteration after the one that ended the last (iterations count
// towards one budget), until a stage stops the solve.
//
//   auto stages = jetddp::buildCostStages(problem, options, box);
//   jetddp::runStages(stages.size(), [&](std::size_t k, int first) { return iterate(k, first); });
#pragma once

#include <vector>

#include "core/shooting_problem.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/loss_model.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// How one stage's inner loop ended.
struct StageOutcome {
  enum End { NextStage, Stopped, OutOfIterations } end = Stopped;
  int next_iteration = 0;  // NextStage: the first iteration of the next stage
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
  const bool smoothing = options.smoothing_stages > 0 && (width.array() > 0.0).all();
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
                             k + 1 == stages.size() && options.smoothing_stages > 0, box,
                             stages[k]);
  return stages;
}

}  // namespace jetddp
