// The DDP forward pass and its backtracking line search on alpha = 1, 1/2, ...:
//
//   x^_0 = x0,  u^_t = u_t + alpha k_t + K_t (x^_t (-) x_t)  (projected onto the bounds when
//   the solver clamps),  x^_{t+1} = f(x^_t, u^_t) (+) (alpha - 1) fbar_{t+1}
//
// with the gaps fbar kept open by (1 - alpha) (FDDP; a feasible trajectory and a full step
// close them), accepted by the expected-improvement rule of Crocoddyl's FDDP (Mastalli et al.
// 2020, "Crocoddyl: an efficient and versatile framework for multi-contact optimal control"):
//
//   expected = alpha (d1 + alpha d2 / 2),  d1 = dg + dv,  d2 = dq - 2 dv,
//   dv = sum fbar.V_xx (x^ - x);   accept when actual > armijo_fraction * expected
//   (expected > 0; with a negligible slope d1 the cost may not rise beyond round-off), or
//   actual > negative_step_factor * expected (expected <= 0: closing gaps may cost).
// On a feasible trajectory with a non-negative cost a trial is abandoned as soon as its
// partial cost rules it out. The accepted trial becomes the trajectory (swapped, no copy).
//
// Trials in pairs (threads >= 2, SolverOptions::threads): a rollout is a recursion over the
// knots and cannot be split, but two step lengths can be tried at once. Where the knots'
// derivatives split over threads (heavy knots, KnotLoop) and a rollout takes at least 5
// thread_min_work_s (100 us by default; the first one is timed: the satellite's 1400 knots,
// 0.3 ms, not its 100-knot MPC window's 23 us or the cart-pole's 7 us), alpha and alpha / 2
// are rolled out together, on two threads, and examined in that order: the step taken is the one
// the serial search takes, bit for bit, and `evaluations` counts the trials the rule examined (not
// the second of a pair whose first was accepted), so it does not depend on the thread count either.
//
// Trials side by side (one thread, or where pairs on threads do not pay): a rollout waits on
// its own chain of knots (x_{t+1} needs x_t: the cart-pole's sincos and division), and the
// core has room for a second, independent chain; alpha and alpha / 2 rolled out knot by knot
// in one loop, each with its own arithmetic unchanged, take 1.4 times one rollout on the
// cart-pole (two on the satellite, the quadrotor 1.7, Valkyrie 2: their knots fill the core).
// So, where a second trial is likely (after a rejected one, or from the start when the last
// search took no full step), the pair is rolled out side by side when it was measured at
// most SolverOptions::interleave_max_ratio (1.5) times the fastest single rollout (three
// of each timed, the first searches). Examined in the same order as above: the same step,
// bit for bit, and the same count (docs/threads.md: how the bits were kept). Measured
// (bench_cartpole_solvers, boxfddp_huber): 48.3 against 45.4 us per iteration.
//
//   jetddp::LineSearch<Model> ls(problem.knots, options.threads, options.thread_min_work_s);
//   const auto step = ls.search(problem, stage, backward, derivatives, traj, cost, feasible,
//                               clamp, nonnegative, dg, dq, options);
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/inline.hpp"
#include "core/knot_parallel.hpp"
#include "solvers/backward_pass.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// An accepted step (alpha 0: none), its cost decrease and the model's prediction of it.
struct LineSearchStep {
  double alpha = 0.0;     // the step length
  double decrease = 0.0;  // J before minus J after
  double expected = 0.0;  // the model's decrease for that step
  int side_by_side = 0;   // trials rolled out side by side in pairs (file header)
};

// The forward pass and its backtracking of the file header, trial buffers made once.
template <class Model>
class LineSearch {
 public:
  // N states and N - 1 controls.
  using TrajectoryType = TrajectoryOf<Model>;

  // Buffers for a problem of this many knots; threads and min_work_s as SolverOptions::threads
  // and thread_min_work_s (file header: trials in pairs).
  explicit LineSearch(int knots, int threads = 1, double min_work_s = KnotLoop::kDefaultMinWork)
      : trials_{TrajectoryType(knots), TrajectoryType(knots)},
        threads_(resolvedKnotThreads(threads)),
        min_work_s_(min_work_s) {}

  // Backtracks from alpha = 1 for line_search_steps trials. On acceptance `traj`, `cost` (and
  // `feasible` after a full step) are the trial's.
  LineSearchStep search(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                        const BackwardPass<Model>& backward,
                        const TrajectoryDerivatives<Model>& derivatives, TrajectoryType& traj,
                        double& cost, bool& feasible, bool clamp, bool nonnegative_cost, double dg,
                        double dq, const SolverOptions& options) {
    LineSearchStep step;
    // A kinked step kept within its pieces (step_subproblem.hpp): the feedback may not carry a
    // control across a breakpoint either.
    const bool within_pieces =
        stage.subproblem == StepSubproblemKind::Kinked && options.steps_within_pieces;
    // Trials j0 .. j0 + count - 1 at alpha, alpha / 2, side by side on this thread.
    const auto trials = [&](int j0, int count, double alpha) {
      double alphas[2], reject_above[2], costs[2], dvs[2];
      TrajectoryType* outs[2];
      for (int j = 0; j < count; ++j) {
        alphas[j] = j == 0 ? alpha : 0.5 * alpha;
        // On a feasible trajectory the expected decrease is known before the rollout, and
        // with a non-negative cost a partial sum above the acceptance bound rejects the step.
        const double model_decrease = alphas[j] * (dg + 0.5 * alphas[j] * dq);
        reject_above[j] = feasible && nonnegative_cost && model_decrease > 0.0
                              ? cost - options.armijo_fraction * model_decrease
                              : INFINITY;
        outs[j] = &trials_[j0 + j];
      }
      const RolloutContext context{problem, stage,    backward, derivatives,
                                   traj,    feasible, clamp,    within_pieces};
      forwardPasses(context, count, outs, alphas, reject_above, costs, dvs);
      for (int j = 0; j < count; ++j) outcomes_[j0 + j] = Trial{costs[j], dvs[j]};
    };
    double alpha = 1.0;
    for (int i = 0; i < options.line_search_steps;) {
      const bool side_by_side = !pairs_ && sideBySide(i, options.interleave_max_ratio);
      const int count = (pairs_ || side_by_side) && i + 1 < options.line_search_steps ? 2 : 1;
      if (side_by_side && count == 2) {
        sideBySidePair(alpha, trials, options.interleave_max_ratio);
        step.side_by_side += 2;
      } else {
        rollOut(count, alpha, trials, derivatives.splitsKnots());
      }
      for (int j = 0; j < count; ++j, ++i, alpha *= 0.5) {
        ++evaluations_;
        const Trial& out = outcomes_[j];
        if (!std::isfinite(out.cost)) continue;
        const double d1 = dg + out.dv, d2 = dq - 2.0 * out.dv;
        const double expected = alpha * (d1 + 0.5 * alpha * d2);
        const double actual = cost - out.cost;
        if (acceptable(expected, actual, d1, cost, options)) {
          std::swap(traj.X, trials_[j].X);
          std::swap(traj.U, trials_[j].U);
          step.decrease = actual;
          step.alpha = alpha;
          last_alpha_ = alpha;
          step.expected = expected;
          cost = out.cost;
          // A full step closes every gap: the rollout is then the true nonlinear one.
          if (alpha == 1.0) feasible = true;
          return step;
        }
      }
    }
    last_alpha_ = 0.0;
    return step;
  }

  // Rollouts since resetEvaluations().
  int evaluations() const { return evaluations_; }
  // Sets the cost-evaluation count (a new solve starts at its first rollout).
  void resetEvaluations(int count) { evaluations_ = count; }

 private:
  static constexpr double kNegligibleSlope = 1e-12;
  // A rollout pairs when it takes this many times thread_min_work_s. Why not once: measured
  // in bench_mpc, the satellite's 100-knot window (rollouts of about 23 us) was 7% slower per
  // cycle with pairs (p50 2.48 -> 2.66 ms); the 1400-knot solve (0.3 ms) gains.
  static constexpr double kPairWork = 5.0;
  // Complete rollouts timed, singles and side-by-side pairs, before pairs are chosen.
  static constexpr int kTimedSamples = 3;

  // A trial's outcome: its cost (infinity: rejected) and dv.
  struct Trial {
    double cost = INFINITY;
    double dv = 0.0;
  };

  // trials(j, 1, alpha / 2^j) for j < count: one trial on the calling thread (the first
  // complete ones timed: the first decides whether pairs on two threads pay, the fastest of
  // kTimedSamples is what side-by-side pairs are measured against), two on two threads.
  // knots_split: the derivatives' knot loop splits (its knots are heavy enough, KnotLoop). Why
  // pairs need it too: the second trial reads this iteration's gains on the other core and, when it
  // is taken, leaves the trajectory there, cache lines that the next backward pass writes and reads
  // back; on cheap knots that costs more than the rollout saves (the cart-pole at 6400
  // knots, rollouts of 130 us: 2.0 against 1.4 ms per iteration with pairs, bench_scaling).
  template <class RunTrial>
  void rollOut(int count, double alpha, const RunTrial& trials, bool knots_split) {
    if (count == 1) {
      if (decided_ && single_samples_ >= kTimedSamples) return trials(0, 1, alpha);
      const double seconds = timed([&] { trials(0, 1, alpha); });
      // A trial abandoned early (its partial cost ruled it out) does not measure a rollout.
      if (!std::isfinite(outcomes_[0].cost)) return;
      ++single_samples_;
      single_s_ = std::min(single_s_, seconds);
      if (decided_) return;
      decided_ = true;
      pairs_ = threads_ >= 2 && knots_split && seconds >= kPairWork * min_work_s_;
      return;
    }
    // Two blocks of one trial each, on two threads (knot_parallel.hpp: one thread inside a
    // parallel region or without OpenMP; an exception rethrown on the caller).
    forEachKnotBlock(2, 2, [&](int begin, int end) {
      for (int j = begin; j < end; ++j) trials(j, 1, j == 0 ? alpha : 0.5 * alpha);
    });
  }

  // Whether trial i of this search starts a side-by-side pair (file header): with max_ratio
  // > 0 (SolverOptions::interleave_max_ratio), once single rollouts have been timed, unless
  // pairs were measured slower than max_ratio singles, and where a second trial is likely:
  // after a rejected trial, or from the first when the last search took no full step.
  bool sideBySide(int i, double max_ratio) const {
    return max_ratio > 0.0 && single_samples_ >= kTimedSamples && side_by_side_ != Decision::No &&
           (i > 0 || last_alpha_ < 1.0);
  }
  // alpha and alpha / 2 side by side on this thread; the first kTimedSamples complete pairs
  // are timed, and then compared with the fastest single rollout (a minimum, so that the
  // first, cold rollouts and a busy moment do not decide).
  template <class RunTrial>
  void sideBySidePair(double alpha, const RunTrial& trials, double max_ratio) {
    if (side_by_side_ == Decision::Yes) return trials(0, 2, alpha);
    const double seconds = timed([&] { trials(0, 2, alpha); });
    if (!std::isfinite(outcomes_[0].cost) || !std::isfinite(outcomes_[1].cost)) return;
    pair_s_ = std::min(pair_s_, seconds);
    if (++pair_samples_ < kTimedSamples) return;
    side_by_side_ = pair_s_ <= max_ratio * single_s_ ? Decision::Yes : Decision::No;
  }
  template <class Work>
  static double timed(const Work& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  static bool acceptable(double expected, double actual, double d1, double cost,
                         const SolverOptions& options) {
    if (expected > 0.0) {
      if (std::abs(d1) < kNegligibleSlope)
        return actual > -kNegligibleSlope * std::max(1.0, std::abs(cost));
      return actual > options.armijo_fraction * expected;
    }
    return actual > options.negative_step_factor * expected;
  }

  // What every knot of a trial reads.
  struct RolloutContext {
    const ShootingProblem<Model>& problem;
    const CostStageOf<Model>& stage;
    const BackwardPass<Model>& backward;
    const TrajectoryDerivatives<Model>& derivatives;
    const TrajectoryType& traj;  // the trajectory the step starts from
    bool feasible, clamp, within_pieces;
  };
  // One trial as it is rolled out: its step, bound, next state and sums so far.
  struct TrialRollout {
    TrajectoryType* out;
    double alpha, reject_above;
    StateOf<Model> x_next;
    double cost = 0.0, dv = 0.0;
  };

  // Rolls out the steps of length alpha[j] into trial[j], j < count (1 or 2), knot by knot
  // side by side; sets cost[j] (infinity on a blow-up or once the partial cost exceeds
  // reject_above[j]) and dv[j]. Why two side by side on one thread: a rollout is a chain of
  // dependent knots (the cart-pole's sincos and division) that keeps the core waiting; a
  // second, independent chain fills the waits (file header).
  JETDDP_FLATTEN static void forwardPasses(const RolloutContext& c, int count,
                                           TrajectoryType* const* trial, const double* alpha,
                                           const double* reject_above, double* cost, double* dv) {
    const int last = c.problem.knots - 1;
    TrialRollout r[2];
    bool alive[2] = {false, false};
    for (int j = 0; j < count; ++j) {
      r[j] = TrialRollout{trial[j], alpha[j], reject_above[j], c.problem.x0};
      alive[j] = true;
    }
    for (int t = 0; t < last && (alive[0] || alive[1]); ++t)
      for (int j = 0; j < count; ++j)
        if (alive[j]) alive[j] = runningKnot(c, r[opaque(j)], t);
    for (int j = 0; j < count; ++j) {
      cost[j] = alive[j] ? lastKnot(c, r[opaque(j)]) : INFINITY;
      dv[j] = r[j].dv;
    }
  }
  // i, hidden from the optimiser. Why: knowing which trial a copy of the loop body serves (a
  // peeled first trial), GCC contracted a * b + c into a fused multiply-add in one copy and
  // not in the other, and the cart-pole's trials side by side differed from one after the
  // other in their last bits; with the slot unknown every copy is compiled alike.
  static int opaque(int i) {
#if defined(__GNUC__) || defined(__clang__)
    asm("" : "+r"(i));
#endif
    return i;
  }
  // x^_t of a trial (and its share of dv); returns x^_t (-) x_t.
  static TangentOf<Model> placeKnot(const RolloutContext& c, TrialRollout& r, int t) {
    using Space = typename ModelTraits<Model>::StateSpace;
    const bool close_gaps = c.feasible || r.alpha == 1.0;
    r.out->X[t] = close_gaps
                      ? r.x_next
                      : StateOf<Model>(Space::integrate(
                            r.x_next, TangentOf<Model>((r.alpha - 1.0) * c.derivatives.gap(t))));
    const TangentOf<Model> dx = Space::difference(c.traj.X[t], r.out->X[t]);
    if (!c.feasible) r.dv += c.derivatives.gap(t).dot(c.backward.Vxx(t) * dx);
    return dx;
  }
  // Running knot t of a trial: its control, cost and next state; false once it is ruled out.
  static bool runningKnot(const RolloutContext& c, TrialRollout& r, int t) {
    const TangentOf<Model> dx = placeKnot(c, r, t);
    const auto& d = c.backward.step(t);
    ControlOf<Model> u = c.traj.U[t] + r.alpha * d.k + d.K * dx;
    if (c.clamp) u = c.problem.clamp(u);
    if (c.within_pieces) u = u.cwiseMax(d.step_lower).cwiseMin(d.step_upper);
    r.out->U[t] = u;
    r.cost += stageRunningCost(c.problem, c.stage, t, r.out->X[t], u);
    r.x_next = c.problem.model.step(r.out->X[t], u, c.problem.dt);
    return r.cost <= r.reject_above && r.x_next.allFinite();
  }
  // The last knot of a trial: its state and the terminal cost; the trial's cost, or infinity.
  static double lastKnot(const RolloutContext& c, TrialRollout& r) {
    const int last = c.problem.knots - 1;
    placeKnot(c, r, last);
    r.cost += c.problem.terminalCost(r.out->X[last]);
    return r.cost <= r.reject_above ? r.cost : INFINITY;
  }

  TrajectoryType trials_[2];  // the trial trajectories (the second: a pair's alpha / 2)
  Trial outcomes_[2];
  int threads_;
  double min_work_s_;
  bool decided_ = false;  // whether the first rollout has been timed
  bool pairs_ = false;    // trials in pairs on two threads (file header)
  // Side-by-side pairs on one thread (file header): undecided until timed.
  enum class Decision { Undecided, Yes, No };
  Decision side_by_side_ = Decision::Undecided;
  int single_samples_ = 0, pair_samples_ = 0;       // complete rollouts timed
  double single_s_ = INFINITY, pair_s_ = INFINITY;  // the fastest of them, s
  double last_alpha_ = 1.0;                         // the last search's step (0: none)
  int evaluations_ = 0;
};

}  // namespace jetddp
