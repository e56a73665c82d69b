// Helpers of the tests that compare two solves bit for bit (thread_count_test.cpp,
// side_by_side_trials_test.cpp): bitwise equality of trajectories, and a solve from the
// problem's rollout or from states that leave gaps.
//
//   SolverResult r;
//   const auto traj = solveForBits(problem, options, /*gaps=*/true, r);
//   EXPECT_TRUE(bitwiseEqual(traj.U, other.U));
#pragma once

#include <cstring>

#include "solvers/ddp_solver.hpp"

namespace jetddp {

// Whether two lists of vectors hold the same doubles, bit for bit.
template <class Vectors>
bool bitwiseEqual(const Vectors& a, const Vectors& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].data(), b[i].data(), sizeof(double) * a[i].size()) != 0) return false;
  return true;
}

// Solves `problem`; with `gaps`, from states off the rollout (FDDP keeps the gaps open, so
// the per-knot gaps and the line search's gap terms are exercised).
template <class Model>
Trajectory<ModelTraits<Model>::NX, ModelTraits<Model>::NU> solveForBits(
    const ShootingProblem<Model>& problem, const SolverOptions& options, bool gaps,
    SolverResult& result) {
  DdpSolver<Model> solver(problem, options);
  if (gaps) {
    Trajectory<ModelTraits<Model>::NX, ModelTraits<Model>::NU> guess(problem.knots);
    for (int t = 0; t < problem.knots; ++t)
      guess.X[t] = problem.x0 + 0.01 * t * StateOf<Model>::Ones() / problem.knots;
    result = solver.solve(guess, true);
  } else {
    result = solver.solve();
  }
  return solver.solution();
}

}  // namespace jetddp
