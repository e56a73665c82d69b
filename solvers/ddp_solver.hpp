// DDP, iLQR, FDDP, BoxDDP and BoxFDDP on a ShootingProblem: one engine whose parts are
// SolverOptions::resolvedVariant() (solver_kind.hpp: second-order terms, box subproblem,
// multiple shooting), built from one header per idea:
//
//   trajectory_derivatives.hpp  1. Fx, Fu (Jets), the stage's cost blocks, the gaps
//   backward_pass.hpp           2. the Riccati recursion and the model of the cost change
//   step_subproblem.hpp            its per-knot subproblem: Newton, box QP, kinked or group QP
//   line_search.hpp             3. forward pass and backtracking, Crocoddyl's FDDP acceptance
//   stationarity_measure.hpp       the projected gradient that a convergence claim needs
//   smoothing_continuation.hpp     the stages (smoothed problems, then the problem itself) and
//                                  the driver that runs the iteration loop once per stage
//   regularization_schedule.hpp    mu and its schedule
//   solve_record.hpp               the history, the result and its message
//   support_tracker.hpp            exact zeros and bound contacts per iteration
//   support_polish.hpp             the end of a sparse solve: projected Newton over the loss's
//                                  pieces for the whole trajectory (Bertsekas 1982)
//
// An iteration (iterateStage): derivatives; the backward pass, raising mu until it succeeds; the
// stop on the model's decrease; the line search; mu's schedule; the stop on the cost change once
// the sparsity pattern has held for settle_iterations iterations (settle_support). Where the
// loss is kept exact either stop first runs the support polish (polish_support), which settles
// the pattern itself or hands back to the iterations. `converged` needs stationarity <= its
// tolerance. All buffers are fixed-size Eigen objects allocated once in
// the constructor; an iteration allocates nothing (tests/solvers/no_allocation_test.cpp checks it).
//
//   jetddp::SolverOptions o;  o.kind = jetddp::SolverKind::Fddp;
//   jetddp::DdpSolver<Model> solver(problem, o);
//   jetddp::SolverResult r = solver.solve();            // from zero controls
//   const auto& traj = solver.solution();
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "core/solver_status.hpp"
#include "solvers/backward_pass.hpp"
#include "solvers/line_search.hpp"
#include "solvers/regularization_schedule.hpp"
#include "solvers/smoothing_continuation.hpp"
#include "solvers/solve_record.hpp"
#include "solvers/solver_options.hpp"
#include "solvers/stationarity_measure.hpp"
#include "solvers/step_subproblem.hpp"
#include "solvers/support_polish.hpp"
#include "solvers/support_tracker.hpp"
#include "solvers/trajectory_derivatives.hpp"

namespace jetddp {

// DDP, iLQR, FDDP, BoxDDP and BoxFDDP (SolverOptions::kind) on one problem: buffers made once
// here, solve() as often as needed (the file header has the loop and its parts).
template <class Model>
class DdpSolver {
 public:
  using Problem = ShootingProblem<Model>;     // what it solves
  using Traits = ModelTraits<Model>;          // the model's sizes and types
  static constexpr int NX = Traits::NX;       // state coordinates
  static constexpr int NDX = Traits::NDX;     // state tangent dimension
  static constexpr int NU = Traits::NU;       // controls
  using State = typename Traits::State;       // x (NX)
  using Control = typename Traits::Control;   // u (NU)
  using MatUX = typename Traits::MatUX;       // a feedback gain (NU x NDX)
  using TrajectoryType = Trajectory<NX, NU>;  // N states, N - 1 controls
  // Called after every iteration; return false to stop (status StoppedByCallback).
  using Callback = std::function<bool(const IterationRecord&)>;

  // Validates both (InvalidInput naming the culprit; a constrained problem is refused: the
  // augmented-Lagrangian solver takes it) and allocates every buffer of the iterations.
  DdpSolver(const Problem& problem, const SolverOptions& options = SolverOptions())
      : problem_(unconstrained(validated(problem))),
        options_(validated(options)),
        variant_(options_.resolvedVariant()),
        box_(variant_.box_subproblem && problem_.has_bounds),
        stages_(buildCostStages(problem_, options_, box_)),
        traj_(problem_.knots),
        zero_guess_(problem_.knots),
        derivatives_(problem_.knots, variant_.second_order, options_.threads,
                     options_.thread_min_work_s, options_.thread_min_knot_work_s),
        backward_(problem_.knots, options_.threads),
        line_search_(problem_.knots, options_.threads, options_.thread_min_work_s),
        polish_(problem_.knots),
        polish_trial_(problem_.knots),
        measure_(problem_.knots, options_.stationarity_absolute, options_.threads),
        support_(supportTrackerFor(problem_, clamp())),
        start_controls_(static_cast<std::size_t>(problem_.knots - 1)),
        zero_controls_(static_cast<std::size_t>(problem_.knots - 1), Control::Zero()),
        nonnegative_cost_(problem_.costIsNonNegative()),
        record_(options_.max_iterations),
        settle_changes_(static_cast<int>(options_.settle_fraction * (problem_.knots - 1) * NU)) {
    if (problem_.has_bounds)
      for (auto& u : zero_controls_) u = problem_.clamp(u);
  }

  // The callback of every later solve (empty: none).
  void setCallback(Callback callback) { callback_ = std::move(callback); }
  // The options it was made with (validated).
  const SolverOptions& options() const { return options_; }
  // Its own copy of the problem (setInitialState moves its x0).
  const Problem& problem() const { return problem_; }
  // The last solve's trajectory (the accepted iterate where it stopped).
  const TrajectoryType& solution() const { return traj_; }
  // Feedback gains of the last backward pass: u = u_t + K_t (x (-) x_t) near the solution.
  const MatUX& feedbackGain(int t) const { return backward_.step(t).K; }

  // Moves the initial state (a receding-horizon loop: the measured state). The trajectory of
  // the next solve starts here; nothing is reallocated.
  void setInitialState(const State& x0) {
    require(x0.allFinite(), "DdpSolver::setInitialState: the state is not finite");
    problem_.x0 = x0;
  }

  // The regularisation the next solve starts from (SolverOptions::reg_init), e.g. where the
  // last one ended (regularization()) when warm-starting a sequence of similar problems.
  void setInitialRegularization(double mu) {
    require(std::isfinite(mu) && mu >= 0.0,
            "DdpSolver::setInitialRegularization: needs a finite value >= 0, got ", mu);
    options_.reg_init = mu;
  }
  // The iteration budget of the next solve (SolverOptions::max_iterations), e.g. a short one
  // for an inexact inner solve of an outer loop (solvers/augmented_lagrangian.hpp).
  void setMaxIterations(int iterations) {
    require(iterations >= 1, "DdpSolver::setMaxIterations: needs at least 1, got ", iterations);
    options_.max_iterations = iterations;
  }
  // The regularisation at the end of the last solve.
  double regularization() const { return mu_.value(); }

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
  const SolverResult& solve(const TrajectoryType& guess, bool use_states = false);

 private:
  using Stage = CostStage<NX, NDX, NU>;

  // A problem with constraints needs their multipliers: AugmentedLagrangianSolver.
  static const Problem& unconstrained(const Problem& problem) {
    require(!problem.hasConstraints(), "DdpSolver: the problem has ",
            problem.constraints.size() + problem.terminal_constraints.size(),
            " constraint terms; solve it with AugmentedLagrangianSolver "
            "(solvers/augmented_lagrangian.hpp)");
    return problem;
  }

  // The problem and the options, validated before any buffer is sized from them.
  template <class T>
  static const T& validated(const T& input) {
    input.validate();
    return input;
  }

  // The start of a solve: the guess's controls (projected onto the bounds where the solver
  // clamps), its states (multiple shooting) or their rollout, the first stage, its cost and
  // the initial regularisation. False when the cost or rollout is not finite.
  bool initialize(const TrajectoryType& guess, bool use_states) {
    traj_.U = guess.U;
    if (clamp())
      for (auto& u : traj_.U) u = problem_.clamp(u);
    start_controls_ = traj_.U;  // same size: no allocation
    backward_.resetSteps();     // the box QP warm-starts from k
    support_.reset(traj_.U);
    if (use_states && variant_.multiple_shooting) {
      traj_.X = guess.X;
      feasible_ = false;
    } else {
      problem_.rollout(traj_);
      feasible_ = true;
    }
    enterStage(0);
    line_search_.resetEvaluations(1);
    mu_.reset(options_);
    stationarity_ = NAN;
    measure_.reset();
    return std::isfinite(cost_) && allFinite(traj_);
  }

  // The stage's running costs and step subproblem; the trajectory's cost under them. The
  // regularisation and the subproblems' warm starts carry over from the last stage.
  void enterStage(std::size_t k) {
    stage_ = k;
    pattern_held_ = 0;  // a new stage moves the pattern
    polish_taken_ = 0;
    polish_spent_ = false;
    polish_resumed_ = false;
    quiet_ = 0;
    subproblem_.setStage(stages_[k], box_, options_.steps_within_pieces,
                         options_.one_sided_breakpoints);
    cost_ = stageCost(problem_, stages_[k], traj_);
  }
  bool finalStage() const { return stage_ + 1 == stages_.size(); }
  const Stage& stage() const { return stages_[stage_]; }

  // The iteration loop of stage k, from iteration `first`, until the stage ends (a smoothing
  // stage: its stopping tests hand over to the next stage) or the solve stops.
  StageOutcome iterateStage(std::size_t k, int first) {
    if (k > 0) enterStage(k);  // stage 0 was entered by initialize()
    bool recalc = true;
    for (int iter = first; iter <= options_.max_iterations; ++iter) {
      // 1. Derivatives along the trajectory, after an accepted step or at a new stage.
      if (recalc && !derivatives(iter))
        return finish(SolverStatus::NonFinite, "non-finite derivatives at iteration %d", iter);
      recalc = false;
      // 2. Direction: the backward pass, with the regularisation raised until it succeeds.
      if (!direction()) {
        if (backward_.overflowed())
          return finish(SolverStatus::NonFinite,
                        "the backward pass overflowed at iteration %d (values beyond the double "
                        "range: dynamics or costs badly scaled, a time step too large?)",
                        iter);
        return finish(SolverStatus::RegularizationLimit,
                      "Q_uu is not positive definite even with regularisation %g (iteration %d)",
                      mu_.value(), iter);
      }
      IterationRecord record = startRecord(iter);
      // 3. Stopping test on the model's decrease, once the sparsity pattern has settled (the
      // regularised model underestimates the decrease that moving the last controls to their
      // zero or bound still brings).
      // After settle_iterations iterations in a row whose predicted decrease the cost cannot
      // resolve, the model is believed, pattern or not: what still changes then moves by
      // round-off (an L1 control dithering around 1e-9).
      quiet_ = feasible_ && record.stop_measure < kUnresolvable * std::max(1.0, std::abs(cost_))
                   ? quiet_ + 1
                   : 0;
      if (feasible_ && record.stop_measure < options_.gradient_tolerance) {
        if (!finalStage()) return {StageOutcome::NextStage, iter + 1};
        if (supportSettled() || quiet_ >= options_.settle_iterations || polishes()) {
          const StageOutcome stop = stopOnModelDecrease(record);
          if (stop.end != StageOutcome::Resume) return stop;
          iter = stop.next_iteration - 1;  // the loop's ++iter makes it next_iteration
          recalc = true;
          continue;
        }
      }
      // 4. Line search.
      const LineSearchStep step = record_.timed(&SolvePhaseTimes::line_search_s, [this] {
        return line_search_.search(problem_, stage(), backward_, derivatives_, traj_, cost_,
                                   feasible_, clamp(), nonnegative_cost_, dg_, dq_, options_);
      });
      record_.countSideBySide(step.side_by_side);
      if (step.alpha > 0.0) {
        record.step_expected = step.expected;
        record.step_actual = step.decrease;
      }
      recalc = step.alpha > 0.0;
      // 5. Regularisation update.
      if (!mu_.afterStep(step.alpha, options_)) {
        completeRecord(record, 0.0);
        return finish(SolverStatus::LineSearchFailed,
                      "no step length decreased the cost with regularisation at its maximum %g "
                      "(iteration %d)",
                      mu_.value(), iter);
      }
      completeRecord(record, step.alpha);
      if (callback_ && !callback_(record)) return stoppedByCallback(iter);
      // 6. Stopping test on the cost change (a smoothing stage: its own, and its budget).
      const bool stage_ends = !finalStage() && endsStage(step, iter - (first - 1));
      if (finalStage() && smallCostChange(step, options_.cost_tolerance) &&
          (supportSettled() || polishes())) {
        const StageOutcome stop = stopOnCostChange(step.decrease, iter);
        if (stop.end != StageOutcome::Resume) return stop;
        iter = stop.next_iteration - 1;
        recalc = true;
        continue;
      }
      if (record.time_s >= options_.max_time_s)
        return finish(SolverStatus::TimeLimit, "reached the time limit %g s after %d iterations",
                      options_.max_time_s, iter);
      if (stage_ends) return {StageOutcome::NextStage, iter + 1};
    }
    return {StageOutcome::OutOfIterations, 0};
  }

  // Step 1: derivatives and gaps, and the stationarity measure where it is defined (a
  // feasible trajectory of the problem itself). False on a non-finite value.
  // On threads the iteration's first backward pass runs beside the derivatives, following the
  // knots as they are done (TrajectoryDerivatives::computeBeside); direction() takes its
  // outcome. Its time is the backward pass's, the rest of the region the derivatives'. A
  // backward pass with threads of its own (large states: BackwardPass::teamed) follows the
  // derivatives instead.
  bool derivatives(int iter) {
    double backward_s = 0.0;
    const double start = record_.seconds();
    const auto backward = [&] {
      const double begin = record_.seconds();
      record_.countBackwardPass();
      pending_backward_ = backward_.run(problem_, derivatives_, traj_.U, mu_.value(), feasible_,
                                        subproblem_, stage().exactLoss())
                              ? PendingBackward::Succeeded
                              : PendingBackward::Failed;
      backward_s = record_.seconds() - begin;
    };
    const bool finite =
        backward_.teamed()
            ? derivatives_.compute(problem_, stage(), traj_, feasible_) && (backward(), true)
            : derivatives_.computeBeside(problem_, stage(), traj_, feasible_, backward);
    record_.addPhaseTime(&SolvePhaseTimes::backward_s, backward_s);
    record_.addPhaseTime(&SolvePhaseTimes::derivatives_s, record_.seconds() - start - backward_s);
    if (!finite) return false;
    stationarity_ = NAN;
    if (!feasible_ || !finalStage()) return true;
    // At the first iteration of a feasible start the trajectory is the initial controls'
    // rollout: the measure's reference is its gradient.
    if (iter == 1 && !options_.stationarity_from_zero_controls)
      measure_.setReference(record_.timed(&SolvePhaseTimes::stationarity_s, [this] {
        return measure_.projectedGradientNorm(problem_, stage(), derivatives_, traj_.U, clamp());
      }));
    stationarity_ = measuredStationarity();
    return true;
  }
  bool computeDerivatives() {
    return record_.timed(&SolvePhaseTimes::derivatives_s, [this] {
      return derivatives_.compute(problem_, stage(), traj_, feasible_);
    });
  }
  double measuredStationarity() {
    return record_.timed(&SolvePhaseTimes::stationarity_s, [this] {
      return measure_.relative(
          problem_, stage(), derivatives_, traj_.U, clamp(),
          options_.stationarity_from_zero_controls ? zero_controls_ : start_controls_);
    });
  }

  // Step 2: gains and value function by the backward pass, raising the regularisation until
  // Q_uu is positive definite; then the model's expected decrease. False at reg_max.
  bool direction() {
    bool done = pending_backward_ == PendingBackward::None
                    ? backwardPass()
                    : pending_backward_ == PendingBackward::Succeeded;
    pending_backward_ = PendingBackward::None;
    while (!done) {
      if (backward_.overflowed() || !mu_.raise(options_)) return false;
      done = backwardPass();
    }
    backward_.expectedImprovement(derivatives_, feasible_, stage().exactLoss(), problem_.knots, dg_,
                                  dq_);
    return true;
  }

  bool backwardPass() {
    record_.countBackwardPass();
    return record_.timed(&SolvePhaseTimes::backward_s, [this] {
      return backward_.run(problem_, derivatives_, traj_.U, mu_.value(), feasible_, subproblem_,
                           stage().exactLoss());
    });
  }

  IterationRecord startRecord(int iter) const {
    IterationRecord record;
    record.iteration = iter;
    record.regularization = mu_.value();
    record.expected_improvement = dg_ + 0.5 * dq_;
    record.stop_measure = std::abs(dg_ + 0.5 * dq_);
    record.stationarity = stationarity_;
    record.smoothing_stage = finalStage() ? 0 : static_cast<int>(stage_) + 1;
    return record;
  }
  // The record after the iteration's step of length alpha (0: none): cost, gap (a step of
  // length alpha leaves (1 - alpha) of every gap open), time and support; kept and logged.
  void completeRecord(IterationRecord& record, double alpha) {
    record.cost = cost_;
    record.step_length = alpha;
    record.gap = feasible_ ? 0.0 : (1.0 - alpha) * derivatives_.gapNorm();
    record.time_s = record_.seconds();
    const SupportCounts& c = support_.update(traj_.U);
    record.zeros_exact = c.exact_zero;
    record.zeros_within_beta = c.within_beta;
    record.at_bound = c.at_bound;
    record.support_changes = c.changed;
    // A step shorter than settle_min_step neither holds the pattern nor resets it unless it
    // changes it (solver_options.hpp: a crawl is not a settled pattern).
    if (c.changed > settle_changes_)
      pattern_held_ = 0;
    else if (alpha >= options_.settle_min_step)
      ++pattern_held_;
    record_.add(record, options_.log);
  }

  // The stop the callback asks for, after iteration iter.
  StageOutcome stoppedByCallback(int iter) {
    return finish(SolverStatus::StoppedByCallback,
                  "the callback stopped the solver at iteration %d", iter);
  }

  // Step 3: the model predicts (almost) no decrease. Convergence only where the gradient is
  // small too: a huge regularisation or curvature floor shrinks every step, and with it the
  // decrease.
  StageOutcome stopOnModelDecrease(IterationRecord& record) {
    completeRecord(record, 0.0);
    // The solve goes on past this record where the polish runs: the callback sees it then.
    if (polishes() && callback_ && !callback_(record)) return stoppedByCallback(record.iteration);
    const int iter = polishSupport(record.iteration);
    if (polish_callback_stop_) return stoppedByCallback(iter);
    if (polishHandsBack()) return {StageOutcome::Resume, iter + 1};
    if (stationarity_ <= options_.stationarity_tolerance)
      return finish(SolverStatus::Converged,
                    "expected improvement %g below gradient tolerance %g, stationarity %.3g "
                    "<= %g (projected gradient %.3g)%s",
                    record.stop_measure, options_.gradient_tolerance, stationarity_,
                    options_.stationarity_tolerance, measure_.gradientNorm(),
                    patternHeld().c_str());
    return finish(SolverStatus::Stalled,
                  "expected improvement %g below gradient tolerance %g but stationarity %.3g "
                  "> %g (projected gradient %.3g): the steps are frozen (regularisation %g)",
                  record.stop_measure, options_.gradient_tolerance, stationarity_,
                  options_.stationarity_tolerance, measure_.gradientNorm(), mu_.value());
  }

  // Step 6: an accepted step that changed the (feasible) cost by less than `tolerance`
  // relative.
  bool smallCostChange(const LineSearchStep& step, double tolerance) const {
    return step.alpha > 0.0 && feasible_ &&
           std::abs(step.decrease) < tolerance * std::max(1.0, std::abs(cost_));
  }
  // A smoothing stage ends on its own cost tolerance or after its budget of iterations.
  bool endsStage(const LineSearchStep& step, int iterations_in_stage) const {
    return smallCostChange(step, options_.smoothing_tolerance) ||
           iterations_in_stage >= options_.smoothing_stage_iterations;
  }
  // Whether the stopping rules may stop here: the sparsity pattern (zeros, bound contacts) has
  // held for settle_iterations iterations (SolverOptions::settle_support, settle_fraction), or
  // the problem has no loss that makes zeros.
  bool supportSettled() const {
    return !options_.settle_support || !support_.sparse() ||
           pattern_held_ >= options_.settle_iterations;
  }

  // The converged message's account of the sparsity pattern: how long it held and, where an
  // iteration may change some controls and still count as holding (settle_fraction), how
  // many; nothing for a problem without a sparse loss (no pattern to hold).
  std::string patternHeld() const {
    if (!support_.sparse()) return "";
    std::string text = concat(", sparsity pattern held for ", pattern_held_, " iterations");
    if (settle_changes_ > 0)
      text += concat(" (each changing at most ", settle_changes_, " of ", (problem_.knots - 1) * NU,
                     " controls)");
    if (polish_taken_ > 0)
      text += concat(", support polished in ", polish_taken_, " steps, ended by ", polish_end_,
                     polish_resumed_ ? " (DDP iterations went on after it)" : "");
    return text;
  }

  // A small cost change alone may be slow progress: the gradient where the step landed decides.
  StageOutcome stopOnCostChange(double decrease, int iter) {
    if (!computeDerivatives())
      return finish(SolverStatus::NonFinite, "non-finite derivatives at iteration %d", iter);
    stationarity_ = measuredStationarity();
    iter = polishSupport(iter);
    if (polish_callback_stop_) return stoppedByCallback(iter);
    if (polishHandsBack()) return {StageOutcome::Resume, iter + 1};
    if (stationarity_ <= options_.stationarity_tolerance)
      return finish(SolverStatus::Converged,
                    "cost change %g below cost tolerance %g (relative), stationarity %.3g <= "
                    "%g (projected gradient %.3g)%s",
                    std::abs(decrease), options_.cost_tolerance, stationarity_,
                    options_.stationarity_tolerance, measure_.gradientNorm(),
                    patternHeld().c_str());
    return finish(SolverStatus::Stalled,
                  "cost change %g below cost tolerance %g (relative) but stationarity %.3g > "
                  "%g (projected gradient %.3g)",
                  std::abs(decrease), options_.cost_tolerance, stationarity_,
                  options_.stationarity_tolerance, measure_.gradientNorm());
  }

  // Whether the support polish runs at this stop (SolverOptions::polish_support): a feasible
  // trajectory in the last stage, whose sparse loss the kinked subproblem keeps exact. It then
  // settles the pattern itself, so the stopping rules need not wait for it to hold.
  bool polishes() const {
    return options_.polish_support && options_.polish_steps > 0 && !polish_spent_ && feasible_ &&
           finalStage() && stage().subproblem == StepSubproblemKind::Kinked && support_.sparse();
  }

  // The support polish (support_polish.hpp) where the solve is about to stop: trajectory-wide
  // projected-Newton steps on the exact model, each accepted when the true cost falls by a
  // tenth of the predicted decrease (else mu x 10), until the model predicts nothing the cost
  // can resolve. Each step is an iteration (logged, counted); the derivatives and stationarity
  // are then the polished trajectory's. Returns the last iteration's number.
  int polishSupport(int iter) {
    hand_back_ = false;
    polish_callback_stop_ = false;
    if (!polishes()) return iter;
    double mu = std::max(mu_.value(), options_.reg_min);
    bool moved = false;
    polish_spent_ = true;
    polish_settled_ = false;
    polish_taken_ = 0;
    polish_end_ = "its step limit";
    while (polish_taken_ < options_.polish_steps && iter < options_.max_iterations) {
      double predicted = 0.0;
      const bool descent = record_.timed(&SolvePhaseTimes::backward_s, [&] {
        return polish_.solve(problem_, derivatives_, traj_.U, stage().phi, clamp(), mu, predicted);
      });
      if (!descent || !(predicted > kUnresolvable * std::max(1.0, std::abs(cost_)))) {
        polish_end_ = polish_.complete() ? "no descent left in its model"
                                         : "its model's inner iteration limit";
        polish_settled_ = polish_.complete();
        break;
      }
      ++polish_taken_;
      const double trial_cost = record_.timed(&SolvePhaseTimes::line_search_s, [&] {
        polish_.rollout(problem_, derivatives_, traj_, stage().phi, polish_trial_);
        return stageCost(problem_, stage(), polish_trial_);
      });
      line_search_.resetEvaluations(line_search_.evaluations() + 1);
      IterationRecord record;
      record.iteration = ++iter;
      record.regularization = mu;
      record.expected_improvement = predicted;
      record.stop_measure = predicted;
      record.stationarity = stationarity_;
      const double decrease = cost_ - trial_cost;
      const bool accept = std::isfinite(trial_cost) && decrease >= 0.1 * predicted;
      if (accept) {
        std::swap(traj_.X, polish_trial_.X);
        std::swap(traj_.U, polish_trial_.U);
        cost_ = trial_cost;
        record.step_expected = predicted;
        record.step_actual = decrease;
        // The trust-region rule: mu falls only after a step the model predicted well.
        if (decrease >= 0.75 * predicted) mu = std::max(mu / options_.reg_factor, options_.reg_min);
        moved = true;
      } else {
        mu *= options_.reg_factor;
      }
      completeRecord(record, accept ? 1.0 : 0.0);
      if (callback_ && !callback_(record)) {
        polish_callback_stop_ = true;
        return iter;
      }
      if (!accept && mu > options_.reg_max) {
        polish_end_ = "regularisation at its maximum";
        break;
      }
      if (accept && !computeDerivatives()) break;
      // Done when a step of a complete inner solve changes no control's state and the cost by
      // less than the tolerance (a truncated one may change none and still be far from M's
      // minimum).
      if (accept && support_.counts().changed == 0 && polish_.complete() &&
          decrease < options_.cost_tolerance * std::max(1.0, std::abs(cost_))) {
        polish_end_ = "a step that changed no control";
        polish_settled_ = true;
        break;
      }
    }
    if (moved) stationarity_ = measuredStationarity();
    hand_back_ = !polish_settled_ || !(stationarity_ <= options_.stationarity_tolerance);
    polish_resumed_ = hand_back_;
    return iter;
  }
  // Whether the polish that just ran leaves the solve unfinished: it ended without settling
  // the pattern (its step limit, mu at its maximum) or short of the stationarity tolerance.
  // DDP's iterations then go on from the polished trajectory with the polish spent, under the
  // stopping rules that wait for the pattern to hold (a frozen solve then stops as stalled or
  // at the iteration limit, as without the polish; no stop claims what the polish did not
  // reach).
  bool polishHandsBack() const { return hand_back_; }

  bool clamp() const { return (options_.clamp_controls || box_) && problem_.has_bounds; }
  static bool allFinite(const TrajectoryType& traj) {
    for (const auto& x : traj.X)
      if (!x.allFinite()) return false;
    for (const auto& u : traj.U)
      if (!u.allFinite()) return false;
    return true;
  }

  // Records the outcome (solve_record.hpp).
  template <class... Args>
  StageOutcome finish(SolverStatus status, const char* format, Args... args) {
    // A stop inside a smoothing stage reports the cost of the problem itself.
    if (!finalStage()) enterStage(stages_.size() - 1);
    SolveOutcome outcome;
    outcome.evaluations = line_search_.evaluations();
    outcome.cost = cost_;
    outcome.gap_without_history = feasible_ ? 0.0 : derivatives_.gapNorm();
    outcome.stationarity = stationarity_;
    outcome.gradient_norm = measure_.gradientNorm();
    // Never claim success on a non-finite solution.
    if (status == SolverStatus::Converged && (!std::isfinite(cost_) || !allFinite(traj_)))
      record_.finish(outcome, SolverStatus::NonFinite, "the solution holds non-finite values");
    else if (status != SolverStatus::NonFinite && std::isinf(outcome.gradient_norm))
      // Whatever stopped the solve (a Q_uu no regularisation repairs, frozen steps), the truth
      // is the overflow: the gradient itself left the double range.
      record_.finish(outcome, SolverStatus::NonFinite,
                     "the cost's gradient overflowed (projected gradient inf): values beyond the "
                     "double range, dynamics or costs badly scaled (a time step too large?)");
    else
      record_.finish(outcome, status, format, args...);
    return {StageOutcome::Stopped, 0};
  }

  Problem problem_;
  SolverOptions options_;
  SolverVariant variant_;      // the parts of the algorithm (SolverOptions::resolvedVariant)
  bool box_;                   // the step keeps the bounds (box subproblem, finite bounds)
  std::vector<Stage> stages_;  // smoothing stages, then the problem itself
  TrajectoryType traj_, zero_guess_;
  TrajectoryDerivatives<Model> derivatives_;
  BackwardPass<Model> backward_;
  StepSubproblem<NU, NDX> subproblem_;
  LineSearch<Model> line_search_;
  SupportPolish<Model> polish_;
  TrajectoryType polish_trial_;  // the polished controls' rollout
  StationarityMeasure<Model> measure_;
  SupportTracker<NU> support_;           // the controls' support, per iteration
  std::vector<Control> start_controls_;  // the solve's initial controls
  std::vector<Control> zero_controls_;   // the cold start: zero projected onto the bounds
  bool nonnegative_cost_;
  Callback callback_;
  SolveRecord record_;  // the history and the result
  std::size_t stage_ = 0;
  int settle_changes_;           // changes of the pattern an iteration may make and leave it held
  int pattern_held_ = 0;         // iterations the sparsity pattern has held
  int polish_taken_ = 0;         // support polish steps before the stop (polishSupport)
  bool polish_spent_ = false;    // the polish has run in this stage (it runs once)
  bool polish_settled_ = false;  // ... and ended on a settled pattern (no descent, no change)
  bool hand_back_ = false;       // the polish that just ran leaves the solve unfinished
  bool polish_resumed_ = false;  // ... and so the iterations went on after it
  bool polish_callback_stop_ = false;  // the callback stopped the solve in the polish
  const char* polish_end_ = "";        // what ended them
  int quiet_ = 0;  // iterations in a row whose predicted decrease is below kUnresolvable
  // A decrease, relative to the cost, that a sum of double-precision terms cannot confirm.
  static constexpr double kUnresolvable = 1e-11;
  RegularizationSchedule mu_;
  double cost_ = 0.0, dg_ = 0.0, dq_ = 0.0;
  double stationarity_ = NAN;  // the measure at the last derivative evaluation
  bool feasible_ = true;
  // The backward pass run beside the derivatives, not yet taken by direction().
  enum class PendingBackward { None, Succeeded, Failed } pending_backward_ = PendingBackward::None;
};

// Out of the class (not inline), so that a build can compile a model's solver once and declare
// it `extern template` elsewhere (problems/instances/, JETDDP_COMPILED_SOLVERS).
template <class Model>
const SolverResult& DdpSolver<Model>::solve(const TrajectoryType& guess, bool use_states) {
  problem_.validateTrajectory(guess, "DdpSolver::solve");
  record_.start(options_.log);
  if (!initialize(guess, use_states)) {
    finish(SolverStatus::NonFinite, "the initial guess gives a non-finite cost or rollout");
    return record_.result();
  }
  const StageOutcome outcome = runStages(
      stages_.size(), [this](std::size_t k, int first) { return iterateStage(k, first); });
  if (outcome.end == StageOutcome::OutOfIterations) {
    if (!supportSettled())
      finish(SolverStatus::MaxIterations,
             "reached the iteration limit %d with the sparsity pattern still changing (%d "
             "controls changed their zero or bound state in the last iteration, held for %d "
             "iterations)",
             options_.max_iterations, support_.counts().changed, pattern_held_);
    else
      finish(SolverStatus::MaxIterations, "reached the iteration limit %d",
             options_.max_iterations);
  }
  return record_.result();
}

}  // namespace jetddp
