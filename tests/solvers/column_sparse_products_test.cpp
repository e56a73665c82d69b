// ColumnSparseProducts against the dense blocked products it replaces in the backward pass
// (the expressions of BackwardPass's xColumns / uColumns, copied here): bit for bit on the
// double integrator's Jacobians (the Valkyrie's: 76 states, 38 controls) with both forms of
// the cost blocks, to round-off on random patterns with random values (an empty column, a
// full one), with one control, and scan()'s limit (1/16 of the entries; a NaN counts).
#include "solvers/column_sparse_products.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/knot_cost_blocks.hpp"
#include "models/joint_space_double_integrator.hpp"

namespace jetddp {
namespace {

template <int NDX, int NU>
struct Products {
  Eigen::Matrix<double, NDX, NDX> VxxFx, Qxx;
  Eigen::Matrix<double, NDX, NU> VxxFu;
  Eigen::Matrix<double, NU, NDX> Qux;
  Eigen::Matrix<double, NU, NU> Quu;
};

// The dense products of backward_pass.hpp, columns [B, B + C) of the x and u products.
template <int B, int C, int NDX, int NU, class Blocks>
void denseX(const Eigen::Matrix<double, NDX, NDX>& Vxx, const Eigen::Matrix<double, NDX, NDX>& Fx,
            const Eigen::Matrix<double, NDX, NU>& Fu, const Blocks& L, Products<NDX, NU>& p) {
  auto VxxFx = p.VxxFx.template middleCols<C>(B);
  VxxFx.noalias() = Vxx * Fx.template middleCols<C>(B);
  auto Qxx = p.Qxx.template middleCols<C>(B);
  Qxx = L.Lxx.template middleCols<C>(B);
  Qxx.noalias() += Fx.transpose() * VxxFx;
  auto Qux = p.Qux.template middleCols<C>(B);
  L.template luxColumns<B, C>(Qux);
  // (One control: Eigen's row-major GEMV, which GCC 12 warns about when inlined here with
  // these fixed sizes, replaced by the coefficient-based product.)
  if constexpr (NU == 1)
    Qux.noalias() += Fu.transpose().lazyProduct(VxxFx);
  else
    Qux.noalias() += Fu.transpose() * VxxFx;
}
template <int B, int C, int NDX, int NU, class Blocks>
void denseU(const Eigen::Matrix<double, NDX, NDX>& Vxx, const Eigen::Matrix<double, NDX, NU>& Fu,
            const Blocks& L, Products<NDX, NU>& p) {
  if constexpr (C > 0) {
    auto VxxFu = p.VxxFu.template middleCols<C>(B);
    VxxFu.noalias() = Vxx * Fu.template middleCols<C>(B);
    auto Quu = p.Quu.template middleCols<C>(B);
    L.template luuColumns<B, C>(Quu);
    Quu.noalias() += Fu.transpose() * VxxFu;
  }
}

// Both halves, dense and sparse, for V'_xx = `Vxx` and the blocks L.
template <int NDX, int NU, class Blocks>
void bothWays(const Eigen::Matrix<double, NDX, NDX>& Vxx, const Eigen::Matrix<double, NDX, NDX>& Fx,
              const Eigen::Matrix<double, NDX, NU>& Fu, const Blocks& L, Products<NDX, NU>& dense,
              Products<NDX, NU>& sparse) {
  constexpr int HX = NDX / 2, HU = NU / 2;
  denseX<0, HX>(Vxx, Fx, Fu, L, dense);
  denseX<HX, NDX - HX>(Vxx, Fx, Fu, L, dense);
  denseU<0, HU>(Vxx, Fu, L, dense);
  denseU<HU, NU - HU>(Vxx, Fu, L, dense);
  // One pattern, two instances of the products (as the two threads of the backward pass).
  static JacobianPatterns<NDX, NU> patterns;
  ASSERT_TRUE(patterns.scan(Fx, Fu));
  static ColumnSparseProducts<NDX, NU> first, second;
  first.template xColumns<0, HX>(patterns, Vxx, Fx, Fu, L, sparse.VxxFx, sparse.Qxx, sparse.Qux);
  second.template xColumns<HX, NDX - HX>(patterns, Vxx, Fx, Fu, L, sparse.VxxFx, sparse.Qxx,
                                         sparse.Qux);
  first.template uColumns<0, HU>(patterns, Vxx, Fu, L, sparse.VxxFu, sparse.Quu);
  second.template uColumns<HU, NU - HU>(patterns, Vxx, Fu, L, sparse.VxxFu, sparse.Quu);
}

template <class M>
bool sameBits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}
// max |a - b| / (1 + max |b|).
template <class M>
double relativeGap(const M& a, const M& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

template <class M>
M randomMatrix(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  M m;
  for (int j = 0; j < m.cols(); ++j)
    for (int i = 0; i < m.rows(); ++i) m(i, j) = n(rng);
  return m;
}
template <int N>
Eigen::Matrix<double, N, N> randomSymmetric(std::mt19937& rng) {
  const auto a = randomMatrix<Eigen::Matrix<double, N, N>>(rng);
  return 100.0 * a * a.transpose();
}

constexpr int kQ = 38, kX = 2 * kQ;

// The double integrator's Fx = [I, dt I; 0, I], Fu = [0; dt I].
void doubleIntegrator(Eigen::Matrix<double, kX, kX>& Fx, Eigen::Matrix<double, kX, kQ>& Fu) {
  Eigen::Matrix<double, kX, 1> x = Eigen::Matrix<double, kX, 1>::Zero(), x_next;
  JointSpaceDoubleIntegrator<kQ>{}.linearize(x, Eigen::Matrix<double, kQ, 1>::Zero(), 0.05, x_next,
                                             Fx, Fu);
}

TEST(ColumnSparseProducts, DoubleIntegratorBitwiseAsDenseWithDenseCostBlocks) {
  std::mt19937 rng(7);
  Eigen::Matrix<double, kX, kX> Fx;
  Eigen::Matrix<double, kX, kQ> Fu;
  doubleIntegrator(Fx, Fu);
  KnotCostBlocks<kX, kX, kQ, false> L;
  L.Lxx = randomSymmetric<kX>(rng);
  L.Lux = randomMatrix<Eigen::Matrix<double, kQ, kX>>(rng);
  L.Luu = randomSymmetric<kQ>(rng);
  for (int trial = 0; trial < 5; ++trial) {
    const auto Vxx = randomSymmetric<kX>(rng);
    static Products<kX, kQ> dense, sparse;
    bothWays(Vxx, Fx, Fu, L, dense, sparse);
    EXPECT_TRUE(sameBits(sparse.VxxFx, dense.VxxFx)) << relativeGap(sparse.VxxFx, dense.VxxFx);
    EXPECT_TRUE(sameBits(sparse.Qxx, dense.Qxx)) << relativeGap(sparse.Qxx, dense.Qxx);
    EXPECT_TRUE(sameBits(sparse.Qux, dense.Qux)) << relativeGap(sparse.Qux, dense.Qux);
    EXPECT_TRUE(sameBits(sparse.VxxFu, dense.VxxFu)) << relativeGap(sparse.VxxFu, dense.VxxFu);
    EXPECT_TRUE(sameBits(sparse.Quu, dense.Quu)) << relativeGap(sparse.Quu, dense.Quu);
  }
}

TEST(ColumnSparseProducts, DoubleIntegratorBitwiseAsDenseWithCompactCostBlocks) {
  std::mt19937 rng(11);
  Eigen::Matrix<double, kX, kX> Fx;
  Eigen::Matrix<double, kX, kQ> Fu;
  doubleIntegrator(Fx, Fu);
  // A sparse-control cost: L_ux = 0 and L_uu diagonal, which the compact form does not store.
  CostDerivatives<kX, kX, kQ> full;
  full.setZero();
  full.Lxx = randomSymmetric<kX>(rng);
  full.Luu.diagonal() = randomMatrix<Eigen::Matrix<double, kQ, 1>>(rng).cwiseAbs();
  KnotCostBlocks<kX, kX, kQ, true> L;
  L.store(full);
  ASSERT_TRUE(L.uxZero());
  ASSERT_TRUE(L.uuDiagonal());
  const auto Vxx = randomSymmetric<kX>(rng);
  static Products<kX, kQ> dense, sparse;
  bothWays(Vxx, Fx, Fu, L, dense, sparse);
  EXPECT_TRUE(sameBits(sparse.Qxx, dense.Qxx));
  EXPECT_TRUE(sameBits(sparse.Qux, dense.Qux));
  EXPECT_TRUE(sameBits(sparse.Quu, dense.Quu));
}

// A random pattern (about 3% of the entries, column 3 empty, column 5 full) with random values:
// the same products up to round-off (the order of the terms is the dense kernel's, its fused
// multiply-adds and accumulators need not be).
template <int NDX, int NU>
void expectRandomPatternAgrees(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, NDX, NDX> Fx = Eigen::Matrix<double, NDX, NDX>::Zero();
  Eigen::Matrix<double, NDX, NU> Fu = Eigen::Matrix<double, NDX, NU>::Zero();
  for (int j = 0; j < NDX; ++j)
    for (int i = 0; i < NDX; ++i)
      if (j == 5 || (j != 3 && coin(rng) < 0.03)) Fx(i, j) = n(rng);
  for (int j = 0; j < NU; ++j)
    for (int i = 0; i < NDX; ++i)
      if (coin(rng) < 0.03) Fu(i, j) = n(rng);
  KnotCostBlocks<NDX, NDX, NU, false> L;
  L.Lxx = randomSymmetric<NDX>(rng);
  L.Lux = randomMatrix<Eigen::Matrix<double, NU, NDX>>(rng);
  L.Luu = randomSymmetric<NU>(rng);
  const auto Vxx = randomSymmetric<NDX>(rng);
  static Products<NDX, NU> dense, sparse;
  bothWays(Vxx, Fx, Fu, L, dense, sparse);
  EXPECT_LT(relativeGap(sparse.VxxFx, dense.VxxFx), 1e-14);
  EXPECT_LT(relativeGap(sparse.Qxx, dense.Qxx), 1e-14);
  EXPECT_LT(relativeGap(sparse.Qux, dense.Qux), 1e-14);
  EXPECT_LT(relativeGap(sparse.VxxFu, dense.VxxFu), 1e-14);
  EXPECT_LT(relativeGap(sparse.Quu, dense.Quu), 1e-14);
  // A wrong pattern would be far off: the comparison can fail.
  EXPECT_GT(dense.Qxx.cwiseAbs().maxCoeff(), 1.0);
}

TEST(ColumnSparseProducts, RandomPatternsAgreeToRoundOff) {
  for (unsigned seed = 1; seed <= 4; ++seed) expectRandomPatternAgrees<48, 8>(seed);
  expectRandomPatternAgrees<50, 7>(5);  // odd control halves
}

TEST(ColumnSparseProducts, OneControlHasAnEmptyFirstHalf) { expectRandomPatternAgrees<48, 1>(9); }

TEST(ColumnSparseProducts, ScanRefusesMoreThanOneSixteenthAndCountsNaN) {
  constexpr int N = 48;
  Eigen::Matrix<double, N, N> Fx = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, 4> Fu = Eigen::Matrix<double, N, 4>::Zero();
  Fu(0, 0) = 1.0;
  JacobianPatterns<N, 4> patterns;
  // N * N / 16 = 144 nonzeros fit: three full columns.
  Fx.leftCols<3>().setOnes();
  EXPECT_TRUE(patterns.scan(Fx, Fu));
  EXPECT_TRUE(patterns.sparse());
  Fx(0, 10) = std::numeric_limits<double>::quiet_NaN();  // one more: too many
  EXPECT_FALSE(patterns.scan(Fx, Fu));
  EXPECT_FALSE(patterns.sparse());
  Fx(0, 10) = 0.0;
  EXPECT_TRUE(patterns.scan(Fx, Fu));
  Fu.setOnes();  // Fu dense: the dense products for both
  EXPECT_FALSE(patterns.scan(Fx, Fu));
  EXPECT_FALSE(patterns.sparse());
  ColumnPattern<N, N, 144> pattern;
  Fx.setZero();
  Fx(7, 2) = -0.0;  // a negative zero is a zero
  Fx(9, 2) = 2.0;
  Fx(1, 4) = 3.0;
  ASSERT_TRUE(pattern.scan(Fx));
  EXPECT_EQ(pattern.end(1) - pattern.begin(1), 0);
  ASSERT_EQ(pattern.end(2) - pattern.begin(2), 1);
  EXPECT_EQ(pattern.row(pattern.begin(2)), 9);
  ASSERT_EQ(pattern.end(4) - pattern.begin(4), 1);
  EXPECT_EQ(pattern.row(pattern.begin(4)), 1);
  EXPECT_EQ(pattern.end(N - 1), 2);
}

}  // namespace
}  // namespace jetddp
