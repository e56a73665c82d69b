// choleskyFactorInPlace and choleskySolveInPlace against Eigen's LLT (residuals) and, bit for
// bit, against the textbook recurrences of cholesky_solve.hpp's header written out here as dot
// products (terms in ascending k, each subtracted with one rounding): whichever loop form the
// solve takes (the axpy rows, a row-major B's rows held in registers two at a time, a column
// range, a column-major B), every entry must come out with the same bits.
#include "solvers/cholesky_solve.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>
#include <random>

namespace jetddp {
namespace {

template <int N>
Eigen::Matrix<double, N, N> randomPositiveDefinite(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = normal(rng);
  return A * A.transpose() / N + Eigen::Matrix<double, N, N>::Identity();
}

template <int N, int M, int Options>
Eigen::Matrix<double, N, M, Options> randomRightHandSides(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix<double, N, M, Options> B;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) B(i, j) = normal(rng);
  return B;
}

// The recurrences, one entry at a time: y_i = (b_i - sum_k<i L_ik y_k) / L_ii, then
// x_i = (y_i - sum_k>i L_ki x_k) / L_ii, on the columns [first, first + count).
template <int N, int M, int Options>
void referenceSolve(const Eigen::Matrix<double, N, N>& L, int n,
                    Eigen::Matrix<double, N, M, Options>& B, int first, int count) {
  for (int c = first; c < first + count; ++c) {
    for (int i = 0; i < n; ++i) {
      double s = B(i, c);
      for (int k = 0; k < i; ++k) s = minusProduct(s, L(i, k), B(k, c));
      B(i, c) = s / L(i, i);
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = B(i, c);
      for (int k = i + 1; k < n; ++k) s = minusProduct(s, L(k, i), B(k, c));
      B(i, c) = s / L(i, i);
    }
  }
}

template <class A, class B>
bool sameBits(const A& a, const B& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// Every leading block n = 1 .. N of a random positive definite matrix, the whole of B: the
// same bits as the reference, rows beyond n untouched, and L L^T x = b to round-off.
template <int N, int M, int Options>
void checkWholeSolves(unsigned seed) {
  std::mt19937 rng(seed);
  const Eigen::Matrix<double, N, N> A = randomPositiveDefinite<N>(rng);
  for (int n = 1; n <= N; ++n) {
    Eigen::Matrix<double, N, N> L = A;
    ASSERT_TRUE(choleskyFactorInPlace(L, n)) << "n " << n;
    const auto B = randomRightHandSides<N, M, Options>(rng);
    auto solved = B, reference = B;
    choleskySolveInPlace(L, n, solved);
    referenceSolve(L, n, reference, 0, M);
    EXPECT_TRUE(sameBits(solved, reference)) << "N " << N << " M " << M << " n " << n;
    EXPECT_TRUE(sameBits(solved.bottomRows(N - n).eval(), B.bottomRows(N - n).eval()));
    const Eigen::MatrixXd expected =
        A.topLeftCorner(n, n).llt().solve(Eigen::MatrixXd(B.topRows(n)));
    EXPECT_LE((Eigen::MatrixXd(solved.topRows(n)) - expected).cwiseAbs().maxCoeff(), 1e-11)
        << "N " << N << " M " << M << " n " << n;
  }
}

TEST(CholeskySolve, RowMajorRowsInRegistersHaveTheReferenceBits) {
  checkWholeSolves<38, 38, Eigen::RowMajor>(1);  // Valkyrie's K halves
  checkWholeSolves<38, 76, Eigen::RowMajor>(2);  // K whole: two column blocks (40 + 36)
  checkWholeSolves<18, 12, Eigen::RowMajor>(3);  // the satellite's K
  checkWholeSolves<18, 13, Eigen::RowMajor>(4);  // [Qu Qux]
  checkWholeSolves<5, 81, Eigen::RowMajor>(5);   // three blocks, the last of one column
  checkWholeSolves<2, 2, Eigen::RowMajor>(6);
}

TEST(CholeskySolve, ColumnMajorAndSingleColumnsHaveTheReferenceBits) {
  checkWholeSolves<38, 1, Eigen::ColMajor>(7);  // the box QP's Newton step
  checkWholeSolves<12, 7, Eigen::ColMajor>(8);
  checkWholeSolves<1, 4, Eigen::RowMajor>(9);
}

TEST(CholeskySolve, AColumnRangeChangesOnlyItsColumnsWithTheReferenceBits) {
  std::mt19937 rng(10);
  constexpr int N = 18, M = 13;
  Eigen::Matrix<double, N, N> L = randomPositiveDefinite<N>(rng);
  ASSERT_TRUE(choleskyFactorInPlace(L, 11));
  const auto B = randomRightHandSides<N, M, Eigen::RowMajor>(rng);
  for (int first : {0, 1, 6}) {
    for (int count : {1, 5, M - first}) {
      auto solved = B, reference = B;
      choleskySolveInPlace(L, 11, solved, first, count);
      referenceSolve(L, 11, reference, first, count);
      EXPECT_TRUE(sameBits(solved, reference)) << "first " << first << " count " << count;
    }
  }
}

TEST(CholeskySolve, FactorRejectsABlockThatIsNotPositiveDefinite) {
  Eigen::Matrix3d A;
  A << 4, 2, 0, 2, 1, 0, 0, 0, 1;  // singular leading 2 x 2 block
  Eigen::Matrix3d L = A;
  EXPECT_TRUE(choleskyFactorInPlace(L, 1));
  L = A;
  EXPECT_FALSE(choleskyFactorInPlace(L, 2));
  L = A;
  L(0, 0) = std::nan("");
  EXPECT_FALSE(choleskyFactorInPlace(L, 1));
}

}  // namespace
}  // namespace jetddp
