// A state-control trajectory: X = (x_0 .. x_{N-1}) at the N knots, U = (u_0 .. u_{N-2}).
//
// Sizes: X.size() == N, U.size() == N - 1; each x has NX coordinates, each u NU.
//
//   jetddp::Trajectory<4, 1> traj(200);      // 200 knots, zero states and controls
//   traj.U[0] << 3.0;
#pragma once

#include <Eigen/Core>
#include <vector>

namespace jetddp {

// States x_0 .. x_{N-1} and controls u_0 .. u_{N-2}.
template <int NX, int NU>
struct Trajectory {
  // x (NX).
  using State = Eigen::Matrix<double, NX, 1>;
  // u (NU).
  using Control = Eigen::Matrix<double, NU, 1>;

  Trajectory() = default;
  // N = knots states and N - 1 controls, zero.
  explicit Trajectory(int knots)
      : X(static_cast<std::size_t>(knots), State::Zero()),
        U(static_cast<std::size_t>(knots > 0 ? knots - 1 : 0), Control::Zero()) {}

  // N.
  int knots() const { return static_cast<int>(X.size()); }

  // The states.
  std::vector<State> X;
  // The controls.
  std::vector<Control> U;
};

}  // namespace jetddp
