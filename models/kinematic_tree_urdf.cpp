#include "models/kinematic_tree_urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>

#include "core/error.hpp"
#include "models/srdf_group.hpp"

namespace jetddp {

namespace {

// console_bridge's handler and level are process-wide: one parse at a time (jetddp grid loads
// models from several threads).
std::mutex g_console_mutex;

// Keeps urdfdom's first error message instead of printing it.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() : lock_(g_console_mutex), level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~CapturedLog() override {
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(level_);
  }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    if (first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::lock_guard<std::mutex> lock_;
  console_bridge::LogLevel level_;
  std::string first_;
};

TreeJointType jointType(const urdf::Joint& joint, const std::string& source) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return TreeJointType::Revolute;
    case urdf::Joint::CONTINUOUS: return TreeJointType::Continuous;
    case urdf::Joint::PRISMATIC: return TreeJointType::Prismatic;
    case urdf::Joint::FIXED: return TreeJointType::Fixed;
    default: break;
  }
  throw InvalidInput(concat("URDF ", source, ": joint '", joint.name,
                            "' is floating, planar or of unknown type; only revolute, continuous, "
                            "prismatic and fixed joints are supported (a floating base is an option "
                            "of the loader)"));
}

}  // namespace

KinematicTree loadKinematicTree(const std::string& urdf_path, const KinematicTreeOptions& options) {
  std::ifstream file(urdf_path);
  require(file.good(), "URDF ", urdf_path, ": cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return parseKinematicTree(text.str(), urdf_path, options);
}

KinematicTree parseKinematicTree(const std::string& xml, const std::string& source,
                                 const KinematicTreeOptions& options) {
  urdf::ModelInterfaceSharedPtr model;
  {
    CapturedLog log;
    model = urdf::parseURDF(xml);
    require(model != nullptr, "URDF ", source, ": not a valid URDF",
            log.first().empty() ? std::string() : " (urdfdom: " + log.first() + ")");
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  require(root != nullptr, "URDF ", source, ": no root link");
  if (!options.floating_base_link.empty()) {
    require(model->getLink(options.floating_base_link) != nullptr, "URDF ", source,
            ": unknown floating base link '", options.floating_base_link, "'");
    require(options.floating_base_link == root->name, "URDF ", source, ": the floating base link '",
            options.floating_base_link, "' must be the root link '", root->name, "'");
  }
  KinematicTree tree(root->name,
                     options.floating_base_link.empty() ? std::string() : options.floating_base_name);
  // Depth first from the root: every parent is in the tree before its children.
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::Pose& pose = j->parent_to_joint_origin_transform;
      const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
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
