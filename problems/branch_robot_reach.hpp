// The shipped test robot (data/robots/branch_robot.{urdf,srdf}) reaching with its hand while
// its foot, fixed to the floating base, holds its pose: the tree-reach problem small enough for
// unit tests and demos.
//
//   10 coordinates: floating base (6), shoulder, wrist, waist, lift (SRDF whole_body order)
//   start q0 = [0 0 0.5 0 0 0, 0.3, 0, 0, 0.1]; the hand's target is where the shoulder alone
//   puts it at 0.8 rad: (0.5 cos 0.8, -0.2, 1.3 - 0.5 sin 0.8); foot hold weight 1e4.
//   L2: lambda 1, |u| <= 50; sparse losses: lambda 1000 (beta 1e-3), |u| <= 10.
//
//   auto tree = jetddp::loadBranchRobot();
//   auto problem = jetddp::makeTreeReach<jetddp::kBranchRobotCoordinates>(
//       tree, jetddp::branchRobotReachSettings(jetddp::LossKind::PseudoHuber));
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "core/data_files.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "problems/tree_reach.hpp"

namespace jetddp {

constexpr int kBranchRobotCoordinates =
    10;  // the branch robot's joints (data/robots/branch_robot.urdf)

// `dir` holds branch_robot.urdf and branch_robot.srdf (default: robots/ of JetDDP's data,
// core/data_files.hpp).
inline std::shared_ptr<const KinematicTree> loadBranchRobot(const std::string& dir = "") {
  const std::string urdf =
      dir.empty() ? findDataFile("robots/branch_robot.urdf") : dir + "/branch_robot.urdf";
  const std::string srdf = urdf.substr(0, urdf.size() - 5) + ".srdf";
  return std::make_shared<const KinematicTree>(loadKinematicTree(urdf, srdf, "whole_body"));
}

// Its reach: the hand to a point beside it with the foot held, `loss` on the accelerations.
inline TreeReachSettings branchRobotReachSettings(LossKind loss) {
  TreeReachSettings s;
  s.start = {0, 0, 0.5, 0, 0, 0, 0.3, 0, 0, 0.1};
  s.reach_link = "hand";
  s.target = {0.5 * std::cos(0.8), -0.2, 1.3 - 0.5 * std::sin(0.8)};
  s.hold_links = {"foot"};
  s.hold_weight = 1e4;  // the foot is the base here: hold it firmly
  s.control.loss = loss;
  s.control.lambda = {loss == LossKind::L2 ? 1.0 : 1000.0};
  s.control_limit = loss == LossKind::L2 ? 50.0 : 10.0;
  return s;
}

}  // namespace jetddp
