// Cost terms: Jet derivatives (residual Gauss-Newton, scalar exact) and the tracking and
// control costs against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/state_space.hpp"
#include "costs/autodiff_cost.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"

namespace jetddp {
namespace {

using Space = EuclideanSpace<3>;
using Derivs = CostDerivatives<3, 3, 2>;
using State = Eigen::Vector3d;
using Control = Eigen::Vector2d;

// c(x, u) = x0^2 x1 + sin(x2) u0 + u0 u1^2: non-quadratic, coupled.
struct Coupled {
  template <class T>
  T operator()(int, const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 2, 1>& u) const {
    using std::sin;
    return x[0] * x[0] * x[1] + sin(x[2]) * u[0] + u[0] * u[1] * u[1];
  }
};

// r(x, u) = [x0 - 1, x1 * u0]
struct Residual {
  template <class T>
  Eigen::Matrix<T, 2, 1> operator()(int, const Eigen::Matrix<T, 3, 1>& x,
                                    const Eigen::Matrix<T, 2, 1>& u) const {
    Eigen::Matrix<T, 2, 1> r;
    r[0] = x[0] - 1.0;
    r[1] = x[1] * u[0];
    return r;
  }
};

// Gradient and Hessian of term->value by central differences over z = (x, u).
void finiteDifferences(const CostTerm<3, 3, 2>& term, const State& x, const Control& u,
                       Eigen::Matrix<double, 5, 1>& g, Eigen::Matrix<double, 5, 5>& H) {
  const double h = 1e-4;
  auto f = [&](const Eigen::Matrix<double, 5, 1>& z) {
    const State xs(z[0], z[1], z[2]);
    const Control us(z[3], z[4]);
    return term.value(0, xs, us);
  };
  Eigen::Matrix<double, 5, 1> z;
  z << x[0], x[1], x[2], u[0], u[1];
  for (int i = 0; i < 5; ++i) {
    Eigen::Matrix<double, 5, 1> e = Eigen::Matrix<double, 5, 1>::Zero();
    e[i] = h;
    g[i] = (f(z + e) - f(z - e)) / (2 * h);
    for (int j = 0; j < 5; ++j) {
      Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
      d[j] = h;
      H(i, j) = (f(z + e + d) - f(z + e - d) - f(z - e + d) + f(z - e - d)) / (4 * h * h);
    }
  }
}

void assemble(const Derivs& d, Eigen::Matrix<double, 5, 1>& g, Eigen::Matrix<double, 5, 5>& H) {
  g << d.Lx, d.Lu;
  H.topLeftCorner<3, 3>() = d.Lxx;
  H.bottomLeftCorner<2, 3>() = d.Lux;
  H.topRightCorner<3, 2>() = d.Lux.transpose();
  H.bottomRightCorner<2, 2>() = d.Luu;
}

TEST(CostDerivatives, ScalarCostHasExactHessian) {
  AutoDiffScalarCost<Coupled, Space, 2> term(Coupled{}, CostKind::Task, "coupled");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int trial = 0; trial < 10; ++trial) {
    const State x(d(rng), d(rng), d(rng));
    const Control u(d(rng), d(rng));
    Derivs out;
    out.setZero();
    const double v = term.addDerivatives(0, x, u, 1.0, out);
    EXPECT_DOUBLE_EQ(v, term.value(0, x, u));
    Eigen::Matrix<double, 5, 1> g, g_fd;
    Eigen::Matrix<double, 5, 5> H, H_fd;
    assemble(out, g, H);
    finiteDifferences(term, x, u, g_fd, H_fd);
    EXPECT_LT((g - g_fd).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((H - H_fd).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(CostDerivatives, ResidualCostIsGaussNewton) {
  AutoDiffResidualCost<Residual, Space, 2, 2> term(Residual{}, Eigen::Vector2d(3.0, 0.5),
                                                   CostKind::Task, "residual");
  const State x(0.4, -1.5, 0.2);
  const Control u(0.7, 2.0);
  Derivs out;
  out.setZero();
  term.addDerivatives(0, x, u, 2.0, out);  // weight 2
  // l = 3 (x0 - 1)^2 + 0.5 (x1 u0)^2
  EXPECT_NEAR(out.Lx[0], 2.0 * 6.0 * (0.4 - 1.0), 1e-14);
  EXPECT_NEAR(out.Lx[1], 2.0 * 1.0 * x[1] * u[0] * u[0], 1e-14);
  EXPECT_NEAR(out.Lu[0], 2.0 * 1.0 * x[1] * x[1] * u[0], 1e-14);
  // Gauss-Newton: J^T W J, no second derivative of the residual (exact would add r1 = x1 u0).
  EXPECT_NEAR(out.Lux(0, 1), 2.0 * 1.0 * u[0] * x[1], 1e-14);
  EXPECT_NEAR(out.Lxx(0, 0), 2.0 * 6.0, 1e-14);
  EXPECT_EQ(out.Lu[1], 0.0);
}

TEST(CostDerivatives, StateTrackingMatchesFiniteDifferences) {
  StateTrackingCost<Space, 2> term(State(1.0, 2.0, 3.0), State(10.0, 0.0, 2.5));
  const State x(0.5, -1.0, 4.0);
  Derivs out;
  out.setZero();
  term.addDerivatives(0, x, Control::Zero(), 1.0, out);
  Eigen::Matrix<double, 5, 1> g, g_fd;
  Eigen::Matrix<double, 5, 5> H, H_fd;
  assemble(out, g, H);
  finiteDifferences(term, x, Control::Zero(), g_fd, H_fd);
  EXPECT_LT((g - g_fd).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((H - H_fd).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_DOUBLE_EQ(term.value(0, x, Control::Zero()), 10.0 * 0.25 + 2.5 * 1.0);
}

TEST(CostDerivatives, ControlLossCostAddsRAndLoss) {
  ControlLossCost<3, 3, 2> term(Control(0.5, 0.0),
                                ElementwiseLoss<2>(LossKind::Huber, {1.0}, {2.0}));
  const Control u(0.3, -4.0);
  Derivs out;
  out.setZero();
  const double v = term.addDerivatives(0, State::Zero(), u, 0.1, out);
  EXPECT_NEAR(v, 0.5 * 0.09 + 2.0 * (0.5 * 0.09) + 2.0 * (4.0 - 0.5), 1e-14);
  EXPECT_NEAR(out.Lu[0], 0.1 * (2 * 0.5 * 0.3 + 2.0 * 0.3), 1e-15);
  EXPECT_NEAR(out.Lu[1], 0.1 * (2.0 * -1.0), 1e-15);
  EXPECT_NEAR(out.Luu(0, 0), 0.1 * (1.0 + 2.0), 1e-15);
  EXPECT_NEAR(out.Luu(1, 1), 0.1 * kDefaultHessianFloor, 1e-20);
  EXPECT_EQ(term.kind(), CostKind::Control);
  auto negative_r = [] {
    ControlLossCost<3, 3, 2>(Control(-1, 0), ElementwiseLoss<2>(LossKind::L2, {1}, {1}));
  };
  EXPECT_THROW(negative_r(), InvalidInput);
}

}  // namespace
}  // namespace jetddp
