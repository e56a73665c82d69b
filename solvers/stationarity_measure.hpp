// First-order stationarity of a DDP solve, independent of the regularisation and of any
// curvature floor: the projected gradient of the single-shooting cost J(u_0 .. u_{N-2}),
//
//   |g(U)|_inf,  from the costate recursion
//   lambda_{N-1} = L^N_x,   g_t = L_u + Fu^T lambda_{t+1},   lambda_t = L_x + Fx^T lambda_{t+1},
//
// where a component pushed against an active bound (u_i at its lower bound with g_i > 0, or
// at its upper bound with g_i < 0) counts as zero, and with a loss kept exact (a kinked loss
// phi, a group lasso G) g is the minimum-norm subgradient: 0 at an L1 kink while |g_i| <= the
// slope, max(0, ||r_g|| - lambda_g) for a zero group. The solver's measure is relative,
//
//   stationarity = |g(U)|_inf / |g(U_ref)|_inf     (0 when |g(U)|_inf <= absolute),
//
// with U_ref the solve's initial controls or zero controls (SolverOptions::
// stationarity_from_zero_controls), because gradients scale with each problem's units. A frozen
// step (huge regularisation or curvature floor) leaves the gradient where it started (measure
// near 1) and is never called converged.
// The reference is taken from a rollout of U_ref in this class's own workspace (one knot's
// derivatives, a trajectory), so it may be taken at any time: the solver's derivative buffers
// are never touched.
//
//   jetddp::StationarityMeasure<Model> m(problem.knots, 1e-10);
//   m.reset();                                             // a new solve
//   double s = m.relative(problem, stage, derivatives, traj.U, bounded, initial_controls);
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/model_traits.hpp"
#include "core/shooting_problem.hpp"
#include "losses/kinked_loss.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/trajectory_derivatives.hpp"

namespace jetddp {

// The projected-gradient stationarity measure of the file header, buffers made once.
template <class Model>
class StationarityMeasure {
 public:
  // Controls per knot.
  static constexpr int NU = ModelTraits<Model>::NU;
  // What it reads the costate's inputs from.
  using Derivatives = TrajectoryDerivatives<Model>;

  // Buffers for knots; absolute: the projected gradient's own bound (SolverOptions).
  StationarityMeasure(int knots, double absolute) : absolute_(absolute), reference_traj_(knots) {}

  // Forgets the reference: the next relative() takes it anew.
  void reset() {
    reference_ = NAN;
    gradient_norm_ = NAN;
  }
  // The reference norm, when the caller has it already (the first iteration of a feasible
  // start: the trajectory is U_ref's rollout).
  void setReference(double norm) { reference_ = norm; }
  // A reference norm is set.
  bool hasReference() const { return !std::isnan(reference_); }

  // |g(U)|_inf / |g(U_ref)|_inf at a feasible trajectory whose derivatives (for `stage`, the
  // problem itself) are `derivatives`; U_ref = reference_controls, rolled out when the
  // reference is not known yet. Sets gradientNorm().
  double relative(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                  const Derivatives& derivatives, const std::vector<ControlOf<Model>>& U,
                  bool bounded, const std::vector<ControlOf<Model>>& reference_controls) {
    gradient_norm_ = projectedGradientNorm(problem, stage, derivatives, U, bounded);
    if (gradient_norm_ <= absolute_) return 0.0;
    if (!hasReference()) reference_ = gradientAt(problem, stage, reference_controls, bounded);
    return gradient_norm_ / reference_;
  }
  // |g|_inf of the last relative() (NaN before).
  double gradientNorm() const { return gradient_norm_; }

  // |g(U)|_inf from the derivatives along U's (feasible) trajectory.
  double projectedGradientNorm(const ShootingProblem<Model>& problem,
                               const CostStageOf<Model>& stage, const Derivatives& derivatives,
                               const std::vector<ControlOf<Model>>& U, bool bounded) {
    return norm(problem, stage, derivatives.terminal(), U, bounded,
                [&](int t) { return &derivatives.knot(t); });
  }

  // |g(U)|_inf at `controls` rolled out from x0, in this class's own workspace; infinity when
  // a derivative is not finite.
  double gradientAt(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                    const std::vector<ControlOf<Model>>& controls, bool bounded) {
    reference_traj_.U = controls;  // same size: no allocation
    problem.rollout(reference_traj_);
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    if (!Derivatives::atTerminal(problem, reference_traj_.X[last], terminal_)) return INFINITY;
    return norm(problem, stage, terminal_, controls, bounded,
                [&](int t) -> const typename Derivatives::Knot* {
                  const std::size_t k = static_cast<std::size_t>(t);
                  StateOf<Model> x_next;
                  return Derivatives::atKnot(problem, stage, dt, t, reference_traj_.X[k],
                                             controls[k], knot_, x_next)
                             ? &knot_
                             : nullptr;
                });
  }

 private:
  // The recursion above; knotAt(t) gives knot t's derivatives (nullptr: not finite).
  template <class KnotAt>
  double norm(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
              const typename Derivatives::Blocks& terminal, const std::vector<ControlOf<Model>>& U,
              bool bounded, KnotAt knotAt) {
    const bool kinked = stage.subproblem == StepSubproblemKind::Kinked;
    const bool grouped = stage.subproblem == StepSubproblemKind::Group;
    costate_ = terminal.Lx;
    double largest = 0.0;
    for (int t = problem.knots - 2; t >= 0; --t) {
      const auto* d = knotAt(t);
      if (d == nullptr) return INFINITY;
      gradient_.noalias() = d->L.Lu + d->Fu.transpose().lazyProduct(costate_);
      next_costate_.noalias() = d->L.Lx + d->Fx.transpose().lazyProduct(costate_);
      costate_ = next_costate_;
      const ControlOf<Model>& u = U[static_cast<std::size_t>(t)];
      if (grouped) largest = std::max(largest, addGroupSlopes(problem, stage.groups, u, bounded));
      for (int i = 0; i < NU; ++i) {
        const double g = gradient_[i];
        if (!std::isfinite(g)) return INFINITY;
        if (grouped && stage.groups.group[i] >= 0 && group_norms_[stage.groups.group[i]] == 0.0)
          continue;  // a zero group: its residual is addGroupSlopes'
        // The one-sided slopes of J along u_i: equal, unless a kinked loss has its kink here.
        double left = g, right = g;
        if (kinked) {
          const double y = u[i] - stage.phi.center[i];
          left += stage.phi.slopeLeft(i, y);
          right += stage.phi.slopeRight(i, y);
        }
        if (bounded && u[i] <= problem.lower[i]) left = -INFINITY;  // cannot decrease
        if (bounded && u[i] >= problem.upper[i]) right = INFINITY;  // cannot increase
        largest = std::max(largest, subgradientResidual(left, right));
      }
    }
    return largest;
  }

  // With a group loss: adds its gradient lambda_g v / ||v|| to gradient_ on the moving groups
  // and returns the largest residual of a zero group, max(0, ||r_g|| - lambda_g) with r the
  // gradient less what a bound at the group's centre absorbs (its minimum-norm subgradient's
  // distance from zero). Leaves the group norms in group_norms_.
  double addGroupSlopes(const ShootingProblem<Model>& problem, const GroupLoss<NU>& groups,
                        const ControlOf<Model>& u, bool bounded) {
    group_norms_ = groups.groupNorms(u);
    zero_residual_.setZero();
    for (int i = 0; i < NU; ++i) {
      const int k = groups.group[i];
      if (k < 0) continue;
      if (group_norms_[k] > 0.0) {
        gradient_[i] += groups.weight[k] * (u[i] - groups.center[i]) / group_norms_[k];
        continue;
      }
      double r = gradient_[i];
      if (bounded && u[i] <= problem.lower[i]) r = std::min(r, 0.0);
      if (bounded && u[i] >= problem.upper[i]) r = std::max(r, 0.0);
      zero_residual_[k] += r * r;
    }
    double worst = 0.0;
    for (int k = 0; k < groups.num_groups; ++k)
      if (group_norms_[k] == 0.0)
        worst = std::max(worst, std::sqrt(zero_residual_[k]) - groups.weight[k]);
    return worst;
  }

  double absolute_;
  double reference_ = NAN, gradient_norm_ = NAN;
  TrajectoryOf<Model> reference_traj_;  // U_ref's rollout
  typename Derivatives::Knot knot_;     // one knot of it at a time
  typename Derivatives::Blocks terminal_;
  ControlOf<Model> gradient_, group_norms_, zero_residual_;
  TangentOf<Model> costate_, next_costate_;
};

}  // namespace jetddp
