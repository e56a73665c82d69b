// EuclideanSpace: integrate and difference are inverse, for doubles and Jets.
#include "core/state_space.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

namespace jetddp {
namespace {

TEST(EuclideanSpace, IntegrateAndDifferenceAreInverse) {
  using Space = EuclideanSpace<3>;
  const Eigen::Vector3d x0(1.0, -2.0, 0.5), dx(0.1, 0.2, -0.3);
  const Eigen::Vector3d x1 = Space::integrate(x0, dx);
  EXPECT_TRUE(Space::difference(x0, x1).isApprox(dx, 1e-15));
  EXPECT_TRUE(Space::integrate(x0, Space::difference(x0, x1)).isApprox(x1, 1e-15));
}

TEST(EuclideanSpace, JetPerturbationOfADoubleStateHasUnitDerivative) {
  using Jet = ceres::Jet<double, 2>;
  const Eigen::Vector2d x(3.0, 4.0);
  Eigen::Matrix<Jet, 2, 1> dx(Jet(0.0, 0), Jet(0.0, 1));
  const auto y = EuclideanSpace<2>::integrate(x, dx);
  EXPECT_EQ(y[0].a, 3.0);
  EXPECT_EQ(y[1].v[1], 1.0);
  EXPECT_EQ(y[1].v[0], 0.0);
  static_assert(EuclideanSpace<2>::NX == 2 && EuclideanSpace<2>::NDX == 2);
}

}  // namespace
}  // namespace jetddp
