// Cholesky factorisation and solves on the leading n x n block of a fixed-size matrix.
//
//   choleskyFactorInPlace(A, n):   A[0:n, 0:n] = L L^T, L written into the lower triangle;
//                                  false when the block is not positive definite.
//   choleskySolveInPlace(L, n, B): B[0:n, :] = (L L^T)^-1 B[0:n, :]            O(n^2 M)
// Why not Eigen's LLT: the box QP factorises a different free block every time, which in
// Eigen needs runtime-sized (allocating) matrices; and LLT::solve with a matrix right-hand
// side takes the blocked level-3 path, several times the arithmetic for 1-38 controls.
// Plain loops over fixed-size storage allocate nothing and let the compiler unroll.
//
//   Eigen::Matrix3d A = ...;  Eigen::Matrix<double, 3, 4> B = ...;
//   if (jetddp::choleskyFactorInPlace(A, 3)) jetddp::choleskySolveInPlace(A, 3, B);
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace jetddp {

// L of A's leading n x n block in place; false when it is not positive definite.
template <int N>
bool choleskyFactorInPlace(Eigen::Matrix<double, N, N>& A, int n) {
  for (int j = 0; j < n; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0)) return false;  // also catches NaN
    const double l = std::sqrt(d);
    A(j, j) = l;
    for (int i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s / l;
    }
  }
  return true;
}

// B's first n rows <- (L L^T)^-1 B, in place.
template <int N, int M>
void choleskySolveInPlace(const Eigen::Matrix<double, N, N>& L, int n,
                          Eigen::Matrix<double, N, M>& B) {
  for (int c = 0; c < B.cols(); ++c) {
    for (int i = 0; i < n; ++i) {  // forward: L y = b
      double s = B(i, c);
      for (int k = 0; k < i; ++k) s -= L(i, k) * B(k, c);
      B(i, c) = s / L(i, i);
    }
    for (int i = n - 1; i >= 0; --i) {  // backward: L^T x = y
      double s = B(i, c);
      for (int k = i + 1; k < n; ++k) s -= L(k, i) * B(k, c);
      B(i, c) = s / L(i, i);
    }
  }
}

}  // namespace jetddp
