// Kinked steps kept within the pieces of the loss (SolverOptions::steps_within_pieces,
// solvers/step_subproblem.hpp pieceBox): the pieces that touch a control, on every side of
// every breakpoint; a step subproblem's step and box never reach beyond them; and on the
// cart-pole swing-up solved to tight tolerances they cut the iterations (measured 537 -> 343
// for Huber 25, 5000 -> 466 for SmoothL1 0.01: docs/sparse_convergence.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "losses/kinked_loss.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/step_subproblem.hpp"

namespace jetddp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lower, upper;
};

Interval touching(const KinkedLoss<1>& phi, double u) {
  Interval i{};
  phi.touchingPieces(0, u, i.lower, i.upper);
  return i;
}

TEST(TouchingPieces, L1OnBothSidesOfTheKinkAndAtIt) {
  KinkedLoss<1> phi;
  phi.slope[0] = 2.0;
  phi.center[0] = 0.5;  // the kink at u = 0.5
  const Interval right = touching(phi, 0.5 + 1e-12), left = touching(phi, 0.5 - 1e-12),
                 at = touching(phi, 0.5);
  EXPECT_EQ(right.lower, 0.5);
  EXPECT_EQ(right.upper, kInf);
  EXPECT_EQ(left.lower, -kInf);
  EXPECT_EQ(left.upper, 0.5);
  EXPECT_EQ(at.lower, -kInf);  // on the kink both pieces touch it
  EXPECT_EQ(at.upper, kInf);
}

TEST(TouchingPieces, HuberWellInsideOutsideAndOnItsEdges) {
  KinkedLoss<1> phi;
  phi.slope[0] = 1.0;
  phi.width[0] = 0.1;
  const Interval inside = touching(phi, 0.0), above = touching(phi, 3.0),
                 below = touching(phi, -3.0), upper_edge = touching(phi, 0.1),
                 lower_edge = touching(phi, -0.1), just_inside = touching(phi, 0.1 - 1e-15);
  EXPECT_EQ(inside.lower, -0.1);
  EXPECT_EQ(inside.upper, 0.1);
  EXPECT_EQ(above.lower, 0.1);
  EXPECT_EQ(above.upper, kInf);
  EXPECT_EQ(below.lower, -kInf);
  EXPECT_EQ(below.upper, -0.1);
  EXPECT_EQ(upper_edge.lower, -0.1);  // the well and the linear piece above meet here
  EXPECT_EQ(upper_edge.upper, kInf);
  EXPECT_EQ(lower_edge.lower, -kInf);
  EXPECT_EQ(lower_edge.upper, 0.1);
  EXPECT_EQ(just_inside.lower, -0.1);
  EXPECT_EQ(just_inside.upper, 0.1);
}

TEST(TouchingPieces, NoLossNoLimit) {
  KinkedLoss<1> phi;  // slope 0
  const Interval i = touching(phi, 0.0);
  EXPECT_EQ(i.lower, -kInf);
  EXPECT_EQ(i.upper, kInf);
}

// Random knots of a 3-control kinked subproblem: the step stays in the box, the box within
// the bounds and the touching pieces, and it contains u.
TEST(PieceSteps, TheStepNeverLeavesTheTouchingPieces) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  CostStage<4, 4, 3> stage;
  stage.subproblem = StepSubproblemKind::Kinked;
  stage.phi.slope << 1.0, 0.5, 2.0;
  stage.phi.width << 0.0, 0.2, 0.05;
  StepSubproblem<3, 4> step;
  step.setStage(stage, true, true);
  const Eigen::Vector3d lower(-1.0, -2.0, 0.0), upper(1.0, 2.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    KnotStep<3, 4> d;
    Eigen::Matrix3d A;
    for (int i = 0; i < 9; ++i) A(i) = n(rng);
    d.Quu = A * A.transpose() + 0.1 * Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i) d.Qu[i] = 3.0 * n(rng);
    d.Qux.setRandom();
    Eigen::Vector3d u;
    for (int i = 0; i < 3; ++i) u[i] = std::min(upper[i], std::max(lower[i], n(rng)));
    if (trial % 4 == 0) u[1] = 0.2;  // on the well's edge
    if (trial % 5 == 0) u[0] = 0.0;  // on the kink
    ASSERT_TRUE(step.solve(u, lower, upper, d));
    for (int i = 0; i < 3; ++i) {
      double lo, hi;
      stage.phi.touchingPieces(i, u[i], lo, hi);
      EXPECT_EQ(d.step_lower[i], std::max(lo, lower[i])) << trial;
      EXPECT_EQ(d.step_upper[i], std::min(hi, upper[i])) << trial;
      EXPECT_LE(d.step_lower[i], u[i]);
      EXPECT_GE(d.step_upper[i], u[i]);
      EXPECT_GE(u[i] + d.k[i], d.step_lower[i] - 1e-12) << trial;
      EXPECT_LE(u[i] + d.k[i], d.step_upper[i] + 1e-12) << trial;
    }
  }
}

// The cart-pole swing-up to tight tolerances: the same optimum, in fewer iterations.
TEST(PieceSteps, TightCartPoleSolvesNeedFewerIterations) {
  for (double lambda : {25.0, 7.0}) {
    CartPoleSwingUpSettings s;
    s.control.lambda = {lambda};
    SolverOptions o = cartPoleSwingUpSolverOptions();
    o.max_iterations = 3000;
    o.gradient_tolerance = 1e-12;
    o.cost_tolerance = 1e-14;
    o.stationarity_tolerance = 1e-9;
    DdpSolver<CartPoleModel> within(makeCartPoleSwingUp(s), o);
    o.steps_within_pieces = false;
    DdpSolver<CartPoleModel> across(makeCartPoleSwingUp(s), o);
    const SolverResult& a = within.solve();
    const SolverResult& b = across.solve();
    EXPECT_NEAR(a.cost, b.cost, 1e-6 * b.cost) << lambda;
    EXPECT_LT(a.iterations, 0.8 * b.iterations)
        << lambda << ": " << a.iterations << " vs " << b.iterations;
  }
}

}  // namespace
}  // namespace jetddp
