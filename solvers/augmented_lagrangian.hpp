// An augmented-Lagrangian solver around the DDP family, for problems with constraints.
//
//   min_U J(U)   s.t.  h(t, x_t, u_t) = 0,  g(t, x_t, u_t) <= 0   (core/constraint_term.hpp)
//
// The method is the first-order augmented Lagrangian with safeguarded multipliers of Birgin and
// Martinez (Practical Augmented Lagrangian Methods for Constrained Optimization, SIAM 2014,
// Algorithm 4.1), the outer loop of ALTRO's AL-iLQR (Howell, Jackson, Manchester, IROS 2019):
//   1. inner solve: min_U J(U) + sum_k sum_t psi(c_k(t); lambda_k,t, rho_k) with the DDP solver
//      of SolverOptions::kind (psi: core/constraint_term.hpp), warm-started from the last one;
//   2. lambda <- clip(lambda + rho c), clipped at 0 for inequalities and at +-multiplier_max;
//   3. rho_k <- min(rho_k * penalty_scale, penalty_max) for every term whose violation did not
//      fall below violation_decrease times its last one.
// The inner solver keeps its own subproblems, so control bounds stay in the box QP and a kinked
// L1 loss keeps exact zeros (u == 0.0); only the constraints become penalties.
//
// Statuses: Converged only when the violation (infinity norm of |h| and max(0, g) over every
// knot, AugmentedLagrangianOptions::constraint_tolerance) is below its tolerance and the last
// inner solve converged (its stationarity, of the augmented Lagrangian, below the inner
// tolerance); Infeasible when the penalty reached penalty_max and the violation stopped falling;
// MaxIterations when the outer iterations ran out; an inner failure's own status otherwise.
// The result's cost is the problem's own J (no penalty); its history holds every inner
// iteration in order (numbered on, time since the constrained solve began), whose cost column is
// the augmented objective that iteration minimised and constraint_violation the violation after
// it. The first inner solve runs SolverOptions as given (smoothing stages included), the later
// ones warmStartOptions() of them (for the augmented problem), within warm_max_iterations each
// while the constraints are violated (inexact inner solves, as ALTRO's) and to
// SolverOptions::max_iterations once they hold.
//
//   jetddp::AugmentedLagrangianSolver<Model> solver(problem, options);   // problem.constraints
//   const jetddp::SolverResult& r = solver.solve();
//   r.constraint_violation, r.multiplier_norm, r.outer_iterations;  solver.solution();
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/shooting_problem.hpp"
#include "solvers/augmented_lagrangian_cost.hpp"
#include "solvers/augmented_lagrangian_options.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

// The constrained problem's solver: the outer loop of the header around two DdpSolvers (the
// first inner solve's and the warm-started later ones'), sized once.
template <class Model>
class AugmentedLagrangianSolver {
 public:
  using Problem = ShootingProblem<Model>;                   // with constraints
  using Inner = DdpSolver<Model>;                           // the inner solver
  using TrajectoryType = typename Problem::TrajectoryType;  // X (N states), U (N-1 controls)
  using MatUX = typename Inner::MatUX;                      // a feedback gain (NU x NDX)
  using Callback = typename Inner::Callback;                // per inner iteration

  // Throws InvalidInput for a problem without constraints or bad options, naming the field.
  AugmentedLagrangianSolver(const Problem& problem, const SolverOptions& options = SolverOptions(),
                            const AugmentedLagrangianOptions& al = AugmentedLagrangianOptions())
      : problem_(validated(problem)),
        al_(validatedOptions(al)),
        augmented_(augment(problem_)),
        cold_(augmented_, options),
        warm_(augmented_, warmStartOptions(augmented_, options)) {
    violations_.reserve(static_cast<std::size_t>(options.max_iterations) + 1);
    from_ = TrajectoryType(problem_.knots);
    std::size_t rows = 0;
    for (const auto& m : state_) rows = std::max(rows, static_cast<std::size_t>(m->rows));
    residual_.resize(rows);
    now_.resize(state_.size());
    previous_.resize(state_.size());
  }

  // Called after every inner iteration with its record (constraint_violation set, numbered
  // across the inner solves); return false to stop (StoppedByCallback).
  void setCallback(Callback callback) { callback_ = std::move(callback); }
  // The problem as given, constraints included.
  const Problem& problem() const { return problem_; }
  // The outer loop's settings.
  const AugmentedLagrangianOptions& constraintOptions() const { return al_; }
  // The trajectory of the last inner solve.
  const TrajectoryType& solution() const { return last().solution(); }
  // Feedback gains of the last inner backward pass.
  const MatUX& feedbackGain(int t) const { return last().feedbackGain(t); }
  // The multipliers and penalty of constraint k: problem().constraints, then
  // problem().terminal_constraints (its lambda has rows at every knot; a terminal term's live
  // at knot N-1).
  const ConstraintMultipliers& multipliers(std::size_t k) const { return *state_.at(k); }

  // Solves from zero controls (rolled out from x0).
  const SolverResult& solve() {
    TrajectoryType zero(problem_.knots);
    return solve(zero, false);
  }

  // Solves from `guess` (use_states: FDDP keeps its states, as DdpSolver::solve).
  const SolverResult& solve(const TrajectoryType& guess, bool use_states = false);

 private:
  static const Problem& validated(const Problem& problem) {
    problem.validate();
    require(problem.hasConstraints(),
            "AugmentedLagrangianSolver: the problem has no constraints (solve it with DdpSolver)");
    return problem;
  }
  static const AugmentedLagrangianOptions& validatedOptions(const AugmentedLagrangianOptions& o) {
    o.validate();
    return o;
  }

  // The problem without its constraints, each one's penalty a cost term instead.
  Problem augment(const Problem& problem) {
    Problem out = problem;
    out.constraints.clear();
    out.terminal_constraints.clear();
    for (const auto& c : problem.constraints) {
      state_.push_back(
          std::make_shared<ConstraintMultipliers>(problem.knots, c->rows(), al_.penalty_initial));
      out.running.push_back(
          std::make_shared<AugmentedLagrangianCost<Problem::NX, Problem::NDX, Problem::NU>>(
              c, state_.back(), 1.0 / problem.dt));
    }
    for (const auto& c : problem.terminal_constraints) {
      state_.push_back(
          std::make_shared<ConstraintMultipliers>(problem.knots, c->rows(), al_.penalty_initial));
      out.terminal.push_back(
          std::make_shared<AugmentedLagrangianCost<Problem::NX, Problem::NDX, Problem::NU>>(
              c, state_.back(), 1.0));
    }
    return out;
  }

  const Inner& last() const { return used_warm_ ? warm_ : cold_; }

  // Constraint k (running ones first) and whether it is terminal.
  const typename Problem::ConstraintPtr& constraint(std::size_t k) const {
    return k < problem_.constraints.size()
               ? problem_.constraints[k]
               : problem_.terminal_constraints[k - problem_.constraints.size()];
  }
  bool terminal(std::size_t k) const { return k >= problem_.constraints.size(); }

  // The violation of constraint k along `traj` (NaN when a residual is).
  double violation(std::size_t k, const TrajectoryType& traj) const {
    const auto& c = constraint(k);
    const typename Problem::Control zero = Problem::Control::Zero();
    if (terminal(k)) return c->violation(problem_.knots - 1, traj.X.back(), zero);
    double v = 0.0;
    for (int t = 0; t + 1 < problem_.knots; ++t) {
      const double vt = c->violation(t, traj.X[t], traj.U[t]);
      if (std::isnan(vt)) return NAN;
      v = std::max(v, vt);
    }
    return v;
  }

  // Step 2 of the method for constraint k, at the trajectory of the last inner solve.
  void updateMultipliers(std::size_t k, const TrajectoryType& traj) {
    ConstraintMultipliers& m = *state_[k];
    const auto& c = constraint(k);
    const typename Problem::Control zero = Problem::Control::Zero();
    if (terminal(k)) {
      c->updateMultipliers(problem_.knots - 1, traj.X.back(), zero, m.at(problem_.knots - 1),
                           m.rho);
    } else {
      for (int t = 0; t + 1 < problem_.knots; ++t)
        c->updateMultipliers(t, traj.X[t], traj.U[t], m.at(t), m.rho);
    }
    for (double& l : m.lambda) l = std::clamp(l, -al_.multiplier_max, al_.multiplier_max);
  }

  // Birgin and Martinez's first penalty (AugmentedLagrangianOptions::penalty_initial = 0), at
  // the rollout of the guess's controls.
  double automaticPenalty(const TrajectoryType& guess) {
    from_.U = guess.U;
    if (problem_.has_bounds)
      for (auto& u : from_.U) u = problem_.clamp(u);
    problem_.rollout(from_);
    double squares = 0.0;
    const typename Problem::Control zero = Problem::Control::Zero();
    for (std::size_t k = 0; k < state_.size(); ++k) {
      const auto& c = constraint(k);
      const auto add = [&](int t, const typename Problem::State& x,
                           const typename Problem::Control& u) {
        c->residual(t, x, u, residual_.data());
        for (int i = 0; i < c->rows(); ++i) {
          const double r = residual_[static_cast<std::size_t>(i)];
          const double v = c->type() == ConstraintType::Equality ? r : std::max(0.0, r);
          squares += v * v;
        }
      };
      if (terminal(k)) {
        add(problem_.knots - 1, from_.X.back(), zero);
      } else {
        for (int t = 0; t + 1 < problem_.knots; ++t) add(t, from_.X[t], from_.U[t]);
      }
    }
    const double cost = std::abs(problem_.cost(from_));
    const double rho = 10.0 * std::max(1.0, cost) / std::max(1.0, 0.5 * squares);
    // A non-finite start leaves the decision to the inner solve, which reports it.
    return std::isfinite(rho) ? std::clamp(rho, 1e-8, std::min(1e8, al_.penalty_max)) : 1.0;
  }

  double multiplierNorm() const {
    double n = 0.0;
    for (const auto& m : state_)
      for (double l : m->lambda) n = std::max(n, std::abs(l));
    return n;
  }
  bool penaltiesAtMaximum() const {
    for (const auto& m : state_)
      if (m->rho < al_.penalty_max) return false;
    return true;
  }

  // The inner solve's history appended to the result's, renumbered, with its violations (the
  // callback's; a stop's last record, which no callback saw, gets the solution's).
  void appendHistory(const SolverResult& inner, double offset_s, double final_violation,
                     int outer) {
    for (std::size_t i = 0; i < inner.history.size(); ++i) {
      IterationRecord r = inner.history[i];
      r.outer_iteration = outer;
      r.iteration = static_cast<int>(result_.history.size()) + 1;
      r.time_s += offset_s;
      r.constraint_violation = i < violations_.size()          ? violations_[i]
                               : i + 1 == inner.history.size() ? final_violation
                                                               : NAN;
      result_.history.push_back(r);
    }
    result_.iterations = static_cast<int>(result_.history.size());
    result_.evaluations += inner.evaluations;
    result_.phases.derivatives_s += inner.phases.derivatives_s;
    result_.phases.backward_s += inner.phases.backward_s;
    result_.phases.line_search_s += inner.phases.line_search_s;
    result_.phases.stationarity_s += inner.phases.stationarity_s;
    result_.phases.backward_passes += inner.phases.backward_passes;
    result_.phases.rollouts += inner.phases.rollouts;
    result_.phases.side_by_side += inner.phases.side_by_side;
  }

  Problem problem_;
  AugmentedLagrangianOptions al_;
  std::vector<std::shared_ptr<ConstraintMultipliers>> state_;  // filled by augment()
  Problem augmented_;
  Inner cold_;  // the first inner solve: the options as given
  Inner warm_;  // the later ones, warm-started
  bool used_warm_ = false;
  Callback callback_;
  std::vector<double> violations_;      // of the current inner solve, per iteration
  std::vector<double> now_, previous_;  // per constraint: this and the last outer iteration
  TrajectoryType from_;                 // the warm start of the next inner solve
  std::vector<double> residual_;        // one constraint's rows at one knot
  SolverResult result_;
};

template <class Model>
const SolverResult& AugmentedLagrangianSolver<Model>::solve(const TrajectoryType& guess,
                                                            bool use_states) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double rho = al_.penalty_initial > 0.0 ? al_.penalty_initial : automaticPenalty(guess);
  for (auto& m : state_) {
    std::fill(m->lambda.begin(), m->lambda.end(), 0.0);
    m->rho = rho;
  }
  result_ = SolverResult();
  used_warm_ = false;
  const std::size_t terms = state_.size();
  std::fill(previous_.begin(), previous_.end(), std::numeric_limits<double>::infinity());
  double previous_total = std::numeric_limits<double>::infinity();
  int stuck = 0;  // outer iterations in a row at penalty_max without a falling violation
  SolverStatus status = SolverStatus::MaxIterations;
  std::string message;
  for (int outer = 1; outer <= al_.max_outer_iterations; ++outer) {
    Inner& inner = outer == 1 ? cold_ : warm_;
    if (outer > 1) {
      // Warm: from the last inner solution (a copy: warm_ may be the solver that holds it),
      // with the regularisation it ended at.
      from_ = last().solution();
      inner.setInitialRegularization(last().regularization());
      // Inexact while the constraints are violated; once they hold, a solve to convergence.
      const int full = cold_.options().max_iterations;
      inner.setMaxIterations(previous_total <= al_.constraint_tolerance
                                 ? full
                                 : std::min(full, al_.warm_max_iterations));
    }
    used_warm_ = outer > 1;
    violations_.clear();
    const double offset_s = elapsed();
    const int numbered = static_cast<int>(result_.history.size());
    inner.setCallback([this, &inner, numbered, offset_s, outer](const IterationRecord& record) {
      const double v = problem_.constraintViolation(inner.solution());
      violations_.push_back(v);
      if (!callback_) return true;
      IterationRecord shown = record;
      shown.iteration = numbered + record.iteration;
      shown.time_s += offset_s;
      shown.constraint_violation = v;
      shown.outer_iteration = outer;
      return callback_(shown);
    });
    const SolverResult& r = outer == 1 ? inner.solve(guess, use_states) : inner.solve(from_, true);
    appendHistory(r, offset_s, problem_.constraintViolation(inner.solution()), outer);
    result_.outer_iterations = outer;
    result_.stationarity = r.stationarity;
    result_.gradient_norm = r.gradient_norm;
    result_.gap = r.gap;
    const TrajectoryType& traj = inner.solution();
    double total = 0.0;
    for (std::size_t k = 0; k < terms; ++k) {
      now_[k] = violation(k, traj);
      total = std::isnan(now_[k]) || std::isnan(total) ? NAN : std::max(total, now_[k]);
    }
    result_.constraint_violation = total;
    const bool inner_failed =
        r.status != SolverStatus::Converged && r.status != SolverStatus::MaxIterations &&
        r.status != SolverStatus::Stalled && r.status != SolverStatus::LineSearchFailed;
    if (inner_failed || std::isnan(total)) {
      status = std::isnan(total) ? SolverStatus::NonFinite : r.status;
      message = "outer iteration " + std::to_string(outer) + ": inner solve " +
                to_string(r.status) + ": " + r.message;
      break;
    }
    if (total <= al_.constraint_tolerance && r.converged()) {
      // The multipliers of the solution: the inner solve's stationarity is the Lagrangian's
      // with these, lambda + rho c (the first-order estimate at the point reached).
      for (std::size_t k = 0; k < terms; ++k) updateMultipliers(k, traj);
      status = SolverStatus::Converged;
      message = concat("constraints met (violation ", total, " <= ", al_.constraint_tolerance,
                       ") and the inner solve converged after ", outer, " outer iterations");
      break;
    }
    if (elapsed() >= cold_.options().max_time_s) {
      status = SolverStatus::TimeLimit;
      message = concat("reached the time limit ", cold_.options().max_time_s, " s after ", outer,
                       " outer iterations (violation ", total, ")");
      break;
    }
    // Infeasible: the largest penalty no longer moves the violation (two outer iterations in a
    // row with less than a 1% decrease).
    stuck =
        penaltiesAtMaximum() && total > al_.constraint_tolerance && total > 0.99 * previous_total
            ? stuck + 1
            : 0;
    if (stuck >= 2) {
      status = SolverStatus::Infeasible;
      message = concat("the constraints stay violated by ", total, " (tolerance ",
                       al_.constraint_tolerance, ") at the largest penalty ", al_.penalty_max,
                       " after ", outer, " outer iterations");
      break;
    }
    for (std::size_t k = 0; k < terms; ++k) {
      updateMultipliers(k, traj);
      if (now_[k] > al_.constraint_tolerance && now_[k] > al_.violation_decrease * previous_[k])
        state_[k]->rho = std::min(state_[k]->rho * al_.penalty_scale, al_.penalty_max);
    }
    previous_ = now_;
    previous_total = total;
    if (outer == al_.max_outer_iterations) {
      status = SolverStatus::MaxIterations;
      message = concat("reached the outer iteration limit ", outer, " (violation ", total,
                       ", last inner solve ", to_string(r.status), ")");
    }
  }
  result_.status = status;
  result_.message = message;
  result_.cost = problem_.cost(solution());
  result_.multiplier_norm = multiplierNorm();
  result_.wall_time_s = elapsed();
  if (result_.converged() && !(std::isfinite(result_.cost) && solution().X.back().allFinite())) {
    result_.status = SolverStatus::NonFinite;
    result_.message = "the solution holds non-finite values";
  }
  return result_;
}

}  // namespace jetddp
