// The backward-pass subproblem with a kinked loss kept exact (losses/kinked_loss.hpp):
//
//   min_k  0.5 k^T H k + g^T k + phi(u + k)   s.t.  lo <= k <= hi       (N controls)
//
// H symmetric positive definite (Q_uu of the smooth cost, regularised), phi convex,
// separable, piecewise quadratic: L1 (a kink at the centre), SmoothL1 or Huber (a quadratic
// well). With phi = 0 it is the box QP of box_qp.hpp. The minimiser is exact: on every
// piece of phi the objective is a quadratic, so Newton's method lands on it once the pieces
// are identified.
//
// Method (projected Newton over pieces; Bertsekas 1982 for the box, with the kink as a
// third bound in the spirit of orthant-wise methods, Andrew and Gao 2007). Internally in
// y = u + k - z (the kink at y = 0), each iteration:
//  1. q = gradient of the quadratic. A control is *held* when it sits on a breakpoint (a
//     bound, the kink) and neither direction descends: at the kink -s <= q <= s, at the
//     lower bound q + phi'_+ >= 0, at the upper q + phi'_- <= 0. Every other control is
//     *free* on the piece it lies in, or the one it descends into from a breakpoint.
//  2. Newton on the free controls with held ones fixed and phi exact on each free piece:
//       (H + diag a)_FF y_F = -(g_y + H_FC y_C + c)_F      (phi' = a y + c on the piece).
//     A free control on the edge of its piece whose Newton step leaves the piece is held
//     for this step and the direction recomputed (otherwise the step need not descend).
//  3. Step y + t d, each free control clipped to its piece, t = 1, 1/2, ... by Armijo on the
//     true objective.
// Stops when every control's minimum-norm subgradient residual is below tolerance *
// (1 + |g|_inf + max s) (the optimum to round-off), or after max_iterations.
// The result keeps the free set, the curvature a and slope phi' of each free control's
// piece at the solution, and the Cholesky factor of (H + diag a)_FF, from which DDP takes
// its feedback gains (K_F = -(H + diag a)_FF^-1 Q_ux,F, K = 0 on held controls: a control
// at the kink stays exactly at the centre, u = z, through the forward pass).
// Fixed-size storage only: no allocation.
//
//   jetddp::KinkedQP<2> qp;
//   const auto& r = qp.solve(H, g, lo, hi, u, phi, warm_start);
//   if (r.ok()) step = r.x;
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "losses/kinked_loss.hpp"
#include "solvers/cholesky_solve.hpp"
#include "solvers/qp_result.hpp"

namespace jetddp {

// The statuses this QP reports: Converged, MaxIterations, NotPositiveDefinite, RoundOff
// (qp_result.hpp).
using KinkedQPStatus = QPStatus;

// The kinked QP's budget and line search.
struct KinkedQPOptions {
  int max_iterations = 100;  // projected-Newton steps at most
  double tolerance = 1e-12;  // relative to 1 + |g|_inf + max slope
  double armijo = 1e-4;      // the sufficient-decrease fraction
  int max_backtracks = 40;   // halvings of a step at most
};

// The kinked-loss step subproblem of the file header, N variables, buffers inside.
template <int N>
class KinkedQP {
 public:
  using Result = QPResult<N>;  // x: the step k; value: 0.5 k^T H k + g^T k + phi(u + k)

  // With these options.
  explicit KinkedQP(KinkedQPOptions options = {}) : options_(options) {}

  // The step of the file header's subproblem at u (its result is kept inside).
  const Result& solve(const QPMatrix<N>& H, const QPVector<N>& g, const QPVector<N>& lo,
                      const QPVector<N>& hi, const QPVector<N>& u, const KinkedLoss<N>& phi,
                      const QPVector<N>& warm_start) {
    Result& r = result_;
    // Shift to y = u + k - z: the kink at 0, the quadratic's linear term g - H (u - z).
    offset_ = u - phi.center;
    gy_.noalias() = g - H * offset_;
    lo_ = lo + offset_;
    hi_ = hi + offset_;
    box_lo_ = lo;
    box_hi_ = hi;
    y_ = (warm_start + offset_).cwiseMax(lo_).cwiseMin(hi_);
    const double scale = 1.0 + g.template lpNorm<Eigen::Infinity>() + phi.slope.maxCoeff();
    const double tolerance = options_.tolerance * scale;
    double value = objective(H, phi, y_);
    r.status = KinkedQPStatus::MaxIterations;
    for (r.iterations = 1; r.iterations <= options_.max_iterations; ++r.iterations) {
      q_.noalias() = gy_ + H * y_;
      r.residual = classify(phi, r);
      if (r.residual <= tolerance) {
        r.status = KinkedQPStatus::Converged;
        break;
      }
      if (!newtonDirection(H, r)) {
        r.status = KinkedQPStatus::NotPositiveDefinite;
        return finish(H, g, u, phi, r);
      }
      const double slope = d_.dot(grad_);
      if (!(slope < 0.0)) {
        r.status = KinkedQPStatus::RoundOff;
        break;
      }
      // Armijo along the clipped path: accept when F(y_t) <= F(y) + armijo grad . (y_t - y).
      double t = 1.0;
      bool accepted = false;
      for (int b = 0; b < options_.max_backtracks; ++b, t *= 0.5) {
        for (int i = 0; i < N; ++i)
          trial_[i] =
              r.free[i] ? std::min(std::max(y_[i] + t * d_[i], piece_lo_[i]), piece_hi_[i]) : y_[i];
        const double trial_value = objective(H, phi, trial_);
        if (trial_value <= value + options_.armijo * grad_.dot(trial_ - y_)) {
          y_ = trial_;
          value = trial_value;
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        r.status = KinkedQPStatus::RoundOff;
        break;
      }
    }
    if (r.iterations > options_.max_iterations) r.iterations = options_.max_iterations;
    return finish(H, g, u, phi, r);
  }

 private:
  // 0.5 y^T H y + g_y^T y + phi(y), up to the constant of the shift.
  double objective(const QPMatrix<N>& H, const KinkedLoss<N>& phi, const QPVector<N>& y) const {
    double sum = y.dot(gy_ + 0.5 * H * y);
    for (int i = 0; i < N; ++i) sum += phi.value(i, y[i]);
    return sum;
  }

  // Step 1: held / free, the piece of each free control (curvature, offset, interval) and
  // the gradient grad_ on it. Returns the largest residual.
  double classify(const KinkedLoss<N>& phi, Result& r) {
    double largest = 0.0;
    for (int i = 0; i < N; ++i) {
      const double y = y_[i];
      const double left = q_[i] + phi.slopeLeft(i, y), right = q_[i] + phi.slopeRight(i, y);
      const bool can_left = y > lo_[i], can_right = y < hi_[i];
      const bool go_right = can_right && right < 0.0;
      const bool go_left = can_left && left > 0.0;
      // Held only on a breakpoint: inside a piece a control is free even where its gradient
      // vanishes (it then keeps its feedback gain).
      r.free[i] = go_right || go_left || !(!can_left || !can_right || isBreakpoint(phi, i, y));
      grad_[i] = 0.0;
      if (!r.free[i]) continue;
      const auto piece = phi.piece(i, y, !go_left);
      curvature_[i] = piece.curvature;
      offset_piece_[i] = piece.offset;
      piece_lo_[i] = std::max(piece.lower, lo_[i]);
      piece_hi_[i] = std::min(piece.upper, hi_[i]);
      grad_[i] = go_left ? left : right;
      largest = std::max(largest, std::abs(grad_[i]));
    }
    return largest;
  }

  static bool isBreakpoint(const KinkedLoss<N>& phi, int i, double y) {
    return phi.slope[i] > 0.0 && (y == phi.width[i] || y == -phi.width[i]);
  }

  // Step 2: the Newton direction d_ on the free set; free controls on the edge of their
  // piece whose step would leave it are held instead. False when not positive definite.
  bool newtonDirection(const QPMatrix<N>& H, Result& r) {
    for (int pass = 0; pass <= N; ++pass) {
      indexFree(r);
      if (!factorFree(H, r)) return false;
      for (int j = 0; j < r.num_free; ++j) {
        const int i = r.free_index[j];
        double rhs = gy_[i] + offset_piece_[i];
        for (int c = 0; c < N; ++c)
          if (!r.free[c]) rhs += H(i, c) * y_[c];
        rhs_(j, 0) = rhs;
      }
      choleskySolveInPlace(r.factor, r.num_free, rhs_);
      d_.setZero();
      bool changed = false;
      for (int j = 0; j < r.num_free; ++j) {
        const int i = r.free_index[j];
        d_[i] = -rhs_(j, 0) - y_[i];
        const bool blocked =
            (d_[i] < 0.0 && y_[i] <= piece_lo_[i]) || (d_[i] > 0.0 && y_[i] >= piece_hi_[i]);
        if (blocked) {
          r.free[i] = false;
          grad_[i] = 0.0;
          changed = true;
        }
      }
      if (!changed) {
        for (int i = 0; i < N; ++i)
          if (!r.free[i]) d_[i] = 0.0;
        return true;
      }
    }
    return true;
  }

  void indexFree(Result& r) const {
    r.num_free = 0;
    for (int i = 0; i < N; ++i)
      if (r.free[i]) r.free_index[r.num_free++] = i;
  }

  bool factorFree(const QPMatrix<N>& H, Result& r) const {
    for (int a = 0; a < r.num_free; ++a)
      for (int b = 0; b < r.num_free; ++b) {
        const int i = r.free_index[a], c = r.free_index[b];
        r.factor(a, b) = H(i, c) + (a == b ? curvature_[i] : 0.0);
      }
    return choleskyFactorInPlace(r.factor, r.num_free);
  }

  // The step, the value and, on the final free set, curvature, slope and factor.
  const Result& finish(const QPMatrix<N>& H, const QPVector<N>& g, const QPVector<N>& u,
                       const KinkedLoss<N>& phi, Result& r) {
    q_.noalias() = gy_ + H * y_;
    classify(phi, r);
    indexFree(r);
    r.curvature.setZero();
    r.slope.setZero();
    for (int j = 0; j < r.num_free; ++j) {
      const int i = r.free_index[j];
      r.curvature[i] = curvature_[i];
      r.slope[i] = curvature_[i] * y_[i] + offset_piece_[i];
    }
    if (!factorFree(H, r) && r.status != KinkedQPStatus::NotPositiveDefinite)
      r.status = KinkedQPStatus::NotPositiveDefinite;
    // A held control at the kink (y = 0) gets k = -(u - z): u + k is the centre to round-off,
    // exactly 0.0 when z = 0.
    r.x = y_ - offset_;
    // A control on a bound gets the bound itself, not (lo + off) - off.
    for (int i = 0; i < N; ++i) {
      if (y_[i] <= lo_[i]) r.x[i] = box_lo_[i];
      if (y_[i] >= hi_[i]) r.x[i] = box_hi_[i];
    }
    r.value = r.x.dot(g + 0.5 * H * r.x) + phi.value(u + r.x);
    return r;
  }

  KinkedQPOptions options_;
  Result result_;
  QPVector<N> offset_, gy_, lo_, hi_, box_lo_, box_hi_, y_, q_, grad_, d_, trial_;
  QPVector<N> curvature_, offset_piece_, piece_lo_, piece_hi_;
  Eigen::Matrix<double, N, 1> rhs_;
};

}  // namespace jetddp
