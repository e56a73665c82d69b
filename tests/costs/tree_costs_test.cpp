// Task costs on kinematic trees (frame position, pose hold, joint limits, terminal velocity)
// against central differences, and the joint-space double integrator's analytic Jacobians.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <functional>
#include <memory>
#include <random>

#include "autodiff/derivative_check.hpp"
#include "costs/frame_pose_hold_cost.hpp"
#include "costs/frame_position_cost.hpp"
#include "costs/joint_limit_cost.hpp"
#include "costs/joint_velocity_cost.hpp"
#include "models/joint_space_double_integrator.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "problems/branch_robot_reach.hpp"
#include "tests/support/error_of.hpp"

namespace jetddp {
namespace {

constexpr int NQ = 10;
using State = Eigen::Matrix<double, 2 * NQ, 1>;
using Control = Eigen::Matrix<double, NQ, 1>;
using Term = CostTerm<2 * NQ, 2 * NQ, NQ>;
using Derivs = CostDerivatives<2 * NQ, 2 * NQ, NQ>;

std::shared_ptr<const KinematicTree> robot() {
  return loadBranchRobot(std::string(JETDDP_TEST_DATA_DIR) + "/robots");
}

State randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State x;
  for (int i = 0; i < 2 * NQ; ++i) x[i] = U(rng);
  return x;
}

Eigen::Matrix<double, 2 * NQ, 1> gradientByDifferences(const Term& term, int knot, const State& x) {
  const double h = 1e-6;
  Eigen::Matrix<double, 2 * NQ, 1> g;
  for (int i = 0; i < 2 * NQ; ++i) {
    State xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    g[i] =
        (term.value(knot, xp, Control::Zero()) - term.value(knot, xm, Control::Zero())) / (2 * h);
  }
  return g;
}

// Hessian by central differences of the (analytic) gradient.
Eigen::Matrix<double, 2 * NQ, 2 * NQ> hessianByDifferences(const Term& term, int knot,
                                                           const State& x) {
  const double h = 1e-6;
  Eigen::Matrix<double, 2 * NQ, 2 * NQ> H;
  for (int i = 0; i < 2 * NQ; ++i) {
    State xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    Derivs dp, dm;
    dp.setZero();
    dm.setZero();
    term.addDerivatives(knot, xp, Control::Zero(), 1.0, dp);
    term.addDerivatives(knot, xm, Control::Zero(), 1.0, dm);
    H.col(i) = (dp.Lx - dm.Lx) / (2 * h);
  }
  return H;
}

Derivs derivativesOf(const Term& term, int knot, const State& x, double weight = 1.0) {
  Derivs d;
  d.setZero();
  const double value = term.addDerivatives(knot, x, Control::Zero(), weight, d);
  EXPECT_NEAR(value, term.value(knot, x, Control::Zero()), 1e-12);
  return d;
}

TEST(TreeCosts, FramePositionGradientAndGaussNewtonHessian) {
  const auto tree = robot();
  std::mt19937 rng(11);
  const FramePositionCost<NQ> cost(tree, "hand", Eigen::Vector3d(0.5, -0.1, 1.2), 3.0);
  for (int trial = 0; trial < 5; ++trial) {
    const State x = randomState(rng);
    const Derivs d = derivativesOf(cost, 0, x, 2.0);
    EXPECT_LT((d.Lx - 2.0 * gradientByDifferences(cost, 0, x)).norm(), 1e-6) << trial;
    EXPECT_TRUE(d.Lu.isZero() && d.Luu.isZero() && d.Lux.isZero());
  }
  // At the target the Gauss-Newton Hessian is exact.
  const State x = randomState(rng);
  const Eigen::Vector3d p = tree->linkPose(tree->linkIndex("hand"), x.data()).p;
  const FramePositionCost<NQ> at(tree, "hand", p, 3.0);
  const Derivs d = derivativesOf(at, 0, x);
  EXPECT_LT(d.Lx.norm(), 1e-12);
  EXPECT_LT((d.Lxx - hessianByDifferences(at, 0, x)).norm(), 1e-5);
  EXPECT_LT(d.Lxx.bottomRows<NQ>().norm(), 1e-15);  // no velocity terms
  // Only the chosen knots count.
  const FramePositionCost<NQ> last(tree, "hand", Eigen::Vector3d::Zero(), 1.0, {20});
  EXPECT_EQ(last.value(3, x, Control::Zero()), 0.0);
  EXPECT_GT(last.value(20, x, Control::Zero()), 0.0);
  EXPECT_EQ(errorOf([&] { last.validate(20); }), "FramePositionCost: knot 20 is outside 0..19");
}

TEST(TreeCosts, PoseHoldGradientAndHessianAtTheHeldPose) {
  const auto tree = robot();
  std::mt19937 rng(12);
  const State x0 = randomState(rng);
  for (const char* link : {"hand", "foot"}) {
    const FramePoseHoldCost<NQ> hold(tree, link, x0.head<NQ>(), 5.0);
    EXPECT_EQ(hold.value(0, x0, Control::Zero()), 0.0);
    const Derivs d0 = derivativesOf(hold, 0, x0);
    EXPECT_LT(d0.Lx.norm(), 1e-12);
    EXPECT_LT((d0.Lxx - hessianByDifferences(hold, 0, x0)).norm(), 1e-5) << link;
    for (int trial = 0; trial < 5; ++trial) {
      const State x = randomState(rng);
      const Derivs d = derivativesOf(hold, 0, x);
      EXPECT_LT((d.Lx - gradientByDifferences(hold, 0, x)).norm(), 1e-6) << link << trial;
      // Gauss-Newton: symmetric positive semidefinite.
      EXPECT_LT((d.Lxx - d.Lxx.transpose()).norm(), 1e-12);
      using Hessian = Eigen::Matrix<double, 2 * NQ, 2 * NQ>;
      const double smallest =
          Eigen::SelfAdjointEigenSolver<Hessian>(d.Lxx).eigenvalues().minCoeff();
      EXPECT_GT(smallest, -1e-9);
    }
  }
}

TEST(TreeCosts, JointLimitPenaltyOnBothSidesOfEachKink) {
  const auto tree = robot();
  const JointLimitCost<NQ> limits(*tree, 7.0, 0.01);
  // lift: [0, 0.3] shrunk by 1% of 0.3 on each side; the wrist (continuous) and the base
  // have no limits.
  EXPECT_NEAR(limits.lower()[9], 0.003, 1e-15);
  EXPECT_NEAR(limits.upper()[9], 0.297, 1e-15);
  EXPECT_TRUE(std::isinf(limits.lower()[7]) && std::isinf(limits.upper()[0]));
  State x = State::Zero();
  x[9] = 0.1;  // every joint inside
  x[6] = 0.5;
  x[8] = -0.2;
  EXPECT_EQ(limits.value(0, x, Control::Zero()), 0.0);
  for (double offset : {-1e-3, -1e-7, 0.0, 1e-7, 1e-3, 0.05}) {
    for (double kink : {limits.lower()[9], limits.upper()[9]}) {
      State y = x;
      y[9] = kink + offset;
      const Derivs d = derivativesOf(limits, 0, y);
      const double outside =
          kink == limits.upper()[9] ? std::max(0.0, offset) : std::max(0.0, -offset);
      EXPECT_NEAR(limits.value(0, y, Control::Zero()), 7.0 * outside * outside, 1e-15);
      if (std::abs(offset) > 1e-6) {  // away from the kink, central differences are exact
        EXPECT_NEAR(d.Lx[9], gradientByDifferences(limits, 0, y)[9], 1e-7) << kink << " " << offset;
        EXPECT_NEAR(d.Lxx(9, 9), hessianByDifferences(limits, 0, y)(9, 9), 1e-6);
      }
      EXPECT_NEAR(d.Lxx(9, 9), outside > 0.0 ? 14.0 : 0.0, 1e-12);
      // The first derivative is continuous through the kink: 0 at it.
      if (offset == 0.0) {
        EXPECT_EQ(d.Lx[9], 0.0);
      }
    }
  }
  EXPECT_EQ(errorOf([&] { JointLimitCost<NQ>(*tree, 1.0, 0.5); }),
            "JointLimitCost: safety fraction must be in [0, 0.5), got 0.5");
}

TEST(TreeCosts, TerminalVelocity) {
  std::mt19937 rng(13);
  const JointVelocityCost<NQ> cost(4.0);
  const State x = randomState(rng);
  const Derivs d = derivativesOf(cost, 0, x, 0.5);
  EXPECT_NEAR(cost.value(0, x, Control::Zero()), 4.0 * x.tail<NQ>().squaredNorm(), 1e-14);
  EXPECT_LT((d.Lx - 0.5 * gradientByDifferences(cost, 0, x)).norm(), 1e-7);
  EXPECT_LT((d.Lxx - 0.5 * hessianByDifferences(cost, 0, x)).norm(), 1e-6);
}

TEST(TreeCosts, BadInputMessages) {
  const auto tree = robot();
  EXPECT_EQ(errorOf([&] { FramePositionCost<38>(tree, "hand", Eigen::Vector3d::Zero(), 1.0); }),
            "FramePositionCost: the tree has 10 coordinates, expected 38");
  EXPECT_EQ(errorOf([&] { FramePositionCost<NQ>(tree, "palm", Eigen::Vector3d::Zero(), 1.0); }),
            "kinematic tree: unknown link 'palm' (7 links, root 'base')");
  EXPECT_EQ(errorOf([&] { FramePoseHoldCost<NQ>(tree, "foot", Control::Zero(), -1.0); }),
            "FramePoseHoldCost: weight must be finite and >= 0, got -1");
  EXPECT_EQ(errorOf([&] { JointVelocityCost<NQ>(NAN); }),
            "JointVelocityCost: weight must be finite and >= 0, got nan");
}

TEST(JointSpaceDoubleIntegrator, AnalyticJacobiansMatchJetsAndDifferences) {
  using Model = JointSpaceDoubleIntegrator<38>;
  using D = DynamicsDerivatives<Model>;
  static_assert(HasLinearize<Model>::value, "the model supplies its Jacobians");
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  Model model;
  Model::State x;
  Model::Control u;
  for (int i = 0; i < 76; ++i) x[i] = U(rng);
  for (int i = 0; i < 38; ++i) u[i] = U(rng);
  const auto check = checkDynamicsDerivatives(model, x, u, 0.1);
  EXPECT_TRUE(check.passed(1e-8)) << check.report();
  auto Fx = std::make_unique<Eigen::Matrix<double, 76, 76>>();
  auto Fx_jet = std::make_unique<Eigen::Matrix<double, 76, 76>>();
  Eigen::Matrix<double, 76, 38> Fu, Fu_jet;
  Model::State xn, xn_jet;
  D::firstOrder(model, x, u, 0.1, xn, *Fx, Fu);
  D::jetFirstOrder(model, x, u, 0.1, xn_jet, *Fx_jet, Fu_jet);
  // Equal up to rounding (the compiler may fuse the Jet path's multiply-adds).
  EXPECT_LT((xn - xn_jet).norm(), 1e-14);
  EXPECT_LT((*Fx - *Fx_jet).norm(), 1e-15);
  EXPECT_LT((Fu - Fu_jet).norm(), 1e-15);
}

}  // namespace
}  // namespace jetddp
