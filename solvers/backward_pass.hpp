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
// Large states (48 tangent coordinates or more: the Valkyrie's 76) spend the pass in the
// products V'_xx Fx, V'_xx Fu, Fx^T (.), Fu^T (.) and Qux^T K, O(n^3) a knot, while everything
// else is O(n^2) or the small subproblem. There each product is computed as two fixed column
// halves (the x columns [0, n/2), [n/2, n) and the u columns likewise), the same halves on any
// number of threads: with two or more (threads, SolverOptions::threads), two threads compute
// one half each between barriers; the subproblem runs on the first while the second forms
// Q_x (and scans the next knot's Jacobian patterns, below), and V_x on the first while the
// second symmetrises V_xx; K's columns (StepSubproblem::gains) and V_xx's are split again. A
// column of a product depends only on that column of its right factor, so the halves need no
// exchange until the subproblem reads Q_uu and Q_ux whole. The split is fixed, so the bits do
// not depend on the thread count. Where Fx and Fu are mostly zeros at a knot (found from their
// values: the Valkyrie's double integrator), the first four products skip the zeros
// (solvers/column_sparse_products.hpp: the same numbers, 8x faster for the Valkyrie).
//
//   jetddp::BackwardPass<Model> bp(problem.knots, options.threads);
//   if (bp.run(problem, derivatives, traj.U, mu, feasible, subproblem, stage.exactLoss())) ...
#pragma once

#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/inline.hpp"
#include "core/knot_parallel.hpp"
#include "solvers/column_sparse_products.hpp"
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

  // Buffers for a problem of this many knots; threads as SolverOptions::threads (0: the cores
  // available), used by large states only (file header).
  explicit BackwardPass(int knots, int threads = 1)
      : team_(kBlockedProducts ? std::min(2, resolvedKnotThreads(threads)) : 1),
        steps_(static_cast<std::size_t>(knots - 1)),
        Vx_(static_cast<std::size_t>(knots)),
        Vxx_(static_cast<std::size_t>(knots)),
        patterns_(kBlockedProducts ? 2 : 0),
        sparse_(kBlockedProducts ? 2 : 0) {}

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
    if constexpr (kBlockedProducts) {
#ifdef _OPENMP
      if (team_ > 1 && !omp_in_parallel())
        return runTeamed(problem, derivatives, U, mu, feasible, subproblem, exact_loss);
#endif
    }
    for (int t = last - 1; t >= 0; --t) {
      if (!derivatives.awaitKnot(t)) return false;
      if constexpr (kBlockedProducts) {
        scanPatterns(derivatives.knot(t), t);
        productsHalf(derivatives.knot(t), t, 0);
        productsHalf(derivatives.knot(t), t, 1);
        stateGradientAt(derivatives, t);
        if (!sharedStepAt(problem, derivatives, U, mu, subproblem, t)) return false;
        valueHessianHalf(subproblem, t, 0);
        valueHessianHalf(subproblem, t, 1);
        const bool gradient = valueGradientAt(exact_loss, t);
        const bool hessian = symmetricValueHessianAt(mu, t);
        if (!(feasible ? gradient : valueGradientAtGap(derivatives, t)) || !hessian) {
          overflowed_ = true;
          return false;
        }
      } else {
        products(derivatives.knot(t), t);
        if (!stepAt<true>(problem, derivatives, U, mu, subproblem, t)) return false;
        Knot& d = steps_[static_cast<std::size_t>(t)];
        sumProduct(Vxx_[t], Qxx_, d.Qux.transpose(), d.K);
        if (!valueAt(derivatives, mu, feasible, exact_loss, t)) return false;
      }
    }
    return true;
  }

  // Whether run() computes its products on two threads (a large state and threads >= 2): it
  // must then run outside any parallel region, not beside the derivatives.
  bool teamed() const { return team_ > 1; }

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
  // sizes; beyond, the blocked kernel is faster, on the column halves of the file header.
  static constexpr bool kBlockedProducts = Traits::NDX >= 48;
  static constexpr int NDX = Traits::NDX;
  static constexpr int NU = Traits::NU;

  // Knot t's O(n^3) products for Q, whole (small states).
  void products(const typename TrajectoryDerivatives<Model>::Knot& f, int t) {
    Knot& d = steps_[static_cast<std::size_t>(t)];
    const auto& Vxx_next = Vxx_[t + 1];
    multiply(VxxFx_, Vxx_next, f.Fx);
    multiply(VxxFu_, Vxx_next, f.Fu);
    sumProduct(Qxx_, f.L.Lxx, f.Fx.transpose(), VxxFx_);
    f.L.assignLuxPlus(d.Qux, f.Fu.transpose().lazyProduct(VxxFx_));
    f.L.assignLuuPlus(d.Quu, f.Fu.transpose().lazyProduct(VxxFu_));
  }
  // The same for the x columns and the u columns of one half (0: the first, 1: the second).
  // Out of line, like every function of the large-state loop: the loop on one thread and the
  // loop on two then run the same compiled code, so the same bits (JETDDP_NOINLINE says why).
  // With Fx and Fu column-sparse (the knot's patterns, scanned by scanPatterns) the sparse
  // products (solvers/column_sparse_products.hpp; for the double integrator the same numbers).
  JETDDP_NOINLINE void productsHalf(const typename TrajectoryDerivatives<Model>::Knot& f, int t,
                                    int half) {
    const auto& patterns = patterns_[static_cast<std::size_t>(t % 2)];
    if (patterns.sparse()) {
      auto& sparse = sparse_[static_cast<std::size_t>(half)];
      Knot& d = steps_[static_cast<std::size_t>(t)];
      const auto& Vxx_next = Vxx_[t + 1];
      if (half == 0) {
        sparse.template xColumns<0, NDX / 2>(patterns, Vxx_next, f.Fx, f.Fu, f.L, VxxFx_, Qxx_,
                                             d.Qux);
        sparse.template uColumns<0, NU / 2>(patterns, Vxx_next, f.Fu, f.L, VxxFu_, d.Quu);
      } else {
        sparse.template xColumns<NDX / 2, NDX - NDX / 2>(patterns, Vxx_next, f.Fx, f.Fu, f.L,
                                                         VxxFx_, Qxx_, d.Qux);
        sparse.template uColumns<NU / 2, NU - NU / 2>(patterns, Vxx_next, f.Fu, f.L, VxxFu_, d.Quu);
      }
      return;
    }
    if (half == 0) {
      xColumns<0, NDX / 2>(f, t);
      uColumns<0, NU / 2>(f, t);
    } else {
      xColumns<NDX / 2, NDX - NDX / 2>(f, t);
      uColumns<NU / 2, NU - NU / 2>(f, t);
    }
  }
  // Knot t's Fx and Fu patterns, into the slot t % 2 (productsHalf reads knot t's while the
  // second thread scans knot t - 1's into the other: the file header).
  JETDDP_NOINLINE void scanPatterns(const typename TrajectoryDerivatives<Model>::Knot& f, int t) {
    patterns_[static_cast<std::size_t>(t % 2)].scan(f.Fx, f.Fu);
  }
  // Columns [B, B + C) of V'_xx Fx, Qxx and Qux: each reads only those columns of Fx.
  template <int B, int C>
  void xColumns(const typename TrajectoryDerivatives<Model>::Knot& f, int t) {
    if constexpr (C > 0) {
      Knot& d = steps_[static_cast<std::size_t>(t)];
      auto VxxFx = VxxFx_.template middleCols<C>(B);
      VxxFx.noalias() = Vxx_[t + 1] * f.Fx.template middleCols<C>(B);
      auto Qxx = Qxx_.template middleCols<C>(B);
      Qxx = f.L.Lxx.template middleCols<C>(B);
      Qxx.noalias() += f.Fx.transpose() * VxxFx;
      auto Qux = d.Qux.template middleCols<C>(B);
      f.L.template luxColumns<B, C>(Qux);
      Qux.noalias() += f.Fu.transpose() * VxxFx;
    }
  }
  // Columns [B, B + C) of V'_xx Fu and Quu.
  template <int B, int C>
  void uColumns(const typename TrajectoryDerivatives<Model>::Knot& f, int t) {
    if constexpr (C > 0) {
      Knot& d = steps_[static_cast<std::size_t>(t)];
      auto VxxFu = VxxFu_.template middleCols<C>(B);
      VxxFu.noalias() = Vxx_[t + 1] * f.Fu.template middleCols<C>(B);
      auto Quu = d.Quu.template middleCols<C>(B);
      f.L.template luuColumns<B, C>(Quu);
      Quu.noalias() += f.Fu.transpose() * VxxFu;
    }
  }
  // K's columns of one half, then V_xx = Qxx + Qux^T K (before symmetrisation) on the same
  // columns: V_xx's columns need only K's.
  JETDDP_NOINLINE void valueHessianHalf(StepSubproblem<NU, NDX>& subproblem, int t, int half) {
    Knot& d = steps_[static_cast<std::size_t>(t)];
    if (half == 0)
      subproblem.template gains<0, NDX / 2>(d);
    else
      subproblem.template gains<NDX / 2, NDX - NDX / 2>(d);
    auto& Vxx = Vxx_[t];
    if (half == 0) {
      Vxx.template leftCols<NDX / 2>() = Qxx_.template leftCols<NDX / 2>();
      Vxx.template leftCols<NDX / 2>().noalias() +=
          d.Qux.transpose() * d.K.template leftCols<NDX / 2>();
    } else {
      Vxx.template rightCols<NDX - NDX / 2>() = Qxx_.template rightCols<NDX - NDX / 2>();
      Vxx.template rightCols<NDX - NDX / 2>().noalias() +=
          d.Qux.transpose() * d.K.template rightCols<NDX - NDX / 2>();
    }
  }

  // Knot t after its products: Qx, Qu, the second-order terms, mu, the step subproblem's k and,
  // kWhole, its K (otherwise K follows by halves: StepSubproblem::gains). False when the
  // subproblem fails (overflowed_ set when that is an overflow).
  // (kWhole also Qx; otherwise stateGradientAt computes it, on the second thread when teamed.)
  template <bool kWhole>
  bool stepAt(const ShootingProblem<Model>& problem,
              const TrajectoryDerivatives<Model>& derivatives,
              const std::vector<typename Traits::Control>& U, double mu,
              StepSubproblem<Traits::NU, Traits::NDX>& subproblem, int t) {
    const auto& f = derivatives.knot(t);
    Knot& d = steps_[static_cast<std::size_t>(t)];
    const auto& Vx_next = Vx_[t + 1];
    if constexpr (kWhole) formQx(f, t);
    d.Qu.noalias() = f.L.Lu + f.Fu.transpose().lazyProduct(Vx_next);
    if constexpr (DynamicsDerivatives<Model>::kSecondOrderAvailable) {
      if (derivatives.secondOrder())
        DynamicsDerivatives<Model>::contract(derivatives.tensor(t), Vx_next, Qxx_, d.Qux, d.Quu);
    }
    d.Quu.diagonal().array() += mu;
    const auto& u = U[static_cast<std::size_t>(t)];
    const bool solved = kWhole ? subproblem.solve(u, problem.lower, problem.upper, d)
                               : subproblem.step(u, problem.lower, problem.upper, d);
    if (!solved) {
      // Values beyond the double range make every Q_uu "not positive definite": no
      // regularisation helps, and the truth is the overflow (a time step too large, say).
      // Checked only here, on the way out: the loop itself stays as it was.
      overflowed_ = !d.Quu.allFinite() || !d.Qu.allFinite();
      return false;
    }
    return true;
  }

  // Knot t after V_xx's products: V_x, the symmetrised V_xx, mu and the gap. False on a
  // non-finite value (overflowed_ set).
  bool valueAt(const TrajectoryDerivatives<Model>& derivatives, double mu, bool feasible,
               bool exact_loss, int t) {
    formVx(exact_loss, t);
    symmetriseVxx(mu, t);
    if (!feasible) addGapToVx(derivatives, t);
    if (!Vx_[t].allFinite() || !Vxx_[t].allFinite()) {
      overflowed_ = true;
      return false;
    }
    return true;
  }
  // valueAt's three parts (the large-state loops also run them apart: valueGradientAt and the
  // two after it). V_x = Qx + K^T (Quu k + Qu + phi') + Qux^T k:
  void formVx(bool exact_loss, int t) {
    const Knot& d = steps_[static_cast<std::size_t>(t)];
    // The gradient of the step's model at k: Quu k + Qu, plus phi' on an exact loss's free
    // controls (zero on the free controls when the subproblem is solved exactly).
    Quuk_.noalias() = d.Quu * d.k + d.Qu;
    if (exact_loss) Quuk_ += d.loss_slope;
    Vx_[t].noalias() =
        Qx_ + d.K.transpose().lazyProduct(Quuk_) + d.Qux.transpose().lazyProduct(d.k);
  }
  // V_xx = Qxx + Qux^T K was formed before (K^T Quu K + K^T Qux + Qux^T K = Qux^T K, exactly,
  // because K is zero on the clamped controls and -Quu_FF^-1 Qux_F on the free ones, with the
  // same regularised Quu; with an exact loss, Quu + its curvature on the free controls).
  // Symmetrise: round-off in the products above would otherwise accumulate over N knots.
  void symmetriseVxx(double mu, int t) {
    auto& Vxx = Vxx_[t];
    Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
    Vxx.diagonal().array() += mu;
  }
  // V_x at the gap, + V_xx fbar (after the symmetrisation).
  void addGapToVx(const TrajectoryDerivatives<Model>& derivatives, int t) {
    Vx_[t].noalias() += Vxx_[t] * derivatives.gap(t);
  }
  // Qx = Lx + Fx^T V'_x.
  void formQx(const typename TrajectoryDerivatives<Model>::Knot& f, int t) {
    Qx_.noalias() = f.L.Lx + f.Fx.transpose().lazyProduct(Vx_[t + 1]);
  }

  // stepAt for the large-state loops, out of line (productsHalf says why); Qx apart from it.
  JETDDP_NOINLINE bool sharedStepAt(const ShootingProblem<Model>& problem,
                                    const TrajectoryDerivatives<Model>& derivatives,
                                    const std::vector<typename Traits::Control>& U, double mu,
                                    StepSubproblem<Traits::NU, Traits::NDX>& subproblem, int t) {
    return stepAt<false>(problem, derivatives, U, mu, subproblem, t);
  }
  // Qx, needed only by V_x, so beside the subproblem (the second thread's).
  JETDDP_NOINLINE void stateGradientAt(const TrajectoryDerivatives<Model>& derivatives, int t) {
    formQx(derivatives.knot(t), t);
  }
  // valueAt for the large-state loops in its three parts: V_x on the first thread while the
  // second symmetrises V_xx, then (with gaps) V_x at the gap. False on a non-finite value.
  JETDDP_NOINLINE bool valueGradientAt(bool exact_loss, int t) {
    formVx(exact_loss, t);
    return Vx_[t].allFinite();
  }
  JETDDP_NOINLINE bool symmetricValueHessianAt(double mu, int t) {
    symmetriseVxx(mu, t);
    return Vxx_[t].allFinite();
  }
  JETDDP_NOINLINE bool valueGradientAtGap(const TrajectoryDerivatives<Model>& derivatives, int t) {
    addGapToVx(derivatives, t);
    return Vx_[t].allFinite();
  }

#ifdef _OPENMP
  // run()'s loop for large states on two threads: each computes its half of the products, the
  // first the rest, barriers between (the file header). The same operations as the loop on one
  // thread, in the same order per entry: the same bits.
  bool runTeamed(const ShootingProblem<Model>& problem,
                 const TrajectoryDerivatives<Model>& derivatives,
                 const std::vector<typename Traits::Control>& U, double mu, bool feasible,
                 StepSubproblem<Traits::NU, Traits::NDX>& subproblem, bool exact_loss) {
    const int last = problem.knots - 1;
    bool ok = true, gradient = true, hessian = true;
    scanPatterns(derivatives.knot(last - 1), last - 1);
#pragma omp parallel num_threads(team_) shared(ok, gradient, hessian)
    {
      const int id = omp_get_thread_num();
      const bool alone = omp_get_num_threads() == 1;
      for (int t = last - 1; t >= 0; --t) {
        if (alone || id == 0) productsHalf(derivatives.knot(t), t, 0);
        if (alone || id == 1) productsHalf(derivatives.knot(t), t, 1);
#pragma omp barrier
        if (id == 0) ok = sharedStepAt(problem, derivatives, U, mu, subproblem, t);
        if (alone || id == 1) {
          stateGradientAt(derivatives, t);
          if (t > 0) scanPatterns(derivatives.knot(t - 1), t - 1);
        }
#pragma omp barrier
        if (!ok) break;
        if (alone || id == 0) valueHessianHalf(subproblem, t, 0);
        if (alone || id == 1) valueHessianHalf(subproblem, t, 1);
#pragma omp barrier
        if (id == 0) gradient = valueGradientAt(exact_loss, t);
        if (alone || id == 1) hessian = symmetricValueHessianAt(mu, t);
#pragma omp barrier
        if (!feasible) {
          if (id == 0) gradient = valueGradientAtGap(derivatives, t);
#pragma omp barrier
        }
        if (!gradient || !hessian) break;
      }
    }
    if (ok && (!gradient || !hessian)) overflowed_ = true;
    return ok && gradient && hessian;
  }
#endif

  int team_;  // threads of the products for large states (1 or 2)

  // out = a b, coefficient-based (small states: see kBlockedProducts).
  template <class Out, class A, class B>
  static void multiply(Out& out, const A& a, const B& b) {
    out = a.lazyProduct(b);
  }
  // out = c + a b; the lazy form stays one fused loop (measurably faster than two passes).
  template <class Out, class C, class A, class B>
  static void sumProduct(Out& out, const C& c, const A& a, const B& b) {
    out = c + a.lazyProduct(b);
  }

  std::vector<Knot> steps_;
  std::vector<typename Traits::Tangent> Vx_;
  std::vector<typename Traits::MatXX> Vxx_;
  typename Traits::Control Quuk_;
  typename Traits::Tangent Qx_;
  typename Traits::MatXX Qxx_, VxxFx_;
  typename Traits::MatXU VxxFu_;
  // Large states: the patterns of two knots (t % 2), and each half's sparse products.
  std::vector<JacobianPatterns<NDX, NU>> patterns_;
  std::vector<ColumnSparseProducts<NDX, NU>> sparse_;
  bool overflowed_ = false;
};

}  // namespace jetddp
