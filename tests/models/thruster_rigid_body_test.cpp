// Physics of the thruster-driven rigid body and its tangent-space Jet derivatives.
#include "models/thruster_rigid_body.hpp"

#include <gtest/gtest.h>

#include <random>

#include "autodiff/derivative_check.hpp"

namespace jetddp {
namespace {

using State = Eigen::Matrix<double, 13, 1>;
using Body = ThrusterRigidBody<4>;

// Main thruster through the centre of mass along +z, a steering pair giving torque about z,
// and one off-axis thruster that does both.
Body makeBody() {
  Body b;
  b.mass = 5000.0;
  b.inertia = Eigen::Vector3d(12500.0, 12500.0, 32000.0).asDiagonal();
  b.thrusters = {Thruster{{0, 0, -2}, {0, 0, 1}}, Thruster{{1, 0, 0}, {0, 1, 0}},
                 Thruster{{-1, 0, 0}, {0, -1, 0}}, Thruster{{0.5, 0.3, 1.0}, {0.6, 0.0, 0.8}}};
  b.validate();
  return b;
}

const Eigen::Vector4d kNoThrust = Eigen::Vector4d::Zero();

State rest() {
  State x = State::Zero();
  x[6] = 1.0;
  return x;
}

Eigen::Matrix3d rotation(const State& x) {
  return Eigen::Quaterniond(x[6], x[3], x[4], x[5]).toRotationMatrix();
}

TEST(ThrusterRigidBody, ZeroThrustKeepsRestAndConservesMomentum) {
  const Body b = makeBody();
  State x = rest();
  EXPECT_EQ(b.step(x, kNoThrust, 0.1), x);  // drift-free at rest

  // Linear momentum exactly, angular momentum (world frame) to integration accuracy.
  x.segment<3>(7) << 0.3, -0.2, 0.1;
  x.segment<3>(10) << 0.02, -0.01, 0.03;
  const Eigen::Vector3d p0 = b.mass * x.segment<3>(7);
  const Eigen::Vector3d L0 = rotation(x) * b.inertia * x.segment<3>(10);
  for (int t = 0; t < 1000; ++t) x = b.step(x, kNoThrust, 0.01);
  EXPECT_LT((b.mass * x.segment<3>(7) - p0).norm(), 1e-9);
  const Eigen::Vector3d L = rotation(x) * b.inertia * x.segment<3>(10);
  EXPECT_LT((L - L0).norm(), 1e-3 * L0.norm());
  EXPECT_NEAR(x.segment<4>(3).norm(), 1.0, 1e-12);
}

TEST(ThrusterRigidBody, MainThrusterThroughCentreOfMassTranslates) {
  const Body b = makeBody();
  State x = rest();
  const double force = 200.0, dt = 0.1;
  for (int t = 0; t < 10; ++t) x = b.step(x, Eigen::Vector4d(force, 0, 0, 0), dt);
  EXPECT_NEAR(x[9], 10 * dt * force / b.mass, 1e-14);    // vz = a t with a = F / m
  EXPECT_EQ(x.segment<3>(10), Eigen::Vector3d::Zero());  // no rotation
  EXPECT_EQ(x.segment<4>(3), rest().segment<4>(3));
  EXPECT_EQ(x[7], 0.0);
}

TEST(ThrusterRigidBody, OppositeSteeringPairGivesPureTorque) {
  const Body b = makeBody();
  const State x = b.step(rest(), Eigen::Vector4d(0, 50, 50, 0), 0.1);
  EXPECT_LT(x.segment<3>(7).norm(), 1e-15);          // no net force
  EXPECT_NEAR(x[12], 0.1 * 100.0 / 32000.0, 1e-15);  // tau_z = 2 * 50 N m
  EXPECT_EQ(x[10], 0.0);
  EXPECT_EQ(x[11], 0.0);
}

TEST(ThrusterRigidBody, TangentJacobiansMatchFiniteDifferences) {
  const Body b = makeBody();
  std::mt19937 rng(31);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    State x;
    for (int i = 0; i < 13; ++i) x[i] = n(rng);
    x.segment<4>(3).normalize();
    x.segment<3>(10) *= 0.1;
    Eigen::Vector4d u(std::abs(n(rng)) * 100, std::abs(n(rng)) * 50, std::abs(n(rng)) * 50,
                      std::abs(n(rng)) * 50);
    const DerivativeCheck check = checkDynamicsDerivatives(b, x, u, 0.1);
    EXPECT_TRUE(check.passed(1e-6)) << check.report();
  }
}

TEST(ThrusterRigidBody, ValidationNamesTheProblem) {
  Body b = makeBody();
  b.mass = 0.0;
  EXPECT_THROW(b.validate(), InvalidInput);
  b = makeBody();
  b.inertia(0, 0) = -1.0;
  try {
    b.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "rigid body: inertia is not positive definite");
  }
}

}  // namespace
}  // namespace jetddp
