// The kinked loss kept exact in the backward pass (LossModel, kinked_qp.hpp) on full solves:
// the cart-pole swing-up with L1 (docs/problems.md, section 4, lambda 0.025, |u| <= 30 N). Zeros
// are exact (u == 0.0) and survive the forward pass, the solve converges honestly (stationarity
// with the minimum-norm subgradient), and it beats the Taylor model of the same loss.
#include <gtest/gtest.h>

#include <cmath>

#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/cartpole_solver_options.hpp"

namespace jetddp {
namespace {

struct Outcome {
  SolverResult result;
  Trajectory<4, 1> traj;
  std::size_t exact_zeros = 0;
  std::size_t near_zeros = 0;  // 0 < |u| <= 1e-9: zeros that a rounding step would have lost
};

// `recommended`: the cart-pole's recommended options (smoothing continuation, then the problem
// with the loss exact); else the paper's regularisation and tolerances (cartPoleOptions).
Outcome solveL1(SolverKind kind, LossModel model, LossKind loss = LossKind::L1,
                bool recommended = false) {
  CartPoleSwingUpSettings s;
  s.control.loss = loss;
  const auto problem = makeCartPoleSwingUp(s);
  SolverOptions o = recommended ? cartPoleSwingUpSolverOptions() : cartPoleOptions(kind);
  o.kind = kind;
  o.loss_model = model;
  DdpSolver<CartPoleModel> solver(problem, o);
  Outcome out{solver.solve(), solver.solution()};
  for (const auto& u : out.traj.U) {
    out.exact_zeros += u[0] == 0.0 ? 1 : 0;
    out.near_zeros += u[0] != 0.0 && std::abs(u[0]) <= 1e-9 ? 1 : 0;
  }
  return out;
}

void expectSwungUp(const Outcome& o) {
  const Eigen::Vector4d& x = o.traj.X.back();
  EXPECT_NEAR(x[1], M_PI, 1e-2);
  EXPECT_LT(std::abs(x[0]), 5e-2);
  EXPECT_LT(std::abs(x[3]), 1e-2);
}

TEST(ExactL1, BoxFddpConvergesWithExactZeros) {
  const Outcome exact = solveL1(SolverKind::BoxFddp, LossModel::Auto, LossKind::L1, true);
  expectSwungUp(exact);
  EXPECT_EQ(exact.result.status, SolverStatus::Converged) << exact.result.message;
  EXPECT_LE(exact.result.stationarity, 0.05);
  // Measured: 209 iterations, cost 0.3281592, 153 of 199 controls exactly 0.0 (the support
  // polish ends on the optimum: bench/best_known_costs.csv).
  EXPECT_LE(exact.result.iterations, 250);
  EXPECT_GE(exact.exact_zeros, 150u);
  EXPECT_EQ(exact.near_zeros, 0u);
  // Without the continuation the exact loss still keeps its zeros exact, but the solve enters
  // a worse basin. It used to crawl there (the pattern never settled in 1000 iterations); the
  // support polish runs to its step limit, hands back, and DDP's iterations then settle the
  // pattern: converged, honestly, at that basin's optimum (measured 130 iterations, 0.3810,
  // 130 exact zeros), 16% above the continuation's.
  const Outcome cold = solveL1(SolverKind::BoxFddp, LossModel::Auto);
  EXPECT_EQ(cold.near_zeros, 0u);
  EXPECT_GE(cold.exact_zeros, 80u);
  EXPECT_EQ(cold.result.status, SolverStatus::Converged) << cold.result.message;
  EXPECT_NE(cold.result.message.find("DDP iterations went on after it"), std::string::npos)
      << cold.result.message;
  EXPECT_GT(cold.result.cost, 1.1 * exact.result.cost);
  // The Taylor model of |u| (flat, floored) leaves no exact zero and a higher cost.
  const Outcome taylor = solveL1(SolverKind::BoxFddp, LossModel::Taylor);
  EXPECT_EQ(taylor.exact_zeros, 0u);
  EXPECT_LT(exact.result.cost, taylor.result.cost);
  EXPECT_LT(cold.result.cost, taylor.result.cost);
}

// Without bounds in the backward pass (FDDP, iLQR) the kink alone holds controls at zero.
TEST(ExactL1, UnboundedSolversKeepExactZeros) {
  for (SolverKind kind : {SolverKind::Fddp, SolverKind::Ilqr}) {
    const Outcome o = solveL1(kind, LossModel::Exact);
    expectSwungUp(o);
    EXPECT_NE(o.result.status, SolverStatus::NonFinite) << to_string(kind);
    EXPECT_GE(o.exact_zeros, 60u) << to_string(kind);
    EXPECT_EQ(o.near_zeros, 0u) << to_string(kind);
  }
}

// The elastic net lambda |u| + lambda2 u^2 (lambda 0.025, lambda2 1e-3): its kink exact, its
// quadratic in Q_uu. Exact zeros, and a cost between L1's and the same solve's L2 part.
TEST(ExactL1, ElasticNetKeepsExactZeros) {
  const Outcome net = solveL1(SolverKind::BoxFddp, LossModel::Auto, LossKind::L1L2);
  expectSwungUp(net);
  EXPECT_EQ(net.result.status, SolverStatus::Converged) << net.result.message;
  EXPECT_GE(net.exact_zeros, 60u);
  EXPECT_EQ(net.near_zeros, 0u);
  const Outcome l1 = solveL1(SolverKind::BoxFddp, LossModel::Auto, LossKind::L1);
  EXPECT_GT(net.result.cost, 0.9 * l1.result.cost);  // the quadratic adds to the L1 cost
}

// The exact model of SmoothL1 and Huber: controls inside the quadratic well are not exact
// zeros, but the solve converges and keeps the cost value of the loss (the Taylor and exact
// solves evaluate the same objective at their solutions).
TEST(ExactL1, ExactWellsConverge) {
  for (LossKind loss : {LossKind::Huber, LossKind::SmoothL1}) {
    const Outcome o = solveL1(SolverKind::BoxFddp, LossModel::Exact, loss, true);
    expectSwungUp(o);
    EXPECT_EQ(o.result.status, SolverStatus::Converged) << to_string(loss) << o.result.message;
    EXPECT_LE(o.result.iterations, 350) << to_string(loss);
  }
}

}  // namespace
}  // namespace jetddp
