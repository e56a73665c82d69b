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
// are never touched. Where the solver's knot loop splits (threads >= 2 and work enough:
// TrajectoryDerivatives::knotBlocks), the reference's knots are split the same way, each block
// on its own thread into per-knot copies of what the recursion reads (Fx, Fu, Lx, Lu), and the
// recursion then runs over them on the calling thread: the same numbers as one knot at a time,
// bit for bit. Why: a warm start with gaps (every receding-horizon cycle) takes its reference
// this way once per solve, a whole pass of derivatives that otherwise ran on one core beside
// an iteration split over all (docs/threads.md, "Warm starts: the cold solve's model, and their
// reference split").
//
//   jetddp::StationarityMeasure<Model> m(problem.knots, 1e-10, options.threads);
//   m.reset();                                             // a new solve
//   double s = m.relative(problem, stage, derivatives, traj.U, bounded, initial_controls);
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/knot_parallel.hpp"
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

  // Buffers for knots; absolute: the projected gradient's own bound (SolverOptions); threads as
  // SolverOptions::threads (0: the cores available). With more than one thread the split
  // reference pass's buffers (file header) are made here too: per knot Fx, Fu, Lx and Lu.
  StationarityMeasure(int knots, double absolute, int threads = 1)
      : absolute_(absolute), reference_traj_(knots) {
    const int workers = std::min(resolvedKnotThreads(threads), std::max(1, knots - 1));
    if (workers < 2) return;
    inputs_.resize(static_cast<std::size_t>(knots - 1));
    block_knots_.resize(static_cast<std::size_t>(workers));
  }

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
    if (!hasReference())
      reference_ =
          gradientAt(problem, stage, reference_controls, bounded, derivatives.knotBlocks());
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
  // a derivative is not finite. blocks >= 2 (at most the threads it was made for): the knots'
  // derivatives split into that many blocks (file header); the same value.
  double gradientAt(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                    const std::vector<ControlOf<Model>>& controls, bool bounded, int blocks = 1) {
    reference_traj_.U = controls;  // same size: no allocation
    problem.rollout(reference_traj_);
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    if (!Derivatives::atTerminal(problem, reference_traj_.X[last], terminal_)) return INFINITY;
    blocks = std::min(blocks, static_cast<int>(block_knots_.size()));
    if (blocks >= 2) {
      computeInputs(problem, stage, controls, blocks);
      return norm(problem, stage, terminal_, controls, bounded, [&](int t) -> const CostateInputs* {
        const CostateInputs& in = inputs_[static_cast<std::size_t>(t)];
        return in.finite ? &in : nullptr;
      });
    }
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
  using Traits = ModelTraits<Model>;
  // What the recursion reads of a knot, kept per knot by the split pass (the types of
  // Derivatives::Knot's members, so that the recursion's products are the same code).
  struct CostateInputs {
    typename Traits::MatXX Fx;  // df/ddx
    typename Traits::MatXU Fu;  // df/du
    struct {
      TangentOf<Model> Lx;  // dl/ddx
      ControlOf<Model> Lu;  // dl/du
    } L;
    bool finite = true;  // the knot's derivatives are finite
  };

  // inputs_[t] for every knot of reference_traj_, in `blocks` blocks of knots, one per thread,
  // each through its own scratch knot.
  void computeInputs(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                     const std::vector<ControlOf<Model>>& controls, int blocks) {
    const int n = problem.knots - 1;
    const double dt = problem.dt;
    forEachIndexedKnotBlock(n, blocks, [&](int b, int begin, int end) {
      typename Derivatives::Knot& d = block_knots_[static_cast<std::size_t>(b)];
      for (int t = begin; t < end; ++t) {
        const std::size_t k = static_cast<std::size_t>(t);
        StateOf<Model> x_next;
        CostateInputs& in = inputs_[k];
        in.finite = Derivatives::atKnot(problem, stage, dt, t, reference_traj_.X[k], controls[k], d,
                                        x_next);
        in.Fx = d.Fx;
        in.Fu = d.Fu;
        in.L.Lx = d.L.Lx;
        in.L.Lu = d.L.Lu;
      }
    });
  }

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
  std::vector<CostateInputs> inputs_;   // the split pass: per knot (empty on one thread)
  std::vector<typename Derivatives::Knot> block_knots_;  // the split pass: per block, scratch
  typename Derivatives::Blocks terminal_;
  ControlOf<Model> gradient_, group_norms_, zero_residual_;
  TangentOf<Model> costate_, next_costate_;
};

}  // namespace jetddp
