// Sparse joint selection on a kinematic tree: the shipped test robot (models/robots/) reaches
// with its hand while its foot stays put, once with an L2 control cost and once with
// PseudoHuber. L2 spreads the motion over every coordinate that helps; PseudoHuber picks the
// one joint the task needs (the shoulder). The same code runs Valkyrie with
// makeTreeReach<38> and valkyrieReachSettings() (or `jetddp solve --problem valkyrie`).
//
//   build/examples/kinematic_tree_reach [robot.urdf robot.srdf]
// Exits 1 if a run misses the target by more than 1 cm or PseudoHuber moves as many joints.
#include <cmath>
#include <iostream>

#include "models/kinematic_tree_urdf.hpp"
#include "problems/tree_reach_report.hpp"
#include "solvers/ddp_solver.hpp"

using namespace jetddp;

namespace {

constexpr int NQ = 10;  // floating base + waist, lift, shoulder, wrist

TreeReachReport solve(const std::shared_ptr<const KinematicTree>& tree, const TreeReachSettings& s) {
  const TreeReachProblem<NQ> problem = makeTreeReach<NQ>(tree, s);
  SolverOptions options;
  options.kind = SolverKind::BoxFddp;
  options.max_iterations = 500;
  options.gradient_tolerance = 1e-4;
  options.reg_init = 1e-3;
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
  const std::string dir = JETDDP_ROBOTS_DIR;
  const std::string urdf = argc > 2 ? argv[1] : dir + "/branch_robot.urdf";
  const std::string srdf = argc > 2 ? argv[2] : dir + "/branch_robot.srdf";
  try {
    const auto tree = std::make_shared<const KinematicTree>(loadKinematicTree(urdf, srdf, "whole_body"));
    TreeReachSettings s;
    s.start = {0, 0, 0.5, 0, 0, 0, 0.3, 0, 0, 0.1};  // base, shoulder, wrist, waist, lift
    s.reach_link = "hand";
    s.target = {0.5 * std::cos(0.8), -0.2, 1.3 - 0.5 * std::sin(0.8)};  // shoulder at 0.8 rad
    s.hold_links = {"foot"};
    s.hold_weight = 1e4;
    s.control.loss = LossKind::L2;
    s.control.lambda = {1.0};
    const TreeReachReport l2 = solve(tree, s);
    s.control.loss = LossKind::PseudoHuber;
    s.control.lambda = {1000.0};
    s.control_limit = 10.0;
    const TreeReachReport sparse = solve(tree, s);
    const bool ok = l2.reach_error < 0.01 && sparse.reach_error < 0.01 &&
                    sparse.active_joints.size() < l2.active_joints.size();
    return ok ? 0 : 1;
  } catch (const InvalidInput& e) {
    std::cerr << "kinematic_tree_reach: " << e.what() << "\n";
    return 2;
  }
}
