// The derivatives a DDP iteration linearises with, at every knot of a trajectory:
//
//   x'_{t+1} = f(x_t, u_t),  Fx = df/ddx (NDX x NDX),  Fu = df/du (NDX x NU)   (Jets)
//   L = dt-weighted running cost blocks of the stage (Lx, Lu, Lxx, Lux, Luu)
//   terminal blocks at x_{N-1} (weight 1);  full DDP: the tensors f_zz (secondOrder)
//   gaps  fbar_0 = x_0 (-) x0,  fbar_{t+1} = x_{t+1} (-) f(x_t, u_t)   (zero when feasible)
//
// The stage decides which running terms give their smooth part only (CostStage::exact_term).
// atKnot() is the per-knot step, shared with the stationarity measure's own pass
// (stationarity_measure.hpp). Buffers are allocated once; compute() allocates nothing.
//
//   jetddp::TrajectoryDerivatives<Model> d(problem.knots, false);
//   if (!d.compute(problem, stage, traj, true)) ...   // a non-finite value
//   d.knot(t).Fx;  d.terminal().Lx;  d.gapNorm();
#pragma once

#include <vector>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "core/model_traits.hpp"
#include "core/shooting_problem.hpp"
#include "solvers/cost_stage.hpp"

namespace jetddp {

template <class Model>
class TrajectoryDerivatives {
 public:
  using Traits = ModelTraits<Model>;  // the model's sizes and types (core/model_traits.hpp)
  using Dynamics = DynamicsDerivatives<Model>;
  using Blocks = CostDerivatives<Traits::NX, Traits::NDX, Traits::NU>;

  struct Knot {
    typename Traits::MatXX Fx;
    typename Traits::MatXU Fu;
    Blocks L;
  };

  // second_order: also the tensors f_zz of full DDP (InvalidInput for a model too large for them).
  TrajectoryDerivatives(int knots, bool second_order)
      : knots_(static_cast<std::size_t>(knots - 1)),
        gaps_(static_cast<std::size_t>(knots), Traits::Tangent::Zero()) {
    require(!second_order || Dynamics::kSecondOrderAvailable,
            "DdpSolver: full DDP differentiates the step twice with nested Jets of ",
            Traits::NDX + Traits::NU, " variables; this model has more than ",
            Dynamics::kMaxSecondOrderVariables, " (use ilqr, fddp, boxddp or boxfddp)");
    if (second_order) tensors_.resize(static_cast<std::size_t>(knots - 1));
  }

  // Fx, Fu and the stage's running blocks at knot t, weighted by dt (the problem's step, passed
  // as a value: the caller reads it once); x_next = f(x, u). False on a non-finite value.
  static bool atKnot(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                     double dt, int t, const StateOf<Model>& x, const ControlOf<Model>& u, Knot& d,
                     StateOf<Model>& x_next) {
    Dynamics::firstOrder(problem.model, x, u, dt, x_next, d.Fx, d.Fu);
    d.L.setZero();
    for (std::size_t i = 0; i < stage.running.size(); ++i) {
      const auto& term = stage.running[i];
      if (static_cast<int>(i) == stage.exact_term)
        term->sparsePart()->addSmoothDerivatives(t, x, u, dt, d.L);
      else
        term->addDerivatives(t, x, u, dt, d.L);
    }
    return d.Fx.allFinite() && d.Fu.allFinite() && d.L.Lxx.allFinite() && d.L.Luu.allFinite() &&
           d.L.Lx.allFinite() && d.L.Lu.allFinite();
  }

  // The terminal blocks at x (terminal terms take u = 0, weight 1). False when not finite.
  static bool atTerminal(const ShootingProblem<Model>& problem, const StateOf<Model>& x,
                         Blocks& out) {
    out.setZero();
    const ControlOf<Model> zero = ControlOf<Model>::Zero();
    for (const auto& term : problem.terminal)
      term->addDerivatives(problem.knots - 1, x, zero, 1.0, out);
    return out.Lx.allFinite() && out.Lxx.allFinite();
  }

  // Every knot along `traj`, and its gaps unless `feasible` (then they are zero).
  bool compute(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
               const TrajectoryOf<Model>& traj, bool feasible) {
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    using Space = typename Traits::StateSpace;
    if (!feasible) gaps_[0] = Space::difference(traj.X[0], problem.x0);
    for (int t = 0; t < last; ++t) {
      const std::size_t k = static_cast<std::size_t>(t);
      StateOf<Model> x_next;
      if (!atKnot(problem, stage, dt, t, traj.X[k], traj.U[k], knots_[k], x_next)) return false;
      if (!feasible) gaps_[k + 1] = Space::difference(traj.X[k + 1], x_next);
      if constexpr (Dynamics::kSecondOrderAvailable) {
        if (!tensors_.empty())
          Dynamics::secondOrder(problem.model, traj.X[k], traj.U[k], dt, tensors_[k]);
      }
    }
    if (feasible)
      for (auto& g : gaps_) g.setZero();
    return atTerminal(problem, traj.X[static_cast<std::size_t>(last)], terminal_);
  }

  const Knot& knot(int t) const { return knots_[static_cast<std::size_t>(t)]; }
  const Blocks& terminal() const { return terminal_; }
  const typename Traits::Tangent& gap(int t) const { return gaps_[static_cast<std::size_t>(t)]; }
  bool secondOrder() const { return !tensors_.empty(); }
  const typename Dynamics::Tensor& tensor(int t) const {
    return tensors_[static_cast<std::size_t>(t)];
  }
  // sum_t |fbar_t|_1: the feasibility measure of IterationRecord::gap.
  double gapNorm() const {
    double sum = 0.0;
    for (const auto& g : gaps_) sum += g.template lpNorm<1>();
    return sum;
  }

 private:
  std::vector<Knot> knots_;
  std::vector<typename Traits::Tangent> gaps_;
  std::vector<typename Dynamics::Tensor> tensors_;
  Blocks terminal_;
};

}  // namespace jetddp
