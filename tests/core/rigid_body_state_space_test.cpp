// The rigid-body state space: exp/log maps, inverse pair, unit norm over 1400 steps, and the
// tangent-space Jacobians that Jets seeded at 0 produce.
#include "core/rigid_body_state_space.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace jetddp {
namespace {

using Space = RigidBodyStateSpace;
using State = Eigen::Matrix<double, 13, 1>;
using Tangent = Eigen::Matrix<double, 12, 1>;

State randomState(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  State x;
  for (int i = 0; i < 13; ++i) x[i] = n(rng);
  x.segment<4>(3).normalize();
  return x;
}

Tangent randomTangent(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  Tangent d;
  for (int i = 0; i < 12; ++i) d[i] = n(rng);
  return d;
}

// The same rotation (q and -q are one rotation).
double rotationDistance(const State& a, const State& b) {
  const double dot = std::abs(a.segment<4>(3).dot(b.segment<4>(3)));
  return std::sqrt(std::max(0.0, 1.0 - std::min(1.0, dot)));
}

TEST(RigidBodyStateSpace, DifferenceInvertsIntegrate) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const State x = randomState(rng);
    // Rotations up to ~2.5 rad, and tiny ones that take the series branch.
    const Tangent d = randomTangent(rng, trial % 2 ? 1.0 : 1e-7);
    if (d.segment<3>(3).norm() > 3.0) continue;  // beyond pi the shorter arc is another vector
    const State y = Space::integrate(x, d);
    EXPECT_LT((Space::difference(x, y) - d).cwiseAbs().maxCoeff(), 1e-12) << trial;
    EXPECT_NEAR(Space::quaternionNorm(y), 1.0, 1e-14);
  }
}

TEST(RigidBodyStateSpace, IntegrateInvertsDifference) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 100; ++trial) {
    const State x0 = randomState(rng), x1 = randomState(rng);
    const State y = Space::integrate(x0, Space::difference(x0, x1));
    EXPECT_LT((y.head<3>() - x1.head<3>()).norm(), 1e-12);
    EXPECT_LT((y.tail<6>() - x1.tail<6>()).norm(), 1e-12);
    EXPECT_LT(rotationDistance(y, x1), 1e-7);
    // Log takes the shorter arc.
    EXPECT_LE(Space::difference(x0, x1).segment<3>(3).norm(), M_PI + 1e-12);
  }
}

TEST(RigidBodyStateSpace, KnownRotations) {
  State x = State::Zero();
  x[6] = 1.0;  // identity
  Tangent d = Tangent::Zero();
  d[4] = M_PI / 2;  // 90 degrees about y
  const State y = Space::integrate(x, d);
  EXPECT_NEAR(y[4], std::sin(M_PI / 4), 1e-15);
  EXPECT_NEAR(y[6], std::cos(M_PI / 4), 1e-15);
  // -q is the same rotation: the difference is still 90 degrees about y.
  State minus = y;
  minus.segment<4>(3) *= -1.0;
  EXPECT_LT((Space::difference(x, minus) - d).norm(), 1e-14);
}

TEST(RigidBodyStateSpace, UnitNormOverFourteenHundredSteps) {
  std::mt19937 rng(23);
  State x = randomState(rng);
  for (int t = 0; t < 1400; ++t) x = Space::integrate(x, randomTangent(rng, 0.05));
  EXPECT_NEAR(Space::quaternionNorm(x), 1.0, 1e-12);
}

TEST(RigidBodyStateSpace, JetJacobianOfDifferenceAfterIntegrateIsIdentityAtZero) {
  using Jet = ceres::Jet<double, 12>;
  std::mt19937 rng(24);
  for (int trial = 0; trial < 20; ++trial) {
    const State x = randomState(rng);
    Eigen::Matrix<Jet, 12, 1> d;
    for (int i = 0; i < 12; ++i) d[i] = Jet(0.0, i);
    const Eigen::Matrix<Jet, 12, 1> r = Space::difference(x, Space::integrate(x, d));
    for (int i = 0; i < 12; ++i) {
      EXPECT_TRUE(std::isfinite(r[i].v.sum()));
      for (int j = 0; j < 12; ++j) EXPECT_NEAR(r[i].v[j], i == j ? 1.0 : 0.0, 1e-14);
    }
  }
}

TEST(RigidBodyStateSpace, JacobiansAwayFromZeroMatchFiniteDifferences) {
  // d difference(x0, x1 (+) e) / de through integrate, at a generic pair.
  using Jet = ceres::Jet<double, 12>;
  std::mt19937 rng(25);
  const State x0 = randomState(rng), x1 = Space::integrate(x0, randomTangent(rng, 0.7));
  Eigen::Matrix<Jet, 12, 1> e;
  for (int i = 0; i < 12; ++i) e[i] = Jet(0.0, i);
  const Eigen::Matrix<Jet, 12, 1> r = Space::difference(x0, Space::integrate(x1, e));
  const double h = 1e-6;
  for (int j = 0; j < 12; ++j) {
    Tangent dp = Tangent::Zero(), dm = Tangent::Zero();
    dp[j] = h;
    dm[j] = -h;
    const Tangent fd = (Space::difference(x0, Space::integrate(x1, dp)) -
                        Space::difference(x0, Space::integrate(x1, dm))) /
                       (2 * h);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(r[i].v[j], fd[i], 1e-8) << i << "," << j;
  }
}

}  // namespace
}  // namespace jetddp
