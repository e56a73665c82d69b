// Experiment C of the paper: the Valkyrie humanoid reaching forward (docs/problems.md, section 6).
//
//   38 coordinates: floating base (x y z roll pitch yaw at `pelvis`) + 32 revolute joints in
//   the SRDF group `whole_body` order; T = 20 intervals (21 knots), dt = 0.1 s; start = goal
//   posture below with zero velocities; right palm (`rightPalm`) to [0.5, 0.2, 0.9] at the
//   last knot (w 1e3); `leftFoot`, `rightFoot` held at their start pose on every knot (w 1e3);
//   joint limits shrunk by 1% (w 1e3); terminal velocity (w 1e3).
//   Control cost: L2 run R = 1e-3 I with weight 1000, i.e. lambda = 1 on u^2, |u| <= 50;
//   sparse runs (PseudoHuber beta 1e-3, lambda 1000, R = 0), |u| <= 10.
//
//   auto tree = jetddp::loadValkyrie(jetddp::defaultValkyrieUrdf(), "", "whole_body");  // shipped
//   auto problem = jetddp::makeTreeReach<38>(tree, jetddp::valkyrieReachSettings(LossKind::L2));
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/data_files.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "problems/tree_reach.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

constexpr int kValkyrieCoordinates = 38;  // the floating base's 6 and 32 joints
using ValkyrieProblem = TreeReachProblem<kValkyrieCoordinates>;  // its reach

// The paper's start posture q0 (standing, arms down), in the tree's coordinate order.
inline std::vector<double> valkyrieStartPosture() {
  // clang-format off: one body part per line
  return {0,
          0,
          1.025,
          0,
          0,
          0,  // floating base
          0,
          0,
          -0.49,
          1.205,
          -0.71,
          0,  // left leg
          0,
          0,
          -0.49,
          1.205,
          -0.71,
          0,  // right leg
          0,
          0,
          0,  // torso
          0.300196631343,
          -1.25,
          0,
          -0.785398163397,
          1.571,
          0,
          0,  // left arm
          0,
          0,
          0,  // neck
          0.300196631343,
          1.25,
          0,
          0.785398163397,
          1.571,
          0,
          0};  // right arm
  // clang-format on
}

// The control weight of each loss in the Valkyrie runs: the paper's L2 (1e-3 x 1000) and
// PseudoHuber (1000) values; every unit-well loss (Huber, log-cosh) the same as PseudoHuber,
// the unit-slope ones (SmoothL1, L1, the elastic net) the same effective L1 weight (lambda beta).
inline double valkyrieDefaultLambda(LossKind loss) {
  return loss.scale() == LossScale::UnitWell ? 1000.0 : 1.0;
}

// The paper's reach: the right palm to (0.5, 0.2, 0.9) m, both feet held, `loss` on the
// joint accelerations (beta 1e-3, its default lambda; |qdd| <= 50, 10 for the sparse losses).
inline TreeReachSettings valkyrieReachSettings(LossKind loss = LossKind::L2) {
  TreeReachSettings s;
  s.start = valkyrieStartPosture();
  s.reach_link = "rightPalm";
  s.target = {0.5, 0.2, 0.9};
  s.hold_links = {"leftFoot", "rightFoot"};
  s.control.loss = loss;
  s.control.beta = {1e-3};
  s.control.lambda = {valkyrieDefaultLambda(loss)};
  s.control_limit = loss == LossKind::L2 ? 50.0 : 10.0;
  return s;
}

// The paper's solver settings (docs/problems.md, section 6): BoxFDDP, up to 500 iterations,
// gradient tolerance 1e-4, regularisation 1e-3.
inline SolverOptions valkyrieReachSolverOptions() {
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 500;
  o.gradient_tolerance = 1e-4;
  o.cost_tolerance = 1e-6;
  o.reg_init = 1e-3;
  return o;
}

// The shipped robot: valkyrie/valkyrie.urdf (with valkyrie.srdf beside it) of JetDDP's data
// (core/data_files.hpp: $JETDDP_DATA_DIR, the install prefix or the source tree, whatever the
// working directory). InvalidInput listing the places tried when it is nowhere.
inline std::string defaultValkyrieUrdf() { return findDataFile("valkyrie/valkyrie.urdf"); }

// The robot: with an SRDF (default: the URDF's path with .srdf, when it exists) its `group`
// gives the floating base and the joint order; without one, a floating base at the URDF's
// root and the URDF's joint order.
inline std::shared_ptr<const KinematicTree> loadValkyrie(const std::string& urdf, std::string srdf,
                                                         const std::string& group = "whole_body") {
  require(!urdf.empty(), "valkyrie: no URDF given (the shipped one: defaultValkyrieUrdf())");
  if (srdf.empty()) {
    const std::filesystem::path guess = std::filesystem::path(urdf).replace_extension(".srdf");
    if (std::filesystem::exists(guess)) srdf = guess.string();
  }
  std::shared_ptr<const KinematicTree> tree;
  if (srdf.empty()) {
    KinematicTreeOptions options;
    options.floating_base_link = "pelvis";
    options.floating_base_name = "world_joint";
    tree = std::make_shared<const KinematicTree>(loadKinematicTree(urdf, options));
  } else {
    tree = std::make_shared<const KinematicTree>(loadKinematicTree(urdf, srdf, group));
  }
  require(tree->coordinates() == kValkyrieCoordinates, "valkyrie: ", urdf, " has ",
          tree->coordinates(), " generalised coordinates, expected ", kValkyrieCoordinates,
          " (6 floating base + 32 joints)");
  return tree;
}

}  // namespace jetddp
