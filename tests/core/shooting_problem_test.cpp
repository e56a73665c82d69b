// ShootingProblem::validate and the trajectory checks: bad input throws a message that
// names the culprit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "problems/cart_pole_swingup.hpp"

namespace jetddp {
namespace {

std::string validationMessage(const CartPoleProblem& p) {
  try {
    p.validate();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "valid";
}

TEST(ShootingProblem, DefaultCartPoleIsValid) {
  EXPECT_EQ(validationMessage(makeCartPoleSwingUp()), "valid");
}

TEST(ShootingProblem, RejectsTooFewKnots) {
  CartPoleSwingUpSettings s;
  s.knots = 1;
  EXPECT_EQ(validationMessage(makeCartPoleSwingUp(s)),
            "ShootingProblem: needs at least 2 knots (N >= 2), got 1");
}

TEST(ShootingProblem, RejectsNonPositiveDt) {
  for (double dt : {0.0, -0.01, double(NAN)}) {
    CartPoleSwingUpSettings s;
    s.dt = dt;
    EXPECT_NE(validationMessage(makeCartPoleSwingUp(s)).find("dt must be finite and > 0"),
              std::string::npos);
  }
}

TEST(ShootingProblem, RejectsNanInitialState) {
  auto p = makeCartPoleSwingUp();
  p.x0[2] = NAN;
  EXPECT_EQ(validationMessage(p), "ShootingProblem: x0[2] is not finite (nan)");
}

TEST(ShootingProblem, RejectsCrossedBounds) {
  auto p = makeCartPoleSwingUp();
  p.setControlBounds(Eigen::Matrix<double, 1, 1>(2.0), Eigen::Matrix<double, 1, 1>(1.0));
  EXPECT_EQ(validationMessage(p),
            "ShootingProblem: lower bound of control 0 is greater than its upper bound: 2 > 1");
}

TEST(ShootingProblem, RejectsEmptyCostAndTooFewReferences) {
  auto p = makeCartPoleSwingUp();
  p.running.clear();
  p.terminal.clear();
  EXPECT_EQ(validationMessage(p), "ShootingProblem: the cost has no terms");

  auto q = makeCartPoleSwingUp();
  std::vector<Eigen::Vector4d> refs(7, Eigen::Vector4d::Zero());
  q.running.push_back(
      std::make_shared<StateTrackingCost<EuclideanSpace<4>, 1>>(refs, Eigen::Vector4d::Ones()));
  EXPECT_EQ(validationMessage(q),
            "StateTrackingCost: has 7 references, expected 1 or 200 (one per knot)");
}

TEST(ShootingProblem, RejectsWrongSizedGuess) {
  const auto p = makeCartPoleSwingUp();
  Trajectory<4, 1> guess(200);
  guess.U.pop_back();
  try {
    p.validateTrajectory(guess, "solve");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "solve: initial guess has 198 controls, expected 199");
  }
  Trajectory<4, 1> nan_guess(200);
  nan_guess.U[17][0] = NAN;
  EXPECT_THROW(p.validateTrajectory(nan_guess, "solve"), InvalidInput);
}

TEST(ShootingProblem, CostSplitsIntoTaskAndControlWithDtOnRunningTerms) {
  CartPoleSwingUpSettings s;
  s.knots = 3;
  s.control.loss = LossKind::L2;
  s.control.lambda = {2.0};
  const auto p = makeCartPoleSwingUp(s);
  Trajectory<4, 1> traj(3);
  traj.U[0][0] = 1.0;
  traj.U[1][0] = -3.0;
  p.rollout(traj);
  const auto b = p.breakdown(traj);
  EXPECT_NEAR(b.control, 0.01 * 2.0 * (1.0 + 9.0), 1e-15);
  EXPECT_NEAR(b.task, 100.0 * (traj.X[2] - cartPoleGoal()).squaredNorm(), 1e-12);
  EXPECT_NEAR(p.cost(traj), b.task + b.control, 1e-12);
}

}  // namespace
}  // namespace jetddp
