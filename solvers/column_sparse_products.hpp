// The backward pass's O(n^3) Q products for dynamics whose Jacobians are mostly zeros, found
// from their values at each knot (a model declares nothing):
//
//   V'_xx Fx (NDX x NDX),  Qxx = Lxx + Fx^T (V'_xx Fx),  Qux = Lux + Fu^T (V'_xx Fx)
//   V'_xx Fu (NDX x NU),   Quu = Luu + Fu^T (V'_xx Fu)
//
// computed by column halves [B, B + C) as BackwardPass's dense blocked products are
// (backward_pass.hpp), each half reading only its own columns of V'_xx Fx and V'_xx Fu.
// Fx and Fu are stored by column (the rows of their nonzeros, up to 1/16 of the entries:
// beyond that Eigen's blocked GEMM is faster, and JacobianPatterns::scan says so). With nnz(F_j)
// the nonzeros of column j:
//   (V'_xx F)(:, j)  = sum over the rows k of F_j of F(k, j) V'_xx(:, k)      (axpys)
//   (F^T M)(i, j)    = sum over the rows k of F_i of F(k, i) M(k, j)
// The second is a gather along M's column j; for the x products it runs on the transpose
// T = (V'_xx Fx)(:, half)^T (C x NDX), where it is again an axpy of T's columns, and the result
// is transposed back. O(n (nnz(Fx) + nnz(Fu))) a half instead of O(n^3): for the Valkyrie's
// double integrator (Fx = [I, dt I; 0, I]: 114 of 5776 entries; Fu = [0; dt I]: 38 of 2888)
// 10.5 us a knot against 83 us dense (one core, scan included; docs/threads.md).
//
// Why the same bits as the dense products: every entry is summed over its nonzero terms from
// zero, in increasing k, as Eigen's kernel sums over the depth (a zero term adds nothing). For
// terms whose coefficients are 1 or a single product per entry (the double integrator) the
// result is the same number whatever the kernel's fused multiply-adds and accumulator split,
// so the Valkyrie's iterates do not move (tests/solvers/column_sparse_products_test.cpp checks
// this bitwise and, for random patterns and values, to round-off). The pattern depends on the
// values only, so any thread count takes the same path.
//
//   jetddp::JacobianPatterns<76, 38> patterns;
//   jetddp::ColumnSparseProducts<76, 38> sparse;
//   if (patterns.scan(f.Fx, f.Fu)) {
//     sparse.xColumns<0, 38>(patterns, Vxx_next, f.Fx, f.Fu, f.L, VxxFx, Qxx, Qux);
//     sparse.uColumns<0, 19>(patterns, Vxx_next, f.Fu, f.L, VxxFu, Quu);
//   }
#pragma once

#include <Eigen/Core>

namespace jetddp {

// The rows of the nonzero entries of a Rows x Cols matrix, column by column, up to Cap of them.
template <int Rows, int Cols, int Cap>
class ColumnPattern {
 public:
  // Finds the nonzeros of F (a NaN counts as one); false when there are more than Cap.
  template <class M>
  bool scan(const M& F) {
    int n = 0;
    for (int j = 0; j < Cols; ++j) {
      start_[j] = n;
      for (int i = 0; i < Rows; ++i) {
        if (F(i, j) == 0.0) continue;
        if (n == Cap) return false;
        row_[n++] = i;
      }
    }
    start_[Cols] = n;
    return true;
  }
  // Column j's nonzeros are rows row(n) for n in [begin(j), end(j)).
  int begin(int j) const { return start_[j]; }
  // One past column j's last nonzero (see begin).
  int end(int j) const { return start_[j + 1]; }
  // The row of the n-th nonzero (see begin).
  int row(int n) const { return row_[n]; }

 private:
  int start_[Cols + 1] = {};
  int row_[Cap] = {};
};

// Fx's and Fu's column patterns at one knot, or that they are too dense for these products.
template <int NDX, int NU>
class JacobianPatterns {
 public:
  // Up to 1/16 of Fx's entries nonzero (the file header).
  static constexpr int kCapX = NDX * NDX / 16;
  // Up to 1/16 of Fu's entries nonzero (at least one).
  static constexpr int kCapU = NDX * NU / 16 > 0 ? NDX* NU / 16 : 1;

  // Fx's and Fu's patterns; false (and sparse() false) when either is too dense.
  bool scan(const Eigen::Matrix<double, NDX, NDX>& Fx, const Eigen::Matrix<double, NDX, NU>& Fu) {
    sparse_ = fx.scan(Fx) && fu.scan(Fu);
    return sparse_;
  }
  // Whether the last scan found both sparse enough.
  bool sparse() const { return sparse_; }

  ColumnPattern<NDX, NDX, kCapX> fx;  // Fx's (valid when sparse())
  ColumnPattern<NDX, NU, kCapU> fu;   // Fu's (valid when sparse())

 private:
  bool sparse_ = false;
};

// The products of the file header for one team member's halves, with its own scratch (two
// threads never share one); the knot's patterns are read-only and may be shared.
template <int NDX, int NU>
class ColumnSparseProducts {
 public:
  using MatXX = Eigen::Matrix<double, NDX, NDX>;  // Fx, V'_xx, Qxx
  using MatXU = Eigen::Matrix<double, NDX, NU>;   // Fu, V'_xx Fu
  using MatUX = Eigen::Matrix<double, NU, NDX>;   // Qux
  using MatUU = Eigen::Matrix<double, NU, NU>;    // Quu

  using Patterns = JacobianPatterns<NDX, NU>;  // the knot's Fx and Fu patterns

  // Columns [B, B + C) of V'_xx Fx, Qxx and Qux (p: Fx's and Fu's patterns, p.sparse(); L:
  // the knot's cost blocks, whose luxColumns gives L_ux's columns; Lxx dense).
  template <int B, int C, class Blocks>
  void xColumns(const Patterns& p, const MatXX& Vxx_next, const MatXX& Fx, const MatXU& Fu,
                const Blocks& L, MatXX& VxxFx, MatXX& Qxx, MatUX& Qux) {
    static_assert(C > 0 && C <= kHalfX, "a column half of the state");
    for (int j = B; j < B + C; ++j) axpyColumns(p.fx, Fx, j, Vxx_next, VxxFx.col(j));
    auto T = T_.template topRows<C>();
    T = VxxFx.template middleCols<C>(B).transpose();
    // Fx^T (V'_xx Fx) for these columns, as its transpose: R(:, i) = sum_k Fx(k, i) T(:, k).
    auto R = R_.template topRows<C>();
    for (int i = 0; i < NDX; ++i) axpyColumns(p.fx, Fx, i, T, R.col(i));
    Qxx.template middleCols<C>(B) = L.Lxx.template middleCols<C>(B) + R.transpose();
    auto S = S_.template topRows<C>();
    for (int i = 0; i < NU; ++i) axpyColumns(p.fu, Fu, i, T, S.col(i));
    auto Qux_half = Qux.template middleCols<C>(B);
    L.template luxColumns<B, C>(Qux_half);
    Qux_half += S.transpose();
  }

  // Columns [B, B + C) of V'_xx Fu and Quu (luuColumns gives L_uu's columns).
  template <int B, int C, class Blocks>
  void uColumns(const Patterns& p, const MatXX& Vxx_next, const MatXU& Fu, const Blocks& L,
                MatXU& VxxFu, MatUU& Quu) {
    static_assert(C >= 0 && C <= kHalfU, "a column half of the controls (empty for NU = 1)");
    if constexpr (C > 0) {
      for (int j = B; j < B + C; ++j) axpyColumns(p.fu, Fu, j, Vxx_next, VxxFu.col(j));
      auto Quu_half = Quu.template middleCols<C>(B);
      L.template luuColumns<B, C>(Quu_half);
      // Fu^T (V'_xx Fu) is NU x C: small, gathered entry by entry.
      for (int j = B; j < B + C; ++j) {
        for (int i = 0; i < NU; ++i) {
          double sum = 0.0;
          for (int n = p.fu.begin(i); n < p.fu.end(i); ++n)
            sum += Fu(p.fu.row(n), i) * VxxFu(p.fu.row(n), j);
          Quu(i, j) += sum;
        }
      }
    }
  }

 private:
  static constexpr int kHalfX = NDX - NDX / 2;
  static constexpr int kHalfU = NU - NU / 2;

  // out = sum over the nonzeros (k, j) of F's column j of F(k, j) A(:, k), summed from zero in
  // increasing k (the file header says why). (Starting from the first term instead of from
  // zero moved the Valkyrie's last bits: measured, so not done.)
  template <class Pattern, class F, class A, class Out>
  static void axpyColumns(const Pattern& p, const F& f, int j, const A& a, Out&& out) {
    out.setZero();
    for (int n = p.begin(j); n < p.end(j); ++n) out += f(p.row(n), j) * a.col(p.row(n));
  }

  Eigen::Matrix<double, kHalfX, NDX> T_, R_;  // a half's (V'_xx Fx)^T and (Fx^T V'_xx Fx)^T
  Eigen::Matrix<double, kHalfX, NU> S_;       // a half's (Fu^T V'_xx Fx)^T
};

}  // namespace jetddp
