// Sparse joint selection on a kinematic tree: the shipped test robot (data/robots/) reaches
// with its hand while its foot stays put, once with an L2 control cost and once with
// PseudoHuber. L2 spreads the motion over every coordinate that helps; PseudoHuber picks the
// one joint the task needs (the shoulder). The same code runs Valkyrie with
// makeTreeReach<38> and valkyrieReachSettings() (or `jetddp solve --problem valkyrie`).
//
//   build/examples/kinematic_tree_reach [robot.urdf robot.srdf]
// Exits 1 if a run misses the target by more than 1 cm or PseudoHuber moves as many joints.
#include <iostream>

#include "models/kinematic_tree_urdf.hpp"
#include "problems/branch_robot_reach.hpp"
#include "problems/tree_reach_report.hpp"
#include "solvers/ddp_solver.hpp"

using namespace jetddp;

namespace {

constexpr int NQ = kBranchRobotCoordinates;  // floating base + shoulder, wrist, waist, lift

TreeReachReport solve(const std::shared_ptr<const KinematicTree>& tree,
                      const TreeReachSettings& s) {
  const TreeReachProblem<NQ> problem = makeTreeReach<NQ>(tree, s);
  SolverOptions options;
  options.kind = SolverKind::BoxFddp;
  options.max_iterations = 500;
  options.gradient_tolerance = 1e-4;
  options.reg_init = 1e-3;
  options.cost_tolerance = 1e-12;  // stop on the gradient rule only
  DdpSolver<JointSpaceDoubleIntegrator<NQ>> solver(problem, options);
  const SolverResult result = solver.solve();
  const TreeReachReport report = treeReachReport(problem, solver.solution());
  std::cout << to_string(s.control.loss) << ": " << to_string(result.status) << " after "
            << result.iterations << " iterations, hand " << report.reach_error * 1e3
            << " mm from the target, foot drift " << report.hold_drift[0] * 1e3 << " mm\n  "
            << report.active_joints.size() << " moving coordinates:";
  for (const auto& name : report.active_joints) std::cout << " " << name;
  std::cout << "\n";
  return report;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // The shipped robot (data/robots, found wherever JetDDP is installed), or the given files.
    const auto tree = argc > 2 ? std::make_shared<const KinematicTree>(
                                     loadKinematicTree(argv[1], argv[2], "whole_body"))
                               : loadBranchRobot();
    // Start, target (where the shoulder alone at 0.8 rad puts the hand), foot hold and the
    // per-loss weights and limits: problems/branch_robot_reach.hpp.
    const TreeReachReport l2 = solve(tree, branchRobotReachSettings(LossKind::L2));
    const TreeReachReport sparse = solve(tree, branchRobotReachSettings(LossKind::PseudoHuber));
    const bool ok = l2.reach_error < 0.01 && sparse.reach_error < 0.01 &&
                    sparse.active_joints.size() < l2.active_joints.size();
    return ok ? 0 : 1;
  } catch (const InvalidInput& e) {
    std::cerr << "kinematic_tree_reach: " << e.what() << "\n";
    return 2;
  }
}
