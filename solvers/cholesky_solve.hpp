// Solving (L L^T) X = B in place for fixed-size blocks, given the Cholesky factor L.
//
//   N x N factor L (lower triangular), N x M right-hand side B; O(N^2 M) flops.
// Why not Eigen's LLT::solve: with a matrix right-hand side it takes the blocked level-3
// triangular-solve path (packing, kernels), which for the 1-38 controls of a DDP backward
// pass costs several times the arithmetic itself; plain loops with compile-time bounds let
// the compiler unroll and vectorise.
//
//   Eigen::LLT<Eigen::Matrix2d> llt(Quu);
//   Eigen::Matrix<double, 2, 5> B = rhs;
//   jetddp::choleskySolveInPlace(llt.matrixLLT(), B);   // B = Quu^-1 rhs
#pragma once

#include <Eigen/Core>

namespace jetddp {

// `factor` holds L in its lower triangle (as Eigen::LLT::matrixLLT() returns it).
template <int N, int M>
void choleskySolveInPlace(const Eigen::Matrix<double, N, N>& factor,
                          Eigen::Matrix<double, N, M>& B) {
  const int n = static_cast<int>(factor.rows());
  for (int c = 0; c < B.cols(); ++c) {
    // Forward: L y = b.
    for (int i = 0; i < n; ++i) {
      double s = B(i, c);
      for (int k = 0; k < i; ++k) s -= factor(i, k) * B(k, c);
      B(i, c) = s / factor(i, i);
    }
    // Backward: L^T x = y.
    for (int i = n - 1; i >= 0; --i) {
      double s = B(i, c);
      for (int k = i + 1; k < n; ++k) s -= factor(k, i) * B(k, c);
      B(i, c) = s / factor(i, i);
    }
  }
}

}  // namespace jetddp
