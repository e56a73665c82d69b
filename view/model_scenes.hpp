// The scenes of the built-in models (view/scene.hpp): what `jetddp view` draws for each.
//
//   cartPoleScene       cart on its track (state p), pole swinging about the cart (theta = 0
//                       hangs down), the force as an arrow on the cart, the upright goal marked
//   pendulumScene       a rod about a fixed pivot (theta = 0 hangs down), the torque lighting it
//   doubleIntegratorScene<D>  a point mass moving in D <= 3 axes, one force arrow per axis
//   thrusterBodyScene   a rigid body (p, q) with a plume at each thruster (satellite)
//   quadrotorScene      a body with four arms and rotor discs showing their thrust
//   kinematicTreeScene  a URDF tree: a frame per joint (driven by its coordinate), a capsule
//                       along each link from its joint to its child joints, a sphere at each
//                       movable joint coloured by the control that moves it (Valkyrie)
// `umax`: the control bounds, for the length of plumes and arrows (a non-finite or 0 bound
// makes the viewer scale by the run's largest |u| of that control instead).
//
//   jetddp::Scene s = jetddp::cartPoleScene(jetddp::CartPole{}, 30.0);
//   jetddp::Scene v = jetddp::kinematicTreeScene(tree, 0);   // q = x[0 .. nq-1]
//   v.addMarker(-1, {0.5, 0.2, 0.9}, 0.04, "#2ca02c", "palm target");
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "models/cart_pole.hpp"
#include "models/kinematic_tree.hpp"
#include "models/pendulum.hpp"
#include "models/quadrotor.hpp"
#include "models/thruster_rigid_body.hpp"
#include "view/scene.hpp"

namespace jetddp {

// A bound as the viewer's scale: 0 (the run's largest |u|) when it is not finite.
inline double sceneScale(double bound) {
  return std::isfinite(bound) && bound != 0.0 ? std::abs(bound) : 0.0;
}

// The cart-pole's scene (file header); force_limit scales its arrow.
Scene cartPoleScene(const CartPole& model, double force_limit);
// The pendulum's; torque_limit scales its light.
Scene pendulumScene(const Pendulum& model, double torque_limit);
// The quadrotor's; thrust_limit scales its discs; target marked when finite.
Scene quadrotorScene(const Quadrotor& model, double thrust_limit,
                     const Eigen::Vector3d& target = Eigen::Vector3d::Constant(NAN));
// q = x[first_state ..], control c moves coordinate c (a joint-space double integrator).
Scene kinematicTreeScene(const KinematicTree& tree, int first_state = 0);

// The D-axis point mass's; force_limit scales each axis's arrow.
template <int D>
Scene doubleIntegratorScene(const std::array<double, static_cast<std::size_t>(D)>& force_limit) {
  static_assert(D >= 1 && D <= 3, "doubleIntegratorScene draws 1 to 3 axes");
  Scene s;
  s.title = "double integrator";
  int frame = -1;
  for (int i = 0; i < D; ++i)
    frame = s.addFrame(std::string("axis ") + "xyz"[i], frame,
                       SceneJoint::prismatic(i, Eigen::Vector3d::Unit(i)));
  s.addSphere(frame, Eigen::Vector3d::Zero(), 0.08, "#4c72b0");
  for (int i = 0; i < D; ++i)
    s.addArrow(frame, Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(i), i,
               sceneScale(force_limit[static_cast<std::size_t>(i)]), 0.5, 0.015);
  s.addMarker(-1, Eigen::Vector3d::Zero(), 0.04, "#2ca02c", "goal");
  s.traces.push_back(frame);
  s.grid_height = D == 3 ? -1.0 : -0.1;
  s.view_direction = D == 3 ? Eigen::Vector3d(0.6, -1.0, 0.45) : Eigen::Vector3d(0.0, -0.3, 1.0);
  return s;
}

// A body of box size from its thrusters' extent, each thruster a nozzle with its plume.
template <int NT>
Scene thrusterBodyScene(const ThrusterRigidBody<NT>& body,
                        const std::array<double, static_cast<std::size_t>(NT)>& umax,
                        const std::vector<Eigen::Vector3d>& reference_path = {}) {
  Scene s;
  s.title = "thruster rigid body";
  const int b = s.addFrame("body", -1, SceneJoint::floatingQuaternion(0));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-0.5), hi = Eigen::Vector3d::Constant(0.5);
  for (const Thruster& t : body.thrusters) {
    lo = lo.cwiseMin(t.position);
    hi = hi.cwiseMax(t.position);
  }
  // The body inside the nozzles' ring, so the nozzles and plumes show at its surface.
  const Eigen::Vector3d size = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(0.2)) * 0.8;
  s.addBox(b, 0.5 * (lo + hi), size, "#9aa5b1");
  const double extent = size.maxCoeff();
  double largest = 0.0;
  for (double u : umax) largest = std::max(largest, sceneScale(u));
  for (int i = 0; i < NT; ++i) {
    const Thruster& t = body.thrusters[static_cast<std::size_t>(i)];
    s.addCylinder(b, t.position, t.position - 0.06 * extent * t.direction, 0.025 * extent,
                  "#3d4450");
    // Plume lengths relative to the largest bound, so a 50 N thruster at its bound shows a
    // quarter of a 200 N one's.
    const double bound = sceneScale(umax[static_cast<std::size_t>(i)]);
    const double length =
        largest > 0.0 && bound > 0.0 ? 0.9 * extent * bound / largest : 0.45 * extent;
    s.addPlume(b, t.position - 0.06 * extent * t.direction, t.direction, i, bound,
               std::max(length, 0.1 * extent), 0.05 * extent);
  }
  if (!reference_path.empty()) s.paths.push_back({reference_path, "#9a9a9a"});
  s.traces.push_back(b);
  s.grid = false;
  s.min_view = 3.0 * extent;
  return s;
}

}  // namespace jetddp
