// --problem pendulum: a torque-limited swing-up (problems/pendulum_swingup.hpp).
#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "problems/pendulum_swingup.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

Scene sceneOf(const PendulumProblem& p) { return pendulumScene(p.model.model, upperBounds(p)[0]); }

ProblemEntry pendulumEntry() {
  ProblemEntry e;
  e.name = "pendulum";
  e.description = "swing-up, 100 knots, |u| <= 5 N m";
  e.task_tolerance = 0.05;  // reached: upright within about 3 degrees, nearly at rest
  e.defaults = [](LossKind loss) {
    PendulumSwingUpSettings s;
    s.control.loss = loss;
    s.control.lambda = {defaultLambda(loss)};
    return defaultsOf(s, pendulumSwingUpSolverOptions(), {-s.torque_limit}, {s.torque_limit});
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    PendulumSwingUpSettings s;
    takeRunSettings(s, run);
    PendulumProblem problem = makePendulumSwingUp(s);
    applyBounds(problem, run);
    const Scene scene = sceneOf(problem);
    return withScene<PendulumProblem>(
        preparedProblem(std::move(problem), pendulumGoal(), run, NoExtras{}), scene);
  };
  e.mpc_horizon = PendulumSwingUpSettings{}.knots;
  e.mpc_duration = 10.0;
  e.mpc = [](const ArgParser&, const RunSettings& run, const MpcSettings& m) {
    PendulumSwingUpSettings s;
    takeRunSettings(s, run);
    PendulumProblem problem = makePendulumSwingUp(s);
    applyBounds(problem, run);
    PendulumModel plant = problem.model;
    plant.model.mass *= 1.0 + m.mass_error;
    MpcRun out = closedLoop(
        problem, plant, run, m, [](int) { return pendulumGoal(); }, [](int) {}, {}, 0.05);
    out.scene_json = sceneJson(sceneOf(problem));
    return out;
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(pendulumEntry)
}  // namespace jetddp
