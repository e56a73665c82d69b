// BoxDDP and BoxFDDP: identical to iLQR / FDDP when the bounds never bind; the control-limited
// cart-pole swing-up with every loss; a flat Huber cost (no L2 term) still converges.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/cartpole_solver_options.hpp"

namespace jetddp {
namespace {

TEST(BoxDdp, EqualsUnconstrainedSolverWhenBoundsNeverBind) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;
  s.force_limit = 1e4;  // never reached by any iterate
  const auto problem = makeCartPoleSwingUp(s);
  for (auto [box, plain] : {std::pair{SolverKind::BoxDdp, SolverKind::Ilqr},
                            std::pair{SolverKind::BoxFddp, SolverKind::Fddp}}) {
    DdpSolver<CartPoleModel> a(problem, cartPoleOptions(box)), b(problem, cartPoleOptions(plain));
    const SolverResult ra = a.solve(), rb = b.solve();
    EXPECT_EQ(ra.iterations, rb.iterations) << to_string(box);
    double worst = 0.0;
    for (int t = 0; t < problem.knots; ++t)
      worst = std::max(worst, (a.solution().X[t] - b.solution().X[t]).cwiseAbs().maxCoeff());
    for (int t = 0; t + 1 < problem.knots; ++t)
      worst = std::max(worst, (a.solution().U[t] - b.solution().U[t]).cwiseAbs().maxCoeff());
    EXPECT_LT(worst, 1e-8) << to_string(box) << " vs " << to_string(plain);
  }
}

struct SolveRun {
  SolverResult result;
  Trajectory<4, 1> traj;
};

SolveRun solve(LossKind loss, SolverKind kind, bool clamp = false) {
  CartPoleSwingUpSettings s;
  s.control.loss = loss;
  const auto problem = makeCartPoleSwingUp(s);
  SolverOptions o = cartPoleOptions(kind);
  o.clamp_controls = clamp;
  DdpSolver<CartPoleModel> solver(problem, o);
  return {solver.solve(), solver.solution()};
}

TEST(BoxFddp, SwingsUpWithinThirtyNewtonsWithEveryLoss) {
  for (LossKind loss :
       {LossKind::L2, LossKind::L1, LossKind::SmoothL1, LossKind::Huber, LossKind::PseudoHuber}) {
    for (SolverKind kind : {SolverKind::BoxFddp, SolverKind::BoxDdp}) {
      const SolveRun r = solve(loss, kind);
      const Eigen::Vector4d& x = r.traj.X.back();
      const std::string what = to_string(loss) + " " + to_string(kind);
      EXPECT_NEAR(x[1], M_PI, 1e-2) << what;
      EXPECT_LT(std::abs(x[2]), 1e-2) << what;
      EXPECT_LT(std::abs(x[3]), 1e-2) << what;
      for (const auto& u : r.traj.U) EXPECT_LE(std::abs(u[0]), 30.0) << what;
      EXPECT_NE(r.result.status, SolverStatus::NonFinite) << what;
      if (kind == SolverKind::BoxFddp)
        std::cout << "[ info     ] " << what << ": " << to_string(r.result.status) << " in "
                  << r.result.iterations << " iterations, cost " << r.result.cost << ", zeros "
                  << countZeroControls(r.traj.U, Eigen::Matrix<double, 1, 1>(1e-3)) << "\n";
    }
  }
}

TEST(BoxFddp, BeatsForwardPassClampingOnHuber) {
  const SolveRun box = solve(LossKind::Huber, SolverKind::BoxFddp);
  const SolveRun clamped = solve(LossKind::Huber, SolverKind::Fddp, true);
  std::cout << "[ info     ] huber: boxfddp " << box.result.iterations << " iterations (cost "
            << box.result.cost << "), fddp+clamp " << clamped.result.iterations
            << " iterations (cost " << clamped.result.cost << ", status "
            << to_string(clamped.result.status) << ")\n";
  EXPECT_EQ(box.result.status, SolverStatus::Converged) << box.result.message;
  EXPECT_LT(box.result.iterations, clamped.result.iterations);
  EXPECT_LT(box.result.cost, clamped.result.cost);
}

TEST(BoxFddp, FlatHuberWithoutL2TermConvergesAndSlowProgressIsNotCalledConvergence) {
  // lambda 1e4: outside beta the control cost has zero curvature; only the floor keeps Q_uu PD,
  // and progress is slow. With the default tolerances the pattern is still moving when the
  // budget runs out, and the projected gradient is still above a hundredth of its start: not
  // converged, and the message says why. Run on, the solve reaches a gradient a hundred times
  // below its start.
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::Huber;
  s.control.lambda = {1e4};
  const auto problem = makeCartPoleSwingUp(s);
  SolverOptions o = cartPoleOptions(SolverKind::BoxFddp);
  DdpSolver<CartPoleModel> early(problem, o);
  const SolverResult stop = early.solve();
  EXPECT_NE(stop.status, SolverStatus::Converged) << stop.message;
  o.cost_tolerance = 1e-9;
  o.max_iterations = 5000;
  DdpSolver<CartPoleModel> solver(problem, o);
  const SolverResult r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::Converged) << r.message;
  EXPECT_LT(r.cost, 0.9 * stop.cost);
  EXPECT_LE(r.stationarity, 1e-2 * r.history.front().stationarity);
  EXPECT_GT(stop.stationarity, 1e-2 * stop.history.front().stationarity);
  for (const auto& u : solver.solution().U) EXPECT_LE(std::abs(u[0]), 30.0);
}

TEST(BoxFddp, InfeasibleStartClosesGapsInsideBounds) {
  CartPoleSwingUpSettings s;
  const auto problem = makeCartPoleSwingUp(s);
  Trajectory<4, 1> guess(problem.knots);
  for (int t = 0; t < problem.knots; ++t)
    guess.X[t] = (static_cast<double>(t) / (problem.knots - 1)) * cartPoleGoal();
  for (auto& u : guess.U) u[0] = 100.0;  // outside the box: projected
  DdpSolver<CartPoleModel> solver(problem, cartPoleOptions(SolverKind::BoxFddp));
  const SolverResult r = solver.solve(guess, true);
  EXPECT_EQ(r.gap, 0.0);
  EXPECT_NEAR(solver.solution().X.back()[1], M_PI, 1e-2);
  for (const auto& u : solver.solution().U) EXPECT_LE(std::abs(u[0]), 30.0);
}

}  // namespace
}  // namespace jetddp

namespace jetddp {
namespace {

// The algorithm's parts as free options: a preset's variant gives the preset's solve step for
// step, and the box subproblem combines with the second-order terms (no preset has both).
TEST(SolverVariant, PresetsAndFreeCombinations) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::Huber;
  const auto problem = makeCartPoleSwingUp(s);
  SolverOptions preset = cartPoleOptions(SolverKind::BoxFddp);
  SolverOptions free = cartPoleOptions(SolverKind::Ilqr);  // the kind is overridden
  free.variant = presetVariant(SolverKind::BoxFddp);
  DdpSolver<CartPoleModel> a(problem, preset), b(problem, free);
  const SolverResult ra = a.solve(), rb = b.solve();
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.cost, rb.cost);

  SolverOptions box_ddp = cartPoleOptions(SolverKind::BoxDdp);
  box_ddp.variant = SolverVariant{true, true, false};  // second order + box subproblem
  DdpSolver<CartPoleModel> c(problem, box_ddp);
  const SolverResult rc = c.solve();
  EXPECT_NE(rc.status, SolverStatus::NonFinite);
  EXPECT_NEAR(c.solution().X.back()[1], M_PI, 1e-2);
  for (const auto& u : c.solution().U) EXPECT_LE(std::abs(u[0]), 30.0);
  // Not the same computation as BoxDDP without the second-order terms.
  DdpSolver<CartPoleModel> d(problem, cartPoleOptions(SolverKind::BoxDdp));
  EXPECT_NE(d.solve().cost, rc.cost);
  EXPECT_TRUE(effectiveVariant(SolverKind::Fddp, true, false) ==
              effectiveVariant(SolverKind::Ilqr, true, false));
  EXPECT_FALSE(effectiveVariant(SolverKind::Fddp, true, true) ==
               effectiveVariant(SolverKind::Ilqr, true, true));
  EXPECT_TRUE(effectiveVariant(SolverKind::BoxFddp, false, false) ==
              effectiveVariant(SolverKind::Fddp, false, false));
}

}  // namespace
}  // namespace jetddp
