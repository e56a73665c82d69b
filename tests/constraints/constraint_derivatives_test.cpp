// Constraint Jacobians and augmented-Lagrangian penalty derivatives against central finite
// differences: on a vector space and on the rigid body's manifold (through integrate), on both
// sides of an inequality's kink (the shifted multiplier at 0) and exactly at it, at seeded
// random points; the state bounds' rows, infinite bounds included; violations and their NaN.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "constraints/autodiff_constraint.hpp"
#include "constraints/constraint_derivative_check.hpp"
#include "constraints/keep_out_sphere_constraint.hpp"
#include "constraints/state_bounds_constraint.hpp"
#include "constraints/state_equality_constraint.hpp"
#include "core/rigid_body_state_space.hpp"
#include "core/state_space.hpp"

namespace jetddp {
namespace {

using Body = RigidBodyStateSpace;
using Vec13 = Eigen::Matrix<double, 13, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// r^2 - |p - centre|^2 <= 0 and a control-coupled row, q_z u_0 - 0.1 <= 0.
struct KeepOut {
  Eigen::Vector3d centre;
  double radius;
  template <class T>
  Eigen::Matrix<T, 2, 1> operator()(int, const Eigen::Matrix<T, 13, 1>& x,
                                    const Eigen::Matrix<T, 6, 1>& u) const {
    const Eigen::Matrix<T, 3, 1> d = x.template head<3>() - centre.cast<T>();
    Eigen::Matrix<T, 2, 1> g;
    g[0] = radius * radius - d.squaredNorm();
    g[1] = x[5] * u[0] - 0.1;
    return g;
  }
};
using KeepOutConstraint = AutoDiffConstraint<KeepOut, Body, 6, 2>;

Vec13 randomBodyState(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec13 x;
  for (int i = 0; i < 13; ++i) x[i] = n(rng);
  x.segment<4>(3).normalize();
  return x;
}

// Central differences of f(x (+) dx, u + du) in z = (dx, du), step h.
template <class F>
Eigen::MatrixXd centralDifferences(const F& f, const Vec13& x, const Vec6& u, int rows, double h) {
  Eigen::MatrixXd J(rows, 18);
  for (int j = 0; j < 18; ++j) {
    Eigen::Matrix<double, 12, 1> dx = Eigen::Matrix<double, 12, 1>::Zero();
    Vec6 du = Vec6::Zero();
    (j < 12 ? dx[j] : du[j - 12]) = h;
    const Eigen::VectorXd plus = f(Body::integrate(x, dx), u + du);
    const Eigen::VectorXd minus = f(Body::integrate(x, Eigen::Matrix<double, 12, 1>(-dx)), u - du);
    J.col(j) = (plus - minus) / (2.0 * h);
  }
  return J;
}

TEST(ConstraintDerivatives, JacobianOnTheRigidBodyManifold) {
  std::mt19937 rng(7);
  const KeepOutConstraint c(KeepOut{Eigen::Vector3d(0.3, -0.2, 0.1), 1.5},
                            ConstraintType::Inequality, "keep_out");
  for (int trial = 0; trial < 20; ++trial) {
    const Vec13 x = randomBodyState(rng);
    Vec6 u = Vec6::Random();
    KeepOutConstraint::Residual r;
    KeepOutConstraint::JacobianX Cx;
    KeepOutConstraint::JacobianU Cu;
    c.jacobian(0, x, u, r, Cx, Cu);
    EXPECT_LT((r - c.value(0, x, u)).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::MatrixXd fd = centralDifferences(
        [&](const Vec13& xx, const Vec6& uu) { return Eigen::VectorXd(c.value(0, xx, uu)); }, x, u,
        2, 1e-6);
    EXPECT_LT((Cx - fd.leftCols(12)).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
    EXPECT_LT((Cu - fd.rightCols(6)).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
  }
}

// The ready-made terms on the rigid body's manifold (a stored quaternion coordinate bounded,
// a pose to reach, a sphere), by the derivative checker; a wrong Jacobian fails it.
TEST(ConstraintDerivatives, CheckerOnTheReadyMadeTerms) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec13 x = randomBodyState(rng);
    const Vec13 goal = randomBodyState(rng);
    const Vec6 u = Vec6::Random();
    const auto bounds = stateBounds<Body, 6, 2>({0, 4}, Eigen::Vector2d(-0.5, -0.2),
                                                Eigen::Vector2d(0.5, 0.2), "box");
    const auto reach = stateEquality<Body, 6>(goal, "reach");
    const auto sphere = keepOutSphere<Body, 6>(0, Eigen::Vector3d(0.1, 0.2, -0.3), 0.7, "sphere");
    for (const auto* c : {bounds.get(), reach.get(), sphere.get()}) {
      const DerivativeCheck check = checkConstraintDerivatives<Body, 6>(*c, 0, x, u);
      EXPECT_TRUE(check.passed(1e-6)) << c->name() << ": " << check.report();
    }
  }
  // A constraint whose Jacobian is wrong (the value of x[0]^2, the slope of x[0]) fails.
  struct Wrong : FixedSizeConstraint<13, 12, 6, 1> {
    std::string name() const override { return "wrong"; }
    ConstraintType type() const override { return ConstraintType::Equality; }
    Residual value(int, const State& x, const Control&) const override {
      return Residual(x[0] * x[0]);
    }
    void jacobian(int k, const State& x, const Control& u, Residual& c, JacobianX& Cx,
                  JacobianU& Cu) const override {
      c = value(k, x, u);
      Cx.setZero();
      Cx(0, 0) = x[0];
      Cu.setZero();
    }
  };
  Vec13 x = Vec13::Zero();
  x[0] = 2.0;
  x[6] = 1.0;
  const DerivativeCheck wrong = checkConstraintDerivatives<Body, 6>(Wrong{}, 0, x, Vec6::Zero());
  EXPECT_FALSE(wrong.passed(1e-3)) << wrong.report();
}

// The penalty's gradient (psi is C^1) against central differences of psi, and its Gauss-Newton
// Hessian against C' diag(rho on active rows) C, for multipliers that put the point on either
// side of each row's kink mu = lambda + rho g = 0, and at it.
TEST(ConstraintDerivatives, PenaltyGradientOnBothSidesOfTheKink) {
  std::mt19937 rng(11);
  const Eigen::Vector3d centre(0.3, -0.2, 0.1);
  const KeepOutConstraint c(KeepOut{centre, 1.5}, ConstraintType::Inequality, "keep_out");
  for (int trial = 0; trial < 30; ++trial) {
    const Vec13 x = randomBodyState(rng);
    const Vec6 u = Vec6::Random();
    const double rho = 3.0;
    const Eigen::Vector2d g = c.value(0, x, u);
    // Active side, inactive side, and mu exactly 0 (the kink itself).
    const int side = trial % 3;
    Eigen::Vector2d lambda;
    for (int i = 0; i < 2; ++i)
      lambda[i] = side == 0 ? -rho * g[i] + 0.5 : side == 1 ? -rho * g[i] - 0.5 : -rho * g[i];
    CostDerivatives<13, 12, 6> d;
    d.setZero();
    const double psi = c.addPenaltyDerivatives(0, x, u, lambda.data(), rho, 2.0, d);
    EXPECT_NEAR(psi, c.penalty(0, x, u, lambda.data(), rho), 1e-14 * std::max(1.0, std::abs(psi)));
    const Eigen::MatrixXd fd = centralDifferences(
        [&](const Vec13& xx, const Vec6& uu) {
          return Eigen::VectorXd::Constant(1, c.penalty(0, xx, uu, lambda.data(), rho));
        },
        x, u, 1, 1e-6);
    KeepOutConstraint::Residual r;
    KeepOutConstraint::JacobianX Cx;
    KeepOutConstraint::JacobianU Cu;
    c.jacobian(0, x, u, r, Cx, Cu);
    // At the kink the difference straddles a jump of rho |C|^2 in the second derivative: its
    // error is of order h rho |C|^2 there, round-off elsewhere.
    const double jump = rho * (Cx.squaredNorm() + Cu.squaredNorm());
    const double tol = side == 2 ? 1e-6 * (1.0 + jump) : 1e-6;
    EXPECT_LT((2.0 * fd.leftCols(12).transpose() - d.Lx).cwiseAbs().maxCoeff(), tol)
        << "side " << side;
    EXPECT_LT((2.0 * fd.rightCols(6).transpose() - d.Lu).cwiseAbs().maxCoeff(), tol)
        << "side " << side;
    if (side == 2) continue;  // mu = 0 up to round-off: either one-sided Hessian is right
    Eigen::Vector2d active;
    for (int i = 0; i < 2; ++i) active[i] = lambda[i] + rho * g[i] > 0.0 ? 2.0 * rho : 0.0;
    EXPECT_LT((d.Lxx - Cx.transpose() * active.asDiagonal() * Cx).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((d.Luu - Cu.transpose() * active.asDiagonal() * Cu).cwiseAbs().maxCoeff(), 1e-10);
    if (side == 1) {  // flat: no curvature, no slope
      EXPECT_EQ(d.Lxx.norm(), 0.0);
      EXPECT_EQ(d.Lx.norm(), 0.0);
    }
  }
}

// c = x on the plane.
struct Two {
  template <class T>
  Eigen::Matrix<T, 2, 1> operator()(int, const Eigen::Matrix<T, 2, 1>& x,
                                    const Eigen::Matrix<T, 1, 1>&) const {
    return x;
  }
};

// psi's value: lambda'c + rho/2 |c|^2 for an equality; (mu^2 - lambda^2) / 2 rho for an
// inequality (= lambda g + rho/2 g^2 when active, -lambda^2 / 2 rho when not).
TEST(ConstraintDerivatives, PenaltyValuesAndMultiplierUpdate) {
  using Space = EuclideanSpace<2>;
  const AutoDiffConstraint<Two, Space, 1, 2> eq(Two{}, ConstraintType::Equality, "eq");
  const AutoDiffConstraint<Two, Space, 1, 2> ineq(Two{}, ConstraintType::Inequality, "ineq");
  const Eigen::Vector2d x(0.5, -2.0);
  const Eigen::Matrix<double, 1, 1> u(0.0);
  double lambda[2] = {1.0, 0.5};
  const double rho = 2.0;
  EXPECT_DOUBLE_EQ(eq.penalty(0, x, u, lambda, rho), 1.0 * 0.5 + 0.5 * -2.0 + 0.5 * rho * 4.25);
  // Row 0 active (mu = 2), row 1 not (mu = 0.5 - 4 < 0).
  EXPECT_DOUBLE_EQ(ineq.penalty(0, x, u, lambda, rho),
                   (1.0 * 0.5 + 0.5 * rho * 0.25) + (-0.25 / (2.0 * rho)));
  EXPECT_DOUBLE_EQ(eq.violation(0, x, u), 2.0);
  EXPECT_DOUBLE_EQ(ineq.violation(0, x, u), 0.5);
  ineq.updateMultipliers(0, x, u, lambda, rho);
  EXPECT_DOUBLE_EQ(lambda[0], 2.0);
  EXPECT_DOUBLE_EQ(lambda[1], 0.0);
  double l2[2] = {1.0, 0.5};
  eq.updateMultipliers(0, x, u, l2, rho);
  EXPECT_DOUBLE_EQ(l2[1], 0.5 - 4.0);
  const Eigen::Vector2d nan_state(NAN, 0.0);
  EXPECT_TRUE(std::isnan(ineq.violation(0, nan_state, u)));
}

TEST(ConstraintDerivatives, StateBoundsRowsAndInfiniteBounds) {
  using Space = EuclideanSpace<4>;
  const auto bounds = stateBounds<Space, 1, 2>({0, 2}, Eigen::Vector2d(-0.4, -INFINITY),
                                               Eigen::Vector2d(0.4, 1.0), "box");
  ASSERT_EQ(bounds->rows(), 4);
  EXPECT_EQ(bounds->type(), ConstraintType::Inequality);
  const Eigen::Vector4d x(0.5, 9.0, 0.2, 0.0);
  const Eigen::Matrix<double, 1, 1> u(0.0);
  double g[4];
  bounds->residual(0, x, u, g);
  EXPECT_DOUBLE_EQ(g[0], 0.1);   // 0.5 - 0.4
  EXPECT_DOUBLE_EQ(g[1], -0.8);  // 0.2 - 1.0
  EXPECT_DOUBLE_EQ(g[2], -0.9);  // -0.4 - 0.5
  EXPECT_EQ(g[3], -INFINITY);    // no lower bound on x[2]
  EXPECT_DOUBLE_EQ(bounds->violation(0, x, u), 0.1);
  double lambda[4] = {0.0, 0.0, 0.0, 0.0};
  CostDerivatives<4, 4, 1> d;
  d.setZero();
  bounds->addPenaltyDerivatives(0, x, u, lambda, 10.0, 1.0, d);
  EXPECT_TRUE(d.Lx.allFinite() && d.Lxx.allFinite());
  EXPECT_DOUBLE_EQ(d.Lx[0], 10.0 * 0.1);  // only the violated row: rho g
  EXPECT_DOUBLE_EQ(d.Lxx(0, 0), 10.0);
  EXPECT_EQ(d.Lx.tail<3>().norm(), 0.0);
  EXPECT_THROW((stateBounds<Space, 1, 1>({4}, Eigen::Matrix<double, 1, 1>(0.0),
                                         Eigen::Matrix<double, 1, 1>(1.0), "bad")),
               InvalidInput);
  EXPECT_THROW((stateBounds<Space, 1, 1>({0}, Eigen::Matrix<double, 1, 1>(1.0),
                                         Eigen::Matrix<double, 1, 1>(0.0), "crossed")),
               InvalidInput);
}

}  // namespace
}  // namespace jetddp
