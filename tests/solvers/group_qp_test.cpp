// The group-sparsity subproblem (solvers/group_qp.hpp) against its optimality conditions on
// seeded random instances (n = 2..6, random groups, boxes that contain 0 inside, on a bound, or
// not at all): a convex problem's KKT point is its minimiser. Zero groups are exactly zero.
#include "solvers/group_qp.hpp"

#include <gtest/gtest.h>

#include <random>

namespace jetddp {
namespace {

constexpr int N = 6;
using Vec = Eigen::Matrix<double, N, 1>;
using Mat = Eigen::Matrix<double, N, N>;

// The largest violation of the optimality conditions at k.
template <int M>
double kktViolation(const QPMatrix<M>& H, const QPVector<M>& g, const QPVector<M>& lo,
                    const QPVector<M>& hi, const QPVector<M>& u, const GroupLoss<M>& loss,
                    const QPVector<M>& k) {
  using Vec = QPVector<M>;
  const Vec y = u + k - loss.center, grad = H * k + g;
  // Zero groups: at their centre up to the round-off of u + k - c.
  const Vec norms = loss.groupNorms(u + k);
  const double zero = 1e-14;
  double worst = 0.0;
  auto sided = [&](int i, double v) {  // a component's residual given its bounds
    const bool at_lo = k[i] <= lo[i], at_hi = k[i] >= hi[i];
    if (at_lo && at_hi) return 0.0;
    if (at_lo) return std::max(-v, 0.0);
    if (at_hi) return std::max(v, 0.0);
    return std::abs(v);
  };
  for (int i = 0; i < M; ++i)
    if (loss.group[i] < 0) worst = std::max(worst, sided(i, grad[i]));
  for (int gi = 0; gi < loss.num_groups; ++gi) {
    if (norms[gi] <= zero) {
      double r2 = 0.0;
      for (int i = 0; i < M; ++i) {
        if (loss.group[i] != gi) continue;
        double r = grad[i];
        if (k[i] <= lo[i]) r = std::min(r, 0.0);
        if (k[i] >= hi[i]) r = std::max(r, 0.0);
        r2 += r * r;
      }
      worst = std::max(worst, std::sqrt(r2) - loss.weight[gi]);
    } else {
      for (int i = 0; i < M; ++i)
        if (loss.group[i] == gi)
          worst = std::max(worst, sided(i, grad[i] + loss.weight[gi] * y[i] / norms[gi]));
    }
  }
  return worst;
}

TEST(GroupQP, RandomInstancesMeetTheOptimalityConditions) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  GroupQP<N> qp;
  int zero_groups = 0, moving_groups = 0, sweeps = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Mat R = Mat::NullaryExpr([&] { return unit(rng); });
    const Mat H = R * R.transpose() + 0.05 * Mat::Identity();
    const Vec g = 3.0 * Vec::NullaryExpr([&] { return unit(rng); });
    GroupLoss<N> loss;
    loss.num_groups = 1 + trial % 3;
    for (int i = 0; i < N; ++i) loss.group[i] = static_cast<int>(rng() % (loss.num_groups + 1)) - 1;
    for (int k = 0; k < loss.num_groups; ++k) loss.weight[k] = 2.0 * std::abs(unit(rng));
    loss.center = Vec::NullaryExpr([&] { return 0.3 * unit(rng); });
    const Vec u = Vec::NullaryExpr([&] { return unit(rng); });
    Vec lo, hi;
    for (int i = 0; i < N; ++i) {
      switch ((trial / 3 + i) % 4) {
        case 0:
          lo[i] = -INFINITY;
          hi[i] = INFINITY;
          break;
        case 1:
          lo[i] = loss.center[i] - u[i];
          hi[i] = lo[i] + 2.0;
          break;  // 0 on the lower bound
        case 2:
          lo[i] = -2.0 - u[i];
          hi[i] = 2.0 - u[i];
          break;
        default:
          lo[i] = 0.5 - u[i];
          hi[i] = 1.5 - u[i];
          break;  // c may lie outside
      }
    }
    const Vec warm = trial % 2 ? Vec::Zero() : Vec(Vec::NullaryExpr([&] { return unit(rng); }));
    const auto& r = qp.solve(H, g, lo, hi, u, loss, warm);
    ASSERT_TRUE(r.ok()) << trial;
    sweeps += r.iterations;
    EXPECT_TRUE((r.x.array() >= lo.array() - 1e-15).all() &&
                (r.x.array() <= hi.array() + 1e-15).all());
    EXPECT_LE(kktViolation<N>(H, g, lo, hi, u, loss, r.x), 1e-7)
        << "trial " << trial << " sweeps " << r.iterations << " groups " << loss.group.transpose()
        << " y " << (u + r.x - loss.center).transpose();
    const Vec norms = loss.groupNorms(u + r.x);
    for (int k = 0; k < loss.num_groups; ++k) {
      bool member = false;
      for (int i = 0; i < N; ++i) member = member || loss.group[i] == k;
      if (!member) continue;
      (norms[k] <= 1e-14 ? zero_groups : moving_groups) += 1;
    }
  }
  // Both outcomes are exercised, zero groups exactly at their centre.
  EXPECT_GT(zero_groups, 100);
  EXPECT_GT(moving_groups, 100);
  EXPECT_LT(sweeps / 600.0, 30.0);  // sweeps per solve, on average
}

// The satellite's subproblem: 18 thrusters in 9 pairs, each thrust in [0, 50] (the lower bound
// is the group's zero), H = B^T B + a small diagonal: rank 6 plus round-off (six body wrenches
// drive 18 thrusters), the coupling that makes block coordinate descent crawl. Cold solves meet
// the KKT conditions to 1e-8 (4.6e-9 at worst built by clang 14, where one instance ends in the
// sweeps; 1e-9 by GCC); a DDP iteration's solve, warm-started from the last one's step on a
// nearby instance (g moved by 1%), settles by projected Newton in a few steps (iterations
// count Newton steps, then sweeps; 20 Newton steps is the budget before the sweeps).
TEST(GroupQP, SatelliteLikeInstancesWarmStartedSettleInAFewNewtonSteps) {
  constexpr int M = 18;
  using V = QPVector<M>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  GroupQP<M> qp;
  int most = 0, total = 0, zero_groups = 0, moving_groups = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Matrix<double, 6, M> B =
        Eigen::Matrix<double, 6, M>::NullaryExpr([&] { return unit(rng); });
    const QPMatrix<M> H = B.transpose() * B + (trial % 2 ? 1e-6 : 1e-3) * QPMatrix<M>::Identity();
    const V g = 0.1 * V::NullaryExpr([&] { return unit(rng); });
    GroupLoss<M> loss;
    loss.num_groups = 9;
    for (int i = 0; i < M; ++i) loss.group[i] = i / 2;
    for (int k = 0; k < 9; ++k) loss.weight[k] = 0.05 * std::abs(unit(rng));
    V u;  // a third of the thrusters off
    for (int i = 0; i < M; ++i) u[i] = (i + trial) % 3 == 0 ? 0.0 : 2.0 * std::abs(unit(rng));
    const V lo = -u, hi = V::Constant(50.0) - u;
    const auto& cold = qp.solve(H, g, lo, hi, u, loss, V::Zero());
    ASSERT_TRUE(cold.ok()) << trial;
    EXPECT_LE(kktViolation<M>(H, g, lo, hi, u, loss, cold.x), 1e-8) << trial;
    const V last = cold.x;
    const V g2 = g + 1e-3 * V::NullaryExpr([&] { return unit(rng); });
    const auto& r = qp.solve(H, g2, lo, hi, u, loss, last);
    ASSERT_TRUE(r.ok()) << trial;
    EXPECT_LE(kktViolation<M>(H, g2, lo, hi, u, loss, r.x), 1e-9) << trial;
    most = std::max(most, r.iterations);
    total += r.iterations;
    const V norms = loss.groupNorms(u + r.x);
    for (int k = 0; k < 9; ++k) (norms[k] == 0.0 ? zero_groups : moving_groups) += 1;
  }
  EXPECT_LT(most, 20);            // no warm solve needed block coordinate descent
  EXPECT_LT(total / 300.0, 4.0);  // Newton steps per warm solve, on average
  EXPECT_GT(zero_groups, 300);    // both outcomes, zero groups exactly 0
  EXPECT_GT(moving_groups, 300);
}

TEST(GroupQP, NoGroupsIsTheBoxNewtonStepAndAStrongGroupIsZero) {
  Mat H = Mat::Identity() * 2.0;
  const Vec g = Vec::Constant(-1.0), u = Vec::Zero();
  const Vec lo = Vec::Constant(-INFINITY), hi = Vec::Constant(INFINITY);
  GroupLoss<N> none;
  GroupQP<N> qp;
  const auto& r = qp.solve(H, g, lo, hi, u, none, Vec::Zero());
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.x - Vec::Constant(0.5)).norm(), 1e-12);
  EXPECT_EQ(r.num_free, N);
  // All controls one group, ||g|| = sqrt(6) = 2.449: lambda 2.5 zeroes it, lambda 2.4 does not.
  GroupLoss<N> all;
  all.group.setZero();
  all.num_groups = 1;
  all.weight[0] = 2.5;
  EXPECT_EQ(qp.solve(H, g, lo, hi, u, all, Vec::Zero()).x, Vec::Zero());
  all.weight[0] = 2.4;
  const auto& moving = qp.solve(H, g, lo, hi, u, all, Vec::Zero());
  // k = (1 - lambda / ||g||) / 2 along -g.
  const double expected = (1.0 - 2.4 / std::sqrt(6.0)) / 2.0;
  EXPECT_LT((moving.x - Vec::Constant(expected)).norm(), 1e-9);
}

}  // namespace
}  // namespace jetddp
