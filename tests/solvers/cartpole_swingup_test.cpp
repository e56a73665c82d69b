// The cart-pole swing-up of the paper (section IV-A) with every loss at its default weight.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/cartpole_solver_options.hpp"

namespace jetddp {
namespace {

struct Outcome {
  SolverResult result;
  Trajectory<4, 1> traj;
  std::size_t zeros;
};

Outcome solve(LossKind loss, SolverKind kind) {
  CartPoleSwingUpSettings s;
  s.control.loss = loss;
  const auto problem = makeCartPoleSwingUp(s);
  DdpSolver<CartPoleModel> solver(problem, cartPoleOptions(kind));
  Outcome out{solver.solve(), solver.solution(), 0};
  out.zeros = countZeroControls(out.traj.U, s.control.makeLoss<1>().beta());
  return out;
}

void expectSwungUp(const Outcome& o, const std::string& what) {
  const Eigen::Vector4d& x = o.traj.X.back();
  EXPECT_NEAR(x[1], M_PI, 1e-2) << what;
  EXPECT_LT(std::abs(x[2]), 1e-2) << what;
  EXPECT_LT(std::abs(x[3]), 1e-2) << what;
  EXPECT_TRUE(std::isfinite(o.result.cost)) << what;
  EXPECT_NE(o.result.status, SolverStatus::NonFinite) << what;
}

TEST(CartPoleSwingUp, EveryLossReachesTheGoalWithFddp) {
  std::map<LossKind, std::size_t> zeros;
  for (LossKind loss :
       {LossKind::L2, LossKind::L1, LossKind::SmoothL1, LossKind::Huber, LossKind::PseudoHuber}) {
    const Outcome o = solve(loss, SolverKind::Fddp);
    expectSwungUp(o, to_string(loss));
    zeros[loss] = o.zeros;
    std::cout << "[ info     ] " << to_string(loss) << ": " << to_string(o.result.status)
              << " after " << o.result.iterations << " iterations, cost " << o.result.cost
              << ", zero controls " << o.zeros << " of 199\n";
  }
  // Sparse losses give far more zero controls than L2.
  for (LossKind loss : {LossKind::L1, LossKind::SmoothL1, LossKind::Huber, LossKind::PseudoHuber})
    EXPECT_GT(zeros[loss], zeros[LossKind::L2] + 50) << to_string(loss);
}

// A loss added in one file (losses/log_cosh.hpp) works in a solve without further code: at its
// scale's default weight the swing-up is reached, converged and sparse with BoxFDDP.
// With the recommended options (the continuation): the paper's regularisation alone leaves the
// pattern moving after 1000 iterations, as with the other unit-well losses.
TEST(CartPoleSwingUp, LogCoshAddedInOneFileSwingsUpSparsely) {
  const Outcome l2 = solve(LossKind::L2, SolverKind::BoxFddp);
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::of<LogCoshLoss>();
  DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(s), cartPoleSwingUpSolverOptions());
  Outcome o{solver.solve(), solver.solution(), 0};
  o.zeros = countZeroControls(o.traj.U, Eigen::Matrix<double, 1, 1>(1e-3));
  expectSwungUp(o, "logcosh");
  EXPECT_EQ(o.result.status, SolverStatus::Converged) << o.result.message;
  EXPECT_GT(o.zeros, l2.zeros + 50);
}

TEST(CartPoleSwingUp, L2ConvergesWithEverySolverToTheSameCost) {
  const Outcome fddp = solve(LossKind::L2, SolverKind::Fddp);
  const Outcome ilqr = solve(LossKind::L2, SolverKind::Ilqr);
  const Outcome ddp = solve(LossKind::L2, SolverKind::Ddp);
  for (const Outcome* o : {&fddp, &ilqr, &ddp}) {
    expectSwungUp(*o, "l2");
    EXPECT_EQ(o->result.status, SolverStatus::Converged) << o->result.message;
    EXPECT_LT(o->result.iterations, 100);
  }
  EXPECT_NEAR(ddp.result.cost, fddp.result.cost, 1e-4 * fddp.result.cost);
  EXPECT_NEAR(ilqr.result.cost, fddp.result.cost, 1e-4 * fddp.result.cost);
}

TEST(CartPoleSwingUp, FullDdpReachesTheGoalWithASparseLoss) {
  expectSwungUp(solve(LossKind::Huber, SolverKind::Ddp), "huber ddp");
}

}  // namespace
}  // namespace jetddp
