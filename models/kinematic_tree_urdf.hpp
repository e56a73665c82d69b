// Building a KinematicTree from URDF (urdfdom), optionally ordered by an SRDF group.
//
// Joints: revolute, continuous, prismatic, fixed (floating and planar URDF joints are
// refused: a floating base is the option below). Origins use the joint's quaternion
// directly (urdfdom's getRPY is inaccurate near pitch pi/2). Checked beyond urdfdom: a zero
// axis, revolute/prismatic limits that are not lower < upper, unknown link or joint names,
// a joint order that names fixed joints or misses movable ones. Messages name the file and
// the culprit; urdfdom's own parse error is quoted.
//
//   jetddp::KinematicTree valkyrie = jetddp::loadKinematicTree(
//       "valkyrie_sim.urdf", "valkyrie_sim.srdf", "whole_body");   // 38 coordinates
//   jetddp::KinematicTreeOptions o;  o.floating_base_link = "base";
//   jetddp::KinematicTree robot = jetddp::loadKinematicTree("robot.urdf", o);
#pragma once

#include <string>
#include <vector>

#include "models/kinematic_tree.hpp"

namespace jetddp {

// How a URDF becomes a tree: its floating base and coordinate order.
struct KinematicTreeOptions {
  // "" for a fixed base; otherwise the link carried by a 6-coordinate floating base, which
  // must be the URDF's root link.
  std::string floating_base_link;
  std::string floating_base_name = "floating_base";  // its coordinates: <name>_x .. <name>_yaw
  // Movable joints in coordinate order; empty: the URDF's depth-first order.
  std::vector<std::string> joint_order;
};

// The tree of the URDF at urdf_path; InvalidInput naming the file and the joint or link at fault.
KinematicTree loadKinematicTree(const std::string& urdf_path,
                                const KinematicTreeOptions& options = {});

// The same from URDF text (`source` names it in messages).
KinematicTree parseKinematicTree(const std::string& xml, const std::string& source,
                                 const KinematicTreeOptions& options = {});

// URDF + SRDF group: the group's floating virtual joint (if any) becomes the floating base
// and its other joints give the coordinate order.
KinematicTree loadKinematicTree(const std::string& urdf_path, const std::string& srdf_path,
                                const std::string& group);

}  // namespace jetddp
