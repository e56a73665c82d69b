// Scenes: the JSON round trip (sceneJson -> sceneFromJson -> sceneJson is the same text), the
// checks that name the culprit, and the built-in models' scenes checked against their models
// (the pole's tip where the model puts it, thrusters where the URDF puts them).
#include "view/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/json_reader.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "models/satellite_urdf.hpp"
#include "view/model_scenes.hpp"
#include "view/scene_reader.hpp"

namespace jetddp {
namespace {

std::string errorOf(const Scene& s, int nx, int nu) {
  try {
    s.validate(nx, nu);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

Scene roundTrip(const Scene& s) {
  return sceneFromJson(parseJson(sceneJson(s), "scene.json"), "scene.json");
}

TEST(Scene, JsonRoundTripKeepsEveryField) {
  Scene s = cartPoleScene(CartPole{}, 30.0);
  s.addPlume(0, {1, 2, 3}, {0, 0, -1}, 0, 5.0, 0.7, 0.1);
  s.addRotor(1, {0, 1, 0}, {0, 0, 1}, 0, 2.0, 0.3, 0.2);
  s.paths.push_back({{{0, 0, 0}, {1, 1, 1}}, "#123456"});
  s.traces.push_back(1);
  s.frames[1].joint.scale = -2.0;
  s.frames[1].joint.offset = 0.25;
  s.frames[1].origin_rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const std::string json = sceneJson(s);
  const Scene back = roundTrip(s);
  EXPECT_EQ(sceneJson(back), json);
  EXPECT_EQ(back.frames.size(), 2u);
  EXPECT_EQ(back.frames[1].joint.type, SceneJoint::Type::Revolute);
  EXPECT_EQ(back.frames[1].joint.states, std::vector<int>{1});
  EXPECT_EQ(back.frames[1].joint.scale, -2.0);
  EXPECT_NEAR(back.frames[1].origin_rotation.angularDistance(s.frames[1].origin_rotation), 0.0,
              1e-15);
  EXPECT_EQ(back.effectors.size(), 3u);
  EXPECT_EQ(back.effectors[1].type, SceneEffector::Type::Plume);
  EXPECT_EQ(back.paths[0].colour, "#123456");
  EXPECT_NO_THROW(back.validate(4, 1));
}

TEST(Scene, ChecksNameTheCulprit) {
  Scene s;
  const int body = s.addFrame("body", -1, SceneJoint::floatingQuaternion(0));
  s.addBox(body, {0, 0, 0}, {1, 1, 1}, "#abc");
  EXPECT_EQ(errorOf(s, 13, 2), "");
  EXPECT_EQ(errorOf(s, 6, 2), "scene: frame 'body' reads state 6, expected 0 to 5");
  Scene wrong_parent = s;
  wrong_parent.frames[0].parent = 0;
  EXPECT_EQ(errorOf(wrong_parent, 13, 2),
            "scene: frame 'body' has parent 0, expected -1 (the world) or a frame added before it "
            "(< 0)");
  Scene bad_states = s;
  bad_states.frames[0].joint.states.pop_back();
  EXPECT_EQ(errorOf(bad_states, 13, 2),
            "scene: frame 'body': a floating_quaternion joint reads 7 states, got 6");
  Scene colour = s;
  colour.shapes[0].colour = "red";
  EXPECT_EQ(errorOf(colour, 13, 2), "scene: shape 0 (box): colour 'red', expected #rgb or #rrggbb");
  Scene size = s;
  size.shapes[0].size = {1, 0, 1};
  EXPECT_EQ(errorOf(size, 13, 2), "scene: shape 0 (box): its sizes must be > 0");
  Scene control = s;
  control.addPlume(body, {0, 0, 0}, {0, 0, 1}, 2, 1.0, 1.0, 0.1);
  EXPECT_EQ(errorOf(control, 13, 2), "scene: effector 0 (plume) shows control 2, expected 0 to 1");
  Scene frame = s;
  frame.addMarker(3, {0, 0, 0}, 0.1, "#00ff00");
  EXPECT_EQ(errorOf(frame, 13, 2), "scene: marker 0 is in frame 3, expected -1 (the world) to 0");
  Scene nan = s;
  nan.frames[0].origin_position.x() = NAN;
  EXPECT_EQ(errorOf(nan, 13, 2),
            "scene: frame 'body': its origin must be finite with a unit quaternion");
}

TEST(Scene, ReaderRefusesUnknownKindsAndWrongShapes) {
  auto errorOfJson = [](const std::string& text) -> std::string {
    try {
      sceneFromJson(parseJson(text, "s.json"), "s.json");
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOfJson("{\"format\": \"other\"}"),
            "s.json: expected a scene of format 'jetddp-scene-1', got 'other'");
  EXPECT_EQ(errorOfJson("[]"), "s.json: scene: expected an object, got an array");
  EXPECT_EQ(
      errorOfJson(
          "{\"format\": \"jetddp-scene-1\", \"frames\": [{\"joint\": {\"type\": \"ball\"}}]}"),
      "s.json: scene.frames[0].joint.type: unknown joint type 'ball' (expected fixed, "
      "revolute, prismatic, planar, floating_rpy or floating_quaternion)");
  EXPECT_EQ(
      errorOfJson(
          "{\"format\": \"jetddp-scene-1\", \"shapes\": [{\"type\": \"box\", \"size\": [1, 2]}]}"),
      "s.json: scene.shapes[0].size: expected 3 numbers, got 2");
  EXPECT_EQ(errorOfJson("{\"format\": \"jetddp-scene-1\", \"traces\": [0.5]}"),
            "s.json: scene.traces: expected an integer, got 0.5");
}

// The pose the viewer computes for a frame (view/scene.hpp's maths, in Eigen): the test of the
// scene's description against the model's own convention.
Eigen::Vector3d worldPoint(const Scene& s, int frame, const Eigen::VectorXd& x,
                           const Eigen::Vector3d& local) {
  Eigen::Vector3d p = local;
  for (int f = frame; f >= 0; f = s.frames[static_cast<std::size_t>(f)].parent) {
    const SceneFrame& fr = s.frames[static_cast<std::size_t>(f)];
    const SceneJoint& j = fr.joint;
    Eigen::Vector3d moved = p;
    if (j.type == SceneJoint::Type::Revolute)
      moved = Eigen::AngleAxisd(j.scale * x[j.states[0]] + j.offset, j.axis.normalized()) * p;
    else if (j.type == SceneJoint::Type::Prismatic)
      moved = p + j.axis.normalized() * (j.scale * x[j.states[0]] + j.offset);
    else if (j.type == SceneJoint::Type::FloatingQuaternion)
      moved = Eigen::Quaterniond(x[j.states[6]], x[j.states[3]], x[j.states[4]], x[j.states[5]])
                      .normalized() *
                  p +
              Eigen::Vector3d(x[j.states[0]], x[j.states[1]], x[j.states[2]]);
    else if (j.type == SceneJoint::Type::FloatingRpy)
      moved = (Eigen::AngleAxisd(x[j.states[5]], Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(x[j.states[4]], Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(x[j.states[3]], Eigen::Vector3d::UnitX())) *
                  p +
              Eigen::Vector3d(x[j.states[0]], x[j.states[1]], x[j.states[2]]);
    p = fr.origin_rotation * moved + fr.origin_position;
  }
  return p;
}

TEST(ModelScenes, CartPoleTipIsWhereTheModelPutsIt) {
  const CartPole model;
  const Scene s = cartPoleScene(model, 30.0);
  ASSERT_NO_THROW(s.validate(4, 1));
  // The model: theta = 0 hangs down, the tip at (p + l sin(theta), -l cos(theta)) in x-z.
  for (double theta : {0.0, 0.7, M_PI / 2, M_PI, -2.0}) {
    Eigen::VectorXd x(4);
    x << 0.4, theta, 0.0, 0.0;
    const Eigen::Vector3d tip = worldPoint(s, 1, x, {0.0, 0.0, -model.pole_length});
    EXPECT_NEAR(tip.x(), 0.4 + model.pole_length * std::sin(theta), 1e-12) << theta;
    EXPECT_NEAR(tip.z(), -model.pole_length * std::cos(theta), 1e-12) << theta;
  }
}

TEST(ModelScenes, SatelliteThrustersSitWhereTheUrdfPutsThem) {
  const SatelliteModel sat =
      loadSatelliteUrdf(std::string(JETDDP_TEST_DATA_DIR) + "/satellite/satellite.urdf");
  std::array<double, 18> umax;
  umax.fill(50.0);
  umax[0] = umax[1] = 200.0;
  const Scene s = thrusterBodyScene(sat, umax);
  ASSERT_NO_THROW(s.validate(13, 18));
  ASSERT_EQ(s.effectors.size(), 18u);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(13);
  x << 1, 2, 3, 0, 0, std::sin(0.25), std::cos(0.25), 0, 0, 0, 0, 0, 0;  // yawed by 0.5 rad
  for (int i = 0; i < 18; ++i) {
    const SceneEffector& e = s.effectors[static_cast<std::size_t>(i)];
    EXPECT_EQ(e.control, i);
    EXPECT_EQ(e.type, SceneEffector::Type::Plume);
    EXPECT_NEAR((e.direction - sat.thrusters[static_cast<std::size_t>(i)].direction).norm(), 0.0,
                1e-15);
    // The nozzle sits just behind the thruster frame, along its push direction.
    const Eigen::Vector3d nozzle =
        worldPoint(s, e.frame, x, sat.thrusters[static_cast<std::size_t>(i)].position);
    const Eigen::Vector3d expected = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                                         sat.thrusters[static_cast<std::size_t>(i)].position +
                                     Eigen::Vector3d(1, 2, 3);
    EXPECT_NEAR((nozzle - expected).norm(), 0.0, 1e-12) << i;
  }
  // A 50 N thruster's plume at its bound is a quarter as long as a 200 N one's.
  EXPECT_NEAR(s.effectors[2].length / s.effectors[0].length, 0.25, 1e-12);
}

TEST(ModelScenes, KinematicTreeFramesFollowForwardKinematics) {
  const KinematicTree tree = loadKinematicTree(
      std::string(JETDDP_TEST_DATA_DIR) + "/robots/branch_robot.urdf",
      std::string(JETDDP_TEST_DATA_DIR) + "/robots/branch_robot.srdf", "whole_body");
  const Scene s = kinematicTreeScene(tree, 0);
  ASSERT_NO_THROW(s.validate(2 * tree.coordinates(), tree.coordinates()));
  // Every joint frame's origin is its child link's origin, as linkPose computes it.
  Eigen::VectorXd q(tree.coordinates());
  for (int i = 0; i < q.size(); ++i) q[i] = 0.3 * std::sin(1.7 * i + 0.4);
  for (int j = 0; j < tree.joints(); ++j) {
    const int link = tree.linkIndex(tree.jointSpec(j).child_link);
    const FramePose<double> X = tree.linkPose(link, q.data());
    const Eigen::Vector3d p = worldPoint(s, j + 1, q, Eigen::Vector3d::Zero());
    EXPECT_NEAR((p - X.p).norm(), 0.0, 1e-12) << tree.jointSpec(j).name;
    const Eigen::Vector3d tip = worldPoint(s, j + 1, q, Eigen::Vector3d(0.1, -0.2, 0.3));
    EXPECT_NEAR((tip - (X.R * Eigen::Vector3d(0.1, -0.2, 0.3) + X.p)).norm(), 0.0, 1e-12);
  }
  // A sphere per movable coordinate, coloured by the control that moves it.
  int lit = 0;
  for (const SceneShape& shape : s.shapes) lit += shape.control >= 0 ? 1 : 0;
  EXPECT_EQ(lit, tree.coordinates() - tree.baseCoordinates());
}

}  // namespace
}  // namespace jetddp
