// Physics of the models and the order of the integrators.
#include <gtest/gtest.h>

#include <cmath>

#include "models/cart_pole.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "models/pendulum.hpp"

namespace jetddp {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;

TEST(CartPole, HangingPoleIsAnEquilibriumAndForceAcceleratesTheCart) {
  const CartPole m;
  EXPECT_EQ(m.xdot(Eigen::Vector4d(Eigen::Vector4d::Zero()), Vec1(0.0)).norm(), 0.0);
  // Hanging down, a force F gives pdd = F / mc and thetadd = -F / (l mc).
  const Eigen::Vector4d f = m.xdot(Eigen::Vector4d(Eigen::Vector4d::Zero()), Vec1(2.0));
  EXPECT_DOUBLE_EQ(f[2], 2.0 / m.cart_mass);
  EXPECT_DOUBLE_EQ(f[3], -2.0 / (m.pole_length * m.cart_mass));
  // Upright is an (unstable) equilibrium too; a small tilt falls further away from upright.
  const Eigen::Vector4d up(0, M_PI, 0, 0);
  EXPECT_LT(m.xdot(up, Vec1(0.0)).norm(), 1e-14);
  EXPECT_LT(m.xdot(Eigen::Vector4d(0, M_PI - 0.1, 0, 0), Vec1(0.0))[3], 0.0);
  EXPECT_GT(m.xdot(Eigen::Vector4d(0, M_PI + 0.1, 0, 0), Vec1(0.0))[3], 0.0);
}

TEST(CartPole, ConservesEnergyUnforcedWithRK4) {
  const Discretized<CartPole> model{CartPole{}, Integrator::RK4};
  const CartPole& m = model.model;
  auto energy = [&](const Eigen::Vector4d& x) {
    // Pole tip at (p + l sin th, -l cos th); point mass at the tip.
    const double vx = x[2] + m.pole_length * std::cos(x[1]) * x[3];
    const double vy = m.pole_length * std::sin(x[1]) * x[3];
    return 0.5 * m.cart_mass * x[2] * x[2] + 0.5 * m.pole_mass * (vx * vx + vy * vy) -
           m.pole_mass * m.gravity * m.pole_length * std::cos(x[1]);
  };
  Eigen::Vector4d x(0, 2.0, 0.3, 0);
  const double e0 = energy(x);
  for (int t = 0; t < 1000; ++t) x = model.step(x, Vec1(0.0), 0.001);
  EXPECT_NEAR(energy(x), e0, 1e-8 * std::abs(e0));
}

// Global error of one second of pendulum motion against a fine RK4 reference.
double pendulumError(Integrator integrator, double dt) {
  const Discretized<Pendulum> model{Pendulum{}, integrator};
  const Discretized<Pendulum> fine{Pendulum{}, Integrator::RK4};
  Eigen::Vector2d x(1.0, 0.0), ref(1.0, 0.0);
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int i = 0; i < steps; ++i) x = model.step(x, Vec1(0.3), dt);
  for (int i = 0; i < 10000; ++i) ref = fine.step(ref, Vec1(0.3), 1e-4);
  return (x - ref).norm();
}

TEST(Integrators, ConvergeAtTheirOrder) {
  // Halving dt divides the error by 2^order.
  const double euler = pendulumError(Integrator::ExplicitEuler, 0.01) /
                       pendulumError(Integrator::ExplicitEuler, 0.005);
  const double symplectic = pendulumError(Integrator::SemiImplicitEuler, 0.01) /
                            pendulumError(Integrator::SemiImplicitEuler, 0.005);
  const double rk4 = pendulumError(Integrator::RK4, 0.04) / pendulumError(Integrator::RK4, 0.02);
  EXPECT_NEAR(euler, 2.0, 0.15);
  EXPECT_NEAR(symplectic, 2.0, 0.3);
  EXPECT_NEAR(rk4, 16.0, 1.5);
}

TEST(Integrators, ExactStepsOfTheDoubleIntegrator) {
  using Model = Discretized<DoubleIntegrator<1>>;
  const Eigen::Vector2d x(1.0, 2.0);
  const Vec1 u(3.0);
  const double dt = 0.1;
  const Model euler{{}, Integrator::ExplicitEuler};
  const Model symplectic{{}, Integrator::SemiImplicitEuler};
  const Model rk4{{}, Integrator::RK4};
  EXPECT_TRUE(euler.step(x, u, dt).isApprox(Eigen::Vector2d(1.0 + dt * 2.0, 2.0 + dt * 3.0)));
  EXPECT_TRUE(symplectic.step(x, u, dt).isApprox(
      Eigen::Vector2d(1.0 + dt * (2.0 + dt * 3.0), 2.0 + dt * 3.0)));
  // RK4 integrates a constant acceleration exactly.
  EXPECT_TRUE(rk4.step(x, u, dt).isApprox(
      Eigen::Vector2d(1.0 + dt * 2.0 + 0.5 * dt * dt * 3.0, 2.0 + dt * 3.0), 1e-14));
}

TEST(Integrators, ParseNames) {
  EXPECT_EQ(parseIntegrator("rk4"), Integrator::RK4);
  EXPECT_EQ(parseIntegrator("semi-implicit-euler"), Integrator::SemiImplicitEuler);
  EXPECT_THROW(parseIntegrator("leapfrog"), InvalidInput);
}

}  // namespace
}  // namespace jetddp
