// --problem cartpole: the paper's experiment A (problems/cart_pole_swingup.hpp).
#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "problems/cart_pole_swingup.hpp"

namespace jetddp {
namespace {

ProblemEntry cartPoleEntry() {
  ProblemEntry e;
  e.name = "cartpole";
  e.description = "swing-up, 200 knots, |u| <= 30 N (the paper's experiment A)";
  e.defaults = [](LossKind loss) {
    CartPoleSwingUpSettings s;
    s.control.loss = loss;
    s.control.lambda = {defaultLambda(loss)};
    return defaultsOf(s, cartPoleSwingUpSolverOptions(), {-s.force_limit}, {s.force_limit});
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    CartPoleSwingUpSettings s;
    takeRunSettings(s, run);
    return preparedProblem(makeCartPoleSwingUp(s), cartPoleGoal(), run, NoExtras{});
  };
  // Swing up and balance: the horizon of the offline problem recedes; the plant's cart and
  // pole masses are off by the mass error.
  e.mpc_horizon = CartPoleSwingUpSettings{}.knots;
  e.mpc_duration = 4.0;
  e.mpc = [](const ArgParser&, const RunSettings& run, const MpcSettings& m) {
    CartPoleSwingUpSettings s;
    takeRunSettings(s, run);
    CartPoleProblem problem = makeCartPoleSwingUp(s);
    applyBounds(problem, run);
    CartPoleModel plant = problem.model;
    plant.model.cart_mass *= 1.0 + m.mass_error;
    plant.model.pole_mass *= 1.0 + m.mass_error;
    return closedLoop(
        problem, plant, run, m, [](int) { return cartPoleGoal(); }, [](int) {}, {}, 0.1);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(cartPoleEntry)
}  // namespace jetddp
