// --problem cartpole: the paper's experiment A (problems/cart_pole_swingup.hpp).
#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

// --track-limit P and --terminal-equality.
void takeConstraintFlags(CartPoleSwingUpSettings& s, const ArgParser& args) {
  if (args.has("--track-limit")) {
    s.track_limit = args.number("--track-limit", INFINITY);
    if (!(s.track_limit > 0.0) || !std::isfinite(s.track_limit))
      throw UsageError(concat("--track-limit needs a finite length > 0 in m, got ", s.track_limit));
  }
  s.terminal_equality = args.has("--terminal-equality");
}

// summary.json's track_limit (the figure draws it), when the track is finite.
struct TrackLimitExtra {
  double limit;
  SummaryExtras operator()(const CartPoleProblem&, const TrajectoryOf<CartPoleModel>&) const {
    SummaryExtras e;
    if (std::isfinite(limit)) e.numbers.push_back({"track_limit", {limit}});
    return e;
  }
};

Scene sceneOf(const CartPoleProblem& p) { return cartPoleScene(p.model.model, upperBounds(p)[0]); }

ProblemEntry cartPoleEntry() {
  ProblemEntry e;
  e.name = "cartpole";
  e.description = "swing-up, 200 knots, |u| <= 30 N (the paper's experiment A)";
  e.task_tolerance = 0.05;  // reached: the swung-up pole within about 3 degrees and 0.05 of rest
  e.flags = {{"--track-limit", "P",
              "a finite track: |cart position| <= P m at every knot, a constraint (the "
              "augmented Lagrangian around the chosen solver)",
              ""},
             {"--terminal-equality", "",
              "reach the goal exactly, as a constraint, instead of the terminal penalty of "
              "weight 100",
              ""}};
  e.defaults = [](LossKind loss) {
    CartPoleSwingUpSettings s;
    s.control.loss = loss;
    s.control.lambda = {defaultLambda(loss)};
    return defaultsOf(s, cartPoleSwingUpSolverOptions(), {-s.force_limit}, {s.force_limit});
  };
  e.prepare = [](const ArgParser& args, const RunSettings& run) {
    CartPoleSwingUpSettings s;
    takeRunSettings(s, run);
    takeConstraintFlags(s, args);
    CartPoleProblem problem = makeCartPoleSwingUp(s);
    applyBounds(problem, run);
    const Scene scene = sceneOf(problem);
    return withScene<CartPoleProblem>(
        preparedProblem(std::move(problem), cartPoleGoal(), run, TrackLimitExtra{s.track_limit}),
        scene);
  };
  // Swing up and balance: the horizon of the offline problem recedes; the plant's cart and
  // pole masses are off by the mass error.
  e.mpc_horizon = CartPoleSwingUpSettings{}.knots;
  e.mpc_duration = 4.0;
  e.mpc = [](const ArgParser& args, const RunSettings& run, const MpcSettings& m) {
    if (args.has("--track-limit") || args.has("--terminal-equality"))
      throw UsageError(
          "mpc: --track-limit and --terminal-equality apply to solve, compare, "
          "grid and path (the closed loop has no constraints yet)");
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
