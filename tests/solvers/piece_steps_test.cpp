// Kinked steps kept within the pieces of the loss (SolverOptions::steps_within_pieces,
// solvers/step_subproblem.hpp pieceBox): the pieces that touch a control, on every side of
// every breakpoint; a step subproblem's step and box never reach beyond them; and on the
// cart-pole swing-up solved to tight tolerances they cut the iterations (measured 537 -> 343
// for Huber 25, 5000 -> 466 for SmoothL1 0.01: docs/sparse_convergence.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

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

// One-sided breakpoints (SolverOptions::one_sided_breakpoints): a control on a breakpoint that
// its step moves off has the side it leaves cut from its box, at u exactly; a control held on
// the breakpoint, or inside a piece, keeps the touching pieces. Off, both sides stay.
TEST(PieceSteps, OneSidedBreakpointsCutTheSideTheStepLeaves) {
  CostStage<4, 4, 3> stage;
  stage.subproblem = StepSubproblemKind::Kinked;
  stage.phi.slope << 1.0, 1.0, 1.0;
  stage.phi.width << 0.0, 0.2, 0.2;
  const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-5.0), upper = -lower;
  // u_0 on the L1 kink, u_1 on the well's upper edge, u_2 inside the well; Quu = I and a
  // gradient that moves u_0 up, u_1 down (into the well) and u_2 down.
  const Eigen::Vector3d u(0.0, 0.2, 0.05);
  KnotStep<3, 4> d;
  d.Quu.setIdentity();
  d.Qu << -3.0, 2.0, 0.5;
  d.Qux.setOnes();
  for (const bool one_sided : {false, true}) {
    StepSubproblem<3, 4> step;
    step.setStage(stage, true, true, one_sided);
    ASSERT_TRUE(step.solve(u, lower, upper, d));
    ASSERT_GT(d.k[0], 0.0);
    ASSERT_LT(d.k[1], 0.0);
    ASSERT_LT(d.k[2], 0.0);
    EXPECT_EQ(d.step_lower[0], one_sided ? 0.0 : -5.0) << one_sided;
    EXPECT_EQ(d.step_upper[0], 5.0) << one_sided;
    EXPECT_EQ(d.step_lower[1], -0.2) << one_sided;
    EXPECT_EQ(d.step_upper[1], one_sided ? 0.2 : 5.0) << one_sided;
    EXPECT_EQ(d.step_lower[2], -0.2) << one_sided;  // inside a piece: its closure
    EXPECT_EQ(d.step_upper[2], 0.2) << one_sided;
  }
  // Held on its kink (the gradient within the subdifferential): both sides stay.
  d.Qu << 0.5, 2.0, 0.5;
  StepSubproblem<3, 4> step;
  step.setStage(stage, true, true, true);
  ASSERT_TRUE(step.solve(u, lower, upper, d));
  EXPECT_EQ(d.k[0], 0.0);
  EXPECT_EQ(d.step_lower[0], -5.0);
  EXPECT_EQ(d.step_upper[0], 5.0);
}

// Whole solves with one-sided breakpoints (measured, docs/sparse_convergence.md section 5): the
// seven cart-pole settings converge in at most 250 iterations (232-319 without) within 0.1% of
// their best known cost; L1 to tight tolerances converges (it stalls without) below the best
// cost known before, with every control of the off phases exactly 0.
TEST(PieceSteps, OneSidedBreakpointsCartPoleInAtMost250Iterations) {
  const std::pair<LossKind, double> settings[] = {
      {LossKind::Huber, 25.0},    {LossKind::Huber, 7.0},        {LossKind::SmoothL1, 0.023},
      {LossKind::SmoothL1, 0.01}, {LossKind::PseudoHuber, 25.0}, {LossKind::PseudoHuber, 9.0},
      {LossKind::L1, 0.025}};
  const double best_known[] = {0.32815, 0.091936, 0.30192, 0.13133, 0.32814, 0.11820, 0.32818};
  for (std::size_t i = 0; i < 7; ++i) {
    CartPoleSwingUpSettings s;
    s.control.loss = settings[i].first;
    s.control.lambda = {settings[i].second};
    SolverOptions o = cartPoleSwingUpSolverOptions();
    o.one_sided_breakpoints = true;
    DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(s), o);
    const SolverResult& r = solver.solve();
    const std::string what =
        to_string(settings[i].first) + " " + std::to_string(settings[i].second);
    EXPECT_EQ(r.status, SolverStatus::Converged) << what << ": " << r.message;
    EXPECT_LE(r.iterations, 250) << what;
    EXPECT_LE(r.cost, best_known[i] * 1.001) << what;
  }
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L1;
  s.control.lambda = {0.025};
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.one_sided_breakpoints = true;
  o.max_iterations = 3000;
  o.gradient_tolerance = 1e-12;
  o.cost_tolerance = 1e-14;
  o.stationarity_tolerance = 1e-9;
  DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(s), o);
  const SolverResult& r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::Converged) << r.message;
  EXPECT_LT(r.cost, 0.3281734);  // the best known before (bench/best_known_costs.csv)
  int exact = 0;
  for (const auto& u : solver.solution().U) exact += u[0] == 0.0 ? 1 : 0;
  EXPECT_GE(exact, 150);  // 133 at the best known before
}

}  // namespace
}  // namespace jetddp
