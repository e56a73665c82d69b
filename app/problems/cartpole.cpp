// --problem cartpole: the paper's experiment A (problems/cart_pole_swingup.hpp).
#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

Scene sceneOf(const CartPoleProblem& p) { return cartPoleScene(p.model.model, upperBounds(p)[0]); }

ProblemEntry cartPoleEntry() {
  ProblemEntry e;
  e.name = "cartpole";
  e.description = "swing-up, 200 knots, |u| <= 30 N (the paper's experiment A)";
  e.task_tolerance = 0.05;  // reached: the swung-up pole within about 3 degrees and 0.05 of rest
  e.defaults = [](LossKind loss) {
    CartPoleSwingUpSettings s;
    s.control.loss = loss;
    s.control.lambda = {defaultLambda(loss)};
    return defaultsOf(s, cartPoleSwingUpSolverOptions(), {-s.force_limit}, {s.force_limit});
  };
  e.prepare = [](const ArgParser&, const RunSettings& run) {
    CartPoleSwingUpSettings s;
    takeRunSettings(s, run);
    CartPoleProblem problem = makeCartPoleSwingUp(s);
    applyBounds(problem, run);
    const Scene scene = sceneOf(problem);
    return withScene<CartPoleProblem>(
        preparedProblem(std::move(problem), cartPoleGoal(), run, NoExtras{}), scene);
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
    MpcRun out = closedLoop(
        problem, plant, run, m, [](int) { return cartPoleGoal(); }, [](int) {}, {}, 0.1);
    out.scene_json = sceneJson(sceneOf(problem));
    return out;
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(cartPoleEntry)
}  // namespace jetddp
