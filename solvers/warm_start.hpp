// Initial guesses and warm starts for the DDP family (solvers/ddp_solver.hpp).
//
//   shiftByOneKnot(problem, traj)   the last solution moved one knot ahead for the next control
//                                   cycle: X[t] <- X[t+1], U[t] <- U[t+1], the last control
//                                   held, X[N-1] <- f(X[N-2], U[N-2]); in place, no allocation
//   holdGuess(problem)              x0 at every knot, zero controls (infeasible for FDDP to close)
//   interpolatedGuess(problem, g)   x_t = x0 (+) (t / (N-1)) (g (-) x0) on the state's manifold
//                                   (quaternions slerp-like through the tangent space), zero
//                                   controls
// Single-shooting solvers (ddp, ilqr, boxddp) roll out a guess's controls and ignore its
// states; FDDP and BoxFDDP keep the states (solve(guess, true)) and close the gaps.
//
//   jetddp::Trajectory<4, 1> guess = jetddp::interpolatedGuess(problem, goal);
//   solver.solve(guess, true);
#pragma once

#include "core/shooting_problem.hpp"
#include "core/trajectory.hpp"

namespace jetddp {

// traj one knot on: each knot takes the next one's values, the last state rolled out from the last
// control held.
template <class Problem>
void shiftByOneKnot(const Problem& problem, typename Problem::TrajectoryType& traj) {
  const std::size_t n = traj.X.size();
  if (n < 2) return;
  for (std::size_t t = 0; t + 1 < n; ++t) traj.X[t] = traj.X[t + 1];
  for (std::size_t t = 0; t + 1 < traj.U.size(); ++t) traj.U[t] = traj.U[t + 1];
  traj.X[n - 1] = problem.model.step(traj.X[n - 2], traj.U[n - 2], problem.dt);
}

// x0 at every knot, zero controls.
template <class Problem>
typename Problem::TrajectoryType holdGuess(const Problem& problem) {
  typename Problem::TrajectoryType guess(problem.knots);
  for (auto& x : guess.X) x = problem.x0;
  return guess;
}

// x0 to goal along the manifold, zero controls.
template <class Problem>
typename Problem::TrajectoryType interpolatedGuess(const Problem& problem,
                                                   const typename Problem::State& goal) {
  using Space = typename Problem::StateSpace;
  typename Problem::TrajectoryType guess(problem.knots);
  const auto delta = Space::difference(problem.x0, goal);
  const int last = problem.knots - 1;
  for (int t = 0; t <= last; ++t) {
    const double s = last > 0 ? static_cast<double>(t) / last : 0.0;
    const Eigen::Matrix<double, Problem::NDX, 1> step = s * delta;
    guess.X[t] = Space::integrate(problem.x0, step);
  }
  return guess;
}

}  // namespace jetddp
