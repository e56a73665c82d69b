// The quadrotor: hover equilibrium, the direction of each rotor's force and torque, free fall,
// and its tangent-space Jet derivatives (first and second order) against central differences.
#include "models/quadrotor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "autodiff/derivative_check.hpp"
#include "core/model_names.hpp"
#include "problems/quadrotor_flight.hpp"
#include "tests/support/error_of.hpp"

namespace jetddp {
namespace {

using State = Eigen::Matrix<double, 13, 1>;
constexpr double kDt = 0.02;

State level(double yaw = 0.0) { return quadrotorHover(Eigen::Vector3d::Zero(), yaw); }

TEST(Quadrotor, HoverThrustHoldsItStill) {
  const Quadrotor quad;
  const Eigen::Vector4d hover = Eigen::Vector4d::Constant(quad.hoverThrust());
  EXPECT_NEAR(4 * quad.hoverThrust(), quad.mass * quad.gravity, 1e-12);
  for (double yaw : {0.0, 0.7, -2.0}) {
    const State x = level(yaw);
    EXPECT_LT((quad.step(x, hover, kDt) - x).cwiseAbs().maxCoeff(), 1e-15) << yaw;
  }
}

TEST(Quadrotor, NoThrustFallsFreely) {
  const Quadrotor quad;
  State x = level();
  for (int t = 0; t < 50; ++t) x = quad.step(x, Eigen::Vector4d(Eigen::Vector4d::Zero()), kDt);
  // Semi-implicit Euler: v_n = -g n dt, z_n = -g dt^2 n (n + 1) / 2.
  EXPECT_NEAR(x[9], -quad.gravity * 50 * kDt, 1e-12);
  EXPECT_NEAR(x[2], -quad.gravity * kDt * kDt * 50 * 51 / 2, 1e-12);
  EXPECT_NEAR(x.segment<4>(3).norm(), 1.0, 1e-15);
}

TEST(Quadrotor, RotorsTorqueTheBodyAsLaidOut) {
  const Quadrotor quad;
  const double f = quad.hoverThrust();
  const State x = level();
  // Rotor 2 at +y pushing harder rolls about +x; rotor 1 at +x pitches about -y.
  const State roll = quad.step(x, Eigen::Vector4d(f, f + 0.1, f, f), kDt);
  EXPECT_GT(roll[10], 0.0);
  EXPECT_NEAR(roll[10], kDt * quad.arm_length * 0.1 / quad.inertia[0], 1e-12);
  const State pitch = quad.step(x, Eigen::Vector4d(f + 0.1, f, f, f), kDt);
  EXPECT_LT(pitch[11], 0.0);
  // Rotors 1 and 3 spin the other way from 2 and 4: more thrust on 1 and 3 yaws about +z.
  const State yaw = quad.step(x, Eigen::Vector4d(f + 0.1, f, f + 0.1, f), kDt);
  EXPECT_NEAR(yaw[12], kDt * quad.drag_torque_coefficient * 0.2 / quad.inertia[2], 1e-12);
  EXPECT_NEAR(yaw[10], 0.0, 1e-15);
  EXPECT_NEAR(yaw[11], 0.0, 1e-15);
}

TEST(Quadrotor, TiltedThrustAcceleratesSideways) {
  const Quadrotor quad;
  State x = level();
  // 0.1 rad about +x: the body z axis leans towards -y.
  x[3] = std::sin(0.05);
  x[6] = std::cos(0.05);
  const State next =
      quad.step(x, Eigen::Vector4d(Eigen::Vector4d::Constant(quad.hoverThrust())), kDt);
  EXPECT_NEAR(next[8], -kDt * quad.gravity * std::sin(0.1), 1e-12);
}

TEST(Quadrotor, JetDerivativesMatchCentralDifferences) {
  const Quadrotor quad;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    State x = State::Zero();
    for (int i = 0; i < 13; ++i) x[i] = d(rng);
    x.segment<4>(3).normalize();
    Eigen::Vector4d u;
    for (int i = 0; i < 4; ++i) u[i] = quad.hoverThrust() * (1.0 + d(rng));
    if (trial == 0) {  // exactly at hover, where the solves start
      x = level();
      u.setConstant(quad.hoverThrust());
    }
    const DerivativeCheck first = checkDynamicsDerivatives(quad, x, u, kDt);
    EXPECT_TRUE(first.passed(1e-7)) << first.report();
    Eigen::Matrix<double, 12, 1> lambda;
    for (int i = 0; i < 12; ++i) lambda[i] = d(rng);
    const DerivativeCheck second = checkSecondOrderDerivatives(quad, x, u, kDt, lambda);
    EXPECT_TRUE(second.passed(1e-6)) << second.report();
  }
}

TEST(Quadrotor, NamesAndValidation) {
  const Quadrotor quad;
  EXPECT_EQ(stateNamesOf(quad)[6], "qw");
  EXPECT_EQ(controlNamesOf(quad)[3], "f4");
  Quadrotor bad;
  bad.mass = -1.0;
  EXPECT_EQ(errorOf([&] { bad.validate(); }), "quadrotor: mass must be > 0, got -1");
  QuadrotorFlightSettings s;
  s.max_thrust_factor = 0.5;
  EXPECT_EQ(errorOf([&] { makeQuadrotorFlight(s); }),
            "quadrotor: max_thrust_factor must be > 1 (above hover), got 0.5");
}

}  // namespace
}  // namespace jetddp
