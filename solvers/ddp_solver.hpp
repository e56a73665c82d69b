// DDP, iLQR, FDDP, BoxDDP and BoxFDDP on a ShootingProblem: one engine (solver_kind.hpp).
//
// Each iteration:
//  1. derivatives at every knot: x_{t+1}' = f(x_t, u_t), Fx, Fu (Jets), cost blocks
//     (scaled by dt on running knots), gaps  fbar_0 = x0 (-) x_0,  fbar_{t+1} = f(x_t,u_t) (-)
//     x_{t+1}.
//  2. backward pass, t = N-2 .. 0, with V' = V_{t+1} and V'_x taken at the gap (V'_x + V'_xx fbar):
//       Qx  = Lx + Fx^T V'_x          Qu  = Lu + Fu^T V'_x
//       Qxx = Lxx + Fx^T V'_xx Fx     Qux = Lux + Fu^T V'_xx Fx     Quu = Luu + Fu^T V'_xx Fu
//       (+ V'_x . f_xx, f_ux, f_uu for full DDP)
//       k = -(Quu + mu I)^-1 Qu,  K = -(Quu + mu I)^-1 Qux
//       (box variants: k from the box QP  min 0.5 k^T Quu k + Qu^T k, lo - u <= k <= hi - u,
//        warm-started at the previous k; K = -(Quu_FF)^-1 Qux_F on the free controls, 0 else)
//       (a kinked control loss phi: L1, SmoothL1, Huber, SolverOptions::loss_model: Q without
//        phi, k from  min 0.5 k^T Quu k + Qu^T k + phi(u + k)  (and the box) solved exactly by
//        kinked_qp.hpp; K on its free controls with Quu + diag(phi''); held ones stay at
//        the kink. The expected improvement takes phi's exact change.)
//       (a group loss sum_g lambda_g ||u_g - c_g|| (CostTerm::groupPart): the same with
//        group_qp.hpp, its block soft-threshold switching whole groups off at a knot; K on
//        the moving groups with the norm's curvature.)
//       V_x  = Qx + K^T Quu k + K^T Qu + Qux^T k                 (Tassa 2014's general form)
//       V_xx = Qxx + K^T Quu K + K^T Qux + Qux^T K + mu I = Qxx + Qux^T K + mu I
//              (K_F = -Quu_FF^-1 Qux_F, K_C = 0)
//  3. line search on alpha: u = u_t + alpha k + K (x^_t (-) x_t), x^_{t+1} = f(x^_t, u) with the
//     gap kept open by (1 - alpha) (FDDP; DDP/iLQR stay feasible), accepted by the
//     expected-improvement rule of Crocoddyl's FDDP:
//       expected decrease = alpha (d1 + alpha d2 / 2), d1 = -sum Qu.k - sum V_x.fbar (+ dv),
//       d2 = -sum k.Quu k + sum fbar.V_xx fbar (- 2 dv),  dv = sum fbar.V_xx (x^ - x).
//  4. regularisation schedule and stopping rules of solver_options.hpp.
// solve() reads as these steps: derivatives(), direction() (backward pass and expected
// improvement), the stopping test on the model's decrease, lineSearch(),
// updateRegularization(), the stopping test on the cost change. The parts of the algorithm
// (second-order terms, box subproblem, multiple shooting) are SolverOptions::resolvedVariant():
// a preset's or a free combination. With smoothing stages (SolverOptions::smoothing_stages)
// the running costs are those of the current stage, and a stopping test of a smoothing stage
// moves on to the next one.
// All buffers are fixed-size Eigen objects allocated once in the constructor; an iteration
// allocates nothing (tests/solvers/no_allocation_test.cpp checks it).
//
//   jetddp::SolverOptions o;  o.kind = jetddp::SolverKind::Fddp;
//   jetddp::DdpSolver<Model> solver(problem, o);
//   jetddp::SolverResult r = solver.solve();            // from zero controls
//   const auto& traj = solver.solution();
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <ostream>
#include <vector>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/inline.hpp"
#include "core/shooting_problem.hpp"
#include "core/solver_status.hpp"
#include "solvers/box_qp.hpp"
#include "solvers/cholesky_solve.hpp"
#include "solvers/group_qp.hpp"
#include "solvers/kinked_qp.hpp"
#include "solvers/solver_options.hpp"
#include "solvers/support_tracker.hpp"

namespace jetddp {

template <class Model>
class DdpSolver {
 public:
  using Problem = ShootingProblem<Model>;
  using Traits = ModelTraits<Model>;
  using Space = typename Traits::StateSpace;
  static constexpr int NX = Traits::NX;
  static constexpr int NDX = Traits::NDX;
  static constexpr int NU = Traits::NU;
  using State = typename Traits::State;
  using Tangent = typename Traits::Tangent;
  using Control = typename Traits::Control;
  using MatXX = typename Traits::MatXX;
  using MatXU = typename Traits::MatXU;
  using MatUX = typename Traits::MatUX;
  using MatUU = typename Traits::MatUU;
  using TrajectoryType = Trajectory<NX, NU>;
  // Called after every iteration; return false to stop (status StoppedByCallback).
  using Callback = std::function<bool(const IterationRecord&)>;

  DdpSolver(const Problem& problem, const SolverOptions& options = SolverOptions())
      : problem_(problem), options_(options) {
    problem_.validate();
    options_.validate();
    const std::size_t n = static_cast<std::size_t>(problem_.knots);
    traj_ = TrajectoryType(problem_.knots);
    trial_ = TrajectoryType(problem_.knots);
    knots_.resize(n - 1);
    Vx_.resize(n);
    Vxx_.resize(n);
    gaps_.assign(n, Tangent::Zero());
    variant_ = options_.resolvedVariant();
    if (variant_.second_order) {
      require(kSecondOrderAvailable,
              "DdpSolver: full DDP differentiates the step twice with "
              "nested Jets of ",
              NDX + NU, " variables; this model has more than ", kMaxSecondOrderVariables,
              " (use ilqr, fddp, boxddp or boxfddp)");
      tensors_.resize(n - 1);
    }
    box_ = variant_.box_subproblem && problem_.has_bounds;
    // Histories grow with the iterations done; the first few thousand need no reallocation.
    const std::size_t reserve =
        static_cast<std::size_t>(std::min(options_.max_iterations, 4096)) + 1;
    history_.reserve(reserve);
    result_.history.reserve(reserve);
    result_.message.reserve(sizeof message_);
    zero_guess_ = TrajectoryType(problem_.knots);
    start_controls_.resize(n - 1);
    zero_controls_.assign(n - 1, Control::Zero());
    if (problem_.has_bounds)
      for (auto& u : zero_controls_) u = problem_.clamp(u);
    nonnegative_cost_ = problem_.costIsNonNegative();
    buildStages();
    support_ = supportTrackerFor(problem_, clamp());
  }

  void setCallback(Callback callback) { callback_ = std::move(callback); }
  const SolverOptions& options() const { return options_; }
  const Problem& problem() const { return problem_; }
  const TrajectoryType& solution() const { return traj_; }
  // Feedback gains of the last backward pass: u = u_t + K_t (x (-) x_t) near the solution.
  const MatUX& feedbackGain(int t) const { return knots_[static_cast<std::size_t>(t)].K; }

  // Moves the initial state (a receding-horizon loop: the measured state). The trajectory of
  // the next solve starts here; nothing is reallocated.
  void setInitialState(const State& x0) {
    require(x0.allFinite(), "DdpSolver::setInitialState: the state is not finite");
    problem_.x0 = x0;
  }

  // The regularisation the next solve starts from (SolverOptions::reg_init), e.g. where the
  // last one ended (regularisation()) when warm-starting a sequence of similar problems.
  void setInitialRegularization(double mu) {
    require(std::isfinite(mu) && mu >= 0.0,
            "DdpSolver::setInitialRegularization: needs a finite value >= 0, got ", mu);
    options_.reg_init = mu;
  }
  // The regularisation at the end of the last solve.
  double regularization() const { return mu_; }

  // Solves from zero controls (rolled out from x0).
  const SolverResult& solve() {
    zero_guess_.X.assign(traj_.X.size(), State::Zero());
    zero_guess_.U.assign(traj_.U.size(), Control::Zero());
    return solve(zero_guess_, false);
  }

  // Solves from `guess`. With use_states (FDDP only) the guess's states are kept and the
  // gaps they leave are closed by the solver; otherwise its controls are rolled out.
  // Reuses every buffer: a solve from a guess of the problem's size allocates nothing (a
  // receding-horizon loop can call it every control cycle). The result stays valid until
  // the next solve.
  const SolverResult& solve(const TrajectoryType& guess, bool use_states = false) {
    problem_.validateTrajectory(guess, "DdpSolver::solve");
    start_ = Clock::now();
    history_.clear();
    logHeader();
    if (!initialize(guess, use_states))
      return finish(SolverStatus::NonFinite,
                    "the initial guess gives a non-finite cost or rollout");
    bool recalc = true;
    for (int iter = 1; iter <= options_.max_iterations; ++iter) {
      // 1. Derivatives along the trajectory, after an accepted step or a new stage.
      if (recalc && !derivatives(iter))
        return finish(SolverStatus::NonFinite, "non-finite derivatives at iteration %d", iter);
      recalc = false;
      // 2. Direction: the backward pass, with the regularisation raised until it succeeds.
      if (!direction())
        return finish(SolverStatus::RegularizationLimit,
                      "Q_uu is not positive definite even with regularisation %g (iteration %d)",
                      mu_, iter);
      IterationRecord record = startRecord(iter);
      // 3. Stopping test on the model's decrease (in a smoothing stage: the next stage).
      if (feasible_ && record.stop_measure < options_.gradient_tolerance) {
        if (finalStage()) return stopOnModelDecrease(record);
        nextStage(iter);
        recalc = true;
        continue;
      }
      // 4. Line search.
      const Step step = lineSearch(record);
      recalc = step.alpha > 0.0;
      // 5. Regularisation update.
      if (!updateRegularization(step.alpha)) {
        record.cost = cost_;
        record.time_s = seconds();
        recordSupport(record);
        history_.push_back(record);
        return finish(SolverStatus::LineSearchFailed,
                      "no step length decreased the cost with regularisation at its maximum %g "
                      "(iteration %d)",
                      mu_, iter);
      }
      endRecord(record, step.alpha);
      if (callback_ && !callback_(record))
        return finish(SolverStatus::StoppedByCallback,
                      "the callback stopped the solver at iteration %d", iter);
      // 6. Stopping test on the cost change (in a smoothing stage: the next stage), budget.
      if (!finalStage() && endsStage(step, iter)) {
        nextStage(iter);
        recalc = true;
      } else if (smallCostChange(step, options_.cost_tolerance) && supportSettled()) {
        return stopOnCostChange(step.decrease, iter);
      }
      if (record.time_s >= options_.max_time_s)
        return finish(SolverStatus::TimeLimit, "reached the time limit %g s after %d iterations",
                      options_.max_time_s, iter);
    }
    const int changes = support_.counts().structural_changes;
    if (changes > 0 && options_.settle_support)
      return finish(SolverStatus::MaxIterations,
                    "reached the iteration limit %d with the support still changing (%d "
                    "controls entered or left a zero or a bound in the last iteration)",
                    options_.max_iterations, changes);
    return finish(SolverStatus::MaxIterations, "reached the iteration limit %d",
                  options_.max_iterations);
  }

 private:
  using Clock = std::chrono::steady_clock;
  using Derivatives = DynamicsDerivatives<Model>;
  // Nested Jets hold (n+1)^2 doubles per scalar: past ~16 variables they neither fit the stack
  // nor pay off, so full DDP is compiled only for small models.
  static constexpr int kMaxSecondOrderVariables = 16;
  static constexpr bool kSecondOrderAvailable = NDX + NU <= kMaxSecondOrderVariables;

  // An accepted step of the line search (alpha 0: none) and the cost decrease it made.
  struct Step {
    double alpha = 0.0;
    double decrease = 0.0;
  };

  // The start of a solve: the guess's controls (projected onto the bounds where the solver
  // clamps), its states (multiple shooting) or their rollout, the first stage, its cost and
  // the initial regularisation. False when the cost or rollout is not finite.
  bool initialize(const TrajectoryType& guess, bool use_states) {
    traj_.U = guess.U;
    if (clamp())
      for (auto& u : traj_.U) u = problem_.clamp(u);
    start_controls_ = traj_.U;             // same size: no allocation
    for (auto& d : knots_) d.k.setZero();  // the box QP warm-starts from k
    support_.reset(traj_.U);
    if (use_states && variant_.multiple_shooting) {
      traj_.X = guess.X;
      feasible_ = false;
    } else {
      problem_.rollout(traj_);
      feasible_ = true;
    }
    activateStage(0);
    cost_ = totalCost(traj_);
    evaluations_ = 1;
    mu_ = std::max(options_.reg_init, options_.reg_min);
    stationarity_ = gradient_norm_ = initial_gradient_norm_ = NAN;
    return std::isfinite(cost_) && allFinite(traj_);
  }

  // Step 1: derivatives and gaps, and the stationarity measure where it is defined (a
  // feasible trajectory of the problem itself). False on a non-finite value.
  bool derivatives(int iter) {
    // The measure's reference at zero controls: taken before the trajectory's derivatives,
    // whose buffers it borrows.
    if (iter == 1 && options_.stationarity_from_zero_controls && finalStage())
      initial_gradient_norm_ = gradientAtReferenceControls();
    if (!computeDerivatives()) return false;
    if (feasible_ && finalStage()) {
      // At iteration 1 of a feasible start the trajectory is the initial controls' rollout.
      if (iter == 1 && !options_.stationarity_from_zero_controls)
        initial_gradient_norm_ = projectedGradientNorm();
      stationarity_ = relativeStationarity(false);
    } else {
      stationarity_ = NAN;
    }
    return true;
  }

  // Step 2: gains and value function by the backward pass, raising the regularisation until
  // Q_uu is positive definite; then the model's expected decrease. False at reg_max.
  bool direction() {
    while (!backwardPass()) {
      if (mu_ >= options_.reg_max) return false;
      increaseRegularization();
    }
    updateExpectedImprovement();
    return true;
  }

  IterationRecord startRecord(int iter) const {
    IterationRecord record;
    record.iteration = iter;
    record.regularization = mu_;
    record.expected_improvement = dg_ + 0.5 * dq_;
    record.stop_measure = std::abs(dg_ + 0.5 * dq_);
    record.stationarity = stationarity_;
    return record;
  }

  void endRecord(IterationRecord& record, double alpha) {
    record.cost = cost_;
    record.step_length = alpha;
    // A step of length alpha leaves (1 - alpha) of every gap open.
    record.gap = feasible_ ? 0.0 : (1.0 - alpha) * gapNorm();
    record.time_s = seconds();
    recordSupport(record);
    history_.push_back(record);
    log(record);
  }

  // The support after the iteration (its counts and changes: support_tracker.hpp).
  void recordSupport(IterationRecord& record) {
    const SupportCounts& c = support_.update(traj_.U);
    record.zeros_exact = c.exact_zero;
    record.zeros_within_beta = c.within_beta;
    record.at_bound = c.at_bound;
    record.support_changes = c.changed;
  }
  // Whether the cost-change rule may stop here: the iteration left the structural support
  // (exact zeros, bounds) as it was (SolverOptions::settle_support).
  bool supportSettled() const {
    return !options_.settle_support || support_.counts().structural_changes == 0;
  }

  // Step 3: the model predicts (almost) no decrease. Convergence only where the gradient is
  // small too: a huge regularisation or curvature floor shrinks every step, and with it the
  // decrease.
  const SolverResult& stopOnModelDecrease(IterationRecord& record) {
    record.cost = cost_;
    record.gap = gapNorm();
    record.time_s = seconds();
    recordSupport(record);
    history_.push_back(record);
    log(record);
    if (std::isnan(stationarity_)) stationarity_ = relativeStationarity(true);
    if (stationarity_ <= options_.stationarity_tolerance)
      return finish(SolverStatus::Converged,
                    "expected improvement %g below gradient tolerance %g, stationarity %.3g "
                    "<= %g (projected gradient %.3g)",
                    record.stop_measure, options_.gradient_tolerance, stationarity_,
                    options_.stationarity_tolerance, gradient_norm_);
    return finish(SolverStatus::Stalled,
                  "expected improvement %g below gradient tolerance %g but stationarity %.3g "
                  "> %g (projected gradient %.3g): the steps are frozen (regularisation %g)",
                  record.stop_measure, options_.gradient_tolerance, stationarity_,
                  options_.stationarity_tolerance, gradient_norm_, mu_);
  }

  // Step 4: backtracking alpha = 1, 1/2, ... with the acceptance rule of acceptable(); an
  // accepted trial becomes the trajectory.
  Step lineSearch(IterationRecord& record) {
    Step step;
    double alpha = 1.0;
    for (int i = 0; i < options_.line_search_steps; ++i, alpha *= 0.5) {
      // On a feasible trajectory the expected decrease is known before the rollout, and
      // with a non-negative cost a partial sum above the acceptance bound rejects the step.
      const double model_decrease = alpha * (dg_ + 0.5 * alpha * dq_);
      const double reject_above = feasible_ && nonnegative_cost_ && model_decrease > 0.0
                                      ? cost_ - options_.armijo_fraction * model_decrease
                                      : INFINITY;
      const double trial_cost = forwardPass(alpha, reject_above);
      if (!std::isfinite(trial_cost)) continue;
      const double d1 = dg_ + dv_, d2 = dq_ - 2.0 * dv_;
      const double expected = alpha * (d1 + 0.5 * alpha * d2);
      const double actual = cost_ - trial_cost;
      if (acceptable(expected, actual, d1)) {
        std::swap(traj_.X, trial_.X);
        std::swap(traj_.U, trial_.U);
        step.decrease = actual;
        step.alpha = alpha;
        cost_ = trial_cost;
        record.step_expected = expected;
        record.step_actual = actual;
        // A full step closes every gap: the rollout is then the true nonlinear one.
        if (alpha == 1.0) feasible_ = true;
        return step;
      }
    }
    return step;
  }

  // Step 5: a long step lowers the regularisation, the shortest or none raises it. False when
  // no step was accepted with the regularisation at its maximum.
  bool updateRegularization(double alpha) {
    const bool smallest = alpha == 0.0 || isSmallestStep(alpha);
    if (alpha > options_.step_decrease_threshold) decreaseRegularization();
    if (!smallest) return true;
    if (alpha == 0.0 && mu_ >= options_.reg_max) return false;
    increaseRegularization();
    return true;
  }

  // Step 6: an accepted step that changed the (feasible) cost by less than `tolerance`
  // relative.
  bool smallCostChange(const Step& step, double tolerance) const {
    return step.alpha > 0.0 && feasible_ &&
           std::abs(step.decrease) < tolerance * std::max(1.0, std::abs(cost_));
  }
  bool endsStage(const Step& step, int iter) const {
    return smallCostChange(step, options_.smoothing_tolerance) ||
           iter - stage_start_ >= options_.smoothing_stage_iterations;
  }

  // A small cost change alone may be slow progress: the gradient where the step landed decides.
  const SolverResult& stopOnCostChange(double decrease, int iter) {
    if (!computeDerivatives())
      return finish(SolverStatus::NonFinite, "non-finite derivatives at iteration %d", iter);
    stationarity_ = relativeStationarity(true);
    if (stationarity_ <= options_.stationarity_tolerance)
      return finish(SolverStatus::Converged,
                    "cost change %g below cost tolerance %g (relative), stationarity %.3g <= "
                    "%g (projected gradient %.3g)",
                    std::abs(decrease), options_.cost_tolerance, stationarity_,
                    options_.stationarity_tolerance, gradient_norm_);
    return finish(SolverStatus::Stalled,
                  "cost change %g below cost tolerance %g (relative) but stationarity %.3g > "
                  "%g (projected gradient %.3g)",
                  std::abs(decrease), options_.cost_tolerance, stationarity_,
                  options_.stationarity_tolerance, gradient_norm_);
  }

  // Per-knot buffers, allocated once.
  struct KnotData {
    MatXX Fx;
    MatXU Fu;
    CostDerivatives<NX, NDX, NU> L;
    Control Qu;
    MatUU Quu;  // regularised, as factorised
    MatUX Qux;
    Control k;
    MatUX K;
    Control phi_slope;  // kinked loss: phi' at u + k on the free controls
    double phi_change;  // kinked loss: phi(u) - phi(u + k)
  };

  bool clamp() const { return (options_.clamp_controls || box_) && problem_.has_bounds; }
  bool isSmallestStep(double alpha) const {
    return alpha <= std::pow(0.5, options_.line_search_steps - 1) * (1.0 + 1e-12);
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  static bool allFinite(const TrajectoryType& traj) {
    for (const auto& x : traj.X)
      if (!x.allFinite()) return false;
    for (const auto& u : traj.U)
      if (!u.allFinite()) return false;
    return true;
  }

  // Records the outcome in result_. The message is formatted into a fixed buffer and copied
  // into a string reserved in the constructor: finishing a solve allocates nothing.
  template <class... Args>
  const SolverResult& finish(SolverStatus status, const char* format, Args... args) {
    // A stop inside a smoothing stage reports the cost of the problem itself.
    if (!finalStage()) {
      activateStage(stages_.size() - 1);
      cost_ = totalCost(traj_);
    }
    // Never claim success on a non-finite solution.
    if (status == SolverStatus::Converged && (!std::isfinite(cost_) || !allFinite(traj_))) {
      status = SolverStatus::NonFinite;
      format = "the solution holds non-finite values";
    }
    if constexpr (sizeof...(Args) == 0) {
      std::snprintf(message_, sizeof message_, "%s", format);
    } else {
      std::snprintf(message_, sizeof message_, format, args...);
    }
    result_.status = status;
    result_.message.assign(message_);
    result_.iterations = static_cast<int>(history_.size());
    result_.evaluations = evaluations_;
    result_.cost = cost_;
    result_.gap = history_.empty() ? (feasible_ ? 0.0 : gapNorm()) : history_.back().gap;
    result_.stationarity = stationarity_;
    result_.gradient_norm = gradient_norm_;
    result_.history.assign(history_.begin(), history_.end());
    result_.wall_time_s = seconds();
    return result_;
  }

  // The line-search acceptance of Crocoddyl's FDDP (Mastalli et al. 2020). Where the model
  // predicts a decrease, the actual decrease must reach armijo_fraction of it (or, with a
  // negligible slope d1, the cost may not rise beyond round-off). Where it predicts an
  // increase (closing gaps can cost), the actual increase may be at most
  // negative_step_factor times the predicted one; never more.
  bool acceptable(double expected, double actual, double d1) const {
    if (expected > 0.0) {
      if (std::abs(d1) < kNegligibleSlope)
        return actual > -kNegligibleSlope * std::max(1.0, std::abs(cost_));
      return actual > options_.armijo_fraction * expected;
    }
    return actual > options_.negative_step_factor * expected;
  }
  static constexpr double kNegligibleSlope = 1e-12;

  double gapNorm() const {
    double sum = 0.0;
    for (const auto& g : gaps_) sum += g.template lpNorm<1>();
    return sum;
  }

  void increaseRegularization() { mu_ = std::min(mu_ * options_.reg_factor, options_.reg_max); }
  void decreaseRegularization() { mu_ = std::max(mu_ / options_.reg_factor, options_.reg_min); }

  // Matrix products of the backward pass. Up to ~48 tangent coordinates coefficient-based
  // (lazy) products win: Eigen's blocked GEMM kernel packs its operands, which costs more than
  // the arithmetic at cart-pole or satellite sizes; beyond, the blocked kernel is faster.
  static constexpr bool kBlockedProducts = NDX >= 48;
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

  // Derivatives and gaps along the current trajectory. False on a non-finite value.
  bool computeDerivatives() {
    const int last = problem_.knots - 1;
    const double dt = problem_.dt;
    if (!feasible_) gaps_[0] = Space::difference(traj_.X[0], problem_.x0);
    for (int t = 0; t < last; ++t) {
      KnotData& d = knots_[static_cast<std::size_t>(t)];
      State x_next;
      Derivatives::firstOrder(problem_.model, traj_.X[t], traj_.U[t], dt, x_next, d.Fx, d.Fu);
      if (!feasible_) gaps_[t + 1] = Space::difference(traj_.X[t + 1], x_next);
      if constexpr (kSecondOrderAvailable) {
        if (!tensors_.empty())
          Derivatives::secondOrder(problem_.model, traj_.X[t], traj_.U[t], dt,
                                   tensors_[static_cast<std::size_t>(t)]);
      }
      d.L.setZero();
      for (std::size_t i = 0; i < running_->size(); ++i) {
        const auto& term = (*running_)[i];
        if (static_cast<int>(i) == kinked_term_ || static_cast<int>(i) == group_term_)
          term->addSmoothDerivatives(t, traj_.X[t], traj_.U[t], dt, d.L);
        else
          term->addDerivatives(t, traj_.X[t], traj_.U[t], dt, d.L);
      }
      if (!d.Fx.allFinite() || !d.Fu.allFinite() || !d.L.Lxx.allFinite() || !d.L.Luu.allFinite() ||
          !d.L.Lx.allFinite() || !d.L.Lu.allFinite())
        return false;
    }
    if (feasible_)
      for (auto& g : gaps_) g.setZero();
    terminal_.setZero();
    const Control zero = Control::Zero();
    for (const auto& term : problem_.terminal)
      term->addDerivatives(last, traj_.X[last], zero, 1.0, terminal_);
    return terminal_.Lx.allFinite() && terminal_.Lxx.allFinite();
  }

  // First-order stationarity, independent of the regularisation and of any curvature floor:
  // the projected gradient of the single-shooting cost J(u_0..u_{N-2}) relative to its value
  // at the solve's initial controls,
  //   stationarity = |g(u)|_inf / |g(u_initial)|_inf,
  // with g from the costate recursion
  //   lambda_{N-1} = L^N_x,  g_t = L_u + Fu^T lambda_{t+1},  lambda_t = L_x + Fx^T lambda_{t+1},
  // where a component pushed against an active bound (u_i at its lower bound with g_i > 0, or
  // at its upper bound with g_i < 0) counts as zero, and with a kinked loss g_i is the
  // minimum-norm subgradient (0 at the kink while |g_i| <= the L1 slope). Relative, because
  // gradients scale with each problem's units. A frozen step (huge regularisation or curvature
  // floor) or a warm start that stops after one small step leaves the gradient where it started
  // (measure near 1) and is never called converged. 0 when |g(u)| <= stationarity_absolute. Sets
  // gradient_norm_; needs computeDerivatives() at the (feasible) trajectory. Its first call in a
  // solve may roll out the initial controls (a start from states has gaps, where g is not defined),
  // reusing the derivative buffers: only when `at_stop`; mid-solve it then gives NaN.
  double relativeStationarity(bool at_stop) {
    gradient_norm_ = projectedGradientNorm();
    if (gradient_norm_ <= options_.stationarity_absolute) return 0.0;
    if (std::isnan(initial_gradient_norm_)) {
      if (!at_stop) return NAN;  // mid-solve the derivative buffers are still needed
      initial_gradient_norm_ = gradientAtReferenceControls();
    }
    return gradient_norm_ / initial_gradient_norm_;
  }

  // |g|_inf at the current trajectory (see relativeStationarity).
  double projectedGradientNorm() {
    const int last = problem_.knots - 1;
    const bool bounded = clamp();
    costate_ = terminal_.Lx;
    double norm = 0.0;
    for (int t = last - 1; t >= 0; --t) {
      const KnotData& d = knots_[static_cast<std::size_t>(t)];
      gradient_.noalias() = d.L.Lu + d.Fu.transpose().lazyProduct(costate_);
      Qx_.noalias() = d.L.Lx + d.Fx.transpose().lazyProduct(costate_);
      costate_ = Qx_;
      const Control& u = traj_.U[static_cast<std::size_t>(t)];
      if (grouped_) norm = std::max(norm, addGroupSlopes(u));
      for (int i = 0; i < NU; ++i) {
        const double g = gradient_[i];
        if (!std::isfinite(g)) return INFINITY;
        if (grouped_ && groups_.group[i] >= 0 && group_norms_[groups_.group[i]] == 0.0)
          continue;  // a zero group: its residual is addGroupSlopes'
        // The one-sided slopes of J along u_i: equal, unless a kinked loss has its kink here.
        double left = g, right = g;
        if (kinked_) {
          const double y = u[i] - phi_.center[i];
          left += phi_.slopeLeft(i, y);
          right += phi_.slopeRight(i, y);
        }
        if (bounded && u[i] <= problem_.lower[i]) left = -INFINITY;  // cannot decrease
        if (bounded && u[i] >= problem_.upper[i]) right = INFINITY;  // cannot increase
        const double residual = right < 0.0 ? -right : (left > 0.0 ? left : 0.0);
        norm = std::max(norm, residual);
      }
    }
    return norm;
  }

  // With a group loss: adds its gradient lambda_g v / ||v|| to gradient_ on the moving
  // groups and returns the largest residual of a zero group, max(0, ||r_g|| - lambda_g) with
  // r the gradient less what a bound at the group's centre absorbs (its minimum-norm
  // subgradient's distance from zero). Leaves the group norms in group_norms_.
  double addGroupSlopes(const Control& u) {
    group_norms_ = groups_.groupNorms(u);
    const bool bounded = clamp();
    zero_residual_.setZero();
    for (int i = 0; i < NU; ++i) {
      const int k = groups_.group[i];
      if (k < 0) continue;
      if (group_norms_[k] > 0.0) {
        gradient_[i] += groups_.weight[k] * (u[i] - groups_.center[i]) / group_norms_[k];
        continue;
      }
      double r = gradient_[i];
      if (bounded && u[i] <= problem_.lower[i]) r = std::min(r, 0.0);
      if (bounded && u[i] >= problem_.upper[i]) r = std::max(r, 0.0);
      zero_residual_[k] += r * r;
    }
    double worst = 0.0;
    for (int k = 0; k < groups_.num_groups; ++k)
      if (group_norms_[k] == 0.0)
        worst = std::max(worst, std::sqrt(zero_residual_[k]) - groups_.weight[k]);
    return worst;
  }

  // projectedGradientNorm() at the measure's reference controls (the initial ones, or zero:
  // SolverOptions::stationarity_from_zero_controls) rolled out.
  double gradientAtReferenceControls() {
    return options_.stationarity_from_zero_controls ? gradientAtControls(zero_controls_)
                                                    : gradientAtControls(start_controls_);
  }

  // projectedGradientNorm() at `controls` rolled out; the solution stays in traj_ (swapped
  // aside into trial_ meanwhile), the derivative buffers are overwritten.
  double gradientAtControls(const std::vector<Control>& controls) {
    std::swap(traj_.X, trial_.X);
    std::swap(traj_.U, trial_.U);
    traj_.U = controls;
    const bool was_feasible = feasible_;
    feasible_ = true;
    problem_.rollout(traj_);
    const double norm = computeDerivatives() ? projectedGradientNorm() : INFINITY;
    feasible_ = was_feasible;
    std::swap(traj_.X, trial_.X);
    std::swap(traj_.U, trial_.U);
    return norm;
  }

  // False when Q_uu + mu I is not positive definite or V blows up.
  JETDDP_FLATTEN bool backwardPass() {
    const int last = problem_.knots - 1;
    Vxx_[last] = terminal_.Lxx;
    Vx_[last] = terminal_.Lx;
    if (!feasible_) Vx_[last].noalias() += Vxx_[last] * gaps_[last];
    for (int t = last - 1; t >= 0; --t) {
      KnotData& d = knots_[static_cast<std::size_t>(t)];
      const Tangent& Vx_next = Vx_[t + 1];
      const MatXX& Vxx_next = Vxx_[t + 1];
      Qx_.noalias() = d.L.Lx + d.Fx.transpose().lazyProduct(Vx_next);
      d.Qu.noalias() = d.L.Lu + d.Fu.transpose().lazyProduct(Vx_next);
      multiply(VxxFx_, Vxx_next, d.Fx);
      multiply(VxxFu_, Vxx_next, d.Fu);
      sumProduct(Qxx_, d.L.Lxx, d.Fx.transpose(), VxxFx_);
      sumProduct(d.Qux, d.L.Lux, d.Fu.transpose(), VxxFx_);
      sumProduct(d.Quu, d.L.Luu, d.Fu.transpose(), VxxFu_);
      if constexpr (kSecondOrderAvailable) {
        if (!tensors_.empty())
          Derivatives::contract(tensors_[static_cast<std::size_t>(t)], Vx_next, Qxx_, d.Qux, d.Quu);
      }
      d.Quu.diagonal().array() += mu_;
      const bool ok = grouped_  ? groupGains(t, d)
                      : kinked_ ? kinkedGains(t, d)
                      : box_    ? boxGains(t, d)
                                : newtonGains(d);
      if (!ok) return false;
      Tangent& Vx = Vx_[t];
      MatXX& Vxx = Vxx_[t];
      // The gradient of the step's model at k: Quu k + Qu, plus phi' on the kinked loss's
      // free controls (zero on the free controls when the subproblem is solved exactly).
      Quuk_.noalias() = d.Quu * d.k + d.Qu;
      if (kinked_ || grouped_) Quuk_ += d.phi_slope;
      Vx.noalias() = Qx_ + d.K.transpose().lazyProduct(Quuk_) + d.Qux.transpose().lazyProduct(d.k);
      // K^T Quu K + K^T Qux + Qux^T K = Qux^T K, exactly, because K is zero on the clamped
      // controls and -Quu_FF^-1 Qux_F on the free ones (with the same regularised Quu; with a
      // kinked loss, Quu + diag(phi'') of the free controls' pieces).
      sumProduct(Vxx, Qxx_, d.Qux.transpose(), d.K);
      // Symmetrise: round-off in the products above would otherwise accumulate over N knots.
      Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
      Vxx.diagonal().array() += mu_;
      if (!feasible_) Vx.noalias() += Vxx * gaps_[t];
      if (!Vx.allFinite() || !Vxx.allFinite()) return false;
    }
    return true;
  }

  // k = -Quu^-1 Qu, K = -Quu^-1 Qux. False when Quu (regularised) is not positive definite.
  bool newtonGains(KnotData& d) {
    llt_.compute(d.Quu);
    if (llt_.info() != Eigen::Success) return false;
    rhs_.col(0) = d.Qu;
    rhs_.template rightCols<NDX>() = d.Qux;
    choleskySolveInPlace(llt_.matrixLLT(), NU, rhs_);
    d.k = -rhs_.col(0);
    d.K = -rhs_.template rightCols<NDX>();
    return true;
  }

  // K = -(factor factor^T)^-1 Qux_F on a subproblem's free controls, 0 on the held ones
  // (BoxQP, KinkedQP and GroupQP results: free_index, num_free, factor).
  template <class QPResult>
  void freeControlGains(const QPResult& qp, KnotData& d) {
    d.K.setZero();
    for (int j = 0; j < qp.num_free; ++j) rhsK_.row(j) = d.Qux.row(qp.free_index[j]);
    choleskySolveInPlace(qp.factor, qp.num_free, rhsK_);
    for (int j = 0; j < qp.num_free; ++j) d.K.row(qp.free_index[j]) = -rhsK_.row(j);
  }

  // k from the box QP on the control step, K on the free controls only.
  bool boxGains(int t, KnotData& d) {
    const Control& u = traj_.U[static_cast<std::size_t>(t)];
    const auto& qp = box_qp_.solve(d.Quu, d.Qu, problem_.lower - u, problem_.upper - u, d.k);
    if (!qp.ok()) return false;
    d.k = qp.x;
    freeControlGains(qp, d);
    return true;
  }

  // k from the subproblem with the kinked loss exact (and the box when bounded), K on its
  // free controls with the curvature of their pieces.
  bool kinkedGains(int t, KnotData& d) { return exactLossGains(t, d, kinked_qp_, phi_); }

  // k from the subproblem with the group loss exact (and the box when bounded), K on its free
  // controls (moving groups, off the bounds) with the loss's curvature there.
  bool groupGains(int t, KnotData& d) { return exactLossGains(t, d, group_qp_, groups_); }

  // The two subproblems that keep a nonsmooth loss exact take the same inputs: the step's
  // box (none when unbounded), the control and the loss; the loss's change along k enters
  // the expected decrease.
  template <class Subproblem, class Loss>
  bool exactLossGains(int t, KnotData& d, Subproblem& subproblem, const Loss& loss) {
    const Control& u = traj_.U[static_cast<std::size_t>(t)];
    const auto& qp =
        box_ ? subproblem.solve(d.Quu, d.Qu, problem_.lower - u, problem_.upper - u, u, loss, d.k)
             : subproblem.solve(d.Quu, d.Qu, unbounded_lo_, unbounded_hi_, u, loss, d.k);
    if (!qp.ok()) return false;
    d.k = qp.x;
    d.phi_slope = qp.slope;
    d.phi_change = loss.value(u) - loss.value(u + d.k);
    freeControlGains(qp, d);
    return true;
  }

  // The running costs of one stage of the solve: a smoothing stage or the problem itself.
  struct CostStage {
    std::vector<typename Problem::TermPtr> running;
    KinkedLoss<NU> phi;  // the kinked loss minimised exactly, dt-weighted
    int kinked_term = -1;
    bool kinked = false;
    GroupLoss<NU> groups;  // the group loss minimised exactly, dt-weighted
    int group_term = -1;
    bool grouped = false;
  };

  // Smoothing continuation: stages k = 0 .. smoothing_stages - 1 with every running term
  // smoothed (CostTerm::smoothed) to widths W rho^k, then the problem itself (the last stage).
  // A stage that smooths nothing is left out, and so are the narrower ones after it.
  void buildStages() {
    stages_.clear();
    Control width = Control::Constant(options_.smoothing_width);
    const bool bounded =
        problem_.has_bounds && problem_.lower.allFinite() && problem_.upper.allFinite();
    if (options_.smoothing_width == 0.0 && bounded)
      width = (problem_.upper - problem_.lower) / 6.0;  // a sixth of each control's range
    const bool smoothing = options_.smoothing_stages > 0 && (width.array() > 0.0).all();
    for (int k = 0; smoothing && k < options_.smoothing_stages; ++k) {
      CostStage stage;
      bool changed = false;
      for (const auto& term : problem_.running) {
        auto smoothed = term->smoothed(width);
        changed = changed || smoothed != nullptr;
        stage.running.push_back(smoothed ? smoothed : term);
      }
      if (!changed) break;
      stages_.push_back(std::move(stage));
      width *= options_.smoothing_ratio;
    }
    CostStage problem_stage;
    problem_stage.running = problem_.running;
    stages_.push_back(std::move(problem_stage));
    for (std::size_t k = 0; k < stages_.size(); ++k)
      findKinkedTerm(stages_[k], k + 1 == stages_.size() && options_.smoothing_stages > 0);
  }

  // The first running term with a kinked part (CostTerm::kinkedPart) is minimised exactly
  // under LossModel::Exact, and under Auto when all its kinks are L1 ones (width 0) or in the
  // last stage of a smoothing continuation (loss_model.hpp); its slopes are weighted by dt
  // like every running cost. Further kinked terms keep their Taylor models.
  // A group loss (CostTerm::groupPart) is minimised exactly unless LossModel::Taylor, and
  // then a kinked loss keeps its Taylor model (one subproblem holds one of them).
  void findKinkedTerm(CostStage& stage, bool after_smoothing) const {
    if (options_.loss_model == LossModel::Taylor) return;
    for (std::size_t i = 0; i < stage.running.size(); ++i) {
      GroupLoss<NU> groups;
      if (!stage.running[i]->groupPart(groups) || !groups.any()) continue;
      groups.weight *= problem_.dt;
      stage.groups = groups;
      stage.group_term = static_cast<int>(i);
      stage.grouped = true;
      return;
    }
    for (std::size_t i = 0; i < stage.running.size(); ++i) {
      KinkedLoss<NU> phi;
      if (!stage.running[i]->kinkedPart(phi) || !phi.any()) continue;
      if (options_.loss_model == LossModel::Auto && !after_smoothing &&
          (phi.width.array() > 0.0).any())
        return;
      phi.slope *= problem_.dt;
      stage.phi = phi;
      stage.kinked_term = static_cast<int>(i);
      stage.kinked = true;
      return;
    }
  }

  void activateStage(std::size_t k) {
    stage_ = k;
    const CostStage& stage = stages_[k];
    running_ = &stage.running;
    phi_ = stage.phi;
    kinked_term_ = stage.kinked_term;
    kinked_ = stage.kinked;
    groups_ = stage.groups;
    group_term_ = stage.group_term;
    grouped_ = stage.grouped;
  }
  bool finalStage() const { return stage_ + 1 == stages_.size(); }

  // Moves on to the next stage at the current trajectory: its cost, from the next iteration
  // its derivatives; the regularisation and the subproblems' warm starts carry over.
  void nextStage(int iter) {
    activateStage(stage_ + 1);
    cost_ = totalCost(traj_);
    stage_start_ = iter;
    stationarity_ = NAN;
    // The measure's reference, the problem's gradient at the initial controls, is taken now,
    // while the derivative buffers are free (they are recomputed next iteration): the
    // measure is then logged through the last stage, not only at its stop.
    if (finalStage() && std::isnan(initial_gradient_norm_) && feasible_)
      initial_gradient_norm_ = gradientAtReferenceControls();
  }

  double runningCost(int t, const State& x, const Control& u) const {
    double sum = 0.0;
    for (const auto& term : *running_) sum += term->value(t, x, u);
    return problem_.dt * sum;
  }
  double totalCost(const TrajectoryType& traj) const {
    double total = problem_.terminalCost(traj.X.back());
    for (int t = 0; t + 1 < problem_.knots; ++t) total += runningCost(t, traj.X[t], traj.U[t]);
    return total;
  }

  // The model of the cost change along the step, m(alpha) = alpha (dg + alpha dq / 2): the
  // smooth part's quadratic model, and with a kinked loss its exact change phi(u) - phi(u + k)
  // in dg (by convexity phi(u + alpha k) <= (1 - alpha) phi(u) + alpha phi(u + k), so m is a
  // lower bound of the decrease the model predicts: the proximal-Newton decrement of Lee, Sun
  // and Saunders 2014).
  void updateExpectedImprovement() {
    dg_ = 0.0;
    dq_ = 0.0;
    const int last = problem_.knots - 1;
    for (int t = 0; t < last; ++t) {
      const KnotData& d = knots_[static_cast<std::size_t>(t)];
      dg_ -= d.Qu.dot(d.k);
      dq_ -= d.k.dot(d.Quu * d.k);
      if (kinked_ || grouped_) dg_ += d.phi_change;
    }
    if (!feasible_) {
      for (int t = 0; t <= last; ++t) {
        dg_ -= Vx_[t].dot(gaps_[t]);
        dq_ += gaps_[t].dot(Vxx_[t] * gaps_[t]);
      }
    }
  }

  // Rolls out the step of length alpha into trial_; returns its cost, or infinity on a
  // blow-up or once the partial cost exceeds reject_above.
  JETDDP_FLATTEN double forwardPass(double alpha, double reject_above) {
    const int last = problem_.knots - 1;
    const double dt = problem_.dt;
    const bool close_gaps = feasible_ || alpha == 1.0;
    ++evaluations_;
    double cost = 0.0;
    dv_ = 0.0;
    State x_next = problem_.x0;
    for (int t = 0; t <= last; ++t) {
      trial_.X[t] =
          close_gaps ? x_next : State(Space::integrate(x_next, Tangent((alpha - 1.0) * gaps_[t])));
      const Tangent dx = Space::difference(traj_.X[t], trial_.X[t]);
      if (!feasible_) dv_ += gaps_[t].dot(Vxx_[t] * dx);
      if (t == last) break;
      const KnotData& d = knots_[static_cast<std::size_t>(t)];
      Control u = traj_.U[t] + alpha * d.k + d.K * dx;
      if (clamp()) u = problem_.clamp(u);
      trial_.U[t] = u;
      cost += runningCost(t, trial_.X[t], u);
      x_next = problem_.model.step(trial_.X[t], u, dt);
      if (!(cost <= reject_above) || !x_next.allFinite()) return INFINITY;
    }
    cost += problem_.terminalCost(trial_.X[last]);
    return cost <= reject_above ? cost : INFINITY;
  }

  // --verbose: a header, then one row per iteration (log()); "grad" is the stationarity
  // measure, the last four columns the support (IterationRecord).
  void logHeader() const {
    if (options_.log == nullptr) return;
    *options_.log << " iter  cost            gap       reg      step    dV_exp     grad       "
                     "zeros  exact  bound  changed\n";
  }
  void log(const IterationRecord& r) const {
    if (options_.log == nullptr) return;
    char line[192];
    std::snprintf(
        line, sizeof line, "%5d  %.8e  %.2e  %.1e  %.4f  %.3e  %.3e  %5d  %5d  %5d  %7d\n",
        r.iteration, r.cost, r.gap, r.regularization, r.step_length, r.expected_improvement,
        r.stationarity, r.zeros_within_beta, r.zeros_exact, r.at_bound, r.support_changes);
    *options_.log << line;
  }

  Problem problem_;
  SolverOptions options_;
  Callback callback_;
  TrajectoryType traj_, trial_;
  std::vector<KnotData> knots_;
  std::vector<Tangent> Vx_;
  std::vector<MatXX> Vxx_;
  std::vector<Tangent> gaps_;
  std::vector<typename Derivatives::Tensor> tensors_;  // full DDP only: f_zz per knot
  CostDerivatives<NX, NDX, NU> terminal_;
  std::vector<IterationRecord> history_;
  Eigen::LLT<MatUU> llt_;
  Eigen::Matrix<double, NU, 1 + NDX> rhs_;  // [Qu Qux], solved in place
  MatUX rhsK_;                              // Qux on the free controls (box variants)
  BoxQP<NU> box_qp_;
  KinkedQP<NU> kinked_qp_;
  SupportTracker<NU> support_;     // the controls' support, per iteration
  std::vector<CostStage> stages_;  // smoothing stages, then the problem itself
  std::size_t stage_ = 0;
  int stage_start_ = 0;  // the iteration at which the current stage began
  const std::vector<typename Problem::TermPtr>* running_ = nullptr;  // the stage's terms
  KinkedLoss<NU> phi_;  // the stage's kinked loss, dt-weighted (kinked_ only)
  int kinked_term_ = -1;
  bool kinked_ = false;
  GroupLoss<NU> groups_;  // the stage's group loss, dt-weighted (grouped_ only)
  int group_term_ = -1;
  bool grouped_ = false;
  GroupQP<NU> group_qp_;
  Control group_norms_, zero_residual_;  // addGroupSlopes' per-group buffers
  const Control unbounded_lo_ = Control::Constant(-INFINITY);
  const Control unbounded_hi_ = Control::Constant(INFINITY);
  Control Quuk_, gradient_;
  Tangent Qx_, costate_;
  MatXX Qxx_, VxxFx_;
  MatXU VxxFu_;
  double cost_ = 0.0, mu_ = 0.0, dg_ = 0.0, dq_ = 0.0, dv_ = 0.0;
  double stationarity_ = NAN;  // relativeStationarity() at the last derivative evaluation
  double gradient_norm_ = NAN, initial_gradient_norm_ = NAN;
  std::vector<Control> start_controls_;  // the solve's initial controls
  std::vector<Control> zero_controls_;   // the cold start: zero projected onto the bounds
  bool feasible_ = true;
  bool nonnegative_cost_ = false;
  SolverVariant variant_;  // the parts of the algorithm (SolverOptions::resolvedVariant)
  bool box_ = false;
  int evaluations_ = 0;
  SolverResult result_;
  TrajectoryType zero_guess_;
  Clock::time_point start_;  // of the current solve
  char message_[256] = {};
};

}  // namespace jetddp
