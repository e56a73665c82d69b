// ElementwiseLoss: per-control parameters, the Hessian floor, validation, zero counting.
#include "losses/elementwise_loss.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "losses/log_cosh.hpp"
#include "losses/sparsity.hpp"

namespace jetddp {
namespace {

using Vec3 = Eigen::Vector3d;

TEST(ElementwiseLoss, PerControlBetaAndLambda) {
  ElementwiseLoss<3> loss(LossKind::Huber, {0.1, 1.0, 2.0}, {1.0, 2.0, 3.0});
  const Vec3 u(0.5, 0.5, -3.0);
  EXPECT_NEAR(loss.value(u), 1.0 * 0.1 * (0.5 - 0.05) + 2.0 * 0.125 + 3.0 * 2.0 * (3.0 - 1.0),
              1e-14);
  EXPECT_TRUE(loss.gradient(u).isApprox(Vec3(0.1, 1.0, -6.0), 1e-14));
}

TEST(ElementwiseLoss, ScalarParametersBroadcast) {
  ElementwiseLoss<3> loss(LossKind::PseudoHuber, {0.5}, {2.0});
  EXPECT_TRUE(loss.beta().isApprox(Vec3::Constant(0.5)));
  EXPECT_TRUE(loss.lambda().isApprox(Vec3::Constant(2.0)));
}

TEST(ElementwiseLoss, HessianFloorReplacesFlatCurvatureOnly) {
  ElementwiseLoss<3> loss(LossKind::Huber, {1.0}, {4.0}, 1e-3);
  const Vec3 h = loss.hessianDiagonal(Vec3(0.5, 2.0, -7.0));
  EXPECT_DOUBLE_EQ(h[0], 4.0);   // inside beta: lambda * 1
  EXPECT_DOUBLE_EQ(h[1], 1e-3);  // outside: 0, floored
  EXPECT_DOUBLE_EQ(h[2], 1e-3);
  // The floor never touches value or gradient.
  EXPECT_DOUBLE_EQ(loss.gradient(Vec3(0.5, 2.0, -7.0))[2], -4.0);
  ElementwiseLoss<3> l1(LossKind::L1, {1.0}, {1.0});
  EXPECT_DOUBLE_EQ(l1.hessianDiagonal(Vec3(0.3, 0, -2))[1], kDefaultHessianFloor);
}

TEST(ElementwiseLoss, RejectsBadParametersNamingThem) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([] { ElementwiseLoss<3>(LossKind::Huber, {0.0}, {1.0}); }),
            "loss huber: beta must be finite and > 0, got 0 for control 0");
  EXPECT_EQ(message([] {
              ElementwiseLoss<3>(LossKind::L1, {1.0, 1.0, -2.0}, {1.0});
            }),
            "loss l1: beta must be finite and > 0, got -2 for control 2");
  EXPECT_EQ(message([] { ElementwiseLoss<3>(LossKind::SmoothL1, {1.0}, {-1.0}); }),
            "loss smoothl1: lambda must be finite and >= 0, got -1 for control 0");
  EXPECT_EQ(message([] {
              ElementwiseLoss<3>(LossKind::Huber, {1.0, 2.0}, {1.0});
            }),
            "loss huber: beta needs 1 or 3 values (one per control), got 2");
  EXPECT_EQ(message([] { ElementwiseLoss<3>(LossKind::Huber, {NAN}, {1.0}); }),
            "loss huber: beta must be finite and > 0, got nan for control 0");
  EXPECT_EQ(message([] { ElementwiseLoss<3>(LossKind::Huber, {1.0}, {1.0}, -1.0); }),
            "loss: hessian floor must be finite and >= 0, got -1");
}

// The elastic net: lambda |u| + lambda2 u^2, gradient and curvature against central
// differences on both sides of the kink and away from it; lambda2 only for l1l2.
TEST(ElementwiseLoss, ElasticNetIsL1PlusAQuadratic) {
  const ElementwiseLoss<3> net(LossKind::L1L2, {1e-3}, {0.5, 1.0, 2.0}, 1e-6, CurvatureModel::Exact,
                               {0.25, 0.0, 3.0});
  EXPECT_DOUBLE_EQ(net.value(Vec3(-2.0, 0.5, 0.0)), 0.5 * 2.0 + 0.25 * 4.0 + 1.0 * 0.5);
  const double h = 1e-6;  // below the distance 1e-3 of the nearest point to the kink
  for (double x : {-1.3, -1e-3, 1e-3, 0.7, 4.0}) {
    const Vec3 u = Vec3::Constant(x);
    const Vec3 g = net.gradient(u), k = net.hessianDiagonal(u);
    for (int i = 0; i < 3; ++i) {
      Vec3 up = u, down = u;
      up[i] += h;
      down[i] -= h;
      EXPECT_NEAR(g[i], (net.value(up) - net.value(down)) / (2.0 * h),
                  1e-8 * (1.0 + std::abs(g[i])))
          << x << " " << i;
      const double curvature = (net.gradient(up)[i] - net.gradient(down)[i]) / (2.0 * h);
      EXPECT_NEAR(k[i], std::max(curvature, 1e-6), 1e-6) << x << " " << i;
    }
  }
  EXPECT_DOUBLE_EQ(net.gradient(Vec3::Zero())[2], 0.0);  // the least-norm subgradient at 0
  EXPECT_THROW(ElementwiseLoss<3>(LossKind::L1, {1.0}, {1.0}, 1e-6, CurvatureModel::Exact, {1.0}),
               InvalidInput);
  EXPECT_THROW(
      ElementwiseLoss<3>(LossKind::L1L2, {1.0}, {1.0}, 1e-6, CurvatureModel::Exact, {-1.0}),
      InvalidInput);
}

TEST(LossKind, ParsesNamesAndRejectsUnknown) {
  EXPECT_EQ(parseLossKind("l1l2"), LossKind::L1L2);
  EXPECT_EQ(parseLossKind("pseudohuber"), LossKind::PseudoHuber);
  EXPECT_EQ(parseLossKind("smoothl1"), LossKind::SmoothL1);
  EXPECT_THROW(parseLossKind("huber2"), InvalidInput);
}

TEST(LossKind, EveryRegisteredLossRoundTripsByName) {
  std::set<std::string> names;
  for (LossKind k : LossKind::all()) {
    EXPECT_EQ(parseLossKind(to_string(k)), k);
    names.insert(to_string(k));
  }
  EXPECT_EQ(names.size(), LossKind::all().size());  // no two share a name
  EXPECT_EQ(parseLossKind("logcosh"), LossKind::of<LogCoshLoss>());
  try {
    parseLossKind("cauchy");
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of l2, l1, smoothl1, huber, pseudohuber, "
                                         "l1l2, logcosh"),
              std::string::npos)
        << e.what();
  }
}

TEST(LossKind, TraitsOfThePapersLosses) {
  EXPECT_FALSE(LossKind::L2.sparse());
  EXPECT_TRUE(LossKind::Huber.sparse());
  EXPECT_TRUE(LossKind::L1L2.takesLambda2());
  EXPECT_FALSE(LossKind::L1.takesLambda2());
  EXPECT_EQ(LossKind::Huber.scale(), LossScale::UnitWell);
  EXPECT_EQ(LossKind::SmoothL1.scale(), LossScale::UnitSlope);
  EXPECT_EQ(LossKind::of<LogCoshLoss>().scale(), LossScale::UnitWell);
}

TEST(Sparsity, CountsZerosByBetaAndByTolerance) {
  std::vector<Eigen::Vector2d> U = {{0.0, 0.05}, {1e-4, -2e-3}, {-0.5, 0.009}};
  EXPECT_EQ(countZeroControls<2>(U, Eigen::Vector2d(1e-3, 1e-2)), 4u);  // 0, 1e-4, -2e-3, 0.009
  EXPECT_EQ(countSmallControls<2>(U, 1e-2), 4u);
  EXPECT_EQ(countSmallControls<2>(U, 1e-3), 2u);
  EXPECT_EQ(countZeroControls<2>(U, Eigen::Vector2d(1.0, 1.0)), 6u);
}

}  // namespace
}  // namespace jetddp

namespace jetddp {
namespace {

TEST(ElementwiseLoss, SecantCurvatureIsTheChordSlopeOutsideBeta) {
  ElementwiseLoss<3> huber(LossKind::Huber, {0.5}, {2.0}, 1e-6, CurvatureModel::Secant);
  const Vec3 h = huber.hessianDiagonal(Vec3(0.25, 2.0, -4.0));
  EXPECT_DOUBLE_EQ(h[0], 2.0);              // inside beta: exact, lambda * 1
  EXPECT_DOUBLE_EQ(h[1], 2.0 * 0.5 / 2.0);  // lambda * beta / |u|
  EXPECT_DOUBLE_EQ(h[2], 2.0 * 0.5 / 4.0);
  // The chord model majorises Huber: q(v) = l(u) + l'(u)(v - u) + k/2 (v - u)^2 >= l(v).
  for (double u : {0.7, 1.5, -3.0})
    for (double v : {-5.0, -1.0, -0.2, 0.0, 0.3, 0.9, 4.0}) {
      const Vec3 uu(u, 0, 0);
      const double k = huber.hessianDiagonal(uu)[0];
      const double q =
          huber.value(uu) + huber.gradient(uu)[0] * (v - u) + 0.5 * k * (v - u) * (v - u);
      EXPECT_GE(q + 1e-12, huber.value(Vec3(v, 0, 0))) << "u " << u << " v " << v;
    }
  // Exact and secant agree on L2, and the value and gradient never depend on the model.
  ElementwiseLoss<3> l2e(LossKind::L2, {1.0}, {1.0}),
      l2s(LossKind::L2, {1.0}, {1.0}, 1e-6, CurvatureModel::Secant);
  EXPECT_TRUE(l2e.hessianDiagonal(Vec3(3, -2, 0)).isApprox(l2s.hessianDiagonal(Vec3(3, -2, 0))));
  EXPECT_EQ(parseCurvatureModel("secant"), CurvatureModel::Secant);
  EXPECT_THROW(parseCurvatureModel("newton"), InvalidInput);
}

}  // namespace
}  // namespace jetddp
