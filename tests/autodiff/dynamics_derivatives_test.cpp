// Jet derivatives of every model: against the hand-derived cart-pole Jacobian, against
// central finite differences (the public checker), and the second-order terms of full DDP
// against finite differences of the exact Jacobian.
#include <gtest/gtest.h>

#include <random>

#include "autodiff/derivative_check.hpp"
#include "models/acrobot.hpp"
#include "models/cart_pole.hpp"
#include "models/cart_pole_analytic.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "models/pendulum.hpp"

namespace jetddp {
namespace {

template <class Model>
void randomPoint(std::mt19937& rng, typename ModelTraits<Model>::State& x,
                 typename ModelTraits<Model>::Control& u) {
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (int i = 0; i < x.size(); ++i) x[i] = d(rng);
  for (int i = 0; i < u.size(); ++i) u[i] = 10.0 * d(rng);
}

TEST(DynamicsDerivatives, CartPoleJetJacobianMatchesHandDerived) {
  const Discretized<CartPole> model{CartPole{}, Integrator::ExplicitEuler};
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d x, x_next;
    Eigen::Matrix<double, 1, 1> u;
    randomPoint<Discretized<CartPole>>(rng, x, u);
    Eigen::Matrix4d Fx, Fx_ref;
    Eigen::Vector4d Fu, Fu_ref;
    DynamicsDerivatives<Discretized<CartPole>>::firstOrder(model, x, u, 0.01, x_next, Fx, Fu);
    cartPoleEulerJacobian(CartPole{}, x, u[0], 0.01, Fx_ref, Fu_ref);
    EXPECT_LT((Fx - Fx_ref).cwiseAbs().maxCoeff(), 1e-13) << "x = " << x.transpose();
    EXPECT_LT((Fu - Fu_ref).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_TRUE(x_next.isApprox(model.step(x, u, 0.01), 1e-15));
  }
}

// The same checks for every model and integrator.
template <class Model>
struct Case {
  Model model;
  double dt;
};

template <class Model>
void checkModel(const Model& model, double dt, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    typename ModelTraits<Model>::State x;
    typename ModelTraits<Model>::Control u;
    randomPoint<Model>(rng, x, u);
    const DerivativeCheck first = checkDynamicsDerivatives(model, x, u, dt);
    EXPECT_TRUE(first.passed(1e-7)) << first.report();
    typename ModelTraits<Model>::Tangent lambda;
    for (int i = 0; i < lambda.size(); ++i)
      lambda[i] = std::uniform_real_distribution<double>(-2, 2)(rng);
    const DerivativeCheck second = checkSecondOrderDerivatives(model, x, u, dt, lambda);
    EXPECT_TRUE(second.passed(1e-6)) << second.report();
  }
}

TEST(DynamicsDerivatives, CartPoleAllIntegratorsMatchFiniteDifferences) {
  for (Integrator i : {Integrator::ExplicitEuler, Integrator::SemiImplicitEuler, Integrator::RK4})
    checkModel(Discretized<CartPole>{CartPole{}, i}, 0.05, 11);
}

TEST(DynamicsDerivatives, PendulumAllIntegratorsMatchFiniteDifferences) {
  for (Integrator i : {Integrator::ExplicitEuler, Integrator::SemiImplicitEuler, Integrator::RK4})
    checkModel(Discretized<Pendulum>{Pendulum{}, i}, 0.05, 12);
}

TEST(DynamicsDerivatives, AcrobotAllIntegratorsMatchFiniteDifferences) {
  for (Integrator i : {Integrator::ExplicitEuler, Integrator::SemiImplicitEuler, Integrator::RK4})
    checkModel(Discretized<Acrobot>{Acrobot{}, i}, 0.02, 14);
}

TEST(DynamicsDerivatives, AcrobotConservesEnergyWithoutTorque) {
  // E = kinetic + potential (hanging is the minimum); RK4 at 1 ms keeps it to 1e-6 over 2 s.
  const Acrobot a;
  auto energy = [&](const Eigen::Vector4d& x) {
    const double c2 = std::cos(x[1]);
    const double m11 = a.I1 + a.I2 + a.m1 * a.lc1 * a.lc1 +
                       a.m2 * (a.l1 * a.l1 + a.lc2 * a.lc2 + 2 * a.l1 * a.lc2 * c2);
    const double m12 = a.I2 + a.m2 * (a.lc2 * a.lc2 + a.l1 * a.lc2 * c2);
    const double m22 = a.I2 + a.m2 * a.lc2 * a.lc2;
    const double kinetic = 0.5 * (m11 * x[2] * x[2] + 2 * m12 * x[2] * x[3] + m22 * x[3] * x[3]);
    const double potential = -(a.m1 * a.lc1 + a.m2 * a.l1) * a.gravity * std::cos(x[0]) -
                             a.m2 * a.lc2 * a.gravity * std::cos(x[0] + x[1]);
    return kinetic + potential;
  };
  const Discretized<Acrobot> model{a, Integrator::RK4};
  Eigen::Vector4d x(1.0, -0.5, 0.3, 2.0);
  const double e0 = energy(x);
  const Eigen::Matrix<double, 1, 1> no_torque = Eigen::Matrix<double, 1, 1>::Zero();
  for (int k = 0; k < 2000; ++k) x = model.step(x, no_torque, 1e-3);
  EXPECT_NEAR(energy(x), e0, 1e-6 * std::abs(e0));
}

TEST(DynamicsDerivatives, DoubleIntegratorMatchesAndHasNoCurvature) {
  using Model = Discretized<DoubleIntegrator<3>>;
  const Model model{{}, Integrator::RK4};
  checkModel(model, 0.1, 13);
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Random();
  Eigen::Vector3d u(1, 2, 3);
  Eigen::Matrix<double, 6, 6> Hxx = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 3, 6> Hux = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix3d Huu = Eigen::Matrix3d::Zero();
  DynamicsDerivatives<Model>::addSecondOrder(model, x, u, 0.1, Eigen::Matrix<double, 6, 1>::Ones(),
                                             Hxx, Hux, Huu);
  EXPECT_EQ(Hxx.cwiseAbs().maxCoeff() + Hux.cwiseAbs().maxCoeff() + Huu.cwiseAbs().maxCoeff(), 0.0);
}

TEST(DynamicsDerivatives, SecondOrderTermIsNonTrivialOnTheCartPole) {
  // Guards against a contraction that silently returns zeros.
  using Model = Discretized<CartPole>;
  const Model model{CartPole{}, Integrator::ExplicitEuler};
  Eigen::Matrix4d Hxx = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 1, 4> Hux = Eigen::Matrix<double, 1, 4>::Zero();
  Eigen::Matrix<double, 1, 1> Huu = Eigen::Matrix<double, 1, 1>::Zero();
  DynamicsDerivatives<Model>::addSecondOrder(model, Eigen::Vector4d(0, 0.7, 0, 1.5),
                                             Eigen::Matrix<double, 1, 1>(2.0), 0.01,
                                             Eigen::Vector4d(1, 2, 3, 4), Hxx, Hux, Huu);
  EXPECT_GT(Hxx.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT(Hux.cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((Hxx - Hxx.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

// A model whose derivative is wrong on purpose: the checker must catch it.
struct BrokenModel {
  static constexpr int NX = 1, NU = 1;
  template <class T>
  Eigen::Matrix<T, 1, 1> step(const Eigen::Matrix<T, 1, 1>& x, const Eigen::Matrix<T, 1, 1>& u,
                              double) const {
    // sin(x) through its value only: the Jet loses d/dx.
    Eigen::Matrix<T, 1, 1> out;
    out[0] = u[0] + constant<T>(std::sin(valueOf(x[0])));
    return out;
  }
};

TEST(DerivativeCheck, CatchesAWrongDerivative) {
  const DerivativeCheck check = checkDynamicsDerivatives(
      BrokenModel{}, Eigen::Matrix<double, 1, 1>(0.3), Eigen::Matrix<double, 1, 1>(1.0), 0.1);
  EXPECT_FALSE(check.passed(1e-3));
  EXPECT_NEAR(check.max_abs_error, std::cos(0.3), 1e-8);
  EXPECT_EQ(check.worst_col, 0);
}

TEST(NestedJet, MixesWithDoublesAndGivesExactSecondDerivatives) {
  using J = ceres::Jet<double, 2>;
  using J2 = ceres::Jet<J, 2>;
  const J2 x(J(0.3, 0), 0), y(J(-1.2, 1), 1);
  const J2 f = 3.0 * x * x * y + 1.0 - y / 2.0 + 2.0 / (x + 4.0);
  EXPECT_NEAR(f.a.a, 3 * 0.09 * -1.2 + 1 + 0.6 + 2 / 4.3, 1e-15);
  EXPECT_NEAR(f.v[0].v[0], 6 * -1.2 + 4 / std::pow(4.3, 3), 1e-13);  // d2f/dx2
  EXPECT_NEAR(f.v[0].v[1], 6 * 0.3, 1e-14);                          // d2f/dxdy
  EXPECT_NEAR(f.v[1].v[0], 6 * 0.3, 1e-14);
  EXPECT_NEAR(f.v[1].v[1], 0.0, 1e-15);
  EXPECT_EQ(valueOf(f), f.a.a);
  EXPECT_EQ(constant<J2>(2.5).v[1].a, 0.0);
}

}  // namespace
}  // namespace jetddp
