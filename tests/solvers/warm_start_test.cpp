// Warm starts for every solver: from a shifted solution, a perturbed solution and an
// infeasible state guess; the line-search acceptance rule on every accepted step; the solver
// in a loop (new initial state, moved references, time budget) and the receding horizon.
#include "solvers/warm_start.hpp"

#include <gtest/gtest.h>

#include <random>

#include "models/acrobot.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/satellite_tracking.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/receding_horizon.hpp"
#include "tests/solvers/cartpole_solver_options.hpp"

namespace jetddp {
namespace {

// Every accepted step obeys the acceptance rule: a predicted decrease is met to
// armijo_fraction (or the slope is negligible and nothing rose beyond round-off); a
// predicted increase (closing gaps) is exceeded by at most negative_step_factor.
void expectHonestSteps(const SolverResult& r, const SolverOptions& o, const std::string& what) {
  for (const IterationRecord& rec : r.history) {
    if (rec.step_length == 0.0) continue;
    if (rec.step_expected > 0.0)
      EXPECT_GT(rec.step_actual, std::min(o.armijo_fraction * rec.step_expected,
                                          -1e-12 * std::max(1.0, std::abs(rec.cost))))
          << what << " iteration " << rec.iteration;
    else
      EXPECT_GT(rec.step_actual, o.negative_step_factor * rec.step_expected)
          << what << " iteration " << rec.iteration << ": cost rose by " << -rec.step_actual
          << ", predicted " << -rec.step_expected;
  }
}

struct Reference {
  CartPoleProblem problem = makeCartPoleSwingUp();
  Trajectory<4, 1> solution;
  double cost = 0.0;
  Reference() {
    DdpSolver<CartPoleModel> solver(problem, cartPoleOptions(SolverKind::BoxFddp));
    cost = solver.solve().cost;
    solution = solver.solution();
  }
};
const Reference& reference() {
  static const Reference r;
  return r;
}

TEST(WarmStart, ShiftedSolutionWithStatesNeverAcceptsACostBlowUp) {
  const Reference& ref = reference();
  // The solution shifted by 20 knots: its states no longer start at x0 and its tail is a
  // held control. FDDP and BoxFDDP keep the states and close the gaps; the single-shooting
  // solvers roll out the shifted controls from x0.
  Trajectory<4, 1> shifted = ref.solution;
  for (int k = 0; k < 20; ++k) shiftByOneKnot(ref.problem, shifted);
  for (SolverKind kind : allSolverKinds()) {
    const SolverOptions o = cartPoleOptions(kind);
    DdpSolver<CartPoleModel> solver(ref.problem, o);
    const SolverResult r = solver.solve(shifted, true);
    expectHonestSteps(r, o, to_string(kind));
    EXPECT_LT((solver.solution().X.back() - cartPoleGoal()).norm(), 0.05) << to_string(kind);
    // Full DDP from this rollout is still descending after 1000 iterations (cost 1.59,
    // measured); the Gauss-Newton solvers converge.
    if (kind == SolverKind::Ddp) continue;
    EXPECT_TRUE(r.converged()) << to_string(kind) << ": " << r.message;
    EXPECT_LT(r.cost, 3.0 * ref.cost) << to_string(kind);
    if (isMultipleShooting(kind)) {
      for (const IterationRecord& rec : r.history)
        EXPECT_LT(rec.cost, 1e3) << to_string(kind) << " iteration " << rec.iteration;
    }
  }
}

// The acrobot swing-up (401 knots, RK4, |u| <= 20, L2 1e-2, Qf 100) warm-started from its
// own solution shifted by 50 knots, states kept. The former acceptance test also took any
// step with a negative slope d1: BoxFDDP then accepted steps that raised the cost to 2.6e5
// and stopped at the iteration limit at 3x the cold cost. Now: converged, at the cold cost.
TEST(WarmStart, ShiftedAcrobotSolutionDoesNotBlowUp) {
  using Model = Discretized<Acrobot>;
  ShootingProblem<Model> problem(Model{Acrobot{}, Integrator::RK4}, 401, 0.01,
                                 Eigen::Vector4d::Zero());
  using Control = Eigen::Matrix<double, 1, 1>;
  const Eigen::Vector4d upright(M_PI, 0.0, 0.0, 0.0);
  problem.running.push_back(std::make_shared<ControlLossCost<4, 4, 1>>(
      Control::Zero(), ElementwiseLoss<1>(LossKind::L2, {1e-2}, {1e-2})));
  problem.terminal.push_back(std::make_shared<StateTrackingCost<EuclideanSpace<4>, 1>>(
      upright, Eigen::Vector4d::Constant(100.0)));
  problem.setControlBounds(Control(-20.0), Control(20.0));
  const SolverOptions o;  // BoxFDDP, the program's defaults
  DdpSolver<Model> cold(problem, o);
  const SolverResult reference = cold.solve();
  ASSERT_TRUE(reference.converged()) << reference.message;
  Trajectory<4, 1> shifted = cold.solution();
  for (int k = 0; k < 50; ++k) shiftByOneKnot(problem, shifted);
  DdpSolver<Model> warm(problem, o);
  const SolverResult r = warm.solve(shifted, true);
  expectHonestSteps(r, o, "boxfddp");
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_LT(r.cost, 1.01 * reference.cost);
  EXPECT_LT((warm.solution().X.back() - upright).norm(), 0.02);
  for (const IterationRecord& rec : r.history) EXPECT_LT(rec.cost, 1e3) << rec.iteration;
}

TEST(WarmStart, PerturbedSolutionConvergesBackQuickly) {
  const Reference& ref = reference();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  Trajectory<4, 1> perturbed = ref.solution;
  for (auto& u : perturbed.U) u[0] = std::clamp(u[0] + noise(rng), -30.0, 30.0);
  for (SolverKind kind : allSolverKinds()) {
    const SolverOptions o = cartPoleOptions(kind);
    DdpSolver<CartPoleModel> solver(ref.problem, o);
    const SolverResult r = solver.solve(perturbed, false);
    expectHonestSteps(r, o, to_string(kind));
    EXPECT_TRUE(r.converged()) << to_string(kind) << ": " << r.message;
    EXPECT_LT((solver.solution().X.back() - cartPoleGoal()).norm(), 0.05) << to_string(kind);
    EXPECT_LT(r.cost, 1.5 * ref.cost) << to_string(kind);
  }
}

TEST(WarmStart, InfeasibleStateGuessIsClosedByTheMultipleShootingSolvers) {
  const Reference& ref = reference();
  const Trajectory<4, 1> line = interpolatedGuess(ref.problem, cartPoleGoal());
  EXPECT_EQ(line.X.front(), ref.problem.x0);
  EXPECT_LT((line.X.back() - cartPoleGoal()).norm(), 1e-15);
  for (SolverKind kind : allSolverKinds()) {
    const SolverOptions o = cartPoleOptions(kind);
    DdpSolver<CartPoleModel> solver(ref.problem, o);
    const SolverResult r = solver.solve(line, true);
    expectHonestSteps(r, o, to_string(kind));
    EXPECT_EQ(r.gap, 0.0) << to_string(kind);
    EXPECT_LT((solver.solution().X.back() - cartPoleGoal()).norm(), 0.05) << to_string(kind);
    DdpSolver<CartPoleModel> cold(ref.problem, o);
    const SolverResult from_rollout = cold.solve();
    if (isMultipleShooting(kind)) {
      // The straight line is used: a different path (BoxFDDP: 570 iterations to 0.341
      // against 728 to 0.378 from the rollout; unbounded FDDP is still descending at 1000).
      EXPECT_NE(r.iterations, from_rollout.iterations) << to_string(kind);
      if (kind == SolverKind::BoxFddp) {
        EXPECT_TRUE(r.converged()) << r.message;
      }
    } else {
      // Single shooting rolls out the guess's (zero) controls: the cold start exactly.
      EXPECT_EQ(r.iterations, from_rollout.iterations) << to_string(kind);
      EXPECT_EQ(r.cost, from_rollout.cost) << to_string(kind);
    }
  }
  // hold: x0 everywhere (for the hanging cart-pole the rollout of zero controls too).
  const Trajectory<4, 1> hold = holdGuess(ref.problem);
  for (const auto& x : hold.X) EXPECT_EQ(x, ref.problem.x0);
}

TEST(WarmStart, InterpolationFollowsTheManifold) {
  SatelliteTrackingSettings s;
  s.knots = 11;
  const SatelliteProblem problem = makeSatelliteTracking(s);
  RigidBodyState goal = problem.x0;
  goal[5] = std::sin(0.5);  // 1 rad about z
  goal[6] = std::cos(0.5);
  goal[3] = goal[4] = 0.0;
  const auto guess = interpolatedGuess(problem, goal);
  for (int t = 0; t <= 10; ++t) {
    EXPECT_NEAR(guess.X[t].segment<4>(3).norm(), 1.0, 1e-12) << t;
    const auto d = RigidBodyStateSpace::difference(problem.x0, guess.X[t]);
    EXPECT_NEAR(d.segment<3>(3).norm(),
                0.1 * t * RigidBodyStateSpace::difference(problem.x0, goal).segment<3>(3).norm(),
                1e-9)
        << t;
  }
}

TEST(SolverInALoop, NewInitialStateAndMovedReferenceReuseTheSolver) {
  CartPoleProblem problem(CartPoleModel{CartPole{}, Integrator::ExplicitEuler}, 150, 0.01,
                          cartPoleGoal());
  using Space = CartPoleModel::StateSpace;
  auto goal =
      std::make_shared<StateTrackingCost<Space, 1>>(cartPoleGoal(), Eigen::Vector4d::Constant(1e4));
  problem.running.push_back(std::make_shared<ControlLossCost<4, 4, 1>>(
      Eigen::Matrix<double, 1, 1>(1e-3), ElementwiseLoss<1>(LossKind::Huber, {1e-3}, {1.0})));
  problem.terminal.push_back(goal);
  problem.setControlBounds(Eigen::Matrix<double, 1, 1>(-30.0), Eigen::Matrix<double, 1, 1>(30.0));
  DdpSolver<CartPoleModel> solver(problem, cartPoleOptions(SolverKind::BoxFddp));
  // Move the cart to p = 0.3 from a tilted start, then to p = -0.3 from where it ended.
  solver.setInitialState(cartPoleGoal() + Eigen::Vector4d(0.0, 0.1, 0.0, 0.0));
  goal->setReference(0, cartPoleGoal() + Eigen::Vector4d(0.3, 0.0, 0.0, 0.0));
  const SolverResult first = solver.solve();
  EXPECT_TRUE(first.converged()) << first.message;
  EXPECT_NEAR(solver.solution().X.front()[1], M_PI + 0.1, 1e-15);
  EXPECT_NEAR(solver.solution().X.back()[0], 0.3, 0.02);
  const Eigen::Vector4d end = solver.solution().X.back();
  solver.setInitialState(end);
  goal->setReference(0, cartPoleGoal() + Eigen::Vector4d(-0.3, 0.0, 0.0, 0.0));
  const SolverResult second = solver.solve();
  EXPECT_TRUE(second.converged()) << second.message;
  EXPECT_EQ(solver.solution().X.front(), end);
  EXPECT_NEAR(solver.solution().X.back()[0], -0.3, 0.02);
  EXPECT_THROW(goal->setReference(1, cartPoleGoal()), InvalidInput);
  EXPECT_THROW(solver.setInitialState(Eigen::Vector4d::Constant(NAN)), InvalidInput);
}

TEST(SolverInALoop, TimeBudgetStopsWithAnHonestStatus) {
  SolverOptions o = cartPoleOptions(SolverKind::BoxFddp);
  o.max_time_s = 1e-9;
  DdpSolver<CartPoleModel> solver(reference().problem, o);
  const SolverResult r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::TimeLimit);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(to_string(r.status), "time_limit");
  EXPECT_NE(r.message.find("time limit"), std::string::npos) << r.message;
  o.max_time_s = 0.0;
  EXPECT_THROW((DdpSolver<CartPoleModel>(reference().problem, o)), InvalidInput);
}

TEST(RecedingHorizon, BalancesTheCartPoleAgainstAModelError) {
  CartPoleSwingUpSettings settings;
  settings.knots = 50;
  CartPoleProblem problem = makeCartPoleSwingUp(settings);
  problem.x0 = cartPoleGoal() + Eigen::Vector4d(0.0, 0.3, 0.0, 0.0);
  SolverOptions o = cartPoleOptions(SolverKind::BoxFddp);
  o.max_iterations = 2;
  RecedingHorizon<CartPoleModel> mpc(problem, o);
  mpc.start(holdGuess(problem));
  CartPoleModel plant = problem.model;
  plant.model.pole_mass *= 1.2;
  Eigen::Vector4d x = problem.x0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Matrix<double, 1, 1> u = mpc.control(x);
    EXPECT_LE(std::abs(u[0]), 30.0);
    x = plant.step(x, u, problem.dt);
  }
  EXPECT_LT((x - cartPoleGoal()).norm(), 0.05) << x.transpose();
  EXPECT_LE(mpc.lastResult().iterations, 2);
}

// A warm start solves the cold solve's last stage: the cart-pole's continuation ends on the
// exact kinked loss, and the satellite (a tracking problem, no continuation) keeps the smooth
// Huber model and its box QP, which the warm options once turned exact.
template <class Problem>
void expectTheColdSolvesLastModel(const Problem& problem, const SolverOptions& cold,
                                  StepSubproblemKind expected) {
  const SolverOptions warm = warmStartOptions(problem, cold);
  EXPECT_EQ(warm.smoothing_stages, 0);
  EXPECT_TRUE(warm.stationarity_from_zero_controls);
  const auto cold_stages = buildCostStages(problem, cold, true);
  const auto warm_stages = buildCostStages(problem, warm, true);
  ASSERT_EQ(warm_stages.size(), 1u);
  EXPECT_EQ(cold_stages.back().subproblem, expected);
  EXPECT_EQ(warm_stages.back().subproblem, expected);
}

TEST(WarmStart, OptionsKeepTheColdSolvesLastModel) {
  expectTheColdSolvesLastModel(reference().problem, cartPoleSwingUpSolverOptions(),
                               StepSubproblemKind::Kinked);
  SatelliteTrackingSettings s;
  s.knots = 100;
  expectTheColdSolvesLastModel(makeSatelliteTracking(s), satelliteTrackingSolverOptions(),
                               StepSubproblemKind::Box);
}

}  // namespace
}  // namespace jetddp
