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
// rejected. Constraints of the problem (core/constraint_term.hpp) become NLopt's vector
// constraints, one row per constraint row and knot, with gradients from the forward
// sensitivities S_t = dx_t/dU (S_0 = 0, S_{t+1} = Fx_t S_t + Fu_t E_t, E_t selecting u_t):
//   dc/dU = Cx_t S_t + Cu_t E_t
// for LD_SLSQP (equalities and inequalities), LD_MMA and LD_CCSAQ (inequalities only); others
// refuse a constrained problem. Converged then also needs the violation within
// NloptOptions::constraint_tolerance and the Lagrangian stationary: multipliers of the
// equalities and near-active inequalities by least squares, the projected residual
// |dJ/dU + A' lambda| below gradient_tolerance and no inequality multiplier below 0 (Stalled
// otherwise, Infeasible when NLopt stopped with the constraints violated).
// Nothing throws out of the objective callback: a non-finite value is recorded,
// NLopt is told to stop, and the result says so. Return codes map onto SolverStatus.
//
//   jetddp::NloptOptions o;  o.algorithm = "LD_LBFGS";  o.max_evaluations = 2000;
//   jetddp::NloptShootingSolver<Model> solver(problem, o);
//   jetddp::SolverResult r = solver.solve();          // history: one record per evaluation
//   solver.setCallback([](const IterationRecord& r) { return r.iteration < 100; });  // stop
#pragma once

#include <nlopt.h>

#include <Eigen/Dense>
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

// Single shooting with NLopt on a problem: the controls are the unknowns (file header).
template <class Model>
class NloptShootingSolver {
 public:
  using Problem = ShootingProblem<Model>;            // what it solves
  static constexpr int NU = ModelTraits<Model>::NU;  // controls per knot
  using TrajectoryType = TrajectoryOf<Model>;        // N states, N - 1 controls
  using Traits = ModelTraits<Model>;                 // the model's sizes and types

  // Validates both (InvalidInput naming the culprit) and makes the buffers.
  NloptShootingSolver(const Problem& problem, const NloptOptions& options = NloptOptions())
      : problem_(problem),
        options_(options),
        algorithm_(parseGradientAlgorithm(options.algorithm)) {
    problem_.validate();
    options_.validate();
    traj_ = TrajectoryType(problem_.knots);
    prepareConstraints();
    support_ = supportTrackerFor(problem_, problem_.has_bounds);
    const std::size_t n = static_cast<std::size_t>(problem_.knots - 1);
    Fx_.resize(n);
    Fu_.resize(n);
  }

  // The last solve's trajectory (its rollout).
  const TrajectoryType& solution() const { return traj_; }

  // Called after every objective evaluation of solve() with its record; return false to stop
  // (status StoppedByCallback, the best point so far kept).
  using Callback = std::function<bool(const IterationRecord&)>;
  // The callback of every later solve (empty: none).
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

  // Solves from zero controls.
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
    const std::vector<double> row_tolerance(static_cast<std::size_t>(std::max(rows_[0], rows_[1])),
                                            options_.constraint_tolerance);
    if (rows_[kEquality] > 0)
      nlopt_add_equality_mconstraint(opt, static_cast<unsigned>(rows_[kEquality]),
                                     &NloptShootingSolver::equalities, this, row_tolerance.data());
    if (rows_[kInequality] > 0)
      nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(rows_[kInequality]),
                                       &NloptShootingSolver::inequalities, this,
                                       row_tolerance.data());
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
      if (problem_.hasConstraints()) lagrangianResidual(n, u.data(), g);
      projected_gradient_ = projectedGradient(n, u.data(), g.data());
      history_.pop_back();  // the check is not one of NLopt's evaluations
    }
    problem_.rollout(traj_);
    result.cost = problem_.cost(traj_);
    result.constraint_violation = problem_.constraintViolation(traj_);
    result.multiplier_norm = multiplier_norm_;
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
      const bool stationary =
          projected_gradient_ <= options_.gradient_tolerance && !negative_multiplier_;
      const bool feasible = !(r.constraint_violation > options_.constraint_tolerance);
      r.status = !feasible    ? SolverStatus::Infeasible
                 : stationary ? SolverStatus::Converged
                              : SolverStatus::Stalled;
      r.message = concat("NLopt ", name, ", projected gradient ", projected_gradient_,
                         projected_gradient_ <= options_.gradient_tolerance ? " <= " : " > ",
                         options_.gradient_tolerance);
      if (problem_.hasConstraints())
        r.message += concat(" (of the Lagrangian",
                            negative_multiplier_ ? ", an inequality multiplier < 0" : "",
                            "), constraint violation ", r.constraint_violation,
                            feasible ? " <= " : " > ", options_.constraint_tolerance);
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

  static constexpr int kEquality = 0, kInequality = 1;
  static constexpr int NDX = Traits::NDX;

  // Checks that the algorithm takes the problem's constraints; counts their rows and sizes the
  // buffers of their gradients once.
  void prepareConstraints() {
    if (!problem_.hasConstraints()) return;
    const auto count = [this](const auto& list, int knots) {
      for (const auto& c : list)
        rows_[c->type() == ConstraintType::Equality ? kEquality : kInequality] += c->rows() * knots;
    };
    count(problem_.constraints, problem_.knots - 1);
    count(problem_.terminal_constraints, 1);
    const std::string& a = options_.algorithm;
    require(a == "LD_SLSQP" || a == "LD_MMA" || a == "LD_CCSAQ", "NLopt algorithm ", a,
            " takes no constraints; this problem has ",
            problem_.constraints.size() + problem_.terminal_constraints.size(),
            " constraint terms: use LD_SLSQP (or LD_MMA, LD_CCSAQ for inequalities only)");
    require(rows_[kEquality] == 0 || a == "LD_SLSQP", "NLopt algorithm ", a,
            " takes inequality constraints only; this problem has ", rows_[kEquality],
            " equality rows: use LD_SLSQP");
    int widest = 0;
    for (const auto* list : {&problem_.constraints, &problem_.terminal_constraints})
      for (const auto& c : *list) widest = std::max(widest, c->rows());
    const int n = (problem_.knots - 1) * NU;
    c_.resize(static_cast<std::size_t>(widest));
    cx_.resize(static_cast<std::size_t>(widest * NDX));
    cu_.resize(static_cast<std::size_t>(widest * NU));
    S_.setZero(NDX, n);
    S_next_.setZero(NDX, n);
    ctraj_ = TrajectoryType(problem_.knots);
  }

  static void equalities(unsigned m, double* result, unsigned n, const double* u, double* grad,
                         void* data) {
    constraintsCallback(kEquality, m, result, n, u, grad, data);
  }
  static void inequalities(unsigned m, double* result, unsigned n, const double* u, double* grad,
                           void* data) {
    constraintsCallback(kInequality, m, result, n, u, grad, data);
  }
  static void constraintsCallback(int type, unsigned m, double* result, unsigned n, const double* u,
                                  double* grad, void* data) {
    auto* self = static_cast<NloptShootingSolver*>(data);
    try {
      self->constraintRows(type, result, n, u, grad);
      return;
    } catch (const std::exception& e) {
      self->error_ = std::string("exception in a constraint: ") + e.what();
    } catch (...) {
      self->error_ = "unknown exception in a constraint";
    }
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
    self->stop(grad, m * n);
  }

  // The rows of one type (equality or inequality), knot by knot (running terms in order, then
  // terminal ones), and, with `grad` (row-major, rows x n), their gradients by the forward
  // sensitivities. Allocates nothing: the buffers were sized by prepareConstraints().
  void constraintRows(int type, double* result, unsigned n, const double* u, double* grad) {
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const int last = problem_.knots - 1;
    for (int t = 0; t < last; ++t)
      for (int i = 0; i < NU; ++i) ctraj_.U[t][i] = u[t * NU + i];
    ctraj_.X[0] = problem_.x0;
    if (grad != nullptr) S_.setZero();
    int row = 0;
    const auto rowsAt = [&](const auto& list, int t, const typename Traits::Control& ut) {
      for (const auto& c : list) {
        if ((c->type() == ConstraintType::Equality ? kEquality : kInequality) != type) continue;
        const int r = c->rows();
        c->residualJacobian(t, ctraj_.X[t], ut, c_.data(), cx_.data(), cu_.data());
        for (int i = 0; i < r; ++i) result[row + i] = c_[static_cast<std::size_t>(i)];
        if (grad != nullptr) {
          Eigen::Map<RowMajor> G(grad + static_cast<std::size_t>(row) * n, r, n);
          const Eigen::Map<const Eigen::MatrixXd> Cx(cx_.data(), r, NDX);
          const Eigen::Map<const Eigen::MatrixXd> Cu(cu_.data(), r, NU);
          G.setZero();
          // x_t depends on u_0 .. u_{t-1} only; u_t enters through Cu (none at the terminal knot).
          G.leftCols(t * NU).noalias() = Cx * S_.leftCols(t * NU);
          if (t < last) G.middleCols(t * NU, NU) = Cu;
        }
        row += r;
      }
    };
    for (int t = 0; t < last; ++t) {
      rowsAt(problem_.constraints, t, ctraj_.U[t]);
      if (grad == nullptr) {
        ctraj_.X[t + 1] = problem_.model.step(ctraj_.X[t], ctraj_.U[t], problem_.dt);
        continue;
      }
      DynamicsDerivatives<Model>::firstOrder(problem_.model, ctraj_.X[t], ctraj_.U[t], problem_.dt,
                                             ctraj_.X[t + 1], Fx_[t], Fu_[t]);
      S_next_.leftCols((t + 1) * NU).noalias() = Fx_[t] * S_.leftCols((t + 1) * NU);
      S_next_.middleCols(t * NU, NU) += Fu_[t];
      S_.leftCols((t + 1) * NU) = S_next_.leftCols((t + 1) * NU);
    }
    rowsAt(problem_.terminal_constraints, last, Traits::Control::Zero());
  }

  // dJ/dU into the Lagrangian's gradient dJ/dU + A' lambda at the solution: lambda by least
  // squares over the equality rows and the inequality rows within the tolerance of active
  // (the others' multipliers are 0 by complementarity); records |lambda|_inf and whether an
  // inequality multiplier came out below 0 (a point that is not a KKT point).
  void lagrangianResidual(unsigned n, const double* u, std::vector<double>& g) {
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    std::vector<double> value[2], jac[2];
    for (int type : {kEquality, kInequality}) {
      value[type].resize(static_cast<std::size_t>(rows_[type]));
      jac[type].resize(static_cast<std::size_t>(rows_[type]) * n);
      if (rows_[type] > 0) constraintRows(type, value[type].data(), n, u, jac[type].data());
    }
    std::vector<int> active_ineq;
    for (int i = 0; i < rows_[kInequality]; ++i)
      if (value[kInequality][static_cast<std::size_t>(i)] >= -options_.constraint_tolerance)
        active_ineq.push_back(i);
    const int m = rows_[kEquality] + static_cast<int>(active_ineq.size());
    multiplier_norm_ = 0.0;
    negative_multiplier_ = false;
    if (m == 0) return;
    Eigen::MatrixXd At(n, m);  // columns: the active rows' gradients
    const Eigen::Map<const RowMajor> Aeq(jac[kEquality].data(), rows_[kEquality], n);
    const Eigen::Map<const RowMajor> Ain(jac[kInequality].data(), rows_[kInequality], n);
    At.leftCols(rows_[kEquality]) = Aeq.transpose();
    for (std::size_t k = 0; k < active_ineq.size(); ++k)
      At.col(rows_[kEquality] + static_cast<int>(k)) = Ain.row(active_ineq[k]).transpose();
    Eigen::Map<Eigen::VectorXd> grad(g.data(), n);
    const Eigen::VectorXd lambda = At.colPivHouseholderQr().solve(-grad);
    grad += At * lambda;
    multiplier_norm_ = lambda.size() ? lambda.cwiseAbs().maxCoeff() : 0.0;
    const double scale = std::max(1.0, multiplier_norm_);
    for (std::size_t k = 0; k < active_ineq.size(); ++k)
      negative_multiplier_ |= lambda[rows_[kEquality] + static_cast<int>(k)] < -1e-6 * scale;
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
  int rows_[2] = {0, 0};             // constraint rows: equality, inequality
  std::vector<double> c_, cx_, cu_;  // one term's residual and Jacobians at one knot
  Eigen::MatrixXd S_, S_next_;       // the sensitivities dx_t/dU (NDX x n)
  TrajectoryType ctraj_;             // the constraints' rollout
  double multiplier_norm_ = 0.0;
  bool negative_multiplier_ = false;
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
