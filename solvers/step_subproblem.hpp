// The step subproblem of the DDP backward pass at one knot: the feedforward step k and the
// feedback gain K from the knot's Q blocks (Quu regularised), chosen once per stage
// (cost_stage.hpp, StepSubproblemKind):
//
//   Newton  k = -Quu^-1 Qu,  K = -Quu^-1 Qux                              (Cholesky)
//   Box     k = argmin 0.5 k'Quu k + Qu'k,  lo - u <= k <= hi - u          (box_qp.hpp)
//   Kinked  k = argmin 0.5 k'Quu k + Qu'k + phi(u + k)  (and the box)      (kinked_qp.hpp)
//   Group   k = argmin 0.5 k'Quu k + Qu'k + G(u + k)    (and the box)      (group_qp.hpp)
//
// and for the three QPs K_F = -(Quu + C)_FF^-1 Qux_F on the free controls (C: the exact loss's
// curvature there), K = 0 on the held ones (Tassa, Mansard, Todorov 2014, "Control-limited
// differential dynamic programming", ICRA). With an exact loss the result also carries its
// slope at u + k on the free controls (it enters V_x) and its exact change phi(u) - phi(u + k)
// (the expected decrease). The box QPs warm-start from the knot's previous k. A kinked step
// may be kept within the pieces of phi that touch u (pieceBox below), and off a breakpoint on
// the side it moves to (sideOfBreakpoint). No allocation. solve()
// is step() (k) then gains() (K, by columns: a range at a time, for the threads of a large
// state's backward pass, backward_pass.hpp).
//
//   jetddp::StepSubproblem<1, 4> step;
//   step.setStage(stage, bounded, options.steps_within_pieces, options.one_sided_breakpoints);
//   if (!step.solve(u, lower, upper, knot)) ...   // Quu (+ the loss) not positive definite
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "losses/group_loss.hpp"
#include "losses/kinked_loss.hpp"
#include "solvers/box_qp.hpp"
#include "solvers/cholesky_solve.hpp"
#include "solvers/cost_stage.hpp"
#include "solvers/group_qp.hpp"
#include "solvers/kinked_qp.hpp"

namespace jetddp {

// One knot's Q blocks (inputs) and the step the subproblem chose for them (outputs).
template <int NU, int NDX>
struct KnotStep {
  Eigen::Matrix<double, NU, 1> Qu;     // dQ/du
  Eigen::Matrix<double, NU, NU> Quu;   // regularised, as factorised
  Eigen::Matrix<double, NU, NDX> Qux;  // d2Q/du dx
  Eigen::Matrix<double, NU, 1> k = Eigen::Matrix<double, NU, 1>::Zero();  // the feed-forward step
  Eigen::Matrix<double, NU, NDX> K;                                       // the feedback gain
  Eigen::Matrix<double, NU, 1> loss_slope = Eigen::Matrix<double, NU, 1>::Zero();  // exact loss
  double loss_change = 0.0;  // exact loss: phi(u) - phi(u + k)
  // Kinked within pieces: the box the forward pass keeps the control in (the bounds and the
  // pieces of phi that touch u).
  Eigen::Matrix<double, NU, 1> step_lower;
  Eigen::Matrix<double, NU, 1> step_upper;  // (its upper side)
};

// A knot's feed-forward step and gains by the stage's subproblem (file header), buffers inside.
template <int NU, int NDX>
class StepSubproblem {
 public:
  // u (NU).
  using Control = Eigen::Matrix<double, NU, 1>;
  // One knot's inputs and outputs.
  using Knot = KnotStep<NU, NDX>;

  // The stage's subproblem; `bounded`: the step keeps the control bounds (box variants).
  // `within_pieces`: a kinked step stays on the pieces of phi that touch u (SolverOptions::
  // steps_within_pieces), and with `one_sided` on the side of a breakpoint it moves to
  // (one_sided_breakpoints).
  template <class Stage>
  void setStage(const Stage& stage, bool bounded, bool within_pieces, bool one_sided = false) {
    kind_ = stage.subproblem;
    bounded_ = bounded;
    within_pieces_ = within_pieces;
    one_sided_ = one_sided;
    phi_ = stage.phi;
    groups_ = stage.groups;
  }

  // k and K (and the exact loss's slope and change) at control u. False when the free block
  // is not positive definite.
  bool solve(const Control& u, const Control& lower, const Control& upper, Knot& d) {
    if (kind_ == StepSubproblemKind::Newton) return newtonWhole(d);
    if (!step(u, lower, upper, d)) return false;
    gains<0, NDX>(d);
    return true;
  }

  // solve() in two parts: k (and the exact loss's slope and change), keeping the factor...
  bool step(const Control& u, const Control& lower, const Control& upper, Knot& d) {
    switch (kind_) {
      case StepSubproblemKind::Newton: return newtonStep(d);
      case StepSubproblemKind::Box: {
        const auto& qp = box_qp_.solve(d.Quu, d.Qu, lower - u, upper - u, d.k);
        if (!qp.ok()) return false;
        d.k = qp.x;
        last_qp_ = &qp;
        return true;
      }
      case StepSubproblemKind::Kinked:
        if (!within_pieces_) return exactLoss(u, lower, upper, kinked_qp_, phi_, d);
        pieceBox(u, lower, upper, d);
        if (!exactLoss(u, d.step_lower, d.step_upper, kinked_qp_, phi_, d, true)) return false;
        if (one_sided_) sideOfBreakpoint(u, d);
        return true;
      case StepSubproblemKind::Group: return exactLoss(u, lower, upper, group_qp_, groups_, d);
    }
    return false;
  }

  // ... then columns [Begin, Begin + Count) of K from it. A column of K depends on that column
  // of Qux alone, so any split of the columns gives the same bits (solve() too), and two
  // threads may compute two disjoint ranges of one knot at once (the large-state backward pass
  // does).
  template <int Begin, int Count>
  void gains(Knot& d) {
    if (kind_ == StepSubproblemKind::Newton)
      newtonGains<Begin, Count>(d);
    else
      freeControlGains<Begin, Count>(*last_qp_, d);
  }

 private:
  // k = -Quu^-1 Qu; the factor stays for newtonGains.
  bool newtonStep(Knot& d) {
    llt_.compute(d.Quu);
    if (llt_.info() != Eigen::Success) return false;
    rhs_.col(0) = d.Qu;
    choleskySolveInPlace(llt_.matrixLLT(), NU, rhs_, 0, 1);
    d.k = -rhs_.col(0);
    return true;
  }
  // K = -Quu^-1 Qux on columns [Begin, Begin + Count).
  template <int Begin, int Count>
  void newtonGains(Knot& d) {
    auto& rhs = gainColumns<Begin, Count>();
    rhs = d.Qux.template middleCols<Count>(Begin);
    choleskySolveInPlace(llt_.matrixLLT(), NU, rhs);
    d.K.template middleCols<Count>(Begin) = -rhs;
  }
  // k and K in one solve of [Qu Qux] (fewer passes for a small state; the same bits).
  bool newtonWhole(Knot& d) {
    llt_.compute(d.Quu);
    if (llt_.info() != Eigen::Success) return false;
    rhs_.col(0) = d.Qu;
    rhs_.template rightCols<NDX>() = d.Qux;
    choleskySolveInPlace(llt_.matrixLLT(), NU, rhs_);
    d.k = -rhs_.col(0);
    d.K = -rhs_.template rightCols<NDX>();
    return true;
  }

  // The two QPs that keep a nonsmooth loss exact take the same inputs: the step's box (none
  // when unbounded), the control and the loss.
  template <class QP, class Loss>
  bool exactLoss(const Control& u, const Control& lower, const Control& upper, QP& qp_solver,
                 const Loss& loss, Knot& d, bool boxed = false) {
    const auto& qp = bounded_ || boxed
                         ? qp_solver.solve(d.Quu, d.Qu, lower - u, upper - u, u, loss, d.k)
                         : qp_solver.solve(d.Quu, d.Qu, unbounded_lo_, unbounded_hi_, u, loss, d.k);
    if (!qp.ok()) return false;
    d.k = qp.x;
    d.loss_slope = qp.slope;
    d.loss_change = loss.value(u) - loss.value(u + d.k);
    last_qp_ = &qp;
    return true;
  }

  // The step's box for a kinked loss kept within its pieces: the bounds (where the step keeps
  // them) intersected with the pieces of phi that touch u. Why: the Riccati recursion's
  // quadratic value function holds only while every control stays on the piece its subproblem
  // chose; a later control that the feedback K dx pushes across a breakpoint (into or out of
  // the well, through the kink) makes the model wrong, and the line search then cuts the whole
  // step. Within its pieces a control reaches a breakpoint, is held there (no feedback), and
  // crosses it in the next iteration, where the pieces beyond touch it.
  void pieceBox(const Control& u, const Control& lower, const Control& upper, Knot& d) const {
    for (int i = 0; i < NU; ++i) {
      double lo, hi;
      phi_.touchingPieces(i, u[i], lo, hi);
      d.step_lower[i] = bounded_ ? std::max(lo, lower[i]) : lo;
      d.step_upper[i] = bounded_ ? std::min(hi, upper[i]) : hi;
    }
  }

  // A control on a breakpoint that the step moves off it keeps to the side it moves to: the
  // forward pass's box loses the other side. Why: its gain K is the free block's on the piece
  // the QP chose, where the model's gradient in u_i vanishes, so where the feedback K dx
  // would push it back, holding it on the breakpoint costs only second order; across the
  // breakpoint the slope jumps, and the cost departs from the model at first order (the line
  // search then fails at every step length, however short).
  void sideOfBreakpoint(const Control& u, Knot& d) const {
    for (int i = 0; i < NU; ++i) {
      if (d.k[i] == 0.0 || !phi_.onBreakpoint(i, u[i])) continue;
      if (d.k[i] > 0.0)
        d.step_lower[i] = u[i];
      else
        d.step_upper[i] = u[i];
    }
  }

  // K = -(factor factor^T)^-1 Qux_F on the QP's free controls, 0 on the held ones; columns
  // [Begin, Begin + Count).
  template <int Begin, int Count>
  void freeControlGains(const QPResult<NU>& qp, Knot& d) {
    auto& rhs = gainColumns<Begin, Count>();
    d.K.template middleCols<Count>(Begin).setZero();
    for (int j = 0; j < qp.num_free; ++j)
      rhs.row(j) = d.Qux.row(qp.free_index[j]).template segment<Count>(Begin);
    choleskySolveInPlace(qp.factor, qp.num_free, rhs);
    for (int j = 0; j < qp.num_free; ++j)
      d.K.row(qp.free_index[j]).template segment<Count>(Begin) = -rhs.row(j);
  }

  // The right-hand sides of K's columns [Begin, Begin + Count): all of them, or one of the two
  // halves the large-state backward pass solves on two threads at once. Why a buffer per half:
  // in one row-major buffer the halves meet inside a cache line of every row, which both
  // threads then write at once, hundreds of times a knot (false sharing): Valkyrie's K solves
  // took 1.4-1.7x as long on the second thread as on the first, and more at some hours.
  template <int Begin, int Count>
  auto& gainColumns() {
    if constexpr (Begin == 0 && Count == NDX) {
      return rhsK_;
    } else {
      static_assert(
          (Begin == 0 && Count == NDX / 2) || (Begin == NDX / 2 && Count == NDX - NDX / 2),
          "K's columns are solved whole or in the two halves");
      if constexpr (Begin == 0)
        return rhsFirstHalf_;
      else
        return rhsSecondHalf_;
    }
  }

  StepSubproblemKind kind_ = StepSubproblemKind::Newton;
  bool bounded_ = false;
  bool within_pieces_ = false;
  bool one_sided_ = false;
  KinkedLoss<NU> phi_;
  GroupLoss<NU> groups_;
  Eigen::LLT<Eigen::Matrix<double, NU, NU>> llt_;
  // Row-major: the solves work a row at a time (cholesky_solve.hpp); a single column is a
  // column.
  template <int Columns>
  using RowsContiguous =
      Eigen::Matrix<double, NU, Columns, Columns == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  Eigen::Matrix<double, NU, 1 + NDX, Eigen::RowMajor> rhs_;  // [Qu Qux], solved in place
  RowsContiguous<NDX> rhsK_;                                 // Qux on the free controls
  // ... and its two halves (gainColumns), each on cache lines of its own.
  alignas(64) RowsContiguous<NDX / 2> rhsFirstHalf_;
  alignas(64) RowsContiguous<NDX - NDX / 2> rhsSecondHalf_;
  alignas(64) const QPResult<NU>* last_qp_ = nullptr;  // step()'s QP, for gains()
  BoxQP<NU> box_qp_;
  KinkedQP<NU> kinked_qp_;
  GroupQP<NU> group_qp_;
  const Control unbounded_lo_ = Control::Constant(-INFINITY);
  const Control unbounded_hi_ = Control::Constant(INFINITY);
};

}  // namespace jetddp
