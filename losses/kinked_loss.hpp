// The part of a control cost that the solvers treat exactly instead of by its Taylor model:
// a separable, convex, piecewise-quadratic loss with one kink (L1) or a narrow quadratic well
// (SmoothL1, Huber), per control i:
//
//   phi(u) = sum_i s_i h(u_i - z_i; b_i),    s_i >= 0 (slope), b_i >= 0 (width), z_i (centre)
//   h(y; 0) = |y|                                                            (L1)
//   h(y; b) = y^2 / (2 b)  for |y| <= b,   |y| - b / 2  else                 (SmoothL1 shape)
//
// So  lambda L1 = (s = lambda, b = 0),  lambda SmoothL1(beta) = (lambda, beta),
//     lambda Huber(beta) = (lambda beta, beta)   (Huber = beta SmoothL1).
// On each piece h is exactly quadratic: phi_i'(u) = a (u - z) + c with
//   y < -b: a = 0, c = -s;   |y| <= b (b > 0): a = s / b, c = 0;   y > b: a = 0, c = s.
// At y = 0 with b = 0 the slope jumps from -s to s (the kink that makes exact zeros); with
// b > 0 the slope is continuous and only the curvature jumps at y = -b and y = b.
// Why keep it exact: its second-order Taylor model is either flat (zero curvature outside
// the well: DDP's step overshoots the kink and the line search cuts it down) or far too
// steep (s / b inside), which is what made the sparse solves take hundreds of iterations.
// solvers/kinked_qp.hpp minimises a quadratic plus phi exactly.
//
//   jetddp::KinkedLoss<2> phi;  phi.slope << 0.25, 0.25;  // width, centre zero: L1
//   double v = phi.value(u);
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace jetddp {

// The distance from 0 of a coordinate's subdifferential [left, right] (its one-sided slopes;
// -inf / +inf where a bound blocks that direction): the stationarity residual of one control,
// 0 where the interval holds 0 (at an L1 kink while |g| <= the slope, or at a bound the
// gradient pushes against).
inline double subgradientResidual(double left, double right) {
  return right < 0.0 ? -right : (left > 0.0 ? left : 0.0);
}

// phi(u) = sum_i s_i h(u_i - z_i; b_i) over N controls (the file header has h and its pieces).
template <int N>
struct KinkedLoss {
  using Vec = Eigen::Matrix<double, N, 1>;  // one value per control
  Vec slope = Vec::Zero();                  // s_i >= 0 (0: no loss on control i)
  Vec width = Vec::Zero();                  // b_i >= 0 (0: the L1 kink)
  Vec center = Vec::Zero();                 // z_i, the control that costs nothing

  // One piece of h around a point: phi_i' = curvature * (u - z) + offset on [lower, upper]
  // (in y = u - z coordinates).
  struct Piece {
    double curvature;  // a
    double offset;     // c
    double lower;      // where the piece starts (y)
    double upper;      // ... and ends
  };

  // phi(u).
  double value(const Vec& u) const {
    double sum = 0.0;
    for (int i = 0; i < N; ++i) sum += value(i, u[i] - center[i]);
    return sum;
  }
  // s_i h(y; b_i), y = u_i - z_i.
  double value(int i, double y) const {
    const double s = slope[i], b = width[i], a = std::abs(y);
    if (s == 0.0) return 0.0;
    return a < b ? s * y * y / (2.0 * b) : s * (a - 0.5 * b);  // a < b: never 0 / 0
  }
  // The one-sided slopes of phi_i at y (equal except at the L1 kink).
  double slopeLeft(int i, double y) const {
    const double s = slope[i], b = width[i];
    if (y <= -b) return -s;
    return y > b ? s : s * y / b;  // b > 0 here
  }
  // The right-sided slope of phi_i at y.
  double slopeRight(int i, double y) const {
    const double s = slope[i], b = width[i];
    if (y >= b) return s;
    return y < -b ? -s : s * y / b;
  }
  // The piece that contains y, or starts at y and goes right (to_right) / left.
  Piece piece(int i, double y, bool to_right) const {
    const double s = slope[i], b = width[i];
    if (s == 0.0) return {0.0, 0.0, -INFINITY, INFINITY};  // no loss on this control
    const bool below = to_right ? y < -b : y <= -b;
    const bool above = to_right ? y >= b : y > b;
    if (below) return {0.0, -s, -INFINITY, -b};
    if (above) return {0.0, s, b, INFINITY};
    return {s / b, 0.0, -b, b};  // only reached with b > 0
  }
  // The interval [lower, upper] of u_i that the pieces touching u_i span: the closure of the
  // piece that contains u_i, or of the two that meet where u_i sits on a breakpoint (the kink,
  // or z - b and z + b). No loss on the control: the whole line.
  // Why in u, not in y = u - z: a control held on a breakpoint is set to exactly z + b (these
  // bounds), and (z + b) - z need not be b in floating point when z != 0 (a quadrotor's hover
  // thrust): compared in y, a control on the outer breakpoint could read as inside the well,
  // get the well alone as its box, and be held on the breakpoint for ever.
  void touchingPieces(int i, double u, double& lower, double& upper) const {
    lower = -INFINITY;
    upper = INFINITY;
    if (slope[i] == 0.0) return;
    const double z = center[i], b = width[i];
    // The breakpoints in u: z (b == 0), or z - b and z + b.
    const double left = b > 0.0 ? z - b : z, right = b > 0.0 ? z + b : z;
    if (u > right)
      lower = right;
    else if (u > left)
      lower = left;
    if (u < left)
      upper = left;
    else if (u < right)
      upper = right;
  }
  // Whether u_i sits on a breakpoint of control i's loss (the kink, or z - b or z + b).
  bool onBreakpoint(int i, double u) const {
    if (slope[i] == 0.0) return false;
    const double z = center[i], b = width[i];
    return b > 0.0 ? u == z - b || u == z + b : u == z;
  }
  // Some control has a loss.
  bool any() const { return (slope.array() > 0.0).any(); }
};

}  // namespace jetddp
