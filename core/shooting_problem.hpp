// The discrete optimal control problem that every JetDDP solver takes.
//
//   min_U  J = sum_{t=0}^{N-2} dt * sum_i l_i(t, x_t, u_t)  +  sum_j h_j(x_{N-1})
//   s.t.   x_0 = x0,  x_{t+1} = model.step(x_t, u_t, dt),  lo <= u_t <= hi (optional)
//          c_k(t, x_t, u_t) = 0 or <= 0 at t = 0 .. N-2 (`constraints`, optional),
//          c_k(x_{N-1}) = 0 or <= 0 (`terminal_constraints`, optional)
//
// N knots (x_0 .. x_{N-1}), N-1 controls. Running terms are integrated over the step
// (multiplied by dt), the terminal terms are not (docs/problems.md, section 1). Per-knot references
// live in the cost terms that use them (costs/state_tracking_cost.hpp).
//
//   jetddp::ShootingProblem<Cart> p(model, 200, 0.01, x0);
//   p.running.push_back(control_cost);
//   p.terminal.push_back(goal_cost);
//   p.setControlBounds(Vec1(-30), Vec1(30));
//   p.validate();   // solvers call it too; throws InvalidInput naming the culprit
// A problem with constraints (core/constraint_term.hpp) is solved by the augmented-Lagrangian
// solver (solvers/augmented_lagrangian.hpp); the DDP solvers alone refuse it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/constraint_term.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "core/model_traits.hpp"
#include "core/trajectory.hpp"

namespace jetddp {

// An optimal control problem of a model: horizon, initial state, cost terms, control bounds and
// constraints (the file header has the maths).
template <class Model_>
struct ShootingProblem {
  using Model = Model_;                            // the dynamics (ModelTraits reads it)
  using Traits = ModelTraits<Model>;               // its sizes, state space and derivatives
  using StateSpace = typename Traits::StateSpace;  // vector space or manifold of x
  static constexpr int NX = Traits::NX;            // the state's coordinates
  static constexpr int NDX = Traits::NDX;          // its tangent dimension
  static constexpr int NU = Traits::NU;            // the controls
  using State = typename Traits::State;            // x (NX)
  using Control = typename Traits::Control;        // u (NU)
  using Term = CostTerm<NX, NDX, NU>;              // a cost term of this problem
  using TermPtr = std::shared_ptr<const Term>;     // as the lists hold it
  using TrajectoryType = Trajectory<NX, NU>;       // N states, N - 1 controls
  using Constraint = ConstraintTerm<NX, NDX, NU>;  // a constraint of this problem
  using ConstraintPtr = std::shared_ptr<const Constraint>;  // as the lists hold it

  // A problem of `knots` knots (N) apart by dt from x0, with no cost term yet.
  ShootingProblem(Model model_, int knots_, double dt_, const State& x0_)
      : model(std::move(model_)), knots(knots_), dt(dt_), x0(x0_) {}

  Model model;                    // the dynamics, x_{t+1} = model.step(x_t, u_t, dt)
  int knots;                      // N: states x_0 .. x_{N-1}, controls u_0 .. u_{N-2}
  double dt;                      // seconds between knots
  State x0;                       // the initial state
  std::vector<TermPtr> running;   // l_i(t, x_t, u_t), summed and weighted by dt
  std::vector<TermPtr> terminal;  // h_j(x_{N-1})
  bool has_bounds = false;        // lower <= u <= upper holds (setControlBounds)
  Control lower = Control::Constant(-INFINITY);     // the control bounds
  Control upper = Control::Constant(INFINITY);      // (+inf: none)
  std::vector<ConstraintPtr> constraints;           // at the knots 0 .. N-2, with u_t
  std::vector<ConstraintPtr> terminal_constraints;  // at x_{N-1}, called with u = 0

  // True when either list holds a constraint (the problem is then for the augmented Lagrangian).
  bool hasConstraints() const { return !constraints.empty() || !terminal_constraints.empty(); }

  // lo <= u_t <= hi at every knot (validate() checks lo <= hi).
  void setControlBounds(const Control& lo, const Control& hi) {
    lower = lo;
    upper = hi;
    has_bounds = true;
  }

  // Checks everything a solver relies on, once, before solving.
  void validate() const {
    require(knots >= 2, "ShootingProblem: needs at least 2 knots (N >= 2), got ", knots);
    require(std::isfinite(dt) && dt > 0.0, "ShootingProblem: dt must be finite and > 0, got ", dt);
    for (int i = 0; i < NX; ++i)
      require(std::isfinite(x0[i]), "ShootingProblem: x0[", i, "] is not finite (", x0[i], ")");
    require(!running.empty() || !terminal.empty(), "ShootingProblem: the cost has no terms");
    for (const auto& term : running) {
      require(term != nullptr, "ShootingProblem: a running cost term is null");
      term->validate(knots);
    }
    for (const auto& term : terminal) {
      require(term != nullptr, "ShootingProblem: a terminal cost term is null");
      term->validate(knots);
    }
    for (const auto* list : {&constraints, &terminal_constraints})
      for (const auto& c : *list) {
        require(c != nullptr, "ShootingProblem: a constraint is null");
        require(c->rows() >= 1, "ShootingProblem: constraint '", c->name(), "' has ", c->rows(),
                " rows, expected at least 1");
        c->validate(knots);
      }
    if (has_bounds) {
      for (int i = 0; i < NU; ++i) {
        require(!std::isnan(lower[i]) && !std::isnan(upper[i]), "ShootingProblem: control bound ",
                i, " is NaN");
        require(lower[i] <= upper[i], "ShootingProblem: lower bound of control ", i,
                " is greater than its upper bound: ", lower[i], " > ", upper[i]);
      }
    }
  }

  // Throws InvalidInput unless `traj` has N states and N-1 controls, all finite.
  void validateTrajectory(const TrajectoryType& traj, const char* who) const {
    require(traj.X.size() == static_cast<std::size_t>(knots), who, ": initial guess has ",
            traj.X.size(), " states, expected ", knots);
    require(traj.U.size() == static_cast<std::size_t>(knots - 1), who, ": initial guess has ",
            traj.U.size(), " controls, expected ", knots - 1);
    for (std::size_t t = 0; t < traj.X.size(); ++t)
      require(traj.X[t].allFinite(), who, ": initial state guess at knot ", t, " is not finite");
    for (std::size_t t = 0; t < traj.U.size(); ++t)
      require(traj.U[t].allFinite(), who, ": initial control guess at knot ", t, " is not finite");
  }

  // True when every term says it is never negative (the line search may then stop early).
  bool costIsNonNegative() const {
    for (const auto& term : running)
      if (!term->nonNegative()) return false;
    for (const auto& term : terminal)
      if (!term->nonNegative()) return false;
    return true;
  }

  // u projected onto the bounds (u itself without bounds).
  Control clamp(const Control& u) const {
    return has_bounds ? Control(u.cwiseMax(lower).cwiseMin(upper)) : u;
  }

  // dt times the running terms at knot t.
  double runningCost(int t, const State& x, const Control& u) const {
    double sum = 0.0;
    for (const auto& term : running) sum += term->value(t, x, u);
    return dt * sum;
  }

  // The terminal terms at x (as x_{N-1}).
  double terminalCost(const State& x) const {
    double sum = 0.0;
    const Control zero = Control::Zero();
    for (const auto& term : terminal) sum += term->value(knots - 1, x, zero);
    return sum;
  }

  // x_0 = x0, x_{t+1} = step(x_t, u_t). Resizes nothing: traj must have the problem's sizes.
  void rollout(TrajectoryType& traj) const {
    traj.X[0] = x0;
    for (int t = 0; t + 1 < knots; ++t) traj.X[t + 1] = model.step(traj.X[t], traj.U[t], dt);
  }

  // J of a trajectory (its states as they are: no rollout).
  double cost(const TrajectoryType& traj) const {
    double total = terminalCost(traj.X.back());
    for (int t = 0; t + 1 < knots; ++t) total += runningCost(t, traj.X[t], traj.U[t]);
    return total;
  }

  // The largest constraint violation along `traj` (infinity norm of |h| and max(0, g) over
  // every knot and term); 0 without constraints, NaN when a residual is NaN.
  double constraintViolation(const TrajectoryType& traj) const {
    double v = 0.0;
    const auto take = [&v](double knot_violation) {
      v = std::isnan(knot_violation) || std::isnan(v) ? NAN : std::max(v, knot_violation);
    };
    for (const auto& c : constraints)
      for (int t = 0; t + 1 < knots; ++t) take(c->violation(t, traj.X[t], traj.U[t]));
    const Control zero = Control::Zero();
    for (const auto& c : terminal_constraints) take(c->violation(knots - 1, traj.X.back(), zero));
    return v;
  }

  // The cost split into task (state) and control parts, as the reports give them.
  struct Breakdown {
    double task = 0.0;     // the terms of kind Task
    double control = 0.0;  // the terms of kind Control
  };
  // J of `traj` split by the terms' kinds.
  Breakdown breakdown(const TrajectoryType& traj) const {
    Breakdown b;
    for (int t = 0; t + 1 < knots; ++t)
      for (const auto& term : running) {
        const double v = dt * term->value(t, traj.X[t], traj.U[t]);
        (term->kind() == CostKind::Task ? b.task : b.control) += v;
      }
    const Control zero = Control::Zero();
    for (const auto& term : terminal) {
      const double v = term->value(knots - 1, traj.X.back(), zero);
      (term->kind() == CostKind::Task ? b.task : b.control) += v;
    }
    return b;
  }
};

}  // namespace jetddp
