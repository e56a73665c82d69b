// Box-constrained quadratic programme by projected Newton (Tassa, Mansard, Todorov 2014).
//
//   min_x  0.5 x^T H x + g^T x    s.t.  lo <= x <= hi        (N variables, H symmetric)
//
// Each iteration: the gradient q = g + H x; a variable is clamped when it sits on a bound
// and the gradient pushes outwards (x_i = lo_i and q_i > 0, or x_i = hi_i and q_i < 0), free
// otherwise. Newton step on the free variables with the clamped ones fixed,
//   x_F <- -H_FF^-1 (g_F + H_FC x_C),
// then a projected Armijo backtracking line search along that direction. Converges when the
// free gradient is below gradient_tolerance (checked from the second iteration on, so at
// least one Newton step is always taken), or the relative improvement below
// improvement_tolerance, or when every variable is clamped.
// lo == hi fixes a variable; infinite bounds leave it free. A positive semidefinite H is
// handled by the caller's floor/regularisation: a free block that is not positive definite
// returns NotPositiveDefinite (DDP then raises its regularisation).
// The result keeps the free set and the Cholesky factor of H_FF, from which DDP takes its
// feedback gains (K_F = -H_FF^-1 Q_ux,F, K_C = 0). All storage is fixed-size: no allocation.
//
//   jetddp::BoxQP<2> qp;
//   const auto& r = qp.solve(H, g, lo, hi, warm_start);
//   if (r.ok()) use(r.x);
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "solvers/cholesky_solve.hpp"
#include "solvers/qp_result.hpp"

namespace jetddp {

// The statuses this QP reports: Converged, AllClamped, MaxIterations, NotPositiveDefinite,
// NoDescent, StepTooSmall (qp_result.hpp).
using BoxQPStatus = QPStatus;

// The box QP's budget and tolerances.
struct BoxQPOptions {
  int max_iterations = 100;             // Newton steps at most
  double gradient_tolerance = 1e-8;     // the free gradient's norm that stops it
  double improvement_tolerance = 1e-8;  // ... or this relative improvement
  double step_decrease = 0.6;           // the line search's factor
  double min_step = 1e-22;              // the shortest step it tries
  double armijo = 0.1;                  // the sufficient-decrease fraction
};

// The projected-Newton box QP of the file header, N variables, buffers inside.
template <int N>
class BoxQP {
 public:
  // What solve returns.
  using Result = QPResult<N>;

  // With these options.
  explicit BoxQP(BoxQPOptions options = {}) : options_(options) {}

  // Solves from `warm_start` (projected onto the box first). The returned reference stays
  // valid until the next call.
  const Result& solve(const QPMatrix<N>& H, const QPVector<N>& g, const QPVector<N>& lo,
                      const QPVector<N>& hi, const QPVector<N>& warm_start) {
    Result& r = result_;
    r.x = warm_start.cwiseMax(lo).cwiseMin(hi);
    r.value = r.x.dot(g + 0.5 * H * r.x);
    r.iterations = 0;
    r.status = BoxQPStatus::MaxIterations;
    Eigen::Matrix<bool, N, 1> clamped_old;
    clamped_old.setConstant(false);
    bool factored = false;
    double old_value = r.value;

    for (int iter = 0; iter < options_.max_iterations; ++iter) {
      r.iterations = iter + 1;
      if (iter > 0 && old_value - r.value < options_.improvement_tolerance * std::abs(old_value)) {
        r.status = BoxQPStatus::Converged;
        return r;
      }
      old_value = r.value;
      grad_.noalias() = g + H * r.x;

      // Active set: on a bound with the gradient pointing out of the box.
      Eigen::Matrix<bool, N, 1> clamped;
      bool all_clamped = true, changed = !factored;
      for (int i = 0; i < N; ++i) {
        clamped[i] = (r.x[i] <= lo[i] && grad_[i] > 0.0) || (r.x[i] >= hi[i] && grad_[i] < 0.0);
        all_clamped = all_clamped && clamped[i];
        changed = changed || clamped[i] != clamped_old[i];
      }
      setFreeSet(r, clamped);
      if (all_clamped) {
        r.status = BoxQPStatus::AllClamped;
        return r;
      }
      // Refactorise only when the free set changed.
      if (changed) {
        gatherFreeBlock(H, r);
        if (!choleskyFactorInPlace(r.factor, r.num_free)) {
          r.status = BoxQPStatus::NotPositiveDefinite;
          return r;
        }
        factored = true;
      }
      clamped_old = clamped;

      double free_gradient2 = 0.0;
      for (int j = 0; j < r.num_free; ++j)
        free_gradient2 += grad_[r.free_index[j]] * grad_[r.free_index[j]];
      // Not before the first Newton step: a warm start with a small gradient may still be far
      // from the minimiser when H is ill-conditioned, and one step makes it exact.
      if (iter > 0 && std::sqrt(free_gradient2) < options_.gradient_tolerance) {
        r.status = BoxQPStatus::Converged;
        return r;
      }

      // Newton direction on the free set with the clamped variables held:
      // x_F* = -H_FF^-1 (g + H x_C)_F, search = x* - x on F, 0 on C.
      for (int i = 0; i < N; ++i) x_clamped_[i] = clamped[i] ? r.x[i] : 0.0;
      grad_clamped_.noalias() = g + H * x_clamped_;
      for (int j = 0; j < r.num_free; ++j) rhs_(j, 0) = grad_clamped_[r.free_index[j]];
      choleskySolveInPlace(r.factor, r.num_free, rhs_);
      search_.setZero();
      for (int j = 0; j < r.num_free; ++j) {
        const int i = r.free_index[j];
        search_[i] = -rhs_(j, 0) - r.x[i];
      }
      const double slope = search_.dot(grad_);
      if (slope >= 0.0) {
        // No descent left: optimal when the free gradient vanishes (the Newton point is x).
        r.status = std::sqrt(free_gradient2) < options_.gradient_tolerance ? BoxQPStatus::Converged
                                                                           : BoxQPStatus::NoDescent;
        return r;
      }

      // Projected Armijo backtracking.
      double step = 1.0;
      candidate_ = (r.x + step * search_).cwiseMax(lo).cwiseMin(hi);
      double value = candidate_.dot(g + 0.5 * H * candidate_);
      while ((value - old_value) / (step * slope) < options_.armijo) {
        step *= options_.step_decrease;
        if (step < options_.min_step) {
          r.status = BoxQPStatus::StepTooSmall;
          return r;
        }
        candidate_ = (r.x + step * search_).cwiseMax(lo).cwiseMin(hi);
        value = candidate_.dot(g + 0.5 * H * candidate_);
      }
      r.x = candidate_;
      r.value = value;
    }
    return r;
  }

 private:
  static void setFreeSet(Result& r, const Eigen::Matrix<bool, N, 1>& clamped) {
    r.num_free = 0;
    for (int i = 0; i < N; ++i) {
      r.free[i] = !clamped[i];
      if (!clamped[i]) r.free_index[r.num_free++] = i;
    }
  }

  static void gatherFreeBlock(const QPMatrix<N>& H, Result& r) {
    for (int a = 0; a < r.num_free; ++a)
      for (int b = 0; b < r.num_free; ++b) r.factor(a, b) = H(r.free_index[a], r.free_index[b]);
  }

  BoxQPOptions options_;
  Result result_;
  QPVector<N> grad_, x_clamped_, grad_clamped_, search_, candidate_;
  Eigen::Matrix<double, N, 1> rhs_;
};

}  // namespace jetddp
