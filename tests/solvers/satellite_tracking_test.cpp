// The full 1400-knot satellite tracking solve of the paper (docs/problems.md, section 5) with
// BoxFDDP.
#include "problems/satellite_tracking.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "losses/sparsity.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

struct SatelliteRun {
  SolverResult result;
  Trajectory<13, kSatelliteThrusters> traj;
  std::vector<RigidBodyState> refs;
};

SatelliteRun solveSatellite(LossKind loss) {
  SatelliteTrackingSettings s;
  s.control.loss = loss;
  SatelliteRun run;
  const SatelliteProblem problem = makeSatelliteTracking(s, &run.refs);
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 200;
  o.reg_init = 10.0;
  o.gradient_tolerance = 1e-5;
  o.cost_tolerance = 1e-5;
  DdpSolver<SatelliteModel> solver(problem, o);
  run.result = solver.solve();
  run.traj = solver.solution();
  return run;
}

TEST(SatelliteTracking, HuberTracksEveryStageWithSparseBangBangThrust) {
  const SatelliteRun huber = solveSatellite(LossKind::Huber);
  EXPECT_EQ(huber.result.status, SolverStatus::Converged) << huber.result.message;
  for (const auto& u : huber.traj.U) {
    EXPECT_GE(u.minCoeff(), 0.0);
    EXPECT_LE(u.head<2>().maxCoeff(), 200.0);
    EXPECT_LE(u.tail<16>().maxCoeff(), 50.0);
  }
  for (int end = 349; end < 1400; end += 350) {
    const auto d = RigidBodyStateSpace::difference(huber.refs[end], huber.traj.X[end]);
    EXPECT_LT(d.head<3>().norm(), 0.1) << "position at knot " << end;
    EXPECT_LT(d.segment<3>(3).norm(), 0.05) << "orientation at knot " << end;
  }
  EXPECT_NEAR(huber.traj.X.back().segment<4>(3).norm(), 1.0, 1e-12);
  const std::size_t total = huber.traj.U.size() * kSatelliteThrusters;
  const std::size_t zeros = countSmallControls(huber.traj.U, 1e-3);
  EXPECT_GT(zeros, total / 2) << "most thruster-knots should be zero";
  // Bang-bang: the main thrusters reach their limit.
  double peak = 0.0;
  for (const auto& u : huber.traj.U) peak = std::max(peak, u.head<2>().maxCoeff());
  EXPECT_GT(peak, 199.0);

  const SatelliteRun l2 = solveSatellite(LossKind::L2);
  const std::size_t l2_zeros = countSmallControls(l2.traj.U, 1e-3);
  std::cout << "[ info     ] satellite huber: " << huber.result.iterations << " iterations, "
            << huber.result.wall_time_s << " s, " << zeros << " of " << total
            << " thruster-knots below 1e-3; l2: " << l2_zeros << "\n";
  EXPECT_LT(l2_zeros, zeros);
}

TEST(SatelliteTracking, FullDdpIsRefusedWithAReason) {
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ddp;
  try {
    DdpSolver<SatelliteModel> solver(makeSatelliteTracking(), o);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("use ilqr, fddp, boxddp or boxfddp"), std::string::npos);
  }
}

}  // namespace
}  // namespace jetddp
