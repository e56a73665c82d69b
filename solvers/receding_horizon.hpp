// Model-predictive control with any DDP-family solver: re-solve in a loop from the measured
// state, warm-started from the last solution, and apply its first control.
//
// Each control cycle (control(x)):
//   1. the last solution is shifted one knot ahead (solvers/warm_start.hpp) unless this is
//      the first cycle after start();
//   2. x becomes the initial state (DdpSolver::setInitialState) and the guess's first state;
//   3. the solver runs within its budget (SolverOptions::max_iterations, max_time_s),
//      keeping the guess's states (FDDP/BoxFDDP close the gaps they leave), from reg_init
//      or, with carry_regularization, from the regularisation the last cycle ended with
//      (consecutive problems are nearly the same; on the satellite restarting at its heavy
//      reg_init spends the budget on damped steps, on the cart-pole carrying it over lets
//      undamped steps overshoot: a per-problem choice);
//   4. the first control of the solution is returned.
// The cycles run with warmStartOptions(problem, per_cycle): no smoothing continuation (each
// starts from the last solution, already in its basin), the loss model of a cold solve's last
// stage.
// No cycle allocates (tests/solvers/no_allocation_test.cpp). Tracking references move by
// StateTrackingCost::setReference on a term the caller keeps a pointer to, between cycles.
//
//   jetddp::RecedingHorizon<Model> mpc(problem, options);    // options: the per-cycle budget
//   mpc.start(initial_solution);                             // e.g. a converged offline solve
//   for (...) { u = mpc.control(x_measured); x = plant.step(x, u, dt); }
#pragma once

#include "core/error.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/warm_start.hpp"

namespace jetddp {

// MPC over a DDP solver: each cycle shifts the last solution, moves x0 and re-solves (file
// header).
template <class Model>
class RecedingHorizon {
 public:
  using Solver = DdpSolver<Model>;                         // the solver of every cycle
  using Problem = typename Solver::Problem;                // the window's problem
  using State = typename Solver::State;                    // x
  using Control = typename Solver::Control;                // u
  using TrajectoryType = typename Solver::TrajectoryType;  // the window's trajectory

  // per_cycle: each cycle's options (its budget; warm starts skip the continuation);
  // carry_regularization: each cycle starts at the last one's regularisation.
  RecedingHorizon(const Problem& problem, const SolverOptions& per_cycle,
                  bool carry_regularization = false)
      : solver_(problem, warmStartOptions(problem, per_cycle)),
        guess_(problem.knots),
        reg_init_(per_cycle.reg_init),
        carry_regularization_(carry_regularization) {}

  // The guess of the first cycle (its states and controls, e.g. a converged solve).
  void start(const TrajectoryType& initial) {
    solver_.problem().validateTrajectory(initial, "RecedingHorizon::start");
    guess_ = initial;
    started_ = false;
    solver_.setInitialRegularization(reg_init_);
  }

  // One cycle from the measured state `x`: the control to apply now.
  const Control& control(const State& x) {
    if (started_) {
      guess_ = solver_.solution();
      shiftByOneKnot(solver_.problem(), guess_);
      if (carry_regularization_) solver_.setInitialRegularization(solver_.regularization());
    }
    started_ = true;
    solver_.setInitialState(x);
    guess_.X[0] = x;
    last_ = &solver_.solve(guess_, true);
    return solver_.solution().U[0];
  }

  // The outcome of the last cycle's solve (status, iterations, time).
  const SolverResult& lastResult() const {
    require(last_ != nullptr, "RecedingHorizon::lastResult: no cycle has run");
    return *last_;
  }
  // The solver (its problem's references may be moved between cycles).
  Solver& solver() { return solver_; }
  // The same, read-only.
  const Solver& solver() const { return solver_; }

 private:
  Solver solver_;
  TrajectoryType guess_;
  bool started_ = false;
  double reg_init_;
  bool carry_regularization_;
  const SolverResult* last_ = nullptr;
};

}  // namespace jetddp
