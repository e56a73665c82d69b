// KinkedQP against brute force: every assignment of each control to a bound, a breakpoint of
// its loss or the inside of one of its pieces is solved as a linear system, the best feasible
// one is the minimiser (the objective is strictly convex). Checked for n = 1..6 with L1,
// Huber-shaped and absent losses, random centres, bounds (some infinite), and the degenerate
// cases: gradient exactly at the threshold, kink on a bound or outside the box, lo == hi.
#include "solvers/kinked_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace jetddp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <int N>
struct Problem {
  using Vec = Eigen::Matrix<double, N, 1>;
  Eigen::Matrix<double, N, N> H;
  Vec g, lo, hi, u;
  KinkedLoss<N> phi;

  double objective(const Vec& k) const { return k.dot(g + 0.5 * H * k) + phi.value(u + k); }
};

template <int N>
Problem<N> randomProblem(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 5);
  Problem<N> p;
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = n(rng);
  p.H = A * A.transpose() + 0.05 * Eigen::Matrix<double, N, N>::Identity();
  for (int i = 0; i < N; ++i) {
    p.g[i] = 2.0 * n(rng);
    p.u[i] = n(rng);
    p.lo[i] = kind(rng) == 0 ? -kInf : -std::abs(2.0 * n(rng));
    p.hi[i] = kind(rng) == 0 ? kInf : std::abs(2.0 * n(rng));
    const int k = kind(rng);
    p.phi.slope[i] = k == 0 ? 0.0 : std::abs(2.0 * n(rng));
    p.phi.width[i] = k <= 2 ? 0.0 : 0.3 * std::abs(n(rng));  // L1 or a Huber-shaped well
    p.phi.center[i] = k == 1 ? 0.5 * n(rng) : 0.0;
  }
  return p;
}

// One control's candidate states: a fixed y (bound or breakpoint) or a piece of phi.
struct Candidate {
  bool fixed;
  double y;                                // fixed value (in y = u + k - z)
  double curvature, offset, lower, upper;  // piece: phi' = curvature y + offset on [lower, upper]
};

template <int N>
std::vector<Candidate> candidates(const Problem<N>& p, int i) {
  const double off = p.u[i] - p.phi.center[i];
  const double lo = p.lo[i] + off, hi = p.hi[i] + off;
  const double s = p.phi.slope[i], b = p.phi.width[i];
  std::vector<Candidate> out;
  auto fixed = [&](double y) {
    if (std::isfinite(y) && y >= lo && y <= hi) out.push_back({true, y, 0, 0, 0, 0});
  };
  fixed(lo);
  fixed(hi);
  if (s == 0.0) {
    out.push_back({false, 0, 0, 0, lo, hi});
    return out;
  }
  fixed(-b);
  if (b > 0.0) fixed(b);
  out.push_back({false, 0, 0.0, -s, lo, std::min(hi, -b)});
  if (b > 0.0) out.push_back({false, 0, s / b, 0.0, std::max(lo, -b), std::min(hi, b)});
  out.push_back({false, 0, 0.0, s, std::max(lo, b), hi});
  return out;
}

template <int N>
Eigen::Matrix<double, N, 1> bruteForce(const Problem<N>& p) {
  using Vec = Eigen::Matrix<double, N, 1>;
  std::vector<std::vector<Candidate>> options(N);
  for (int i = 0; i < N; ++i) options[i] = candidates(p, i);
  const Vec off = p.u - p.phi.center;
  const Vec gy = p.g - p.H * off;
  Vec best = Vec::Zero();
  double best_value = kInf;
  std::vector<int> pick(N, 0);
  while (true) {
    std::vector<int> free;
    Vec y = Vec::Zero();
    for (int i = 0; i < N; ++i) {
      const Candidate& c = options[i][pick[i]];
      if (c.fixed)
        y[i] = c.y;
      else
        free.push_back(i);
    }
    const int nf = static_cast<int>(free.size());
    bool feasible = true;
    if (nf > 0) {
      Eigen::MatrixXd M(nf, nf);
      Eigen::VectorXd rhs(nf);
      for (int a = 0; a < nf; ++a) {
        const Candidate& c = options[free[a]][pick[free[a]]];
        rhs[a] = -gy[free[a]] - c.offset;
        for (int j = 0; j < N; ++j)
          if (options[j][pick[j]].fixed) rhs[a] -= p.H(free[a], j) * y[j];
        for (int b = 0; b < nf; ++b) M(a, b) = p.H(free[a], free[b]) + (a == b ? c.curvature : 0);
      }
      const Eigen::VectorXd sol = M.llt().solve(rhs);
      for (int a = 0; a < nf; ++a) {
        const Candidate& c = options[free[a]][pick[free[a]]];
        y[free[a]] = sol[a];
        feasible = feasible && sol[a] >= c.lower - 1e-12 && sol[a] <= c.upper + 1e-12;
      }
    }
    if (feasible) {
      const Vec k = y - off;
      const double v = p.objective(k);
      if (v < best_value) {
        best_value = v;
        best = k;
      }
    }
    int i = 0;
    while (i < N && ++pick[i] == static_cast<int>(options[i].size())) pick[i++] = 0;
    if (i == N) break;
  }
  return best;
}

// Largest minimum-norm subgradient residual, the box's normal cone included.
template <int N>
double kktResidual(const Problem<N>& p, const Eigen::Matrix<double, N, 1>& k) {
  const Eigen::Matrix<double, N, 1> q = p.g + p.H * k;
  double worst = 0.0;
  for (int i = 0; i < N; ++i) {
    double y = p.u[i] + k[i] - p.phi.center[i];
    if (std::abs(y) < 1e-14) y = 0.0;  // at the kink up to the round-off of u + (z - u) - z
    double left = q[i] + p.phi.slopeLeft(i, y), right = q[i] + p.phi.slopeRight(i, y);
    if (k[i] <= p.lo[i] + 1e-12) left = -kInf;  // may not move left
    if (k[i] >= p.hi[i] - 1e-12) right = kInf;
    const double r = right < 0.0 ? -right : (left > 0.0 ? left : 0.0);
    worst = std::max(worst, r);
  }
  return worst;
}

template <int N>
void checkRandom(unsigned seed, int count) {
  std::mt19937 rng(seed);
  KinkedQP<N> qp;
  for (int c = 0; c < count; ++c) {
    const Problem<N> p = randomProblem<N>(rng);
    const Eigen::Matrix<double, N, 1> expected = bruteForce(p);
    for (const auto& warm : {Eigen::Matrix<double, N, 1>::Zero().eval(), expected,
                             Eigen::Matrix<double, N, 1>::Constant(0.7).eval()}) {
      const auto& r = qp.solve(p.H, p.g, p.lo, p.hi, p.u, p.phi, warm);
      ASSERT_EQ(r.status, KinkedQPStatus::Converged) << "n " << N << " case " << c;
      EXPECT_LE((r.x - expected).template lpNorm<Eigen::Infinity>(),
                1e-9 * (1.0 + expected.template lpNorm<Eigen::Infinity>()))
          << "n " << N << " case " << c << "\n"
          << r.x.transpose() << "\n"
          << expected.transpose();
      EXPECT_LE(kktResidual(p, r.x), 1e-9)
          << "n " << N << " case " << c << " H " << p.H << " g " << p.g.transpose() << " lo "
          << p.lo.transpose() << " hi " << p.hi.transpose() << " u " << p.u.transpose() << " s "
          << p.phi.slope.transpose() << " b " << p.phi.width.transpose() << " z "
          << p.phi.center.transpose() << " k " << r.x.transpose();
      EXPECT_NEAR(r.value, p.objective(r.x), 1e-9 * (1.0 + std::abs(r.value)));
    }
  }
}

TEST(KinkedQP, MatchesBruteForceN1) { checkRandom<1>(11, 300); }
TEST(KinkedQP, MatchesBruteForceN2) { checkRandom<2>(12, 300); }
TEST(KinkedQP, MatchesBruteForceN3) { checkRandom<3>(13, 200); }
TEST(KinkedQP, MatchesBruteForceN4) { checkRandom<4>(14, 100); }
TEST(KinkedQP, MatchesBruteForceN5) { checkRandom<5>(15, 40); }
TEST(KinkedQP, MatchesBruteForceN6) { checkRandom<6>(16, 15); }

// One control, L1 weight 1: the minimiser sits at the kink, exactly.
TEST(KinkedQP, ScalarSoftThresholdAndExactZero) {
  KinkedQP<1> qp;
  KinkedLoss<1> phi;
  phi.slope << 1.0;
  const Eigen::Matrix<double, 1, 1> H(2.0), lo(-10.0), hi(10.0), zero(0.0);
  // k^2 + 0.5 k + |0.25 + k|: at k = -0.25 the smooth gradient 0.5 + 2 k = 0 lies in [-1, 1].
  const Eigen::Matrix<double, 1, 1> u(0.25), g(0.5);
  const auto& r = qp.solve(H, g, lo, hi, u, phi, zero);
  ASSERT_EQ(r.status, KinkedQPStatus::Converged);
  EXPECT_EQ(u[0] + r.x[0], 0.0);  // exactly: held at the kink
  EXPECT_EQ(r.num_free, 0);
}

// The gradient exactly at the threshold: q = s at the kink is optimal (held), q = s + tiny
// moves.
TEST(KinkedQP, GradientExactlyAtThreshold) {
  KinkedQP<1> qp;
  KinkedLoss<1> phi;
  phi.slope << 1.0;
  const Eigen::Matrix<double, 1, 1> H(1.0), lo(-kInf), hi(kInf), u(0.0), zero(0.0);
  const auto& held = qp.solve(H, Eigen::Matrix<double, 1, 1>(1.0), lo, hi, u, phi, zero);
  EXPECT_EQ(held.x[0], 0.0);
  EXPECT_EQ(held.num_free, 0);
  const auto& moved = qp.solve(H, Eigen::Matrix<double, 1, 1>(1.5), lo, hi, u, phi, zero);
  EXPECT_NEAR(moved.x[0], -0.5, 1e-15);  // soft threshold: -(1.5 - 1) / 1
  EXPECT_EQ(moved.num_free, 1);
}

// The kink outside the box, on a bound, and a control fixed by lo == hi.
TEST(KinkedQP, KinkOutsideOrOnTheBoxAndFixedControls) {
  KinkedQP<2> qp;
  KinkedLoss<2> phi;
  phi.slope << 1.0, 1.0;
  Eigen::Matrix2d H;
  H << 2.0, 0.5, 0.5, 1.0;
  const Eigen::Vector2d u(5.0, 0.0), g(-1.0, 3.0), zero = Eigen::Vector2d::Zero();
  // Control 0: u + k in [4, 6] never reaches 0; control 1: kink on the upper bound k = 0.
  const Eigen::Vector2d lo(-1.0, -1.0), hi(1.0, 0.0);
  const auto& r = qp.solve(H, g, lo, hi, u, phi, zero);
  ASSERT_EQ(r.status, KinkedQPStatus::Converged);
  Problem<2> p{H, g, lo, hi, u, phi};
  EXPECT_LE((r.x - bruteForce(p)).norm(), 1e-12);
  EXPECT_LE(kktResidual(p, r.x), 1e-12);
  const Eigen::Vector2d fixed_lo(0.3, -1.0), fixed_hi(0.3, 1.0);
  const auto& f = qp.solve(H, g, fixed_lo, fixed_hi, u, phi, zero);
  EXPECT_EQ(f.x[0], 0.3);
  Problem<2> pf{H, g, fixed_lo, fixed_hi, u, phi};
  EXPECT_LE((f.x - bruteForce(pf)).norm(), 1e-12);
}

// Without a loss it is the box QP; without bounds and loss, Newton's step.
TEST(KinkedQP, NoLossIsNewtonsStep) {
  KinkedQP<3> qp;
  KinkedLoss<3> none;
  Eigen::Matrix3d H;
  H << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d g(1, -2, 0.5), inf = Eigen::Vector3d::Constant(kInf);
  const auto& r =
      qp.solve(H, g, -inf, inf, Eigen::Vector3d(0.3, 0, -1), none, Eigen::Vector3d::Zero());
  ASSERT_EQ(r.status, KinkedQPStatus::Converged);
  const Eigen::Vector3d newton = -H.llt().solve(g);
  EXPECT_LE((r.x - newton).norm(), 1e-13);
  EXPECT_EQ(r.num_free, 3);
}

// A matrix that is not positive definite on the free set is reported, not silently used.
TEST(KinkedQP, IndefiniteIsReported) {
  KinkedQP<2> qp;
  KinkedLoss<2> none;
  Eigen::Matrix2d H;
  H << 1, 2, 2, 1;
  const Eigen::Vector2d inf = Eigen::Vector2d::Constant(kInf);
  const auto& r = qp.solve(H, Eigen::Vector2d(1, 1), -inf, inf, Eigen::Vector2d::Zero(), none,
                           Eigen::Vector2d::Zero());
  EXPECT_EQ(r.status, KinkedQPStatus::NotPositiveDefinite);
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace jetddp
