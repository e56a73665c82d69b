// Group sparsity in whole solves: the double integrator (2 accelerations as one group) with
// the group lasso kept exact in the backward pass, against its Taylor model; the cost term's
// derivatives against central differences.
#include <gtest/gtest.h>

#include <random>

#include "costs/group_lasso_cost.hpp"
#include "problems/double_integrator_reach.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {
namespace {

using Term = GroupLassoCost<4, 4, 2>;

DoubleIntegratorProblem groupProblem(double weight) {
  DoubleIntegratorReachSettings s;
  s.control.loss = LossKind::L2;
  s.control.lambda = {0.05};
  DoubleIntegratorProblem p = makeDoubleIntegratorReach(s);
  p.running.push_back(
      std::make_shared<Term>(std::vector<std::vector<int>>{{0, 1}}, std::vector<double>{weight}));
  return p;
}

TEST(GroupLasso, ExactGroupZerosConvergeAndBeatTheTaylorModel) {
  const DoubleIntegratorProblem p = groupProblem(0.5);
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 500;
  o.cost_tolerance = 1e-9;
  DdpSolver<DoubleIntegratorModel> exact(p, o);
  const SolverResult r = exact.solve();
  ASSERT_TRUE(r.converged()) << r.message;
  int zero_knots = 0, half_zero = 0;
  for (const auto& u : exact.solution().U) {
    zero_knots += u[0] == 0.0 && u[1] == 0.0;
    half_zero += (u[0] == 0.0) != (u[1] == 0.0);
  }
  EXPECT_GT(zero_knots, 10);  // the group switched off as a unit ...
  EXPECT_EQ(half_zero, 0);    // ... never one control alone
  EXPECT_EQ(r.history.back().zeros_exact, 2 * zero_knots);
  EXPECT_LT((exact.solution().X.back()).norm(), 0.2);  // it still reaches the goal
  o.loss_model = LossModel::Taylor;
  DdpSolver<DoubleIntegratorModel> taylor(p, o);
  const SolverResult t = taylor.solve();
  int taylor_zero_knots = 0;
  for (const auto& u : taylor.solution().U) taylor_zero_knots += u[0] == 0.0 && u[1] == 0.0;
  EXPECT_EQ(taylor_zero_knots, 0);  // a Taylor model never lands exactly on the kink
  EXPECT_LE(r.cost, t.cost * (1.0 + 1e-6));
}

TEST(GroupLasso, DerivativesMatchCentralDifferencesAwayFromZeroAndVanishAtIt) {
  const Term term({{0, 1}}, {0.7}, Eigen::Vector2d(0.1, -0.2));
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d u(0.1 + normal(rng), -0.2 + normal(rng));
    CostDerivatives<4, 4, 2> d;
    d.setZero();
    term.addDerivatives(0, x, u, 1.0, d);
    const double h = 1e-6;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d up = u, down = u;
      up[i] += h;
      down[i] -= h;
      EXPECT_NEAR(d.Lu[i], (term.value(0, x, up) - term.value(0, x, down)) / (2 * h), 1e-7);
      CostDerivatives<4, 4, 2> dp, dm;
      dp.setZero();
      dm.setZero();
      term.addDerivatives(0, x, up, 1.0, dp);
      term.addDerivatives(0, x, down, 1.0, dm);
      for (int j = 0; j < 2; ++j) EXPECT_NEAR(d.Luu(j, i), (dp.Lu[j] - dm.Lu[j]) / (2 * h), 1e-5);
    }
  }
  CostDerivatives<4, 4, 2> at_zero;
  at_zero.setZero();
  term.addDerivatives(0, x, Eigen::Vector2d(0.1, -0.2), 1.0, at_zero);
  EXPECT_EQ(at_zero.Lu, Eigen::Vector2d::Zero());  // the minimum-norm subgradient
  EXPECT_THROW(Term({{0, 2}}, {1.0}), InvalidInput);
  EXPECT_THROW(Term({{0}, {0, 1}}, {1.0}), InvalidInput);
  EXPECT_THROW(Term({{0, 1}}, {1.0, 2.0}), InvalidInput);
}

}  // namespace
}  // namespace jetddp
