// --problem double-integrator: a 2-D point mass to the origin
// (problems/double_integrator_reach.hpp).
#include "app/run_solver.hpp"
#include "problems/double_integrator_reach.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

ProblemEntry doubleIntegratorEntry() {
  ProblemEntry e;
  e.name = "double-integrator";
  e.description = "2-D point mass to the origin, 100 knots, |u| <= 2";
  e.task_tolerance = 0.05;  // reached: within 5 cm of the origin, nearly at rest
  e.defaults = [](LossKind loss) {
    DoubleIntegratorReachSettings s;
    s.control.loss = loss;
    s.control.lambda = {defaultLambda(loss)};
    return defaultsOf(s, doubleIntegratorReachSolverOptions(), {-s.acceleration_limit},
                      {s.acceleration_limit});
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    DoubleIntegratorReachSettings s;
    takeRunSettings(s, run);
    DoubleIntegratorProblem problem = makeDoubleIntegratorReach(s);
    applyBounds(problem, run);
    const auto upper = upperBounds(problem);
    const Scene scene = doubleIntegratorScene<2>({upper[0], upper[1]});
    return withScene<DoubleIntegratorProblem>(
        preparedProblem(std::move(problem), doubleIntegratorGoal(), run, NoExtras{}), scene);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(doubleIntegratorEntry)
}  // namespace jetddp
