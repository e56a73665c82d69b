// A kinematic tree (a robot without masses): links joined by revolute, continuous,
// prismatic and fixed joints, with an optional floating base, and forward kinematics
// written once for any scalar (double, ceres::Jet).
//
// Generalised coordinates q (nq = coordinates()):
//   floating base (optional): q[0..2] = x y z of the root link, q[3..5] = roll pitch yaw,
//     R_base = Rz(yaw) Ry(pitch) Rx(roll) (URDF's fixed-axis convention);
//   then one coordinate per movable joint, in the order set by setCoordinateOrder (default:
//   the order the joints were added).
// Pose of link L:  X_L = X_base * prod over the joints j on the root->L chain of
//   (origin_j * motion_j(q_j)),  motion = Rot(axis, q) (revolute, continuous) or a
//   translation axis * q (prismatic), identity (fixed). Axes are unit vectors in the joint
//   frame (checked when the joint is added).
//
//   jetddp::KinematicTree tree("base", "floating_base");
//   tree.addJoint({"shoulder", jetddp::TreeJointType::Revolute, "base", "arm",
//                  Eigen::Matrix3d::Identity(), {0, 0, 0.5}, {0, 1, 0}, -1.0, 1.0});
//   jetddp::FramePose<double> X = tree.linkPose(tree.linkIndex("arm"), q.data());
// Loading from URDF/SRDF: models/kinematic_tree_urdf.hpp.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace jetddp {

// The URDF joint types a tree takes (a floating base is the tree's own, not a joint type).
enum class TreeJointType { Revolute, Continuous, Prismatic, Fixed };

// "revolute", "continuous", "prismatic", "fixed" (URDF's names).
inline std::string to_string(TreeJointType type) {
  switch (type) {
    case TreeJointType::Revolute: return "revolute";
    case TreeJointType::Continuous: return "continuous";
    case TreeJointType::Prismatic: return "prismatic";
    case TreeJointType::Fixed: return "fixed";
  }
  return "unknown";
}

// A rigid transform world <- frame: x_world = R x_frame + p.
template <class T>
struct FramePose {
  Eigen::Matrix<T, 3, 3> R;  // the frame's axes in the world
  Eigen::Matrix<T, 3, 1> p;  // its origin in the world
};

// The description of one joint, as given to addJoint.
struct TreeJointSpec {
  std::string name;                           // unique among the tree's joints
  TreeJointType type = TreeJointType::Fixed;  // revolute, continuous, prismatic or fixed
  std::string parent_link;                    // a link already in the tree
  std::string child_link;                     // the new link this joint adds
  Eigen::Matrix3d origin_R = Eigen::Matrix3d::Identity();   // parent <- joint frame at q = 0
  Eigen::Vector3d origin_p = Eigen::Vector3d::Zero();       // ... and its position
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();          // in the joint frame; normalised on add
  double lower = -std::numeric_limits<double>::infinity();  // the joint's limits (rad or m)
  double upper = std::numeric_limits<double>::infinity();   // (+inf: none)
};

// A tree of links joined by revolute, continuous, prismatic and fixed joints, on a fixed or a
// floating base (the file header has the kinematics and a usage example).
class KinematicTree {
 public:
  // floating_base: the name of the 6-coordinate base joint, or "" for a fixed base.
  explicit KinematicTree(std::string root_link, std::string floating_base = "")
      : floating_name_(std::move(floating_base)) {
    links_.push_back({std::move(root_link), {}});
    if (floating()) {
      for (const char* axis : {"x", "y", "z", "roll", "pitch", "yaw"}) {
        coordinate_names_.push_back(floating_name_ + "_" + axis);
        lower_.push_back(-std::numeric_limits<double>::infinity());
        upper_.push_back(std::numeric_limits<double>::infinity());
      }
    }
  }

  // Whether the tree has a 6-coordinate floating base.
  bool floating() const { return !floating_name_.empty(); }
  // The floating base's name ("" for a fixed base).
  const std::string& floatingBaseName() const { return floating_name_; }
  // The size of q: the base's 6 (if floating) and one per movable joint.
  int coordinates() const { return static_cast<int>(coordinate_names_.size()); }
  // How many of q's first coordinates are the base's (6 or 0).
  int baseCoordinates() const { return floating() ? 6 : 0; }
  // The root link's name (link 0).
  const std::string& rootLink() const { return links_.front().name; }
  // The number of links, the root included.
  int links() const { return static_cast<int>(links_.size()); }
  // Joints in the order they were added (a parent link's joint before its children's).
  int joints() const { return static_cast<int>(joints_.size()); }
  // The description joint `joint` was added with.
  const TreeJointSpec& jointSpec(int joint) const {
    return joints_[static_cast<std::size_t>(joint)].spec;
  }
  // The coordinate (index in q) of a joint, -1 for a fixed joint.
  int jointCoordinate(int joint) const {
    return joints_[static_cast<std::size_t>(joint)].coordinate;
  }
  // The name of link `link` (0: the root).
  const std::string& linkName(int link) const {
    return links_[static_cast<std::size_t>(link)].name;
  }
  // The names of q's coordinates (a joint's name; the base's as <base>_x .. <base>_yaw).
  const std::vector<std::string>& coordinateNames() const { return coordinate_names_; }
  // Joint limits per coordinate (+-inf for the floating base and continuous joints).
  double lower(int coordinate) const { return lower_[static_cast<std::size_t>(coordinate)]; }
  // The upper limit of `coordinate` (+inf: none).
  double upper(int coordinate) const { return upper_[static_cast<std::size_t>(coordinate)]; }
  // Both limits finite.
  bool limited(int coordinate) const {
    return std::isfinite(lower(coordinate)) && std::isfinite(upper(coordinate));
  }
  // The type of the joint that moves `coordinate` (Fixed for the floating base's).
  TreeJointType coordinateJointType(int coordinate) const {
    for (const Joint& j : joints_)
      if (j.coordinate == coordinate) return j.spec.type;
    return TreeJointType::Fixed;  // the floating base's coordinates
  }

  // The index of the link named `name`; InvalidInput naming it when the tree has none.
  int linkIndex(const std::string& name) const {
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (links_[i].name == name) return static_cast<int>(i);
    throw InvalidInput(concat("kinematic tree: unknown link '", name, "' (", links_.size(),
                              " links, root '", rootLink(), "')"));
  }

  // Adds a joint and its child link; the parent link must already be in the tree.
  void addJoint(TreeJointSpec spec) {
    const std::string where = concat("kinematic tree: joint '", spec.name, "'");
    for (const Joint& j : joints_) require(j.spec.name != spec.name, where, " is defined twice");
    require(spec.name != floating_name_, where, " has the floating base's name");
    int parent = -1;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (links_[i].name == spec.parent_link) parent = static_cast<int>(i);
      require(links_[i].name != spec.child_link, where, ": child link '", spec.child_link,
              "' is already in the tree (a link has one parent)");
    }
    require(parent >= 0, where, ": unknown parent link '", spec.parent_link, "'");
    require(spec.origin_R.allFinite() && spec.origin_p.allFinite(), where,
            ": origin is not finite");
    require((spec.origin_R.transpose() * spec.origin_R - Eigen::Matrix3d::Identity()).norm() < 1e-9,
            where, ": origin rotation is not orthonormal");
    if (spec.type != TreeJointType::Fixed) {
      const double n = spec.axis.norm();
      // urdfdom accepts a zero axis; the joint would then move nothing.
      require(std::isfinite(n) && n > 1e-12, where, ": axis (", spec.axis.x(), ", ", spec.axis.y(),
              ", ", spec.axis.z(), ") is zero or not finite");
      spec.axis /= n;
    }
    if (spec.type == TreeJointType::Continuous) {
      spec.lower = -std::numeric_limits<double>::infinity();
      spec.upper = std::numeric_limits<double>::infinity();
    }
    if (spec.type == TreeJointType::Revolute || spec.type == TreeJointType::Prismatic)
      require(std::isfinite(spec.lower) && std::isfinite(spec.upper) && spec.lower < spec.upper,
              where, ": ", to_string(spec.type), " limits [", spec.lower, ", ", spec.upper,
              "] are not a finite interval with lower < upper");
    Joint joint{spec, -1};
    if (spec.type != TreeJointType::Fixed) {
      joint.coordinate = coordinates();
      coordinate_names_.push_back(spec.name);
      lower_.push_back(spec.lower);
      upper_.push_back(spec.upper);
    }
    std::vector<int> chain = links_[static_cast<std::size_t>(parent)].chain;
    chain.push_back(static_cast<int>(joints_.size()));
    joints_.push_back(std::move(joint));
    links_.push_back({spec.child_link, std::move(chain)});
  }

  // Renumbers the joint coordinates (after the floating base) in the order of `names`,
  // which must list every movable joint exactly once.
  void setCoordinateOrder(const std::vector<std::string>& names) {
    const int movable = coordinates() - baseCoordinates();
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        require(names[i] != names[k], "kinematic tree: joint '", names[i],
                "' appears twice in the joint order");
    std::vector<int> assigned(joints_.size(), -1);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const int j = jointIndex(names[i]);
      require(joints_[static_cast<std::size_t>(j)].coordinate >= 0, "kinematic tree: joint '",
              names[i], "' of the joint order is fixed: it has no coordinate");
      assigned[static_cast<std::size_t>(j)] = baseCoordinates() + static_cast<int>(i);
    }
    for (std::size_t j = 0; j < joints_.size(); ++j)
      require(joints_[j].coordinate < 0 || assigned[j] >= 0, "kinematic tree: the joint order (",
              names.size(), " joints) misses movable joint '", joints_[j].spec.name, "' (", movable,
              " movable joints)");
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      Joint& joint = joints_[j];
      if (joint.coordinate < 0) continue;
      joint.coordinate = assigned[j];
      const auto c = static_cast<std::size_t>(assigned[j]);
      coordinate_names_[c] = joint.spec.name;
      lower_[c] = joint.spec.lower;
      upper_[c] = joint.spec.upper;
    }
  }

  // The coordinates that move link `link` (floating base first, then its chain's joints):
  // the only nonzero columns of its Jacobian.
  std::vector<int> chainCoordinates(int link) const {
    std::vector<int> out;
    for (int i = 0; i < baseCoordinates(); ++i) out.push_back(i);
    for (int j : links_[static_cast<std::size_t>(link)].chain) {
      const int c = joints_[static_cast<std::size_t>(j)].coordinate;
      if (c >= 0) out.push_back(c);
    }
    return out;
  }

  // World pose of link `link` at q (q points to coordinates() values). Only the chain's
  // coordinates are read. Written with explicit 3x3 loops so T may be a Jet mixing with
  // the double joint data.
  template <class T>
  FramePose<T> linkPose(int link, const T* q) const {
    FramePose<T> X;
    if (floating()) {
      X.R = rpyRotation(q[3], q[4], q[5]);
      X.p << q[0], q[1], q[2];
    } else {
      X.R.setConstant(T(0.0));
      for (int i = 0; i < 3; ++i) X.R(i, i) = T(1.0);
      X.p.setConstant(T(0.0));
    }
    for (int j : links_[static_cast<std::size_t>(link)].chain) {
      const Joint& joint = joints_[static_cast<std::size_t>(j)];
      const TreeJointSpec& s = joint.spec;
      X.p += multiply(X.R, s.origin_p);
      X.R = multiply(X.R, s.origin_R);
      switch (s.type) {
        case TreeJointType::Revolute:
        case TreeJointType::Continuous:
          X.R = multiply(X.R, axisRotation(s.axis, q[joint.coordinate]));
          break;
        case TreeJointType::Prismatic: {
          const Eigen::Matrix<T, 3, 1> d = multiply(X.R, s.axis);
          for (int i = 0; i < 3; ++i) X.p[i] += d[i] * q[joint.coordinate];
          break;
        }
        case TreeJointType::Fixed: break;
      }
    }
    return X;
  }

 private:
  struct Joint {
    TreeJointSpec spec;
    int coordinate;  // index in q, -1 for fixed joints
  };
  struct Link {
    std::string name;
    std::vector<int> chain;  // joint indices from the root to this link
  };

  int jointIndex(const std::string& name) const {
    for (std::size_t i = 0; i < joints_.size(); ++i)
      if (joints_[i].spec.name == name) return static_cast<int>(i);
    throw InvalidInput(
        concat("kinematic tree: unknown joint '", name, "' (", joints_.size(), " joints)"));
  }

  template <class T, class U>
  static Eigen::Matrix<T, 3, 3> multiply(const Eigen::Matrix<T, 3, 3>& A,
                                         const Eigen::Matrix<U, 3, 3>& B) {
    Eigen::Matrix<T, 3, 3> C;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        C(i, k) = A(i, 0) * B(0, k) + A(i, 1) * B(1, k) + A(i, 2) * B(2, k);
    return C;
  }
  template <class T>
  static Eigen::Matrix<T, 3, 1> multiply(const Eigen::Matrix<T, 3, 3>& A,
                                         const Eigen::Vector3d& b) {
    Eigen::Matrix<T, 3, 1> c;
    for (int i = 0; i < 3; ++i) c[i] = A(i, 0) * b[0] + A(i, 1) * b[1] + A(i, 2) * b[2];
    return c;
  }

  // Rodrigues: R = c I + s [a]x + (1 - c) a a^T for a unit axis a.
  template <class T>
  static Eigen::Matrix<T, 3, 3> axisRotation(const Eigen::Vector3d& a, const T& angle) {
    using std::cos;
    using std::sin;
    const T c = cos(angle), s = sin(angle);
    const T t = 1.0 - c;
    Eigen::Matrix<T, 3, 3> R;
    R(0, 0) = c + t * (a[0] * a[0]);
    R(1, 1) = c + t * (a[1] * a[1]);
    R(2, 2) = c + t * (a[2] * a[2]);
    R(0, 1) = t * (a[0] * a[1]) - s * a[2];
    R(1, 0) = t * (a[0] * a[1]) + s * a[2];
    R(0, 2) = t * (a[0] * a[2]) + s * a[1];
    R(2, 0) = t * (a[0] * a[2]) - s * a[1];
    R(1, 2) = t * (a[1] * a[2]) - s * a[0];
    R(2, 1) = t * (a[1] * a[2]) + s * a[0];
    return R;
  }

  // Rz(yaw) Ry(pitch) Rx(roll).
  template <class T>
  static Eigen::Matrix<T, 3, 3> rpyRotation(const T& roll, const T& pitch, const T& yaw) {
    using std::cos;
    using std::sin;
    const T cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw),
            sy = sin(yaw);
    Eigen::Matrix<T, 3, 3> R;
    R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    return R;
  }

  std::string floating_name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<std::string> coordinate_names_;
  std::vector<double> lower_, upper_;
};

// Orientation error of R against a reference R0: e = vee(skew(R0^T R)) = sin(theta) * axis
// of the relative rotation. Equal to the log map to first order, zero iff R = R0 (for
// theta < pi), and smooth everywhere (no sqrt or arccos at the identity, where a held
// frame sits): the residual of the pose-hold cost.
template <class T>
Eigen::Matrix<T, 3, 1> orientationError(const Eigen::Matrix3d& R0,
                                        const Eigen::Matrix<T, 3, 3>& R) {
  // M = R0^T R, only its off-diagonal entries are needed.
  auto m = [&](int i, int k) {
    return R0(0, i) * R(0, k) + R0(1, i) * R(1, k) + R0(2, i) * R(2, k);
  };
  Eigen::Matrix<T, 3, 1> e;
  e[0] = 0.5 * (m(2, 1) - m(1, 2));
  e[1] = 0.5 * (m(0, 2) - m(2, 0));
  e[2] = 0.5 * (m(1, 0) - m(0, 1));
  return e;
}

}  // namespace jetddp
