#include "view/model_scenes.hpp"

namespace jetddp {

Scene cartPoleScene(const CartPole& model, double force_limit) {
  Scene s;
  s.title = "cart-pole";
  const double l = model.pole_length;
  // The track: a rail along x, as long as a swing-up needs.
  const int cart = s.addFrame("cart", -1, SceneJoint::prismatic(0, Eigen::Vector3d::UnitX()));
  s.addBox(-1, Eigen::Vector3d(0.0, 0.0, -0.1 * l), Eigen::Vector3d(6.0 * l, 0.04 * l, 0.03 * l),
           "#6b7280");
  s.addBox(cart, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.4, 0.25, 0.15) * l, "#4c72b0");
  // theta = 0 hangs down: rotating (0, 0, -l) about -y by theta puts the tip at
  // (l sin(theta), 0, -l cos(theta)), the model's convention.
  const int pole = s.addFrame("pole", cart, SceneJoint::revolute(1, -Eigen::Vector3d::UnitY()),
                              Eigen::Vector3d(0.0, -0.14 * l, 0.0));
  s.addCapsule(pole, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, -l), 0.025 * l, "#8e44ad");
  s.addSphere(pole, Eigen::Vector3d(0.0, 0.0, -l), 0.06 * l, "#8e44ad");
  s.addArrow(cart, Eigen::Vector3d(0.0, 0.0, 0.1 * l), Eigen::Vector3d::UnitX(), 0,
             sceneScale(force_limit), 0.8 * l, 0.015 * l);
  s.addMarker(-1, Eigen::Vector3d(0.0, -0.14 * l, l), 0.04 * l, "#2ca02c", "goal: upright");
  s.grid = false;
  s.view_direction = Eigen::Vector3d(0.0, -1.0, 0.12);
  s.min_view = 3.0 * l;
  return s;
}

Scene pendulumScene(const Pendulum& model, double torque_limit) {
  Scene s;
  s.title = "pendulum";
  const double l = model.length;
  s.addSphere(-1, Eigen::Vector3d::Zero(), 0.04 * l, "#3d4450");
  const int rod = s.addFrame("rod", -1, SceneJoint::revolute(0, -Eigen::Vector3d::UnitY()));
  // The rod lights up while the torque is on (the control's colour code).
  s.addCapsule(rod, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, -l), 0.04 * l, "#8e44ad", 0);
  s.addSphere(rod, Eigen::Vector3d(0.0, 0.0, -l), 0.09 * l, "#8e44ad");
  s.addArrow(rod, Eigen::Vector3d(0.0, 0.0, -l), Eigen::Vector3d::UnitX(), 0,
             sceneScale(torque_limit), 0.6 * l, 0.015 * l);
  s.addMarker(-1, Eigen::Vector3d(0.0, 0.0, l), 0.04 * l, "#2ca02c", "goal: upright");
  s.grid = false;
  s.view_direction = Eigen::Vector3d(0.0, -1.0, 0.1);
  s.min_view = 2.5 * l;
  return s;
}

Scene quadrotorScene(const Quadrotor& model, double thrust_limit, const Eigen::Vector3d& target) {
  Scene s;
  s.title = "quadrotor";
  const double L = model.arm_length;
  const int body = s.addFrame("body", -1, SceneJoint::floatingQuaternion(0));
  s.addBox(body, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.5, 0.25) * L, "#3d4450");
  // Rotor i in the "+" layout of models/quadrotor.hpp.
  const Eigen::Vector3d rotors[4] = {{L, 0, 0}, {0, L, 0}, {-L, 0, 0}, {0, -L, 0}};
  for (int i = 0; i < 4; ++i) {
    s.addCylinder(body, Eigen::Vector3d::Zero(), rotors[i], 0.06 * L,
                  i == 0 ? "#c0392b" : "#6b7280");
    s.addRotor(body, rotors[i] + Eigen::Vector3d(0, 0, 0.08 * L), Eigen::Vector3d::UnitZ(), i,
               sceneScale(thrust_limit), 1.2 * L, 0.45 * L);
  }
  if (target.allFinite()) s.addMarker(-1, target, 0.2 * L, "#2ca02c", "goal");
  s.traces.push_back(body);
  s.grid_height = -0.3;
  s.grid_size = 4.0;
  s.min_view = 8.0 * L;
  return s;
}

Scene kinematicTreeScene(const KinematicTree& tree, int first_state) {
  Scene s;
  s.title = "kinematic tree";
  std::vector<int> frame_of_link(static_cast<std::size_t>(tree.links()), -1);
  const int root =
      s.addFrame(tree.rootLink(), -1,
                 tree.floating() ? SceneJoint::floatingRpy(first_state) : SceneJoint::fixed());
  frame_of_link[0] = root;
  // Joints are stored parent before child (addJoint needs the parent link first).
  for (int j = 0; j < tree.joints(); ++j) {
    const TreeJointSpec& spec = tree.jointSpec(j);
    const int coordinate = tree.jointCoordinate(j);
    const int parent = frame_of_link[static_cast<std::size_t>(tree.linkIndex(spec.parent_link))];
    SceneJoint joint;
    if (spec.type == TreeJointType::Prismatic)
      joint = SceneJoint::prismatic(first_state + coordinate, spec.axis);
    else if (spec.type != TreeJointType::Fixed)
      joint = SceneJoint::revolute(first_state + coordinate, spec.axis);
    const int f = s.addFrame(spec.name, parent, joint, spec.origin_p,
                             Eigen::Quaterniond(spec.origin_R).normalized());
    frame_of_link[static_cast<std::size_t>(tree.linkIndex(spec.child_link))] = f;
    // The parent link as a capsule from its own frame to this joint.
    if (spec.origin_p.norm() > 1e-4)
      s.addCapsule(parent, Eigen::Vector3d::Zero(), spec.origin_p, 0.018, "#8a94a6");
    if (coordinate >= 0) s.addSphere(f, Eigen::Vector3d::Zero(), 0.035, "#5b6577", coordinate);
  }
  // Leaves (hands, feet, head) get a small end so that they show.
  std::vector<bool> has_child(static_cast<std::size_t>(tree.links()), false);
  for (int j = 0; j < tree.joints(); ++j)
    has_child[static_cast<std::size_t>(tree.linkIndex(tree.jointSpec(j).parent_link))] = true;
  for (int l = 0; l < tree.links(); ++l)
    if (!has_child[static_cast<std::size_t>(l)])
      s.addSphere(frame_of_link[static_cast<std::size_t>(l)], Eigen::Vector3d::Zero(), 0.025,
                  "#8a94a6");
  if (tree.floating())
    s.addBox(root, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.18, 0.25, 0.12), "#8a94a6");
  s.view_direction = Eigen::Vector3d(1.0, -0.7, 0.35);
  return s;
}

}  // namespace jetddp
