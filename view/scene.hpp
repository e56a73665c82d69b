// A scene description: what `jetddp view` draws for a model, and which states and controls
// move it. Written once per model (view/model_scenes.hpp for the built-in ones), saved as a
// run folder's scene.json, played by the viewer (view/assets/viewer.js) knot by knot.
//
// Frames form a tree (parent before child). A frame's pose in its parent at knot k is
//   origin (fixed: origin_position, origin_rotation) * motion(x_k),
// where the joint's motion is
//   fixed                  identity
//   revolute               Rot(axis, s x[i] + o)             states {i}
//   prismatic              Trans(axis (s x[i] + o))          states {i}
//   planar                 Trans(x[i], x[j], 0) Rot(z, x[l])  states {i, j, l}
//   floating_rpy           Trans(x[i..i+2]) Rz(yaw) Ry(pitch) Rx(roll), x[i+3..i+5] = roll
//                          pitch yaw (URDF's convention)      states {i, .., i+5}
//   floating_quaternion    Trans(x[i..i+2]) q(x[i+3..i+6] = qx qy qz qw)   states {i, .., i+6}
// with s = scale, o = offset. Shapes (box, sphere, cylinder, capsule) sit in a frame; a shape
// with `control` >= 0 is coloured by that control (zero now / used in the run / never used).
// Effectors show a control u_j in their frame at `position` along unit `direction`:
//   plume   exhaust of a thruster pushing along `direction`: a cone of length `length` u / max
//           pointing against it, and nothing at all when u is 0
//   rotor   a disc of `radius` normal to `direction` whose opacity and rod grow with u / max
//   arrow   a force along `direction`, `length` u / max long (negative u points back)
// Markers are spheres (a target), paths fixed polylines (a reference), traces the paths a
// frame's origin takes over the run. The world is z-up; lengths in metres.
//
//   jetddp::Scene s;                                         // a cart-pole
//   const int cart = s.addFrame("cart", -1, jetddp::SceneJoint::prismatic(0, {1, 0, 0}));
//   s.addBox(cart, {0, 0, 0}, {0.4, 0.25, 0.15}, "#4c72b0");
//   const int pole = s.addFrame("pole", cart, jetddp::SceneJoint::revolute(1, {0, -1, 0}));
//   s.addCapsule(pole, {0, 0, 0}, {0, 0, -1}, 0.03, "#dd8452", 0);   // lit by u_0
//   s.addArrow(cart, {0, 0, 0}, {1, 0, 0}, 0, 30.0, 0.6);
//   std::string json = jetddp::sceneJson(s);
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace jetddp {

// An unaligned quaternion (x y z w): scenes cross the compiled library's interface, and a
// consumer built with other SIMD flags than the library must see the same layout (an aligned
// Eigen::Quaterniond is 16-byte aligned without AVX, 32 with it). Converts to and from
// Eigen::Quaterniond.
using SceneRotation = Eigen::Quaternion<double, Eigen::DontAlign>;

// How a frame moves in its parent with the states (the header comment has each motion).
struct SceneJoint {
  // The motions of the header comment.
  enum class Type { Fixed, Revolute, Prismatic, Planar, FloatingRpy, FloatingQuaternion };
  Type type = Type::Fixed;  // which motion
  std::vector<int> states;  // the state indices the motion reads (see the header comment)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // revolute and prismatic: in the parent
  double scale = 1.0;                               // s: the motion reads s x[i] + o
  double offset = 0.0;                              // o

  // No motion.
  static SceneJoint fixed() { return {}; }
  // Rot(axis, scale x[state] + offset).
  static SceneJoint revolute(int state, const Eigen::Vector3d& axis, double scale = 1.0,
                             double offset = 0.0) {
    return {Type::Revolute, {state}, axis, scale, offset};
  }
  // Trans(axis (scale x[state] + offset)).
  static SceneJoint prismatic(int state, const Eigen::Vector3d& axis, double scale = 1.0,
                              double offset = 0.0) {
    return {Type::Prismatic, {state}, axis, scale, offset};
  }
  // Trans(x[x], x[y], 0) Rot(z, x[yaw]).
  static SceneJoint planar(int x, int y, int yaw) { return {Type::Planar, {x, y, yaw}}; }
  // Position x[first .. first+2], roll pitch yaw x[first+3 .. first+5].
  static SceneJoint floatingRpy(int first);
  // Position x[first .. first+2], quaternion (qx qy qz qw) x[first+3 .. first+6].
  static SceneJoint floatingQuaternion(int first);
};

// "fixed", "revolute", "prismatic", "planar", "floating_rpy", "floating_quaternion".
const char* to_string(SceneJoint::Type type);

// A frame of the scene's tree: where it sits in its parent and how it moves.
struct SceneFrame {
  std::string name;  // shown by the viewer, named in messages
  int parent = -1;   // -1: the world
  SceneJoint joint;  // its motion with the states
  Eigen::Vector3d origin_position = Eigen::Vector3d::Zero();  // the fixed part of its pose
  SceneRotation origin_rotation = SceneRotation::Identity();  // ... and its rotation
};

// A solid in a frame.
struct SceneShape {
  // What solid.
  enum class Type { Box, Sphere, Cylinder, Capsule };
  Type type = Type::Box;                             // which of them
  int frame = -1;                                    // the frame it sits in
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // box, sphere
  Eigen::Vector3d size = Eigen::Vector3d::Ones();    // box edge lengths
  Eigen::Vector3d from = Eigen::Vector3d::Zero();    // cylinder, capsule: one end ...
  Eigen::Vector3d to = Eigen::Vector3d::UnitZ();     // ... and the other
  double radius = 0.05;                              // sphere, cylinder, capsule
  std::string colour = "#8a94a6";                    // CSS colour
  double opacity = 1.0;                              // 0 (invisible) .. 1
  int control = -1;  // >= 0: coloured by this control (highlighted while it is non-zero)
};

// A control drawn in a frame (the header comment has the three kinds).
struct SceneEffector {
  // How it is drawn.
  enum class Type { Plume, Rotor, Arrow };
  Type type = Type::Plume;                               // which of them
  int frame = -1;                                        // the frame it sits in
  int control = 0;                                       // u_j it shows
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // in the frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit: the push, the disc's normal
  double max = 1.0;      // the control value drawn at full `length` (its bound)
  double length = 1.0;   // m at u = max
  double radius = 0.05;  // m: the plume's base, the rotor's disc, the arrow's shaft
};

// A sphere at a fixed place in a frame (a target), with a label.
struct SceneMarker {
  int frame = -1;                                      // -1: the world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the frame
  double radius = 0.05;                                // m
  std::string colour = "#2ca02c";                      // CSS colour
  std::string label;                                   // shown beside it ("" : none)
};

// A fixed polyline in the world (a reference).
struct ScenePath {
  std::vector<Eigen::Vector3d> points;  // m, z-up
  std::string colour = "#7f7f7f";       // CSS colour
};

// What `jetddp view` draws for a model (the header comment has the whole description).
struct Scene {
  std::string title;                     // the page's heading
  std::vector<SceneFrame> frames;        // the tree, parents first
  std::vector<SceneShape> shapes;        // solids in the frames
  std::vector<SceneEffector> effectors;  // controls drawn in the frames
  std::vector<SceneMarker> markers;      // targets
  std::vector<ScenePath> paths;          // references
  std::vector<int> traces;               // frames whose origin's path over the run is drawn
  bool grid = true;                      // a floor grid at z = grid_height
  double grid_size = 10.0;               // m: the grid's edge
  double grid_height = 0.0;              // m
  Eigen::Vector3d view_direction = Eigen::Vector3d(0.6, -1.0, 0.45);  // camera from the centre
  double min_view = 1.0;  // m: the smallest extent the camera frames

  // Each returns the index of what it added. A frame in `parent` (-1: the world).
  int addFrame(const std::string& name, int parent, const SceneJoint& joint,
               const Eigen::Vector3d& origin_position = Eigen::Vector3d::Zero(),
               const SceneRotation& origin_rotation = SceneRotation::Identity());
  // A box of edge lengths `size` centred at `center` (lit by `control` when >= 0).
  int addBox(int frame, const Eigen::Vector3d& center, const Eigen::Vector3d& size,
             const std::string& colour, int control = -1);
  // A sphere.
  int addSphere(int frame, const Eigen::Vector3d& center, double radius, const std::string& colour,
                int control = -1);
  // A cylinder from `from` to `to`.
  int addCylinder(int frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                  const std::string& colour, int control = -1);
  // A capsule (a cylinder with round ends) from `from` to `to`.
  int addCapsule(int frame, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                 const std::string& colour, int control = -1);
  // A thruster's plume showing u_control, pushing along `push_direction`.
  int addPlume(int frame, const Eigen::Vector3d& position, const Eigen::Vector3d& push_direction,
               int control, double max, double length, double radius);
  // A rotor's disc normal to `normal` showing u_control.
  int addRotor(int frame, const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
               int control, double max, double length, double radius);
  // A force arrow along `direction` showing u_control.
  int addArrow(int frame, const Eigen::Vector3d& position, const Eigen::Vector3d& direction,
               int control, double max, double length, double radius = 0.02);
  // A target sphere with an optional label.
  int addMarker(int frame, const Eigen::Vector3d& position, double radius,
                const std::string& colour, const std::string& label = "");

  // InvalidInput naming the culprit when an index is out of range for a model with nx states
  // and nu controls, a parent comes after its child, a size is not positive or a number is
  // not finite: "scene: frame 'pole' reads state 4, expected < 4".
  void validate(int nx, int nu) const;
};

// The scene as JSON (the viewer's input, a run folder's scene.json).
std::string sceneJson(const Scene& scene);

}  // namespace jetddp
