// The quadrotor flight (problems/quadrotor_flight.hpp) with every solver: it reaches the hover
// pose, the rotors stay at hover thrust most of the time (the sparse loss on the deviation),
// and the box solvers keep the thrusts within their bounds.
#include "problems/quadrotor_flight.hpp"

#include <gtest/gtest.h>

#include "solvers/ddp_solver.hpp"

namespace jetddp {
namespace {

TEST(QuadrotorFlight, EverySolverReachesThePoseWithSparseRotorCommands) {
  const QuadrotorFlightSettings settings;
  const QuadrotorProblem problem = makeQuadrotorFlight(settings);
  const Eigen::Matrix<double, 13, 1> goal = quadrotorFlightGoal(settings);
  const double hover = settings.model.hoverThrust();
  Trajectory<13, 4> guess(problem.knots);
  for (auto& u : guess.U) u.setConstant(hover);
  for (SolverKind kind : allSolverKinds()) {
    SolverOptions o = quadrotorFlightSolverOptions();
    o.kind = kind;
    o.clamp_controls = !isBoxConstrained(kind);
    DdpSolver<Quadrotor> solver(problem, o);
    const SolverResult r = solver.solve(guess, false);
    EXPECT_EQ(r.status, SolverStatus::Converged) << to_string(kind) << ": " << r.message;
    const auto& traj = solver.solution();
    const auto error = RigidBodyStateSpace::difference(goal, traj.X.back());
    EXPECT_LT(error.head<3>().norm(), 2e-3) << to_string(kind);
    EXPECT_LT(error.segment<3>(3).norm(), 2e-3) << to_string(kind);
    EXPECT_LT(error.tail<6>().norm(), 1e-2) << to_string(kind);
    std::size_t at_hover = 0;
    for (const auto& u : traj.U) {
      for (int i = 0; i < 4; ++i) at_hover += std::abs(u[i] - hover) <= settings.control.beta[0];
      EXPECT_GE(u.minCoeff(), 0.0) << to_string(kind);
      EXPECT_LE(u.maxCoeff(), problem.upper[0] + 1e-12) << to_string(kind);
    }
    EXPECT_GE(at_hover, 0.85 * 4 * traj.U.size()) << to_string(kind);
  }
}

}  // namespace
}  // namespace jetddp
