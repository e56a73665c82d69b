// The backward-pass subproblem with a group-sparsity loss kept exact (losses/group_loss.hpp):
//
//   min_k  0.5 k^T H k + g^T k + sum_g lambda_g ||u_g + k_g - c_g||   s.t.  lo <= k <= hi
//
// H (N x N) positive definite, groups disjoint. In y = u + k - c the loss is sum lambda_g
// ||y_g||, a block-separable convex term, so block coordinate descent over the groups (and the
// ungrouped controls, each a block with only the box) converges to the minimiser (Tseng 2001,
// "Convergence of a block coordinate descent method for nondifferentiable minimization",
// JOTA 109). One block, the others fixed: min_z 0.5 z^T A z + b^T z + lambda ||z|| over its box
// (A = H_gg, b = the smooth gradient minus A y_g). Its solution is z = 0 exactly - the block
// soft-threshold - when 0 is in the box and
//   || r || <= lambda,   r_i = b_i, or min(b_i, 0) where 0 is the lower bound, max(b_i, 0)
//                         where it is the upper (the normal cone of the box at 0 absorbs the rest),
// and otherwise the minimiser of the smooth problem away from 0, found by projected gradient
// with backtracking.
// Method: projected Newton over the structure first (newton() below: zero groups and bounds
// held, Newton with the norm's curvature on the rest, entering groups along their residual,
// Armijo on the projected path; Bertsekas 1982, "Projected Newton methods for optimization
// problems with simple constraints", SIAM J. Control Optim. 20), from k = 0 or the warm start,
// whichever is lower. It settles nearly every instance in a few steps. Where it does not (its
// budget, or round-off), block coordinate descent goes on from its iterate: rounds of a few
// sweeps alternating with damped Newton steps on the free controls, until a sweep moves no
// block by more than `tolerance`.
// Measured (tests/solvers/group_qp_test.cpp): 600 random instances, n = 6, KKT residual
// <= 1e-7, 4.5 steps per solve; satellite-like instances (18 thrusters in 9 pairs, H of rank 6
// plus 1e-6 I) to 1e-8 from k = 0 and 1e-9 warm-started. The satellite's group lasso: 12-14 ms
// per iteration against 11 ms without the groups (bench/bench_satellite.cpp; block coordinate
// descent alone took 86 ms).
// Result: the step k; the free controls (in no zero group, at no bound) with the Cholesky factor
// of (H + C)_FF, C = lambda_g / ||y_g|| (I - y^_g y^_g^T) the loss's curvature on each moving
// group (the feedback gains K_F = -(H + C)_FF^-1 Q_ux,F); the loss's gradient on the free
// controls. Allocates nothing.
//
//   jetddp::GroupQP<18> qp;
//   const auto& r = qp.solve(Quu, Qu, lower - u, upper - u, u, loss, k_warm);
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "losses/group_loss.hpp"
#include "solvers/cholesky_solve.hpp"
#include "solvers/qp_result.hpp"

namespace jetddp {

// The group QP's budget.
struct GroupQPOptions {
  int max_block_iterations = 50;  // block-coordinate sweeps at most
  double tolerance = 1e-10;       // largest block change of a last sweep, relative to 1 + |y|_inf
};

// The group-lasso step subproblem of the file header, N variables, buffers inside.
template <int N>
class GroupQP {
 public:
  // With these options.
  explicit GroupQP(GroupQPOptions options = {}) : options_(options) {}

  // x: the step k; iterations: the sweeps; slope: the loss's gradient at u + k on the free
  // controls, 0 elsewhere; status Converged, MaxIterations (no sweep settled), NotFinite or
  // NotPositiveDefinite.
  using Result = QPResult<N>;

  // The step of the file header's subproblem at u (its result is kept inside).
  const Result& solve(const QPMatrix<N>& H, const QPVector<N>& g, const QPVector<N>& lo,
                      const QPVector<N>& hi, const QPVector<N>& u, const GroupLoss<N>& loss,
                      const QPVector<N>& warm_start) {
    Result& r = result_;
    r.status = QPStatus::MaxIterations;
    y0_ = u - loss.center;
    ylo_ = y0_ + lo;
    yhi_ = y0_ + hi;
    g_ = g;
    // Start from the warm start or from k = 0, whichever is lower: after a full DDP step the
    // zero groups sit at their centre and k = 0 keeps them there, where the last step would
    // move them off again.
    y_ = y0_.cwiseMax(ylo_).cwiseMin(yhi_);
    trial_ = (y0_ + warm_start).cwiseMax(ylo_).cwiseMin(yhi_);
    if (objective(H, loss, trial_) < objective(H, loss, y_)) y_ = trial_;
    grad_.noalias() = H * (y_ - y0_) + g;
    // Projected Newton (below) identifies the structure and lands on the minimiser in a few
    // steps on nearly every knot; where it stalls, block coordinate descent (which converges
    // for any instance) goes on from its iterate.
    r.iterations = 0;
    bool settled = newton(H, loss, r.iterations);
    for (int round = 0; round < kRounds && !settled; ++round) {
      for (int sweep = 0; sweep < kSweepsPerRound && !settled; ++sweep, ++r.iterations) {
        double change = 0.0;
        for (int i = 0; i < N; ++i) {  // the ungrouped controls: a clamped Newton step
          if (loss.group[i] >= 0) continue;
          if (!(H(i, i) > 0.0)) return failed(QPStatus::NotPositiveDefinite);
          const double b = grad_[i] - H(i, i) * y_[i];
          const double z = std::min(std::max(-b / H(i, i), ylo_[i]), yhi_[i]);
          change = std::max(change, move(H, i, z));
        }
        for (int k = 0; k < loss.num_groups; ++k) change = std::max(change, solveGroup(H, loss, k));
        if (!std::isfinite(change)) return failed(QPStatus::NotFinite);
        settled = change <= options_.tolerance * (1.0 + y_.cwiseAbs().maxCoeff());
      }
      if (settled) break;
      polish(H, loss);
    }
    // k = y - y0, with the bound itself where y sits on one (y0 + lo - y0 may miss lo by an
    // ulp, which would read as free) and -y0 on the zero groups (u + k = c exactly for c = 0).
    const QPVector<N> norms = groupNormsOfY(loss);
    for (int i = 0; i < N; ++i) {
      const int k = loss.group[i];
      r.x[i] = y_[i] <= ylo_[i]            ? lo[i]
               : y_[i] >= yhi_[i]          ? hi[i]
               : k >= 0 && norms[k] == 0.0 ? -y0_[i]
                                           : y_[i] - y0_[i];
    }
    return finishResult(H, loss, settled);
  }

 private:
  // Rounds of a few sweeps (enough to find the structure), each followed by a Newton polish.
  static constexpr int kRounds = 30;
  static constexpr int kSweepsPerRound = 4;

  // Projected Newton steps at most before block coordinate descent takes over.
  static constexpr int kNewtonIterations = 20;

  // Projected Newton over the structure (the kinked QP's method, kinked_qp.hpp, with a group's
  // zero as its breakpoint). Each iteration:
  //  1. Every moving group whose block minimiser, the others held, is 0 (the soft-threshold
  //     test of the file header) is set to 0: an exact block step, so the objective does not
  //     rise, and the only way an iterate reaches a group's kink exactly.
  //  2. Held: zero groups that pass the test, and controls on a bound whose gradient pushes
  //     outwards. Entering: zero groups that fail it. Free: the rest.
  //  3. Direction: Newton on the free controls, (H + C)_FF d = -(grad + loss slope)_F with C the
  //     loss's curvature; an entering group moves along -r (r its residual) to that line's
  //     minimiser, (|r| - lambda) / (r^ A r^) (the norm has no Hessian at 0).
  //  4. Step y + t d projected on the box, t = 1, 1/2, ... by Armijo on the true objective.
  // True (settled) once the largest optimality residual is below tolerance * (1 + |g|_inf +
  // max lambda); false when the budget runs out or no step descends (round-off).
  bool newton(const QPMatrix<N>& H, const GroupLoss<N>& loss, int& iterations) {
    double lambda_max = 0.0;
    for (int k = 0; k < loss.num_groups; ++k) lambda_max = std::max(lambda_max, loss.weight[k]);
    const double tolerance = options_.tolerance * (1.0 + g_.cwiseAbs().maxCoeff() + lambda_max);
    for (int it = 0; it < kNewtonIterations; ++it, ++iterations) {
      for (int k = 0; k < loss.num_groups; ++k) zeroGroupIfOptimal(H, loss, k);
      const QPVector<N> norms = groupNormsOfY(loss);
      // The total gradient t of every control in a moving group or in none.
      total_ = grad_;
      for (int i = 0; i < N; ++i) {
        const int k = loss.group[i];
        if (k >= 0 && norms[k] > 0.0) total_[i] += loss.weight[k] * y_[i] / norms[k];
      }
      double residual = 0.0;
      dir_.setZero();
      int m = 0;
      for (int i = 0; i < N; ++i) {
        const int k = loss.group[i];
        if (k >= 0 && norms[k] == 0.0) continue;  // zero groups: below
        const bool held =
            (y_[i] <= ylo_[i] && total_[i] >= 0.0) || (y_[i] >= yhi_[i] && total_[i] <= 0.0);
        if (held) continue;
        residual = std::max(residual, std::abs(total_[i]));
        index_[m] = i;
        b_[m++] = total_[i];
      }
      for (int k = 0; k < loss.num_groups; ++k) {
        if (norms[k] != 0.0) continue;
        const double excess = enteringDirection(H, loss, k);
        residual = std::max(residual, excess);
      }
      if (residual <= tolerance) return true;
      if (m > 0 && !newtonDirection(H, loss, norms, m)) return false;
      if (!lineSearch(H, loss, norms)) return false;
    }
    return false;
  }

  // Step 3 of newton() on the m controls of index_ (their total gradient in b_): Newton's
  // direction, recomputed without the controls on a bound that it would push outwards (their
  // projection would cut the step to a direction that need not descend; Bertsekas 1982).
  bool newtonDirection(const QPMatrix<N>& H, const GroupLoss<N>& loss, const QPVector<N>& norms,
                       int m) {
    for (;;) {
      curvatureMatrix(H, loss, norms, m, newton_);
      if (!choleskyFactorInPlace(newton_, m)) return false;
      QPVector<N> step = -b_;
      choleskySolveInPlace(newton_, m, step);
      int kept = 0;
      for (int a = 0; a < m; ++a) {
        const int i = index_[a];
        if ((y_[i] <= ylo_[i] && step[a] < 0.0) || (y_[i] >= yhi_[i] && step[a] > 0.0)) continue;
        index_[kept] = i;
        b_[kept] = b_[a];
        step[kept++] = step[a];
      }
      if (kept == m) {
        for (int a = 0; a < m; ++a) dir_[index_[a]] = step[a];
        return true;
      }
      m = kept;
      if (m == 0) return true;
    }
  }

  // Step 1 of newton(): group k to 0 when that is its block minimiser with the others held, or
  // merely lowers the objective: -grad_g.y_g + y_g^T A y_g / 2 - lambda |y_g| <= 0. Why the
  // second: a group whose optimum is 0 is not at 0 until an iterate lands there, and Newton's
  // steps on the norm's smooth part step over the kink from side to side instead.
  void zeroGroupIfOptimal(const QPMatrix<N>& H, const GroupLoss<N>& loss, int k) {
    double residual = 0.0, norm = 0.0, change = 0.0;
    for (int i = 0; i < N; ++i) {
      if (loss.group[i] != k) continue;
      if (ylo_[i] > 0.0 || yhi_[i] < 0.0) return;  // 0 outside the box
      double Ay = 0.0;
      for (int j = 0; j < N; ++j)
        if (loss.group[j] == k) Ay += H(i, j) * y_[j];
      residual += squaredResidualAtZero(i, grad_[i] - Ay);
      norm += y_[i] * y_[i];
      change += y_[i] * (0.5 * Ay - grad_[i]);
    }
    if (norm == 0.0) return;
    norm = std::sqrt(norm);
    if (std::sqrt(residual) > loss.weight[k] && change - loss.weight[k] * norm > 0.0) return;
    for (int i = 0; i < N; ++i)
      if (loss.group[i] == k) move(H, i, 0.0);
  }

  // r_i^2 at y_i = 0 for smooth gradient b (the box's normal cone at 0 absorbs b's outward part).
  double squaredResidualAtZero(int i, double b) const {
    if (ylo_[i] == 0.0) b = std::min(b, 0.0);
    if (yhi_[i] == 0.0) b = std::max(b, 0.0);
    return b * b;
  }

  // Step 3 of newton() for zero group k: its residual's excess |r| - lambda (<= 0: held), and,
  // when positive, its direction in dir_.
  double enteringDirection(const QPMatrix<N>& H, const GroupLoss<N>& loss, int k) {
    double r2 = 0.0;
    bool member = false;
    for (int i = 0; i < N; ++i) {
      if (loss.group[i] != k) continue;
      member = true;
      if (ylo_[i] > 0.0 || yhi_[i] < 0.0) return 0.0;  // cannot be at 0: never a zero group
      const double r = std::sqrt(squaredResidualAtZero(i, grad_[i]));
      dir_[i] = grad_[i] < 0.0 ? r : -r;  // -r_i
      r2 += r * r;
    }
    const double excess = member ? std::sqrt(r2) - loss.weight[k] : 0.0;
    if (excess <= 0.0) {
      for (int i = 0; i < N; ++i)
        if (loss.group[i] == k) dir_[i] = 0.0;
      return excess;
    }
    // Along unit direction e = -r / |r|: f(t e) = -t (|r| - lambda) + t^2 e^T A e / 2.
    double curvature = 0.0;
    for (int i = 0; i < N; ++i) {
      if (loss.group[i] != k) continue;
      for (int j = 0; j < N; ++j)
        if (loss.group[j] == k) curvature += dir_[i] * H(i, j) * dir_[j];
    }
    const double length = excess / std::max(curvature / r2, 1e-300) / std::sqrt(r2);
    for (int i = 0; i < N; ++i)
      if (loss.group[i] == k) dir_[i] *= length;
    return excess;
  }

  // Step 4 of newton(): y <- P(y + t dir_) with Armijo's test against the first-order change
  // of the true objective over the projected displacement.
  bool lineSearch(const QPMatrix<N>& H, const GroupLoss<N>& loss, const QPVector<N>& norms) {
    double t = 1.0;
    for (int backtrack = 0; backtrack < 40; ++backtrack, t *= 0.5) {
      trial_ = (y_ + t * dir_).cwiseMax(ylo_).cwiseMin(yhi_);
      // First-order change: total gradient on moving controls, s.d + lambda |d_g| on groups
      // entering from 0.
      double predicted = 0.0;
      QPVector<N> entering = QPVector<N>::Zero();
      for (int i = 0; i < N; ++i) {
        const double d = trial_[i] - y_[i];
        const int k = loss.group[i];
        if (k >= 0 && norms[k] == 0.0) {
          predicted += grad_[i] * d;
          entering[k] += d * d;
        } else {
          predicted += total_[i] * d;
        }
      }
      for (int k = 0; k < loss.num_groups; ++k)
        if (norms[k] == 0.0) predicted += loss.weight[k] * std::sqrt(entering[k]);
      if (!(predicted < 0.0)) return false;
      if (objectiveChange(H, loss, trial_ - y_) <= 1e-4 * predicted) {
        y_ = trial_;
        grad_.noalias() = H * (y_ - y0_) + g_;
        return true;
      }
    }
    return false;
  }

  // ||y_g|| per group.
  QPVector<N> groupNormsOfY(const GroupLoss<N>& loss) const {
    QPVector<N> squares = QPVector<N>::Zero();
    for (int i = 0; i < N; ++i)
      if (loss.group[i] >= 0) squares[loss.group[i]] += y_[i] * y_[i];
    return squares.cwiseSqrt();
  }
  // The subproblem's objective at y: 0.5 d^T H d + g^T d + sum lambda ||y_g||, d = y - y0.
  double objective(const QPMatrix<N>& H, const GroupLoss<N>& loss, const QPVector<N>& y) const {
    const QPVector<N> d = y - y0_;
    double v = 0.5 * d.dot(H * d) + g_.dot(d);
    QPVector<N> squares = QPVector<N>::Zero();
    for (int i = 0; i < N; ++i)
      if (loss.group[i] >= 0) squares[loss.group[i]] += y[i] * y[i];
    for (int k = 0; k < loss.num_groups; ++k) v += loss.weight[k] * std::sqrt(squares[k]);
    return v;
  }

  // f(y + d) - f(y) computed from d (not as a difference of two values, whose round-off, near
  // the minimiser, hides the change of a converging Newton step): grad.d + d^T H d / 2 +
  // sum lambda_g (|y_g + d_g| - |y_g|), the norms' difference as (d.(2y + d)) / (|y + d| + |y|).
  double objectiveChange(const QPMatrix<N>& H, const GroupLoss<N>& loss,
                         const QPVector<N>& d) const {
    double change = grad_.dot(d) + 0.5 * d.dot(H * d);
    QPVector<N> before = QPVector<N>::Zero(), after = QPVector<N>::Zero(),
                cross = QPVector<N>::Zero();
    for (int i = 0; i < N; ++i) {
      const int k = loss.group[i];
      if (k < 0) continue;
      before[k] += y_[i] * y_[i];
      after[k] += (y_[i] + d[i]) * (y_[i] + d[i]);
      cross[k] += d[i] * (2.0 * y_[i] + d[i]);
    }
    for (int k = 0; k < loss.num_groups; ++k) {
      const double sum = std::sqrt(after[k]) + std::sqrt(before[k]);
      if (sum > 0.0) change += loss.weight[k] * cross[k] / sum;
    }
    return change;
  }

  // Damped Newton steps on the free controls (in no zero group, at no bound), the others held,
  // each projected onto the box and accepted only when it lowers the objective.
  void polish(const QPMatrix<N>& H, const GroupLoss<N>& loss) {
    for (int it = 0; it < 30; ++it) {
      const QPVector<N> norms = groupNormsOfY(loss);
      int m = 0;
      double largest = 0.0;
      for (int i = 0; i < N; ++i) {
        const int k = loss.group[i];
        if ((k >= 0 && norms[k] == 0.0) || y_[i] <= ylo_[i] || y_[i] >= yhi_[i]) continue;
        index_[m] = i;
        b_[m] = grad_[i] + (k >= 0 ? loss.weight[k] * y_[i] / norms[k] : 0.0);
        largest = std::max(largest, std::abs(b_[m]));
        ++m;
      }
      if (m == 0 || largest <= 1e-14 * (1.0 + grad_.cwiseAbs().maxCoeff())) return;
      curvatureMatrix(H, loss, norms, m, newton_);
      if (!choleskyFactorInPlace(newton_, m)) return;
      Eigen::Matrix<double, N, 1> step = -b_;
      choleskySolveInPlace(newton_, m, step);
      const double f0 = objective(H, loss, y_);
      double alpha = 1.0;
      bool accepted = false;
      for (int backtrack = 0; backtrack < 40 && !accepted; ++backtrack, alpha *= 0.5) {
        trial_ = y_;
        for (int a = 0; a < m; ++a) {
          const int i = index_[a];
          trial_[i] = std::min(std::max(y_[i] + alpha * step[a], ylo_[i]), yhi_[i]);
        }
        accepted = objective(H, loss, trial_) < f0;
      }
      if (!accepted) return;
      y_ = trial_;
      grad_.noalias() = H * (y_ - y0_) + g_;
    }
  }

  // (H + C) on the m controls of index_: C = lambda / ||y_g|| (I - y^ y^T) within each group.
  void curvatureMatrix(const QPMatrix<N>& H, const GroupLoss<N>& loss, const QPVector<N>& norms,
                       int m, QPMatrix<N>& out) const {
    for (int a = 0; a < m; ++a) {
      const int i = index_[a];
      for (int c = 0; c < m; ++c) {
        const int j = index_[c];
        double v = H(i, j);
        const int k = loss.group[i];
        if (k >= 0 && k == loss.group[j]) {
          const double n = norms[k];
          v += loss.weight[k] / n * ((i == j ? 1.0 : 0.0) - y_[i] * y_[j] / (n * n));
        }
        out(a, c) = v;
      }
    }
  }

  // Sets y_i = z, updating the smooth gradient; returns |change|.
  double move(const QPMatrix<N>& H, int i, double z) {
    const double d = z - y_[i];
    if (d == 0.0) return 0.0;
    y_[i] = z;
    grad_ += H.col(i) * d;
    return std::abs(d);
  }

  // One group's block: the soft-threshold test, else projected gradient away from 0.
  double solveGroup(const QPMatrix<N>& H, const GroupLoss<N>& loss, int k) {
    const double lambda = loss.weight[k];
    int m = 0;
    for (int i = 0; i < N; ++i)
      if (loss.group[i] == k) index_[m++] = i;
    if (m == 0) return 0.0;
    // b = gradient of the smooth part without the block's own quadratic: grad - A y.
    bool zero_in_box = true;
    double residual = 0.0;
    for (int a = 0; a < m; ++a) {
      const int i = index_[a];
      double b = grad_[i];
      for (int c = 0; c < m; ++c) b -= H(i, index_[c]) * y_[index_[c]];
      b_[a] = b;
      zero_in_box = zero_in_box && ylo_[i] <= 0.0 && yhi_[i] >= 0.0;
      double ri = b;
      if (ylo_[i] == 0.0) ri = std::min(b, 0.0);
      if (yhi_[i] == 0.0) ri = std::max(b, 0.0);
      residual += ri * ri;
    }
    double change = 0.0;
    if (zero_in_box && std::sqrt(residual) <= lambda) {
      for (int a = 0; a < m; ++a) change = std::max(change, move(H, index_[a], 0.0));
      return change;
    }
    // f(z) = 0.5 z^T A z + b^T z + lambda |z|, minimised over the block's box from its current
    // value (or, from 0, a small step along the descent direction -r).
    for (int a = 0; a < m; ++a) z_[a] = y_[index_[a]];
    if (blockNorm(z_, m) == 0.0)
      for (int a = 0; a < m; ++a) z_[a] = clampBlock(a, -1e-3 * b_[a] / (1.0 + std::abs(b_[a])));
    double step = 1.0 / (blockScale(H, m) + lambda / std::max(blockNorm(z_, m), 1e-300));
    double f = blockValue(H, lambda, z_, m);
    for (int it = 0; it < options_.max_block_iterations; ++it) {
      const double norm = blockNorm(z_, m);
      for (int a = 0; a < m; ++a) {
        double ga = b_[a] + (norm > 0.0 ? lambda * z_[a] / norm : 0.0);
        for (int c = 0; c < m; ++c) ga += H(index_[a], index_[c]) * z_[c];
        gz_[a] = ga;
      }
      double f_new = 0.0, moved = 0.0;
      for (int backtrack = 0; backtrack < 60; ++backtrack) {
        double model = f;
        moved = 0.0;
        for (int a = 0; a < m; ++a) {
          trial_[a] = clampBlock(a, z_[a] - step * gz_[a]);
          const double d = trial_[a] - z_[a];
          model += gz_[a] * d + 0.5 / step * d * d;
          moved = std::max(moved, std::abs(d));
        }
        f_new = blockValue(H, lambda, trial_, m);
        if (f_new <= model + 1e-15 * std::abs(f)) break;
        step *= 0.5;
      }
      for (int a = 0; a < m; ++a) z_[a] = trial_[a];
      f = f_new;
      if (moved <= 1e-15 * (1.0 + blockNorm(z_, m))) break;
      step *= 2.0;  // let the step grow back after a backtrack
    }
    for (int a = 0; a < m; ++a) change = std::max(change, move(H, index_[a], z_[a]));
    return change;
  }

  double clampBlock(int a, double v) const {
    const int i = index_[a];
    return std::min(std::max(v, ylo_[i]), yhi_[i]);
  }
  static double blockNorm(const QPVector<N>& z, int m) { return z.head(m).norm(); }
  double blockScale(const QPMatrix<N>& H, int m) const {
    double s = 0.0;  // the infinity norm of A: an upper bound of its largest eigenvalue
    for (int a = 0; a < m; ++a) {
      double row = 0.0;
      for (int c = 0; c < m; ++c) row += std::abs(H(index_[a], index_[c]));
      s = std::max(s, row);
    }
    return s;
  }
  double blockValue(const QPMatrix<N>& H, double lambda, const QPVector<N>& z, int m) const {
    double v = lambda * blockNorm(z, m);
    for (int a = 0; a < m; ++a) {
      double Az = 0.0;
      for (int c = 0; c < m; ++c) Az += H(index_[a], index_[c]) * z[c];
      v += 0.5 * z[a] * Az + b_[a] * z[a];
    }
    return v;
  }

  // Free set, the loss's gradient and curvature on it, and the factor of (H + C)_FF.
  const Result& failed(QPStatus status) {
    result_.status = status;
    return result_;
  }

  const Result& finishResult(const QPMatrix<N>& H, const GroupLoss<N>& loss, bool settled) {
    Result& r = result_;
    const QPVector<N> norms = groupNormsOfY(loss);
    r.num_free = 0;
    r.slope.setZero();
    for (int i = 0; i < N; ++i) {
      const int k = loss.group[i];
      const bool zero_group = k >= 0 && norms[k] == 0.0;
      const bool at_bound = y_[i] <= ylo_[i] || y_[i] >= yhi_[i];
      r.free[i] = !zero_group && !at_bound;
      if (!r.free[i]) continue;
      index_[r.num_free] = i;
      r.free_index[r.num_free++] = i;
      if (k >= 0) r.slope[i] = loss.weight[k] * y_[i] / norms[k];
    }
    curvatureMatrix(H, loss, norms, r.num_free, r.factor);
    r.status = !r.x.allFinite()                               ? QPStatus::NotFinite
               : !choleskyFactorInPlace(r.factor, r.num_free) ? QPStatus::NotPositiveDefinite
               : settled                                      ? QPStatus::Converged
                                                              : QPStatus::MaxIterations;
    return r;
  }

  GroupQPOptions options_;
  Result result_;
  QPVector<N> y0_, ylo_, yhi_, y_, g_, grad_, b_, z_, gz_, trial_, total_, dir_;
  QPMatrix<N> newton_;
  Eigen::Matrix<int, N, 1> index_;
};

}  // namespace jetddp
