// --problem cartpole: the spec's experiment A (problems/cart_pole_swingup.hpp).
#include "app/run_solver.hpp"
#include "problems/cart_pole_swingup.hpp"

namespace jetddp {
namespace {

ProblemEntry cartPoleEntry() {
  ProblemEntry e;
  e.name = "cartpole";
  e.description = "swing-up, 200 knots, |u| <= 30 N (spec section 4)";
  e.defaults = [](LossKind loss) {
    const CartPoleSwingUpSettings s;
    ProblemDefaults d;
    d.options = cartPoleSwingUpSolverOptions();
    d.control = s.control;
    d.control.loss = loss;
    d.control.lambda = {defaultLambda(loss)};
    d.knots = s.knots;
    d.dt = s.dt;
    d.integrator = to_string(s.integrator);
    d.umin = {-s.force_limit};
    d.umax = {s.force_limit};
    return d;
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    CartPoleSwingUpSettings s;
    s.control = run.control;
    s.knots = run.knots;
    s.dt = run.dt;
    s.integrator = parseIntegrator(run.integrator);
    return preparedProblem(makeCartPoleSwingUp(s), cartPoleGoal(), run, NoExtras{});
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(cartPoleEntry)
}  // namespace jetddp
