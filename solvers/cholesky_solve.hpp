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
// Each entry is computed by the textbook recurrence, its terms subtracted in ascending k:
//   L_ij = (A_ij - sum_k<j L_ik L_jk) / L_jj,   y_i = (b_i - sum_k<i L_ik y_k) / L_ii,
//   x_i = (y_i - sum_k>i L_ki x_k) / L_ii.
// The loops run that recurrence for many entries at once (the rows below j of a column; the
// columns of B, a row at a time), so the inner loop is an axpy over contiguous memory that
// the compiler vectorises, not a dot product whose running sum chains every step on the one
// before. Why it matters: a dot product of 38 terms waits on 38 dependent multiply-adds; the
// Valkyrie's K (38 controls, 76 right-hand sides) spent half its backward pass so. Every entry
// sees the same operations in the same order as the dot-product form (minusProduct: each
// term subtracted with one rounding), whatever the vector width: the same bits on any CPU
// with FMA.
// Pass B row-major (Eigen::RowMajor) for contiguous rows; column-major works, strided.
// A row-major B solved whole (no column range) takes its rows' running values in registers,
// up to kRegisterColumns columns at a time (solveRowsInRegisters): the entry order is the
// same, the loads and stores of the axpy form are gone, and the forward substitution runs
// two rows at once, which read the same earlier rows (row i + 1's last term, k = i, waits for
// row i). The backward one cannot: row i - 1's first term is row i. bench_box_qp's
// choleskySolve: a half of Valkyrie's K (38 x 38) 9.2-13.0 -> 5.9-6.5 us, the satellite's K
// (18 x 12) 1.44-1.46 -> 0.70-0.81 us; the same bits (tests/solvers/cholesky_solve_test.cpp).
//
//   Eigen::Matrix3d A = ...;  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> B = ...;
//   if (jetddp::choleskyFactorInPlace(A, 3)) jetddp::choleskySolveInPlace(A, 3, B);
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace jetddp {

// s - a b, rounded once where the CPU has a fused multiply-add (the form the compiler gave the
// dot-product loops before, whose bits the solvers keep), twice without one. Spelled out
// because the compiler does not contract an axpy loop the way it did the running sum.
inline double minusProduct(double s, double a, double b) {
#ifdef __FMA__
  return std::fma(-a, b, s);
#else
  return s - a * b;
#endif
}

// L of A's leading n x n block in place; false when it is not positive definite.
template <int N>
bool choleskyFactorInPlace(Eigen::Matrix<double, N, N>& A, int n) {
  for (int j = 0; j < n; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0)) return false;  // also catches NaN
    const double l = std::sqrt(d);
    A(j, j) = l;
    // Column j below the diagonal, one k at a time: A(i, j) -= A(i, k) A(j, k) for all i > j.
    double* column = &A(0, j);
    for (int k = 0; k < j; ++k) {
      const double a = A(j, k);
      const double* left = &A(0, k);
      for (int i = j + 1; i < n; ++i) column[i] = minusProduct(column[i], left[i], a);
    }
    for (int i = j + 1; i < n; ++i) column[i] /= l;
  }
  return true;
}

// The `count` entries at `row` (stride `step`) -= l times those at `source`.
inline void subtractScaledRow(double* row, const double* source, double l, int count, int step) {
  if (step == 1) {
    for (int c = 0; c < count; ++c) row[c] = minusProduct(row[c], l, source[c]);
  } else {
    for (int c = 0; c < count; ++c)
      row[c * step] = minusProduct(row[c * step], l, source[c * step]);
  }
}

// The `count` entries at `row` (stride `step`) /= d.
inline void divideRow(double* row, double d, int count, int step) {
  for (int c = 0; c < count; ++c) row[c * step] /= d;
}

// The widest column block whose running values stay in registers. Two rows of 40 doubles are
// 20 AVX2 registers of 4, so a few spill to L1, and it is still the fastest measured (38 x 38,
// AVX2: 7.0 us at 40, 8.6 at 24, 12.4 at 16, against 8.2-9.2 for the axpy form): narrower
// blocks have too few independent sums to hide the multiply-add's latency.
constexpr int kRegisterColumns = 40;

// Rows i (and, kPair, i + 1) of the forward substitution on the W columns that start at B
// (row-major, `stride` doubles a row): each entry's terms in ascending k, as the axpy form.
template <int W, bool kPair>
inline void forwardRows(const double* L, int ldl, double* B, int stride, int i) {
  double first[W], second[W];
  double* row = B + i * stride;
  for (int w = 0; w < W; ++w) first[w] = row[w];
  if constexpr (kPair)
    for (int w = 0; w < W; ++w) second[w] = row[stride + w];
  for (int k = 0; k < i; ++k) {
    const double* earlier = B + k * stride;
    const double l = L[i + k * ldl];
    for (int w = 0; w < W; ++w) first[w] = minusProduct(first[w], l, earlier[w]);
    if constexpr (kPair) {
      const double l_next = L[i + 1 + k * ldl];
      for (int w = 0; w < W; ++w) second[w] = minusProduct(second[w], l_next, earlier[w]);
    }
  }
  const double d = L[i + i * ldl];
  for (int w = 0; w < W; ++w) row[w] = first[w] / d;
  if constexpr (kPair) {
    const double l_next = L[i + 1 + i * ldl], d_next = L[i + 1 + (i + 1) * ldl];
    for (int w = 0; w < W; ++w) row[stride + w] = minusProduct(second[w], l_next, row[w]) / d_next;
  }
}

// Row i of the backward substitution on the W columns at B (terms in ascending k > i).
template <int W>
inline void backwardRow(const double* L, int ldl, double* B, int stride, int n, int i) {
  double running[W];
  double* row = B + i * stride;
  for (int w = 0; w < W; ++w) running[w] = row[w];
  for (int k = i + 1; k < n; ++k) {
    const double* later = B + k * stride;
    const double l = L[k + i * ldl];
    for (int w = 0; w < W; ++w) running[w] = minusProduct(running[w], l, later[w]);
  }
  const double d = L[i + i * ldl];
  for (int w = 0; w < W; ++w) row[w] = running[w] / d;
}

// Both substitutions on the columns [Begin, M) of a row-major B, kRegisterColumns at a time.
template <int N, int M, int Begin>
void solveRowsInRegisters(const double* L, int n, double* B) {
  if constexpr (Begin < M) {
    constexpr int W = M - Begin < kRegisterColumns ? M - Begin : kRegisterColumns;
    double* columns = B + Begin;
    int i = 0;
    for (; i + 1 < n; i += 2) forwardRows<W, true>(L, N, columns, M, i);
    if (i < n) forwardRows<W, false>(L, N, columns, M, i);
    for (i = n - 1; i >= 0; --i) backwardRow<W>(L, N, columns, M, n, i);
    solveRowsInRegisters<N, M, Begin + W>(L, n, B);
  }
}

// B's first n rows <- (L L^T)^-1 B, in place; on columns [first, first + count) only when
// given (count -1: to the last). The columns are independent: a split changes no bit.
template <int N, int M, int Options>
void choleskySolveInPlace(const Eigen::Matrix<double, N, N>& L, int n,
                          Eigen::Matrix<double, N, M, Options>& B, int first = 0, int count = -1) {
  const int m = count < 0 ? static_cast<int>(B.cols()) - first : count;
  if (m <= 0) return;
  if constexpr (N > 0 && M > 1 && (Options & Eigen::RowMajor) != 0) {
    if (first == 0 && m == M) {
      solveRowsInRegisters<N, M, 0>(L.data(), n, B.data());
      return;
    }
  }
  // Along a row of B: the next column's entry.
  const int step = static_cast<int>(B.colStride());
  for (int i = 0; i < n; ++i) {  // forward: L y = b
    double* row = &B(i, first);
    for (int k = 0; k < i; ++k) subtractScaledRow(row, &B(k, first), L(i, k), m, step);
    divideRow(row, L(i, i), m, step);
  }
  for (int i = n - 1; i >= 0; --i) {  // backward: L^T x = y
    double* row = &B(i, first);
    for (int k = i + 1; k < n; ++k) subtractScaledRow(row, &B(k, first), L(k, i), m, step);
    divideRow(row, L(i, i), m, step);
  }
}

}  // namespace jetddp
