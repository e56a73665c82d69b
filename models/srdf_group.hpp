// Reading a joint group from an SRDF file (MoveIt's semantic robot description).
//
// An SRDF <group name="G"> lists <joint name="..."/> members and <group name="..."/>
// subgroups (expanded in place, in order). A member that is a <virtual_joint> of type
// "floating" is the floating base: its child_link is the link it carries. <link> and
// <chain> members are not supported (they would need the URDF to expand) and are refused
// with a message, as are planar and fixed virtual joints.
//
//   jetddp::SrdfGroup g = jetddp::readSrdfGroup("valkyrie_sim.srdf", "whole_body");
//   g.floating_joint == "world_joint", g.floating_link == "pelvis", g.joints.size() == 32
#pragma once

#include <string>
#include <vector>

namespace jetddp {

// One <group> of an SRDF file: its floating virtual joint and its joints.
struct SrdfGroup {
  std::string name;                 // the group's name
  std::string floating_joint;       // "" when the group has no floating virtual joint
  std::string floating_link;        // the virtual joint's child_link
  std::vector<std::string> joints;  // the other members, in order
};

// Throws InvalidInput naming the file and the culprit: missing file, malformed XML, unknown
// group, unsupported member, a subgroup cycle, a joint listed twice.
SrdfGroup readSrdfGroup(const std::string& path, const std::string& group);

// The same from SRDF text (`source` names it in messages).
SrdfGroup parseSrdfGroup(const std::string& xml, const std::string& source,
                         const std::string& group);

}  // namespace jetddp
