// The support polish: the last steps of a sparse solve with a kinked loss kept exact, taken by
// projected Newton over the pieces of the loss in the space of the whole control trajectory
// rather than knot by knot. At the trajectory (X, U), with the dynamics linearised
// (dx_{t+1} = Fx dx_t + Fu du_t, dx_0 = 0) and the smooth cost's quadratic model l_t, it
// solves
//
//   min_du  M(du) = sum_t l_t(dx_t, du_t) + l_N(dx_N) + phi(u + du) + mu/2 |du|^2
//           s.t. lower <= u + du <= upper                         (N - 1 knots, NU controls)
//
// (phi: the stage's kinked loss, losses/kinked_loss.hpp), then takes u + du if the true cost
// falls by at least a tenth of what M predicts, raising mu tenfold if not (DdpSolver).
// Why: near a sparse optimum DDP's step is a linear policy k + K dx fixed to the pieces each
// knot's subproblem chose; the ramps at the ends of the cart-pole's bursts must move together
// (the terminal cost couples them, rank NX over all N NU controls) and each control's feedback
// carries it across or onto breakpoints its own subproblem did not plan for, so the line
// search cuts the step to 1/32-1/256 and the last zeros take a hundred iterations. Here the
// pieces are chosen for the whole trajectory at once, on the exact model.
//
// Inner method (Bertsekas 1982, projected Newton, with the loss's breakpoints as bounds, as in
// kinked_qp.hpp): from du = 0, each inner iteration
//  1. the gradient q of the smooth part of M by the adjoint recursion
//       lambda_N = Lx_N + Lxx_N dx_N,  q_t = Lu + Lux dx + (Luu + mu) du + Fu' lambda_{t+1},
//       lambda_t = Lx + Lxx dx + Lux' du + Fx' lambda_{t+1};
//  2. a control on a breakpoint (a kink, a well's edge, a bound) is held when neither side
//     descends (q + phi'_+ >= 0 and q + phi'_- <= 0; a bound closes its side); every other
//     control is free on the piece it lies in or descends into, with curvature a and the full
//     gradient g = q + phi' there; stop when max |g| over the free controls (the minimum-norm
//     subgradient) is below 1e-10 (1 + max |q| + max slope);
//  3. the Newton direction p on the free controls, held ones fixed: the Riccati recursion of
//     min 0.5 p'(H + diag a) p + g'p (H: M's Hessian, never formed), V_N = (0, Lxx_N); a
//     plain one with a mask, not backward_pass.hpp's, whose per-knot subproblems would choose
//     the pieces again knot by knot (what step 2 decides for the whole trajectory);
//  4. du <- P(du + s p), P clipping each free control to its piece (and bounds), s = 1, 1/2,
//     ... by Armijo on M, which the linear rollout evaluates exactly.
// Every buffer is made once here; polish steps allocate nothing.
//
//   jetddp::SupportPolish<Model> polish(problem.knots);
//   double predicted;
//   if (polish.solve(problem, derivatives, traj.U, stage.phi, true, mu, predicted))
//     polish.rollout(problem, derivatives, traj, stage.phi, trial);  // then the true cost
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/shooting_problem.hpp"
#include "losses/kinked_loss.hpp"
#include "solvers/trajectory_derivatives.hpp"

namespace jetddp {

// The trajectory-wide kinked QP of the file header, its per-knot buffers made once.
template <class Model>
class SupportPolish {
 public:
  using Traits = ModelTraits<Model>;              // the model's sizes and types
  static constexpr int NU = Traits::NU;           // controls
  static constexpr int NDX = Traits::NDX;         // state tangent dimension
  using Control = typename Traits::Control;       // u (NU)
  using Tangent = Eigen::Matrix<double, NDX, 1>;  // dx (NDX)

  // Buffers for a problem of this many knots.
  explicit SupportPolish(int knots)
      : w_(static_cast<std::size_t>(knots - 1), Control::Zero()),
        trial_(w_),
        p_(w_),
        g_(w_),
        a_(w_),
        lo_(w_),
        hi_(w_),
        k_(w_),
        K_(w_.size(), Eigen::Matrix<double, NU, NDX>::Zero()),
        held_(w_.size(), Eigen::Matrix<bool, NU, 1>::Constant(false)),
        dx_(static_cast<std::size_t>(knots), Tangent::Zero()) {}

  // Solves the file header's problem at controls U; false when it finds no descent (the
  // controls are optimal for M to its tolerance, or a Q_uu is not positive definite).
  // `predicted`: M(0) - M(du) without the mu term, the decrease the model promises.
  bool solve(const ShootingProblem<Model>& problem, const TrajectoryDerivatives<Model>& d,
             const std::vector<Control>& U, const KinkedLoss<NU>& phi, bool bounded, double mu,
             double& predicted) {
    mu_ = mu;
    complete_ = true;
    bounded_ = bounded && problem.has_bounds;
    std::copy(U.begin(), U.end(), w_.begin());
    const double start = objective(d, U, phi, w_);
    double value = start;
    int stalled = 0;
    for (int iter = 0;; ++iter) {
      if (iter == kMaxInner) {
        complete_ = false;
        break;
      }
      const double residual = classify(problem, d, U, phi);
      if (residual <= kTolerance * scale_) break;
      // A free control on the edge of its piece whose Newton step leaves the piece is held
      // and the direction recomputed (else the step need not descend; kinked_qp.hpp).
      bool direction = false;
      for (int pass = 0; pass < kEdgePasses && !direction; ++pass) {
        if (!newtonDirection(problem, d)) return false;
        direction = !holdLeavingEdges();
      }
      if (!direction) break;
      // The full projected step when Armijo takes it (it may change many pieces at once);
      // else the step to the first breakpoint on the way, on which M is a convex quadratic
      // falling all the way (p is its Newton direction there).
      double slope_sum = 0.0;
      for (std::size_t t = 0; t < w_.size(); ++t) {
        trial_[t] = (w_[t] + p_[t]).cwiseMax(lo_[t]).cwiseMin(hi_[t]);
        slope_sum += g_[t].dot(trial_[t] - w_[t]);
      }
      double v = slope_sum < 0.0 ? objective(d, U, phi, trial_) : INFINITY;
      const bool full = v <= value + kArmijo * slope_sum;
      if (!full) {
        if (!stepToFirstBreakpoint()) break;
        v = objective(d, U, phi, trial_);
        // A control within round-off of its piece's end gives a step of round-off size that
        // only sets it on the end: taken, so that the next iteration sees it there.
        if (!(v <= value + kRoundOff * std::max(1.0, std::abs(value)))) break;
      }
      // Full steps of round-off size only (a control held against its own descent, whose
      // residual no Newton step on the others reduces): as good as this model gets. A step to
      // a breakpoint is progress however small: it sets a control on a new piece's end.
      stalled = full && value - v <= kRoundOff * std::max(1.0, std::abs(value)) ? stalled + 1 : 0;
      value = v;
      std::swap(w_, trial_);
      if (stalled >= kStallSteps) break;
    }
    double prox = 0.0;
    for (std::size_t t = 0; t < w_.size(); ++t) prox += (w_[t] - U[t]).squaredNorm();
    predicted = start - value + 0.5 * mu_ * prox;
    return start - value > 0.0;
  }

  // Whether the last solve() ended on its own test (M minimised to its tolerance, no descent
  // direction, or round-off steps only), not at its limit of kMaxInner inner iterations: only
  // then does a polish step that changed no control, or a model that promises nothing, say the
  // pattern has settled (truncated, the inner steps to the first breakpoint may promise 1e-12).
  bool complete() const { return complete_; }

  // Rolls the last solve()'s controls out from x0 into `trial` in closed loop around the
  // linear model's prediction: u_t = w_t + K_t (x_t - X_t - dx_t), clipped to the piece w_t
  // lies on, with K the gains of M's Riccati pass at w (zero for a held control). Why not the
  // open-loop w: on an unstable model (the quadrotor) the true states drift from the linear
  // prediction and the true cost meets M only at a large mu (the polish then alternated
  // accepted steps at mu 1e-3 with rejected ones at 1e-4); the feedback keeps the states near
  // the prediction, and the clipping keeps each control on the piece the polish chose (a
  // held zero stays exactly zero). On a linear model this is the open-loop w exactly.
  void rollout(const ShootingProblem<Model>& problem, const TrajectoryDerivatives<Model>& d,
               const typename ShootingProblem<Model>::TrajectoryType& traj,
               const KinkedLoss<NU>& phi, typename ShootingProblem<Model>::TrajectoryType& trial) {
    using Space = typename Traits::StateSpace;
    classify(problem, d, traj.U, phi);
    const bool gains = newtonDirection(problem, d);
    const int last = problem.knots - 1;
    trial.X[0] = problem.x0;
    for (int t = 0; t < last; ++t) {
      const std::size_t s = static_cast<std::size_t>(t);
      Control u = w_[s];
      if (gains) {
        const Tangent e = Space::difference(traj.X[s], trial.X[s]) - dx_[s];
        u = (u + K_[s] * e).cwiseMax(lo_[s]).cwiseMin(hi_[s]);
      }
      trial.U[s] = u;
      trial.X[s + 1] = problem.model.step(trial.X[s], u, problem.dt);
    }
  }

 private:
  static constexpr int kMaxInner = 50;
  static constexpr double kTolerance = 1e-10;
  static constexpr double kArmijo = 1e-4;
  static constexpr int kEdgePasses = 8;
  static constexpr double kRoundOff = 1e-15;
  static constexpr int kStallSteps = 3;

  // M(W - U) by the linear rollout.
  double objective(const TrajectoryDerivatives<Model>& d, const std::vector<Control>& U,
                   const KinkedLoss<NU>& phi, const std::vector<Control>& W) const {
    Tangent dx = Tangent::Zero();
    double m = 0.0;
    for (std::size_t t = 0; t < W.size(); ++t) {
      const auto& k = d.knot(static_cast<int>(t));
      const auto& L = k.L;
      const Control v = W[t] - U[t];
      m += L.Lx.dot(dx) + L.Lu.dot(v) + 0.5 * dx.dot(L.Lxx * dx) + v.dot(L.lux() * dx) +
           0.5 * v.dot(L.luu() * v) + 0.5 * mu_ * v.squaredNorm() + phi.value(W[t]);
      dx = k.Fx * dx + k.Fu * v;
    }
    const auto& T = d.terminal();
    return m + T.Lx.dot(dx) + 0.5 * dx.dot(T.Lxx * dx);
  }

  // Step 1 and 2 at the iterate W: the gradient, the held set, each free control's piece
  // [lo_, hi_] (in u), curvature a_ and gradient g_; returns the largest free |g|.
  double classify(const ShootingProblem<Model>& problem, const TrajectoryDerivatives<Model>& d,
                  const std::vector<Control>& U, const KinkedLoss<NU>& phi) {
    const int last = problem.knots - 1;
    dx_[0].setZero();
    for (int t = 0; t < last; ++t)
      dx_[t + 1] = d.knot(t).Fx * dx_[t] + d.knot(t).Fu * (w_[static_cast<std::size_t>(t)] -
                                                           U[static_cast<std::size_t>(t)]);
    Tangent lambda = d.terminal().Lx + d.terminal().Lxx * dx_[last];
    double residual = 0.0, qmax = 0.0;
    for (int t = last - 1; t >= 0; --t) {
      const std::size_t s = static_cast<std::size_t>(t);
      const auto& k = d.knot(t);
      const Control du = w_[s] - U[s];
      const auto& Lux = k.L.lux();  // made dense once (a reference where the knot keeps it whole)
      const Control q =
          k.L.Lu + Lux * dx_[s] + k.L.luu() * du + mu_ * du + k.Fu.transpose() * lambda;
      lambda = k.L.Lx + k.L.Lxx * dx_[s] + Lux.transpose() * du + k.Fx.transpose() * lambda;
      for (int i = 0; i < NU; ++i) {
        const double w = w_[s][i], y = w - phi.center[i];
        const bool at_lower = bounded_ && w <= problem.lower[i];
        const bool at_upper = bounded_ && w >= problem.upper[i];
        const bool on_break = phi.onBreakpoint(i, w);
        const double right = q[i] + phi.slopeRight(i, y), left = q[i] + phi.slopeLeft(i, y);
        qmax = std::max(qmax, std::abs(q[i]));
        bool hold = false, to_right = true;
        if (at_lower || at_upper || on_break) {
          const bool right_descends = !at_upper && right < 0.0;
          const bool left_descends = !at_lower && left > 0.0;
          hold = !right_descends && !left_descends;
          to_right = right_descends && (!left_descends || -right >= left);
        } else {
          to_right = true;  // inside a piece: either side sees the same piece
        }
        held_[s][i] = hold;
        if (hold) {
          lo_[s][i] = hi_[s][i] = w;
          a_[s][i] = 0.0;
          g_[s][i] = 0.0;
          continue;
        }
        const auto piece = phi.piece(i, y, to_right);
        double lo = phi.slope[i] == 0.0 ? -INFINITY : phi.center[i] + piece.lower;
        double hi = phi.slope[i] == 0.0 ? INFINITY : phi.center[i] + piece.upper;
        // On a breakpoint, the side it moves to only (the other belongs to another piece).
        if (on_break) (to_right ? lo : hi) = w;
        if (bounded_) {
          lo = std::max(lo, problem.lower[i]);
          hi = std::min(hi, problem.upper[i]);
        }
        lo_[s][i] = lo;
        hi_[s][i] = hi;
        a_[s][i] = piece.curvature;
        g_[s][i] = q[i] + piece.curvature * y + piece.offset;
        residual = std::max(residual, std::abs(g_[s][i]));
      }
    }
    scale_ = 1.0 + qmax + phi.slope.maxCoeff();
    return residual;
  }

  // Holds every free control on an edge of its piece whose direction leaves it; true if any.
  bool holdLeavingEdges() {
    bool any = false;
    for (std::size_t t = 0; t < w_.size(); ++t)
      for (int i = 0; i < NU; ++i) {
        if (held_[t][i]) continue;
        const double w = w_[t][i], p = p_[t][i];
        if ((p < 0.0 && w <= lo_[t][i]) || (p > 0.0 && w >= hi_[t][i])) {
          held_[t][i] = true;
          lo_[t][i] = hi_[t][i] = w;
          a_[t][i] = g_[t][i] = 0.0;
          any = true;
        }
      }
    return any;
  }

  // trial_ = W + s p with s the largest step (<= 1) that keeps every control on its piece,
  // the controls that reach their piece's end set exactly on it; false when s is 0.
  bool stepToFirstBreakpoint() {
    double s = 1.0;
    for (std::size_t t = 0; t < w_.size(); ++t)
      for (int i = 0; i < NU; ++i) {
        const double p = p_[t][i];
        if (p > 0.0) s = std::min(s, (hi_[t][i] - w_[t][i]) / p);
        if (p < 0.0) s = std::min(s, (lo_[t][i] - w_[t][i]) / p);
      }
    if (!(s > 0.0)) return false;
    for (std::size_t t = 0; t < w_.size(); ++t)
      for (int i = 0; i < NU; ++i) {
        const double p = p_[t][i], w = w_[t][i] + s * p;
        const double lo = lo_[t][i], hi = hi_[t][i];
        // A control whose own step to its end is within round-off of s lands on the end.
        if (p > 0.0 && (hi - w_[t][i]) / p <= s * (1.0 + 1e-12))
          trial_[t][i] = hi;
        else if (p < 0.0 && (lo - w_[t][i]) / p <= s * (1.0 + 1e-12))
          trial_[t][i] = lo;
        else
          trial_[t][i] = std::min(std::max(w, lo), hi);
      }
    return true;
  }

  // Step 3: p by the Riccati recursion with the held controls fixed (their rows and columns
  // replaced by the identity's, their gradient by 0); false if a Q_uu is not positive definite.
  bool newtonDirection(const ShootingProblem<Model>& problem,
                       const TrajectoryDerivatives<Model>& d) {
    const int last = problem.knots - 1;
    Tangent Vx = Tangent::Zero();
    Eigen::Matrix<double, NDX, NDX> Vxx = d.terminal().Lxx;
    for (int t = last - 1; t >= 0; --t) {
      const std::size_t s = static_cast<std::size_t>(t);
      const auto& k = d.knot(t);
      const Eigen::Matrix<double, NU, NDX> FuV = k.Fu.transpose() * Vxx;
      Control Qu = g_[s] + k.Fu.transpose() * Vx;
      const Tangent Qx = k.Fx.transpose() * Vx;
      Eigen::Matrix<double, NU, NU> Quu = k.L.luu() + FuV * k.Fu;
      Quu.diagonal() += a_[s] + Control::Constant(mu_);
      Eigen::Matrix<double, NU, NDX> Qux = k.L.lux() + FuV * k.Fx;
      const Eigen::Matrix<double, NDX, NDX> Qxx = k.L.Lxx + k.Fx.transpose() * Vxx * k.Fx;
      for (int i = 0; i < NU; ++i) {
        if (!held_[s][i]) continue;
        Quu.row(i).setZero();
        Quu.col(i).setZero();
        Quu(i, i) = 1.0;
        Qu[i] = 0.0;
        Qux.row(i).setZero();
      }
      llt_.compute(Quu);
      if (llt_.info() != Eigen::Success) return false;
      k_[s] = -llt_.solve(Qu);
      K_[s] = -llt_.solve(Qux);
      Vx = Qx + Qux.transpose() * k_[s];
      Vxx = Qxx + Qux.transpose() * K_[s];
      Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
    }
    Tangent xi = Tangent::Zero();
    for (int t = 0; t < last; ++t) {
      const std::size_t s = static_cast<std::size_t>(t);
      p_[s] = k_[s] + K_[s] * xi;
      xi = d.knot(t).Fx * xi + d.knot(t).Fu * p_[s];
    }
    return true;
  }

  // w_: the iterate U + du, kept in u (not du) so that a control clipped onto a breakpoint or
  // bound sits exactly on it; the others are the inner method's per-knot work buffers.
  std::vector<Control> w_, trial_, p_, g_, a_, lo_, hi_, k_;
  std::vector<Eigen::Matrix<double, NU, NDX>> K_;
  std::vector<Eigen::Matrix<bool, NU, 1>> held_;
  std::vector<Tangent> dx_;
  Eigen::LLT<Eigen::Matrix<double, NU, NU>> llt_;
  double mu_ = 0.0, scale_ = 1.0;
  bool complete_ = true;  // the last solve ended on its own test
  bool bounded_ = false;  // the controls keep [lower, upper]
};

}  // namespace jetddp
