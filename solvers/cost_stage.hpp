// One stage of a DDP solve: the running costs it minimises and the step subproblem that suits
// them. A plain solve has one stage, the problem itself; the smoothing continuation
// (smoothing_continuation.hpp) puts smoothed copies of the problem before it.
//
//   J_stage(U) = sum_t dt sum_i l_i(t, x_t, u_t) + sum_j h_j(x_{N-1})      (l_i: `running`)
//
// The step subproblem (step_subproblem.hpp) at each knot of the backward pass:
//   Newton  k = -Quu^-1 Qu                          (smooth costs, no bounds)
//   Box     min 0.5 k'Quu k + Qu'k over the box     (BoxDDP / BoxFDDP with finite bounds)
//   Kinked  min 0.5 k'Quu k + Qu'k + phi(u + k)     (phi: an L1 / SmoothL1 / Huber loss kept
//                                                    exact, losses/kinked_loss.hpp)
//   Group   min 0.5 k'Quu k + Qu'k + G(u + k)       (G: a group lasso, losses/group_loss.hpp)
// The nonsmooth loss of Kinked and Group is one running term's part (`exact_term`): its
// derivatives then exclude that part (SparseControlPart::addSmoothDerivatives), and phi or G is
// weighted by dt like every running cost.
//
//   jetddp::CostStage<4, 4, 1> stage;  stage.running = problem.running;
//   double J = jetddp::stageCost(problem, stage, trajectory);
#pragma once

#include <memory>
#include <vector>

#include "core/cost_term.hpp"
#include "core/model_traits.hpp"
#include "losses/group_loss.hpp"
#include "losses/kinked_loss.hpp"

namespace jetddp {

// How a stage's feed-forward step is found: Newton, the box QP, the kinked QP or the group QP.
enum class StepSubproblemKind { Newton, Box, Kinked, Group };

// One stage of a solve: its running terms and step subproblem (file header).
template <int NX, int NDX, int NU>
struct CostStage {
  std::vector<std::shared_ptr<const CostTerm<NX, NDX, NU>>> running;  // its running terms
  StepSubproblemKind subproblem = StepSubproblemKind::Newton;         // its step subproblem
  int exact_term = -1;   // the running term whose nonsmooth part the subproblem keeps exact
  KinkedLoss<NU> phi;    // Kinked: that part, dt-weighted
  GroupLoss<NU> groups;  // Group: that part, dt-weighted

  // True when the subproblem keeps a nonsmooth loss exact: its slope enters V_x and its exact
  // change the expected decrease.
  bool exactLoss() const {
    return subproblem == StepSubproblemKind::Kinked || subproblem == StepSubproblemKind::Group;
  }
};

// The stage type of a model's problem.
template <class Model>
using CostStageOf =
    CostStage<ModelTraits<Model>::NX, ModelTraits<Model>::NDX, ModelTraits<Model>::NU>;

// dt sum_i l_i(t, x, u) over the stage's running terms.
template <class Problem, class Stage>
double stageRunningCost(const Problem& problem, const Stage& stage, int t,
                        const typename Problem::State& x, const typename Problem::Control& u) {
  double sum = 0.0;
  for (const auto& term : stage.running) sum += term->value(t, x, u);
  return problem.dt * sum;
}

// J_stage of a trajectory: the terminal cost, then the running costs knot by knot.
template <class Problem, class Stage>
double stageCost(const Problem& problem, const Stage& stage,
                 const typename Problem::TrajectoryType& traj) {
  double total = problem.terminalCost(traj.X.back());
  for (int t = 0; t + 1 < problem.knots; ++t)
    total += stageRunningCost(problem, stage, t, traj.X[t], traj.U[t]);
  return total;
}

}  // namespace jetddp
