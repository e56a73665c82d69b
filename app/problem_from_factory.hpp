// A problem entry (app/problem_registry.hpp) from a plain factory function: how a user's own
// model reaches every command of the program (solve, compare, grid, path, the lambda search,
// jetddp view), Python (python/jetddp_python.hpp), paths and grids, with none of the program's
// internals. The factory builds the problem from the run's horizon, step and control loss:
//
//   ShootingProblem<Model> make(const jetddp::ProblemSettings& s)
//     s.knots, s.dt                the horizon and step (--T, --dt)
//     s.control.makeLoss<NU>()     the control loss of --loss, --beta, --lambda, --curvature
//
// and the entry applies the rest of the run's flags itself (--umin / --umax over the
// factory's bounds, --groups, --init, the solver and its settings), summarises every solve
// against `goal` (final_state_error, task_reached within `task_tolerance`) and draws `scene`
// in jetddp view when one is given.
//
//   jetddp::FactoryProblem arm;                  // defaults of the run settings
//   arm.knots = 201;  arm.dt = 0.01;  arm.loss = jetddp::LossKind::L1;  arm.lambda = {0.05};
//   arm.task_tolerance = 0.01;
//   jetddp::registerProblem(jetddp::problemFromFactory<Arm>(
//       "arm", "a planar arm to a pose at rest", makeArmProblem, armGoal(), arm));
//   return jetddp::runProgram(argc, argv);       // app/command_table.hpp: `arm solve ...`
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/run_solver.hpp"
#include "core/shooting_problem.hpp"
#include "view/scene.hpp"

namespace jetddp {

// What the factory is given.
struct ProblemSettings {
  int knots = 0;                // the horizon, --T
  double dt = 0.0;              // the step, s (--dt)
  ControlLossSettings control;  // loss, beta, lambda, curvature, Hessian floor
};

// What a factory problem's run settings default to, and what the entry says of it.
struct FactoryProblem {
  int knots = 101;                    // the default horizon
  double dt = 0.01;                   // the default step, s
  LossKind loss = LossKind::Huber;    // the default control loss
  std::vector<double> beta = {1e-3};  // one value, or one per control
  std::vector<double> lambda;         // one value, or one per control; empty: the loss's own
  std::vector<double> umin;           // lower bounds over the factory's (empty: the factory's)
  std::vector<double> umax;           // upper bounds over the factory's (empty: the factory's)
  SolverOptions options;              // solver, iteration limit, tolerances (SolverOptions{})
  double task_tolerance = NAN;        // the task counts as reached within it; NaN: not judged
  int max_knots = 100000;             // the largest --T
  std::optional<Scene> scene;         // what jetddp view draws; none: no scene.json
};

// The entry named `name` (its --problem name and Python factory name) whose problem
// `make(settings)` builds, judged against `goal`, with the run settings' `defaults`.
template <class Model, class Factory>
ProblemEntry problemFromFactory(std::string name, std::string description, Factory make,
                                const typename ShootingProblem<Model>::State& goal,
                                FactoryProblem defaults = {}) {
  ProblemEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.default_loss = defaults.loss;
  e.integrator_choice = false;  // the factory integrates as it chooses
  e.integrator_label = "the model's own step";
  e.task_tolerance = defaults.task_tolerance;
  e.max_knots = defaults.max_knots;
  e.defaults = [defaults](LossKind loss) {
    ProblemSettings s;
    s.knots = defaults.knots;
    s.dt = defaults.dt;
    s.control.loss = loss;
    s.control.beta = defaults.beta;
    // The weight given is the default loss's; another loss takes its own default.
    s.control.lambda = loss == defaults.loss ? defaults.lambda : std::vector<double>{};
    return defaultsOf(s, defaults.options, defaults.umin, defaults.umax);
  };
  e.prepare = [make = std::move(make), goal, scene = defaults.scene](const ArgParser&,
                                                                     const RunSettings& run) {
    ProblemSettings s;
    takeRunSettings(s, run);
    ShootingProblem<Model> problem = make(static_cast<const ProblemSettings&>(s));
    PreparedProblem prepared = preparedProblem(std::move(problem), goal, run, NoExtras{});
    return scene ? withScene<ShootingProblem<Model>>(std::move(prepared), *scene) : prepared;
  };
  return e;
}

}  // namespace jetddp
