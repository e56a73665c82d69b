// Single shooting with NLopt: minimise J(X(U), U) over the controls U only.
//
// Decision vector: U = (u_0 .. u_{N-2}), (N-1) * NU numbers. States come from the rollout
// x_0 = x0, x_{t+1} = step(x_t, u_t). The objective is exactly the problem's cost (same
// terms, same dt weighting) and its gradient comes from the adjoint recursion over the
// rollout with the same Jet Jacobians the DDP solvers use (no finite differences):
//   lambda_{N-1} = dh/dx(x_{N-1})
//   dJ/du_t      = dt dl/du(x_t, u_t) + Fu_t^T lambda_{t+1}
//   lambda_t     = dt dl/dx(x_t, u_t) + Fx_t^T lambda_{t+1}          (t = N-2 .. 0)
// Control limits become NLopt bound constraints; a start point outside them is projected.
// Any gradient-based NLopt algorithm may be named ("LD_LBFGS" default, "LD_MMA",
// "LD_SLSQP", "LD_TNEWTON_PRECOND_RESTART", "LD_VAR2", ...); derivative-free ones are
// rejected. Nothing throws out of the objective callback: a non-finite value is recorded,
// NLopt is told to stop, and the result says so. Return codes map onto SolverStatus.
//
//   jetddp::NloptOptions o;  o.algorithm = "LD_LBFGS";  o.max_evaluations = 2000;
//   jetddp::NloptShootingSolver<Model> solver(problem, o);
//   jetddp::SolverResult r = solver.solve();          // history: one record per evaluation
//   solver.setCallback([](const IterationRecord& r) { return r.iteration < 100; });  // stop
#pragma once

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "core/solver_status.hpp"
#include "losses/kinked_loss.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/support_tracker.hpp"

namespace jetddp {

template <class Model>
class NloptShootingSolver {
 public:
  using Problem = ShootingProblem<Model>;
  static constexpr int NU = ModelTraits<Model>::NU;
  using TrajectoryType = TrajectoryOf<Model>;
  using Traits = ModelTraits<Model>;

  NloptShootingSolver(const Problem& problem, const NloptOptions& options = NloptOptions())
      : problem_(problem),
        options_(options),
        algorithm_(parseGradientAlgorithm(options.algorithm)) {
    problem_.validate();
    options_.validate();
    traj_ = TrajectoryType(problem_.knots);
    support_ = supportTrackerFor(problem_, problem_.has_bounds);
    const std::size_t n = static_cast<std::size_t>(problem_.knots - 1);
    Fx_.resize(n);
    Fu_.resize(n);
  }

  const TrajectoryType& solution() const { return traj_; }

  // Called after every objective evaluation of solve() with its record; return false to stop
  // (status StoppedByCallback, the best point so far kept).
  using Callback = std::function<bool(const IterationRecord&)>;
  void setCallback(Callback callback) { callback_ = std::move(callback); }

  // J(U) and, when `gradient` is given, dJ/dU by the adjoint recursion; U stacked per knot
  // ((N-1) * NU values). The rollout is left in solution().
  double costAndGradient(const std::vector<double>& U, std::vector<double>* gradient) {
    require(U.size() == static_cast<std::size_t>((problem_.knots - 1) * NU),
            "costAndGradient: U has ", U.size(), " values, expected ", (problem_.knots - 1) * NU);
    if (gradient != nullptr) gradient->resize(U.size());
    history_.clear();
    error_.clear();
    start_ = Clock::now();
    return evaluate(static_cast<unsigned>(U.size()), U.data(),
                    gradient != nullptr ? gradient->data() : nullptr);
  }

  SolverResult solve() { return solve(TrajectoryType(problem_.knots)); }

  // Solves from the controls of `guess` (its states are ignored: single shooting).
  SolverResult solve(const TrajectoryType& guess) {
    problem_.validateTrajectory(guess, "NloptShootingSolver::solve");
    const unsigned n = static_cast<unsigned>((problem_.knots - 1) * NU);
    std::vector<double> u(n), lower(n, -HUGE_VAL), upper(n, HUGE_VAL);
    for (int t = 0; t + 1 < problem_.knots; ++t)
      for (int i = 0; i < NU; ++i) {
        const std::size_t k = static_cast<std::size_t>(t * NU + i);
        u[k] = guess.U[t][i];
        if (problem_.has_bounds) {
          lower[k] = problem_.lower[i];
          upper[k] = problem_.upper[i];
          u[k] = std::min(std::max(u[k], lower[k]), upper[k]);  // project the start point
        }
      }

    nlopt_opt opt = nlopt_create(algorithm_, n);
    opt_ = opt;
    SolverResult result;
    if (opt == nullptr) {
      result.status = SolverStatus::Failed;
      result.message = "NLopt could not create the optimiser (out of memory?)";
      return result;
    }
    nlopt_set_min_objective(opt, &NloptShootingSolver::objective, this);
    if (problem_.has_bounds) {
      nlopt_set_lower_bounds(opt, lower.data());
      nlopt_set_upper_bounds(opt, upper.data());
    }
    nlopt_set_maxeval(opt, options_.max_evaluations);
    nlopt_set_ftol_rel(opt, options_.ftol_rel);
    nlopt_set_ftol_abs(opt, options_.ftol_abs);
    nlopt_set_xtol_rel(opt, options_.xtol_rel);
    if (options_.lbfgs_memory > 0)
      nlopt_set_vector_storage(opt, static_cast<unsigned>(options_.lbfgs_memory));

    history_.clear();
    // The history grows with the evaluations done; the first few thousand need no reallocation
    // (reserving the allowed maximum would take gigabytes for a large --max-iter).
    history_.reserve(static_cast<std::size_t>(std::min(options_.max_evaluations, 4096)) + 8);
    error_.clear();
    stopped_ = false;
    start_gradient_ = NAN;
    support_.reset(guess.U);
    start_ = Clock::now();
    double final_cost = HUGE_VAL;
    const nlopt_result code = nlopt_optimize(opt, u.data(), &final_cost);
    nlopt_destroy(opt);
    opt_ = nullptr;
    stopped_ = false;  // the final gradient check below evaluates

    // NLopt leaves the best point in u; make the trajectory its rollout.
    for (int t = 0; t + 1 < problem_.knots; ++t)
      for (int i = 0; i < NU; ++i) traj_.U[t][i] = u[static_cast<std::size_t>(t * NU + i)];
    result.iterations = static_cast<int>(history_.size());
    projected_gradient_ = NAN;
    if (error_.empty()) {
      std::vector<double> g(n);
      evaluate(n, u.data(), g.data());
      projected_gradient_ = projectedGradient(n, u.data(), g.data());
      history_.pop_back();  // the check is not one of NLopt's evaluations
    }
    problem_.rollout(traj_);
    result.cost = problem_.cost(traj_);
    result.evaluations = result.iterations;
    result.stationarity = relativeToStart(projected_gradient_);
    result.gradient_norm = projected_gradient_;
    result.history = history_;
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - start_).count();
    mapStatus(code, result);
    return result;
  }

 private:
  using Clock = std::chrono::steady_clock;

  void mapStatus(nlopt_result code, SolverResult& r) const {
    const std::string name = nlopt_result_to_string(code);
    if (!error_.empty()) {
      r.status = SolverStatus::NonFinite;
      r.message = error_ + " (NLopt " + name + ")";
    } else if (code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED ||
               code == NLOPT_STOPVAL_REACHED || code == NLOPT_SUCCESS) {
      const bool stationary = projected_gradient_ <= options_.gradient_tolerance;
      r.status = stationary ? SolverStatus::Converged : SolverStatus::Stalled;
      r.message = concat("NLopt ", name, ", projected gradient ", projected_gradient_,
                         stationary ? " <= " : " > ", options_.gradient_tolerance);
    } else if (code == NLOPT_MAXEVAL_REACHED || code == NLOPT_MAXTIME_REACHED) {
      r.status = SolverStatus::MaxIterations;
      r.message = concat("NLopt ", name, " after ", history_.size(), " evaluations");
    } else if (code == NLOPT_ROUNDOFF_LIMITED) {
      r.status = SolverStatus::RoundoffLimited;
      r.message = "NLopt ROUNDOFF_LIMITED: no further progress in floating point";
    } else if (code == NLOPT_FORCED_STOP) {
      r.status = SolverStatus::StoppedByCallback;
      r.message = "the callback asked to stop (NLopt FORCED_STOP)";
    } else {
      r.status = SolverStatus::Failed;
      r.message = "NLopt " + name;
    }
    if (r.status == SolverStatus::Converged && !std::isfinite(r.cost)) {
      r.status = SolverStatus::NonFinite;
      r.message = "the solution has a non-finite cost";
    }
  }

  static double objective(unsigned n, const double* u, double* grad, void* data) {
    auto* self = static_cast<NloptShootingSolver*>(data);
    // Never let an exception cross NLopt's C frames: record it and stop.
    try {
      return self->evaluate(n, u, grad);
    } catch (const std::exception& e) {
      self->error_ = std::string("exception in the objective: ") + e.what();
    } catch (...) {
      self->error_ = "unknown exception in the objective";
    }
    self->stop(grad, n);
    return HUGE_VAL;
  }

  void stop(double* grad, unsigned n) {
    if (grad != nullptr)
      for (unsigned i = 0; i < n; ++i) grad[i] = 0.0;
    // NLopt may still call a few more times; each is answered without evaluating.
    if (opt_ != nullptr) nlopt_force_stop(opt_);
  }

  double evaluate(unsigned n, const double* u, double* grad) {
    if (!error_.empty()) {  // stopping after an error: answer without evaluating
      stop(grad, n);
      return HUGE_VAL;
    }
    const int last = problem_.knots - 1;
    const double dt = problem_.dt;
    for (int t = 0; t < last; ++t)
      for (int i = 0; i < NU; ++i) traj_.U[t][i] = u[t * NU + i];
    traj_.X[0] = problem_.x0;
    double cost = 0.0;
    for (int t = 0; t < last; ++t) {
      if (grad != nullptr) {
        DynamicsDerivatives<Model>::firstOrder(problem_.model, traj_.X[t], traj_.U[t], dt,
                                               traj_.X[t + 1], Fx_[t], Fu_[t]);
      } else {
        traj_.X[t + 1] = problem_.model.step(traj_.X[t], traj_.U[t], dt);
      }
      cost += problem_.runningCost(t, traj_.X[t], traj_.U[t]);
    }
    cost += problem_.terminalCost(traj_.X[last]);
    if (grad != nullptr) {
      // Adjoint (reverse) recursion.
      CostDerivatives<Traits::NX, Traits::NDX, NU> L;
      L.setZero();
      const typename Traits::Control zero = Traits::Control::Zero();
      for (const auto& term : problem_.terminal)
        term->addDerivatives(last, traj_.X[last], zero, 1.0, L);
      typename Traits::Tangent lambda = L.Lx;
      for (int t = last - 1; t >= 0; --t) {
        L.setZero();
        for (const auto& term : problem_.running)
          term->addDerivatives(t, traj_.X[t], traj_.U[t], dt, L);
        const typename Traits::Control g = L.Lu + Fu_[t].transpose().lazyProduct(lambda);
        for (int i = 0; i < NU; ++i) grad[t * NU + i] = g[i];
        // Into L.Lx first: a lazy product must not write the vector it reads.
        L.Lx.noalias() += Fx_[t].transpose().lazyProduct(lambda);
        lambda = L.Lx;
      }
    }
    bool finite = std::isfinite(cost);
    for (unsigned i = 0; grad != nullptr && finite && i < n; ++i) finite = std::isfinite(grad[i]);
    IterationRecord record;
    record.iteration = static_cast<int>(history_.size()) + 1;
    record.cost = cost;
    record.time_s = std::chrono::duration<double>(Clock::now() - start_).count();
    const SupportCounts& support = support_.update(traj_.U);
    record.zeros_exact = support.exact_zero;
    record.zeros_within_beta = support.within_beta;
    record.at_bound = support.at_bound;
    record.support_changes = support.changed;
    if (grad != nullptr && finite) {
      // The same stationarity as the DDP family's (solvers/stationarity_measure.hpp): the
      // projected gradient relative to its value at the start, NLopt's first evaluation.
      record.stop_measure = projectedGradient(n, u, grad);
      if (history_.empty() && opt_ != nullptr) start_gradient_ = record.stop_measure;
      record.stationarity = relativeToStart(record.stop_measure);
    } else {
      record.stop_measure = record.stationarity = NAN;
    }
    // After the callback's stop NLopt may evaluate a few more times: answered, not recorded
    // (the history ends where the stop was asked).
    if (stopped_) return finite ? cost : HUGE_VAL;
    history_.push_back(record);
    if (!finite) {
      error_ = concat("non-finite cost or gradient at evaluation ", record.iteration);
      stop(grad, n);
      return HUGE_VAL;
    }
    // Only NLopt's own evaluations (opt_ set), not solve()'s final gradient check.
    if (callback_ && opt_ != nullptr && !callback_(record)) {
      stopped_ = true;
      nlopt_force_stop(opt_);
    }
    return cost;
  }

  // |g|_inf with a component that a bound it pushes against makes optimal counted as zero.
  double projectedGradient(unsigned n, const double* u, const double* g) const {
    double largest = 0.0;
    for (unsigned k = 0; k < n; ++k) {
      const int i = static_cast<int>(k % NU);
      const bool at_lower = problem_.has_bounds && u[k] <= problem_.lower[i];
      const bool at_upper = problem_.has_bounds && u[k] >= problem_.upper[i];
      largest = std::max(
          largest, subgradientResidual(at_lower ? -INFINITY : g[k], at_upper ? INFINITY : g[k]));
    }
    return largest;
  }

  // A projected gradient over the start's (0 when both are 0: the start was stationary).
  double relativeToStart(double projected) const {
    if (!(start_gradient_ > 0.0)) return projected == 0.0 && start_gradient_ == 0.0 ? 0.0 : NAN;
    return projected / start_gradient_;
  }

  Problem problem_;
  NloptOptions options_;
  nlopt_algorithm algorithm_;
  TrajectoryType traj_;
  std::vector<typename Traits::MatXX> Fx_;
  std::vector<typename Traits::MatXU> Fu_;
  std::vector<IterationRecord> history_;
  SupportTracker<Traits::NU> support_;  // the support per evaluation
  std::string error_;
  double projected_gradient_ = NAN;
  double start_gradient_ = NAN;  // the projected gradient at the start (NLopt's first point)
  nlopt_opt opt_ = nullptr;      // the optimiser of the running solve(), for force_stop
  Callback callback_;
  bool stopped_ = false;  // the callback asked to stop the running solve()
  Clock::time_point start_;
};

}  // namespace jetddp
