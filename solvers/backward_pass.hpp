// The DDP backward pass (Riccati recursion), t = N-2 .. 0, with V' = V_{t+1} and V'_x taken at
// the gap (V'_x + V'_xx fbar) where the trajectory has gaps (FDDP, Mastalli et al. 2020):
//
//   Qx  = Lx + Fx^T V'_x          Qu  = Lu + Fu^T V'_x
//   Qxx = Lxx + Fx^T V'_xx Fx     Qux = Lux + Fu^T V'_xx Fx     Quu = Luu + Fu^T V'_xx Fu + mu I
//   (+ V'_x . f_xx, f_ux, f_uu for full DDP)
//   k, K from the stage's step subproblem (step_subproblem.hpp)
//   V_x  = Qx + K^T (Quu k + Qu + phi') + Qux^T k                 (Tassa 2014's general form)
//   V_xx = Qxx + K^T Quu K + K^T Qux + Qux^T K + mu I = Qxx + Qux^T K + mu I
//          (K_F = -Quu_FF^-1 Qux_F, K_C = 0)
//
// and the model of the cost change along the step, m(alpha) = alpha (dg + alpha dq / 2):
//   dg = -sum Qu.k - sum V_x.fbar (+ sum phi(u) - phi(u + k) with a loss kept exact)
//   dq = -sum k.Quu k + sum fbar.V_xx fbar
// (by convexity phi(u + alpha k) <= (1 - alpha) phi(u) + alpha phi(u + k), so with an exact
// loss m is a lower bound of the decrease the model predicts: the proximal-Newton decrement of
// Lee, Sun and Saunders 2014). Buffers are allocated once; run() allocates nothing.
//
//   jetddp::BackwardPass<Model> bp(problem.knots);
//   if (bp.run(problem, derivatives, traj.U, mu, feasible, subproblem, stage.exactLoss())) ...
#pragma once

#include <vector>

#include "core/inline.hpp"
#include "solvers/step_subproblem.hpp"
#include "solvers/trajectory_derivatives.hpp"

namespace jetddp {

// The Riccati recursion of the file header, its per-knot buffers made once.
template <class Model>
class BackwardPass {
 public:
  // The model's sizes and types.
  using Traits = ModelTraits<Model>;
  // One knot's Q blocks, step and gains.
  using Knot = KnotStep<Traits::NU, Traits::NDX>;

  // Buffers for a problem of this many knots.
  explicit BackwardPass(int knots)
      : steps_(static_cast<std::size_t>(knots - 1)),
        Vx_(static_cast<std::size_t>(knots)),
        Vxx_(static_cast<std::size_t>(knots)) {}

  // Zero feedforward steps: the box QPs' warm start at the beginning of a solve.
  void resetSteps() {
    for (auto& d : steps_) d.k.setZero();
  }

  // The recursion above with regularisation mu. False when the step subproblem finds Q_uu
  // (+ the loss) not positive definite or V blows up. Beside the derivatives (threads:
  // TrajectoryDerivatives::computeBeside) each knot is awaited before it is read; otherwise
  // awaitKnot is true at once. One function either way: the same instructions, the same bits.
  JETDDP_FLATTEN bool run(const ShootingProblem<Model>& problem,
                          const TrajectoryDerivatives<Model>& derivatives,
                          const std::vector<typename Traits::Control>& U, double mu, bool feasible,
                          StepSubproblem<Traits::NU, Traits::NDX>& subproblem, bool exact_loss) {
    const int last = problem.knots - 1;
    overflowed_ = false;
    Vxx_[last] = derivatives.terminal().Lxx;
    Vx_[last] = derivatives.terminal().Lx;
    if (!derivatives.awaitKnot(last)) return false;
    if (!feasible) Vx_[last].noalias() += Vxx_[last] * derivatives.gap(last);
    for (int t = last - 1; t >= 0; --t) {
      if (!derivatives.awaitKnot(t)) return false;
      const auto& f = derivatives.knot(t);
      Knot& d = steps_[static_cast<std::size_t>(t)];
      const auto& Vx_next = Vx_[t + 1];
      const auto& Vxx_next = Vxx_[t + 1];
      Qx_.noalias() = f.L.Lx + f.Fx.transpose().lazyProduct(Vx_next);
      d.Qu.noalias() = f.L.Lu + f.Fu.transpose().lazyProduct(Vx_next);
      multiply(VxxFx_, Vxx_next, f.Fx);
      multiply(VxxFu_, Vxx_next, f.Fu);
      sumProduct(Qxx_, f.L.Lxx, f.Fx.transpose(), VxxFx_);
      sumProduct(d.Qux, f.L.Lux, f.Fu.transpose(), VxxFx_);
      sumProduct(d.Quu, f.L.Luu, f.Fu.transpose(), VxxFu_);
      if constexpr (DynamicsDerivatives<Model>::kSecondOrderAvailable) {
        if (derivatives.secondOrder())
          DynamicsDerivatives<Model>::contract(derivatives.tensor(t), Vx_next, Qxx_, d.Qux, d.Quu);
      }
      d.Quu.diagonal().array() += mu;
      if (!subproblem.solve(U[static_cast<std::size_t>(t)], problem.lower, problem.upper, d)) {
        // Values beyond the double range make every Q_uu "not positive definite": no
        // regularisation helps, and the truth is the overflow (a time step too large, say).
        // Checked only here, on the way out: the loop itself stays as it was.
        overflowed_ = !d.Quu.allFinite() || !d.Qu.allFinite();
        return false;
      }
      auto& Vx = Vx_[t];
      auto& Vxx = Vxx_[t];
      // The gradient of the step's model at k: Quu k + Qu, plus phi' on an exact loss's free
      // controls (zero on the free controls when the subproblem is solved exactly).
      Quuk_.noalias() = d.Quu * d.k + d.Qu;
      if (exact_loss) Quuk_ += d.loss_slope;
      Vx.noalias() = Qx_ + d.K.transpose().lazyProduct(Quuk_) + d.Qux.transpose().lazyProduct(d.k);
      // K^T Quu K + K^T Qux + Qux^T K = Qux^T K, exactly, because K is zero on the clamped
      // controls and -Quu_FF^-1 Qux_F on the free ones (with the same regularised Quu; with an
      // exact loss, Quu + its curvature on the free controls).
      sumProduct(Vxx, Qxx_, d.Qux.transpose(), d.K);
      // Symmetrise: round-off in the products above would otherwise accumulate over N knots.
      Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
      Vxx.diagonal().array() += mu;
      if (!feasible) Vx.noalias() += Vxx * derivatives.gap(t);
      if (!Vx.allFinite() || !Vxx.allFinite()) {
        overflowed_ = true;
        return false;
      }
    }
    return true;
  }

  // Whether the last run() failed on non-finite values (not on a Q_uu that regularisation
  // could make positive definite).
  bool overflowed() const { return overflowed_; }

  // dg and dq of the model m(alpha) above, after run().
  void expectedImprovement(const TrajectoryDerivatives<Model>& derivatives, bool feasible,
                           bool exact_loss, int knots, double& dg, double& dq) const {
    dg = 0.0;
    dq = 0.0;
    const int last = knots - 1;
    for (int t = 0; t < last; ++t) {
      const Knot& d = steps_[static_cast<std::size_t>(t)];
      dg -= d.Qu.dot(d.k);
      dq -= d.k.dot(d.Quu * d.k);
      if (exact_loss) dg += d.loss_change;
    }
    if (!feasible) {
      for (int t = 0; t <= last; ++t) {
        dg -= Vx_[t].dot(derivatives.gap(t));
        dq += derivatives.gap(t).dot(Vxx_[t] * derivatives.gap(t));
      }
    }
  }

  // Knot t's step and gains (the last pass's).
  const Knot& step(int t) const { return steps_[static_cast<std::size_t>(t)]; }
  // V_xx at knot t (the last pass's).
  const typename Traits::MatXX& Vxx(int t) const { return Vxx_[static_cast<std::size_t>(t)]; }

 private:
  // Up to ~48 tangent coordinates coefficient-based (lazy) products win: Eigen's blocked GEMM
  // kernel packs its operands, which costs more than the arithmetic at cart-pole or satellite
  // sizes; beyond, the blocked kernel is faster.
  static constexpr bool kBlockedProducts = Traits::NDX >= 48;
  template <class Out, class A, class B>
  static void multiply(Out& out, const A& a, const B& b) {
    if constexpr (kBlockedProducts)
      out.noalias() = a * b;
    else
      out = a.lazyProduct(b);
  }
  // out = c + a b; the lazy form stays one fused loop (measurably faster than two passes).
  template <class Out, class C, class A, class B>
  static void sumProduct(Out& out, const C& c, const A& a, const B& b) {
    if constexpr (kBlockedProducts) {
      out = c;
      out.noalias() += a * b;
    } else {
      out = c + a.lazyProduct(b);
    }
  }

  std::vector<Knot> steps_;
  std::vector<typename Traits::Tangent> Vx_;
  std::vector<typename Traits::MatXX> Vxx_;
  typename Traits::Control Quuk_;
  typename Traits::Tangent Qx_;
  typename Traits::MatXX Qxx_, VxxFx_;
  typename Traits::MatXU VxxFu_;
  bool overflowed_ = false;
};

}  // namespace jetddp
