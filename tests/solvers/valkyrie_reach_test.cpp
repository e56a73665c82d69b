// Experiment C (docs/problems.md, section 6): Valkyrie reaching with L2 and PseudoHuber control
// costs (the shipped data/valkyrie model), and the same problem on the shipped test robot.
#include "problems/valkyrie_reach.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "problems/branch_robot_reach.hpp"
#include "problems/tree_reach_report.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

const std::string kValkyrie = std::string(JETDDP_TEST_DATA_DIR) + "/valkyrie/valkyrie.urdf";

struct ReachRun {
  SolverResult result;
  TreeReachReport report;
};

template <int NQ>
ReachRun solveReach(const std::shared_ptr<const KinematicTree>& tree, const TreeReachSettings& s) {
  const TreeReachProblem<NQ> problem = makeTreeReach<NQ>(tree, s);
  SolverOptions o =
      tightOptions();  // the paper's: BoxFDDP, up to 500 iterations, gradient tol 1e-4, reg 1e-3
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 500;
  o.gradient_tolerance = 1e-4;
  o.reg_init = 1e-3;
  DdpSolver<JointSpaceDoubleIntegrator<NQ>> solver(problem, o);
  ReachRun run;
  run.result = solver.solve();
  run.report = treeReachReport(problem, solver.solution());
  return run;
}

std::string names(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& n : v) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(ValkyrieReach, L2ReachesWithFeetHeldAndPseudoHuberMovesFarFewerJoints) {
  const auto tree = loadValkyrie(kValkyrie, "");
  const ReachRun l2 = solveReach<38>(tree, valkyrieReachSettings(LossKind::L2));
  const ReachRun ph = solveReach<38>(tree, valkyrieReachSettings(LossKind::PseudoHuber));
  for (const ReachRun* run : {&l2, &ph}) {
    EXPECT_EQ(run->result.status, SolverStatus::Converged) << run->result.message;
    EXPECT_LT(run->report.reach_error, 0.01);
    EXPECT_EQ(run->report.joint_limit_violation, 0.0);
    ASSERT_EQ(run->report.hold_drift.size(), 2u);
    EXPECT_LT(run->report.hold_rotation_drift[0], 1e-3);
    EXPECT_LT(run->report.hold_rotation_drift[1], 1e-3);
  }
  // L2 (R = 1e-3 I, weight 1000) leaves the right foot 1.2 mm off at worst: the paper's
  // weights trade that drift against acceleration cost (1e-3 I alone gives 0.1 mm).
  EXPECT_LT(std::max(l2.report.hold_drift[0], l2.report.hold_drift[1]), 1.5e-3);
  EXPECT_LT(std::max(ph.report.hold_drift[0], ph.report.hold_drift[1]), 1e-3);
  std::cout << "L2: " << l2.report.active_joints.size() << " active joints ("
            << names(l2.report.active_joints) << "), palm error " << l2.report.reach_error << " m, "
            << l2.result.iterations << " iterations\n"
            << "PseudoHuber: " << ph.report.active_joints.size() << " active joints ("
            << names(ph.report.active_joints) << "), palm error " << ph.report.reach_error << " m, "
            << ph.result.iterations << " iterations\n";
  EXPECT_GE(l2.report.active_joints.size(), 20u);  // the paper: about 25
  EXPECT_LE(2 * ph.report.active_joints.size(), l2.report.active_joints.size());
  // The task needs the right shoulder.
  const auto& active = ph.report.active_joints;
  EXPECT_NE(std::find(active.begin(), active.end(), "rightShoulderPitch"), active.end());
}

// The shipped robot reaching with its hand while its foot stays put: the sparse loss moves
// fewer coordinates than L2.
TEST(TreeReach, ShippedRobotReachesWithFewerJointsUnderPseudoHuber) {
  const auto tree = loadBranchRobot(std::string(JETDDP_TEST_DATA_DIR) + "/robots");
  const ReachRun l2 = solveReach<10>(tree, branchRobotReachSettings(LossKind::L2));
  const ReachRun ph = solveReach<10>(tree, branchRobotReachSettings(LossKind::PseudoHuber));
  for (const ReachRun* run : {&l2, &ph}) {
    EXPECT_EQ(run->result.status, SolverStatus::Converged) << run->result.message;
    EXPECT_LT(run->report.reach_error, 0.01);
    EXPECT_LT(run->report.hold_drift[0], 1e-3);
    EXPECT_EQ(run->report.joint_limit_violation, 0.0);
  }
  std::cout << "test robot L2: " << names(l2.report.active_joints) << "\n"
            << "test robot PseudoHuber: " << names(ph.report.active_joints) << "\n";
  EXPECT_LT(ph.report.active_joints.size(), l2.report.active_joints.size());
  EXPECT_NE(std::find(ph.report.active_joints.begin(), ph.report.active_joints.end(), "shoulder"),
            ph.report.active_joints.end());
}

}  // namespace
}  // namespace jetddp
