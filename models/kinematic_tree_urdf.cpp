#include "models/kinematic_tree_urdf.hpp"

#include <Eigen/Geometry>
#include <functional>

#include "core/error.hpp"
#include "models/srdf_group.hpp"
#include "models/urdf_reading.hpp"

namespace jetddp {

namespace {

TreeJointType jointType(const urdf::Joint& joint, const std::string& source) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return TreeJointType::Revolute;
    case urdf::Joint::CONTINUOUS: return TreeJointType::Continuous;
    case urdf::Joint::PRISMATIC: return TreeJointType::Prismatic;
    case urdf::Joint::FIXED: return TreeJointType::Fixed;
    default: break;
  }
  throw InvalidInput(
      concat("URDF ", source, ": joint '", joint.name,
             "' is floating, planar or of unknown type; only revolute, continuous, "
             "prismatic and fixed joints are supported (a floating base is an option "
             "of the loader)"));
}

}  // namespace

KinematicTree loadKinematicTree(const std::string& urdf_path, const KinematicTreeOptions& options) {
  return parseKinematicTree(readModelFile("URDF", urdf_path), urdf_path, options);
}

KinematicTree parseKinematicTree(const std::string& xml, const std::string& source,
                                 const KinematicTreeOptions& options) {
  std::string why;
  const urdf::ModelInterfaceSharedPtr model = parseUrdfModel(xml, why);
  require(model != nullptr, "URDF ", source, ": not a valid URDF",
          why.empty() ? std::string() : " (" + why + ")");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  require(root != nullptr, "URDF ", source, ": no root link");
  if (!options.floating_base_link.empty()) {
    require(model->getLink(options.floating_base_link) != nullptr, "URDF ", source,
            ": unknown floating base link '", options.floating_base_link, "'");
    require(options.floating_base_link == root->name, "URDF ", source, ": the floating base link '",
            options.floating_base_link, "' must be the root link '", root->name, "'");
  }
  KinematicTree tree(
      root->name, options.floating_base_link.empty() ? std::string() : options.floating_base_name);
  // Depth first from the root: every parent is in the tree before its children.
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::Pose& pose = j->parent_to_joint_origin_transform;
      const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                 pose.rotation.z);
      require(q.norm() > 1e-12, "URDF ", source, ": joint '", j->name, "' has a zero rotation");
      TreeJointSpec spec;
      spec.name = j->name;
      spec.type = jointType(*j, source);
      spec.parent_link = j->parent_link_name;
      spec.child_link = j->child_link_name;
      spec.origin_R = q.normalized().toRotationMatrix();
      spec.origin_p = {pose.position.x, pose.position.y, pose.position.z};
      spec.axis = {j->axis.x, j->axis.y, j->axis.z};
      if (j->limits) {
        spec.lower = j->limits->lower;
        spec.upper = j->limits->upper;
      }
      try {
        tree.addJoint(spec);
      } catch (const InvalidInput& e) {
        throw InvalidInput(concat("URDF ", source, ": ", e.what()));
      }
      const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
      require(child != nullptr, "URDF ", source, ": joint '", j->name, "' has no child link");
      visit(*child);
    }
  };
  visit(*root);
  if (!options.joint_order.empty()) {
    try {
      tree.setCoordinateOrder(options.joint_order);
    } catch (const InvalidInput& e) {
      throw InvalidInput(concat("URDF ", source, ": ", e.what()));
    }
  }
  return tree;
}

KinematicTree loadKinematicTree(const std::string& urdf_path, const std::string& srdf_path,
                                const std::string& group) {
  const SrdfGroup g = readSrdfGroup(srdf_path, group);
  KinematicTreeOptions options;
  options.floating_base_link = g.floating_link;
  options.floating_base_name = g.floating_joint.empty() ? "floating_base" : g.floating_joint;
  options.joint_order = g.joints;
  require(!g.joints.empty(), "SRDF ", srdf_path, ": group '", group, "' has no joints");
  try {
    return loadKinematicTree(urdf_path, options);
  } catch (const InvalidInput& e) {
    throw InvalidInput(concat(e.what(), " (SRDF group '", group, "' of ", srdf_path, ")"));
  }
}

}  // namespace jetddp
