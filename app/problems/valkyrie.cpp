// --problem valkyrie: the paper's experiment C (problems/valkyrie_reach.hpp) on the shipped
// robot (data/valkyrie) or any 38-coordinate URDF, with the reach report in the summary.
#include "app/run_solver.hpp"
#include "problems/tree_reach_report.hpp"
#include "problems/valkyrie_reach.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

SummaryExtras treeReachExtras(
    const ValkyrieProblem& problem,
    const Trajectory<2 * kValkyrieCoordinates, kValkyrieCoordinates>& traj) {
  const TreeReachReport r = treeReachReport(problem, traj);
  SummaryExtras extras;
  extras.numbers = {{"active_joints", {static_cast<double>(r.active_joints.size())}},
                    {"palm_error", {r.reach_error}},
                    {"feet_drift_m", r.hold_drift},
                    {"feet_rotation_drift", r.hold_rotation_drift},
                    {"joint_limit_violation", {r.joint_limit_violation}},
                    {"max_joint_speed", {r.max_speed}}};
  extras.names = {{"active_joint_names", r.active_joints},
                  {"hold_links", r.hold_links},
                  {"coordinate_names", r.coordinate_names}};
  // The reach is the task: the palm's distance from its target, not the whole state's.
  extras.task_measure = "palm error (m)";
  extras.task_error = r.reach_error;
  return extras;
}

ProblemEntry valkyrieEntry() {
  ProblemEntry e;
  e.name = "valkyrie";
  e.max_knots = 5000;  // 76 states: about 0.5 MB of derivative blocks per knot
  e.description = "38-DoF humanoid reach, 21 knots (the paper's experiment C)";
  e.task_tolerance = 0.01;  // reached: the palm within 1 cm of its target
  e.default_loss = LossKind::L2;
  e.integrator_choice = false;
  e.flags = {
      {"--urdf", "PATH", "the robot (default: the shipped data/valkyrie/valkyrie.urdf)", ""},
      {"--srdf", "PATH", "SRDF with the joint group (default: the URDF's path with .srdf)", ""},
      {"--group", "G", "SRDF group giving floating base and joint order", "whole_body"},
      {"--target", "X,Y,Z", "right palm target in m", "0.5,0.2,0.9"},
      {"--hard-joint-limits", "",
       "the URDF's joint limits as constraints (the augmented Lagrangian around the chosen "
       "solver) instead of the soft penalty",
       ""}};
  e.defaults = [](LossKind loss) {
    const TreeReachSettings s = valkyrieReachSettings(loss);
    return defaultsOf(s, valkyrieReachSolverOptions(), {-s.control_limit}, {s.control_limit},
                      Integrator::ExplicitEuler);
  };
  e.prepare = [](const ArgParser& args, const RunSettings& run) {
    TreeReachSettings s = valkyrieReachSettings(run.control.loss);
    takeRunSettings(s, run);
    s.hard_joint_limits = args.has("--hard-joint-limits");
    const std::vector<double> target = args.numbers("--target", {});
    if (!target.empty()) {
      if (target.size() != 3)
        throw UsageError(concat("--target needs 3 values (x,y,z in m), got ", target.size()));
      s.target = {target[0], target[1], target[2]};
    }
    const std::string urdf = args.has("--urdf") ? args.value("--urdf", "") : defaultValkyrieUrdf();
    const auto tree =
        loadValkyrie(urdf, args.value("--srdf", ""), args.value("--group", "whole_body"));
    Scene scene = kinematicTreeScene(*tree, 0);
    scene.title = "valkyrie";
    scene.addMarker(-1, s.target, 0.035, "#2ca02c", s.reach_link + " target");
    return withScene<ValkyrieProblem>(
        preparedProblem(makeTreeReach<kValkyrieCoordinates>(tree, s),
                        treeReachStart<kValkyrieCoordinates>(s), run, treeReachExtras),
        scene);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(valkyrieEntry)
}  // namespace jetddp
