// One knot's running-cost blocks as the solvers keep them from the derivatives to the backward
// pass. Two forms, chosen by the sizes:
//
//   compact: Lx (NDX), Lu (NU) and Lxx (NDX x NDX) always; L_ux (NU x NDX) only when one of
//            its entries is not zero, and L_uu (NU x NU) whole only when one of its
//            off-diagonal entries is not zero (otherwise its diagonal alone, NU). The terms add
//            into dense scratch blocks, which store() then keeps.
//   dense:   the CostDerivatives themselves, which the terms add into directly.
//
// Why: a sparse-control cost is mostly a state cost plus a loss per control, so L_ux = 0 and
// L_uu is diagonal. For the satellite (NDX 12, NU 18) those two blocks are half of a knot's
// 8592 bytes. Not writing them every iteration (the derivatives) and not reading them (the
// backward pass) halves the memory a knot moves, and on two threads the lines that travel
// between the cores (docs/threads.md). The price is the copy of Lx, Lu and Lxx out of the
// scratch, so the compact form is the default only where L_ux and L_uu are larger than those
// (the satellite: 540 against 174 numbers; Valkyrie, the quadrotor and the cart-pole keep the
// dense form: 4294 against 5890, 60 against 160, 5 against 21). The structure is read off the
// values at each knot, so a cost term declares nothing; read back, a block gives exactly the
// values it was stored from.
//
//   jetddp::KnotCostBlocks<NX, NDX, NU> L;
//   if constexpr (L.kCompact) { CostDerivatives<NX, NDX, NU> full; ...; L.store(full); }
//   else { L.setZero(); term.addDerivatives(t, x, u, dt, L); }
//   L.luuColumns<0, NU>(Quu);               // L_uu, dense, into Quu
//   L.assignLuuPlus(Quu, A.lazyProduct(B)); // Quu = L_uu + A B
#pragma once

#include <Eigen/Core>

#include "core/cost_blocks.hpp"

namespace jetddp {

// Whether KnotCostBlocks is compact by default: L_ux and L_uu hold more numbers than the Lx, Lu
// and Lxx that the compact form copies (file header).
template <int NDX, int NU>
constexpr bool kCompactCostBlocks = NU*(NU + NDX) > NDX* NDX + NDX + NU;

template <int NX, int NDX, int NU, bool Compact = kCompactCostBlocks<NDX, NU>>
class KnotCostBlocks;

// The compact form (file header).
template <int NX, int NDX, int NU>
class KnotCostBlocks<NX, NDX, NU, true> {
 public:
  static constexpr bool kCompact = true;         // this form
  using MatUX = Eigen::Matrix<double, NU, NDX>;  // the type of L_ux
  using MatUU = Eigen::Matrix<double, NU, NU>;   // the type of L_uu

  Eigen::Matrix<double, NDX, 1> Lx;     // dl/ddx
  Eigen::Matrix<double, NU, 1> Lu;      // dl/du
  Eigen::Matrix<double, NDX, NDX> Lxx;  // d2l/ddx2

  // Keeps `full`'s blocks, L_ux and L_uu as far as they are not zero.
  void store(const CostDerivatives<NX, NDX, NU>& full) {
    Lx = full.Lx;
    Lu = full.Lu;
    Lxx = full.Lxx;
    ux_zero_ = allZero(full.Lux);
    if (!ux_zero_) Lux_ = full.Lux;
    MatUU off_diagonal = full.Luu;
    off_diagonal.diagonal().setZero();
    uu_diagonal_ = allZero(off_diagonal);
    if (uu_diagonal_)
      luu_diagonal_ = full.Luu.diagonal();
    else
      Luu_ = full.Luu;
  }

  // L_ux = 0 (and not stored).
  bool uxZero() const { return ux_zero_; }
  // L_uu is diagonal (only its diagonal stored).
  bool uuDiagonal() const { return uu_diagonal_; }

  // Columns [B, B + C) of L_ux, dense, into out (NU x C).
  template <int B, int C, class Out>
  void luxColumns(Out&& out) const {
    if (ux_zero_)
      out.setZero();
    else
      out = Lux_.template middleCols<C>(B);
  }
  // Columns [B, B + C) of L_uu, dense, into out (NU x C).
  template <int B, int C, class Out>
  void luuColumns(Out&& out) const {
    if (uu_diagonal_) {
      out.setZero();
      for (int j = 0; j < C; ++j) out(B + j, j) = luu_diagonal_[B + j];
    } else {
      out = Luu_.template middleCols<C>(B);
    }
  }

  // out = L_ux + p, for a product p that does not alias out. Where a block is zero the sum is
  // p itself (and on L_uu's diagonal p + L_uu,ii): each entry is then the same number as with
  // the zeros stored, up to the sign of a zero.
  template <class Out, class P>
  void assignLuxPlus(Out& out, const P& p) const {
    if (ux_zero_)
      out.noalias() = p;
    else
      out = Lux_ + p;
  }
  // out = L_uu + p, for a product p that does not alias out (as assignLuxPlus).
  template <class Out, class P>
  void assignLuuPlus(Out& out, const P& p) const {
    if (uu_diagonal_) {
      out.noalias() = p;
      out.diagonal() += luu_diagonal_;
    } else {
      out = Luu_ + p;
    }
  }

  // L_ux, dense (for code outside the iterations' hot loops).
  MatUX lux() const {
    MatUX out;
    luxColumns<0, NDX>(out);
    return out;
  }
  // L_uu, dense (for code outside the iterations' hot loops).
  MatUU luu() const {
    MatUU out;
    luuColumns<0, NU>(out);
    return out;
  }

 private:
  // Every entry is 0 (a NaN is not): a sum of |entries| is 0 only then, and vectorises where
  // a test entry by entry does not.
  template <class M>
  static bool allZero(const M& m) {
    return m.cwiseAbs().sum() == 0.0;
  }

  bool ux_zero_ = true;
  bool uu_diagonal_ = true;
  Eigen::Matrix<double, NU, 1> luu_diagonal_ = Eigen::Matrix<double, NU, 1>::Zero();
  // Valid only when not uxZero() / not uuDiagonal(): never written (so never moved between
  // caches) while the structure holds.
  MatUX Lux_;
  MatUU Luu_;
};

// The dense form: the blocks the terms add into, read through the compact form's interface.
template <int NX, int NDX, int NU>
class KnotCostBlocks<NX, NDX, NU, false> : public CostDerivatives<NX, NDX, NU> {
 public:
  static constexpr bool kCompact = false;        // this form
  using Dense = CostDerivatives<NX, NDX, NU>;    // the blocks, as the terms write them
  using MatUX = Eigen::Matrix<double, NU, NDX>;  // the type of L_ux
  using MatUU = Eigen::Matrix<double, NU, NU>;   // the type of L_uu

  // False: nothing is left out in this form.
  bool uxZero() const { return false; }
  // False: nothing is left out in this form.
  bool uuDiagonal() const { return false; }

  // Columns [B, B + C) of L_ux into out (NU x C).
  template <int B, int C, class Out>
  void luxColumns(Out&& out) const {
    out = Dense::Lux.template middleCols<C>(B);
  }
  // Columns [B, B + C) of L_uu into out (NU x C).
  template <int B, int C, class Out>
  void luuColumns(Out&& out) const {
    out = Dense::Luu.template middleCols<C>(B);
  }
  // out = L_ux + p.
  template <class Out, class P>
  void assignLuxPlus(Out& out, const P& p) const {
    out = Dense::Lux + p;
  }
  // out = L_uu + p.
  template <class Out, class P>
  void assignLuuPlus(Out& out, const P& p) const {
    out = Dense::Luu + p;
  }
  // L_ux.
  const MatUX& lux() const { return Dense::Lux; }
  // L_uu.
  const MatUU& luu() const { return Dense::Luu; }
};

}  // namespace jetddp
