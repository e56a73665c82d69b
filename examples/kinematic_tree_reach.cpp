// Sparse joint selection on a kinematic tree: the shipped test robot (data/robots/) reaches
// with its hand while its foot stays put, once with an L2 control cost and once with
// PseudoHuber. L2 spreads the motion over every coordinate that helps; PseudoHuber picks the
// one joint the task needs (the shoulder). The same code runs Valkyrie with
// makeTreeReach<38> and valkyrieReachSettings() (or `jetddp solve --problem valkyrie`).
//
//   build/examples/kinematic_tree_reach [robot.urdf robot.srdf] [OUTDIR]
// With OUTDIR, writes each run's folder (OUTDIR/l2, OUTDIR/pseudohuber) with the tree's scene
// (moving joints lit, the target marked) and view.html.
// Exits 1 if a run misses the target by more than 1 cm or PseudoHuber moves as many joints.
#include <iostream>

#include "io/summarize.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "problems/branch_robot_reach.hpp"
#include "problems/tree_reach_report.hpp"
#include "solvers/ddp_solver.hpp"
#include "view/model_scenes.hpp"
#include "view/view_page.hpp"

using namespace jetddp;

namespace {

constexpr int NQ = kBranchRobotCoordinates;  // floating base + shoulder, wrist, waist, lift

TreeReachReport solve(const std::shared_ptr<const KinematicTree>& tree, const TreeReachSettings& s,
                      const std::string& out) {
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
  if (!out.empty()) {
    RunLabels labels;
    labels.problem = "branch_robot";
    labels.solver = "boxfddp";
    labels.integrator = "euler";
    Scene scene = kinematicTreeScene(*tree, 0);
    scene.addMarker(-1, s.target, 0.03, "#2ca02c", s.reach_link + " target");
    writeRunFolder(out + "/" + to_string(s.control.loss),
                   summarize(problem, result, solver.solution(), treeReachStart<NQ>(s), labels),
                   problem, solver.solution(), result.history, scene);
  }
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
    const std::string out = argc == 2 ? argv[1] : argc > 3 ? argv[3] : "";
    const auto tree = argc > 2 ? std::make_shared<const KinematicTree>(
                                     loadKinematicTree(argv[1], argv[2], "whole_body"))
                               : loadBranchRobot();
    // Start, target (where the shoulder alone at 0.8 rad puts the hand), foot hold and the
    // per-loss weights and limits: problems/branch_robot_reach.hpp.
    const TreeReachReport l2 = solve(tree, branchRobotReachSettings(LossKind::L2), out);
    const TreeReachReport sparse =
        solve(tree, branchRobotReachSettings(LossKind::PseudoHuber), out);
    const bool ok = l2.reach_error < 0.01 && sparse.reach_error < 0.01 &&
                    sparse.active_joints.size() < l2.active_joints.size();
    return ok ? 0 : 1;
  } catch (const InvalidInput& e) {
    std::cerr << "kinematic_tree_reach: " << e.what() << "\n";
    return 2;
  }
}
