// --problem pendulum: a torque-limited swing-up (problems/pendulum_swingup.hpp).
#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "problems/pendulum_swingup.hpp"

namespace jetddp {
namespace {

ProblemEntry pendulumEntry() {
  ProblemEntry e;
  e.name = "pendulum";
  e.description = "swing-up, 100 knots, |u| <= 5 N m";
  e.defaults = [](LossKind loss) {
    const PendulumSwingUpSettings s;
    ProblemDefaults d;
    d.options = pendulumSwingUpSolverOptions();
    d.control = s.control;
    d.control.loss = loss;
    d.control.lambda = {defaultLambda(loss)};
    d.knots = s.knots;
    d.dt = s.dt;
    d.integrator = to_string(s.integrator);
    d.umin = {-s.torque_limit};
    d.umax = {s.torque_limit};
    return d;
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    PendulumSwingUpSettings s;
    s.control = run.control;
    s.knots = run.knots;
    s.dt = run.dt;
    s.integrator = parseIntegrator(run.integrator);
    return preparedProblem(makePendulumSwingUp(s), pendulumGoal(), run, NoExtras{});
  };
  e.mpc_horizon = PendulumSwingUpSettings{}.knots;
  e.mpc_duration = 10.0;
  e.mpc = [](const ArgParser&, const RunSettings& run, const MpcSettings& m) {
    PendulumSwingUpSettings s;
    s.control = run.control;
    s.knots = run.knots;
    s.dt = run.dt;
    s.integrator = parseIntegrator(run.integrator);
    PendulumProblem problem = makePendulumSwingUp(s);
    applyBounds(problem, run);
    PendulumModel plant = problem.model;
    plant.model.mass *= 1.0 + m.mass_error;
    return closedLoop(
        problem, plant, run, m, [](int) { return pendulumGoal(); }, [](int) {}, {}, 0.05);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(pendulumEntry)
}  // namespace jetddp
