// FDDP from an infeasible initial state guess: it closes the gaps and swings the pole up.
#include <gtest/gtest.h>

#include <cmath>

#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

TEST(FddpInfeasibleStart, ClosesGapsAndReachesTheGoal) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;
  const auto problem = makeCartPoleSwingUp(s);
  // States interpolated from x0 to the goal: far from any rollout of zero controls.
  Trajectory<4, 1> guess(problem.knots);
  for (int t = 0; t < problem.knots; ++t)
    guess.X[t] = (static_cast<double>(t) / (problem.knots - 1)) * cartPoleGoal();
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Fddp;
  o.reg_init = 0.1;
  o.gradient_tolerance = 1e-5;
  DdpSolver<CartPoleModel> solver(problem, o);
  const SolverResult r = solver.solve(guess, true);

  double guess_gap = 0.0;
  for (int t = 0; t + 1 < problem.knots; ++t)
    guess_gap += (problem.model.step(guess.X[t], guess.U[t], problem.dt) - guess.X[t + 1]).norm();
  EXPECT_GT(guess_gap, 1.0);
  EXPECT_EQ(r.status, SolverStatus::Converged) << r.message;
  EXPECT_EQ(r.gap, 0.0);
  // The solution is a true rollout of its controls.
  Trajectory<4, 1> check = solver.solution();
  problem.rollout(check);
  for (int t = 0; t < problem.knots; ++t)
    EXPECT_LT((check.X[t] - solver.solution().X[t]).norm(), 1e-9) << "knot " << t;
  const Eigen::Vector4d& x = solver.solution().X.back();
  EXPECT_NEAR(x[1], M_PI, 1e-2);
  EXPECT_LT(std::abs(x[2]) + std::abs(x[3]), 2e-2);
}

TEST(FddpInfeasibleStart, DdpIgnoresTheStatesOfAGuess) {
  const auto problem = makeCartPoleSwingUp();
  Trajectory<4, 1> guess(problem.knots);
  for (auto& x : guess.X) x = cartPoleGoal();
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ilqr;
  o.max_iterations = 0;
  DdpSolver<CartPoleModel> solver(problem, o);
  const SolverResult r = solver.solve(guess, true);
  EXPECT_EQ(r.status, SolverStatus::MaxIterations);
  // Zero controls from the hanging equilibrium: the rollout stays there, whatever X said.
  EXPECT_EQ(solver.solution().X.back(), Eigen::Vector4d::Zero());
}

}  // namespace
}  // namespace jetddp
