// BoxQP against exact references: active-set enumeration and the KKT conditions on random
// problems, and the degenerate cases.
#include "solvers/box_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

namespace jetddp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <int N>
struct Qp {
  Eigen::Matrix<double, N, N> H;
  Eigen::Matrix<double, N, 1> g, lo, hi;
};

template <int N>
Qp<N> randomQp(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Qp<N> q;
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = n(rng);
  q.H = A * A.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity();
  for (int i = 0; i < N; ++i) {
    q.g[i] = 3.0 * n(rng);
    q.lo[i] = -std::abs(n(rng));
    q.hi[i] = std::abs(n(rng));
  }
  return q;
}

template <int N>
double objective(const Qp<N>& q, const Eigen::Matrix<double, N, 1>& x) {
  return x.dot(q.g + 0.5 * q.H * x);
}

// Enumerates every assignment free / at lo / at hi (3^N) and keeps the best feasible one.
template <int N>
Eigen::Matrix<double, N, 1> enumerate(const Qp<N>& q) {
  Eigen::Matrix<double, N, 1> best = Eigen::Matrix<double, N, 1>::Zero();
  double best_value = kInf;
  int total = 1;
  for (int i = 0; i < N; ++i) total *= 3;
  for (int code = 0; code < total; ++code) {
    Eigen::Matrix<double, N, 1> x = Eigen::Matrix<double, N, 1>::Zero();
    std::vector<int> free;
    int c = code;
    for (int i = 0; i < N; ++i, c /= 3) {
      if (c % 3 == 1)
        x[i] = q.lo[i];
      else if (c % 3 == 2)
        x[i] = q.hi[i];
      else
        free.push_back(i);
    }
    if (!free.empty()) {
      const int f = static_cast<int>(free.size());
      Eigen::MatrixXd Hff(f, f);
      Eigen::VectorXd rhs(f);
      for (int a = 0; a < f; ++a) {
        rhs[a] = -q.g[free[a]];
        for (int i = 0; i < N; ++i)
          if (std::find(free.begin(), free.end(), i) == free.end())
            rhs[a] -= q.H(free[a], i) * x[i];
        for (int b = 0; b < f; ++b) Hff(a, b) = q.H(free[a], free[b]);
      }
      const Eigen::VectorXd xf = Hff.ldlt().solve(rhs);
      for (int a = 0; a < f; ++a) x[free[a]] = xf[a];
    }
    bool feasible = true;
    for (int i = 0; i < N; ++i)
      feasible = feasible && x[i] >= q.lo[i] - 1e-12 && x[i] <= q.hi[i] + 1e-12;
    if (feasible && objective(q, x) < best_value) {
      best_value = objective(q, x);
      best = x;
    }
  }
  return best;
}

// KKT of a box QP: gradient zero on free variables, pointing outwards on active bounds.
template <int N>
double kktResidual(const Qp<N>& q, const Eigen::Matrix<double, N, 1>& x) {
  const Eigen::Matrix<double, N, 1> grad = q.g + q.H * x;
  double worst = 0.0;
  for (int i = 0; i < N; ++i) {
    const bool at_lo = x[i] <= q.lo[i], at_hi = x[i] >= q.hi[i];
    double r = std::abs(grad[i]);
    if (at_lo && at_hi)
      r = 0.0;  // fixed variable
    else if (at_lo)
      r = std::max(0.0, -grad[i]);  // at lo the gradient must be >= 0
    else if (at_hi)
      r = std::max(0.0, grad[i]);  // at hi it must be <= 0
    worst = std::max({worst, r, q.lo[i] - x[i], x[i] - q.hi[i]});
  }
  return worst;
}

template <int N>
void checkRandom(unsigned seed) {
  std::mt19937 rng(seed);
  BoxQPOptions options;
  options.gradient_tolerance = 1e-12;
  options.improvement_tolerance = 1e-15;
  BoxQP<N> qp(options);
  for (int trial = 0; trial < 40; ++trial) {
    const Qp<N> q = randomQp<N>(rng);
    const auto& r = qp.solve(q.H, q.g, q.lo, q.hi, Eigen::Matrix<double, N, 1>::Zero());
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    EXPECT_LT(kktResidual(q, r.x), 1e-9) << "n = " << N << ", trial " << trial;
    const Eigen::Matrix<double, N, 1> ref = enumerate(q);
    EXPECT_LT((r.x - ref).cwiseAbs().maxCoeff(), 1e-8) << "n = " << N << ", trial " << trial;
    // The free set is consistent with the solution.
    for (int i = 0; i < N; ++i) {
      if (!r.free[i]) {
        EXPECT_TRUE(r.x[i] == q.lo[i] || r.x[i] == q.hi[i]);
      }
    }
  }
}

TEST(BoxQP, MatchesActiveSetEnumeration) {
  checkRandom<1>(1);
  checkRandom<2>(2);
  checkRandom<3>(3);
  checkRandom<4>(4);
  checkRandom<6>(6);
}

TEST(BoxQP, InfiniteBoundsGiveTheNewtonStep) {
  std::mt19937 rng(9);
  Qp<4> q = randomQp<4>(rng);
  q.lo.setConstant(-kInf);
  q.hi.setConstant(kInf);
  BoxQP<4> qp;
  const auto& r = qp.solve(q.H, q.g, q.lo, q.hi, Eigen::Vector4d::Ones());
  EXPECT_EQ(r.status, BoxQPStatus::Converged);
  EXPECT_LT((r.x + q.H.ldlt().solve(q.g)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(r.num_free, 4);
  // The factor is the Cholesky factor of H (all free).
  const Eigen::Matrix4d L = r.factor.triangularView<Eigen::Lower>();
  EXPECT_LT((L * L.transpose() - q.H).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(BoxQP, EqualBoundsFixVariables) {
  std::mt19937 rng(10);
  Qp<3> q = randomQp<3>(rng);
  q.lo[1] = q.hi[1] = 0.25;
  BoxQP<3> qp;
  const auto& r = qp.solve(q.H, q.g, q.lo, q.hi, Eigen::Vector3d::Zero());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.x[1], 0.25);
  EXPECT_LT((r.x - enumerate(q)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(BoxQP, EverythingClamped) {
  const Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d g(10.0, -10.0), lo(-1.0, -1.0), hi(1.0, 1.0);
  BoxQP<2> qp;
  const auto& r = qp.solve(H, g, lo, hi, Eigen::Vector2d::Zero());
  EXPECT_EQ(r.status, BoxQPStatus::AllClamped);
  EXPECT_EQ(r.x, Eigen::Vector2d(-1.0, 1.0));
  EXPECT_EQ(r.num_free, 0);
}

TEST(BoxQP, StartOutsideTheBoxIsProjected) {
  std::mt19937 rng(11);
  const Qp<3> q = randomQp<3>(rng);
  BoxQP<3> qp;
  const auto& r = qp.solve(q.H, q.g, q.lo, q.hi, Eigen::Vector3d(100.0, -100.0, 5.0));
  ASSERT_TRUE(r.ok());
  EXPECT_LT(kktResidual(q, r.x), 1e-7);
}

TEST(BoxQP, SemidefiniteHessian) {
  // H = [1 1; 1 1] is singular: with both variables free the Newton step does not exist.
  Eigen::Matrix2d H;
  H << 1.0, 1.0, 1.0, 1.0;
  const Eigen::Vector2d g(-1.0, 0.5), lo(-1.0, -1.0), hi(1.0, 1.0);
  BoxQP<2> qp;
  EXPECT_EQ(qp.solve(H, g, lo, hi, Eigen::Vector2d::Zero()).status,
            BoxQPStatus::NotPositiveDefinite);
  // With the documented floor (a small multiple of I, as the losses and DDP's
  // regularisation add) it is solved, and the KKT conditions hold.
  const Eigen::Matrix2d floored = H + 1e-6 * Eigen::Matrix2d::Identity();
  const auto& r = qp.solve(floored, g, lo, hi, Eigen::Vector2d::Zero());
  ASSERT_TRUE(r.ok()) << to_string(r.status);
  Qp<2> q{floored, g, lo, hi};
  EXPECT_LT(kktResidual(q, r.x), 1e-9);
}

TEST(BoxQP, WarmStartAtTheSolutionReturnsImmediately) {
  std::mt19937 rng(12);
  const Qp<4> q = randomQp<4>(rng);
  BoxQP<4> qp;
  const Eigen::Vector4d x = qp.solve(q.H, q.g, q.lo, q.hi, Eigen::Vector4d::Zero()).x;
  const auto& again = qp.solve(q.H, q.g, q.lo, q.hi, x);
  EXPECT_LE(again.iterations, 2);
  EXPECT_LT((again.x - x).norm(), 1e-12);
}

}  // namespace
}  // namespace jetddp
