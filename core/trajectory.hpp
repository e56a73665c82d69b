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

template <int NX, int NU>
struct Trajectory {
  using State = Eigen::Matrix<double, NX, 1>;
  using Control = Eigen::Matrix<double, NU, 1>;

  Trajectory() = default;
  explicit Trajectory(int knots)
      : X(static_cast<std::size_t>(knots), State::Zero()),
        U(static_cast<std::size_t>(knots > 0 ? knots - 1 : 0), Control::Zero()) {}

  int knots() const { return static_cast<int>(X.size()); }

  std::vector<State> X;
  std::vector<Control> U;
};

}  // namespace jetddp
