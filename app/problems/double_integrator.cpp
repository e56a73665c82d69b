// --problem double-integrator: a 2-D point mass to the origin
// (problems/double_integrator_reach.hpp).
#include "app/run_solver.hpp"
#include "problems/double_integrator_reach.hpp"

namespace jetddp {
namespace {

ProblemEntry doubleIntegratorEntry() {
  ProblemEntry e;
  e.name = "double-integrator";
  e.description = "2-D point mass to the origin, 100 knots, |u| <= 2";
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
    return preparedProblem(makeDoubleIntegratorReach(s), doubleIntegratorGoal(), run, NoExtras{});
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(doubleIntegratorEntry)
}  // namespace jetddp
