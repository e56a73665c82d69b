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
    const DoubleIntegratorReachSettings s;
    ProblemDefaults d;
    d.options = doubleIntegratorReachSolverOptions();
    d.control = s.control;
    d.control.loss = loss;
    d.control.lambda = {defaultLambda(loss)};
    d.knots = s.knots;
    d.dt = s.dt;
    d.integrator = to_string(s.integrator);
    d.umin = {-s.acceleration_limit};
    d.umax = {s.acceleration_limit};
    return d;
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    DoubleIntegratorReachSettings s;
    s.control = run.control;
    s.knots = run.knots;
    s.dt = run.dt;
    s.integrator = parseIntegrator(run.integrator);
    return preparedProblem(makeDoubleIntegratorReach(s), doubleIntegratorGoal(), run, NoExtras{});
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(doubleIntegratorEntry)
}  // namespace jetddp
