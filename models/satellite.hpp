// The satellite of the paper's experiment B: 5000 kg, inertia diag(12500, 12500, 32000) kg m^2,
// 18 thrusters, each pushing along the -z axis of its own frame (no gravity).
//
// Control order (docs/problems.md, section 5): bot_0, top_0 (main thrusters, [0, 200] N), then
// bot_1..bot_8, top_1..top_8 (steering thrusters, [0, 50] N). A thruster frame is given as in URDF:
// position xyz and roll-pitch-yaw of its fixed joint to the base; its push direction is R(rpy) (0,
// 0, -1).
//
//   jetddp::SatelliteModel sat = jetddp::defaultSatellite();      // shipped numbers
//   // or jetddp::loadSatelliteUrdf(path) (models/satellite_urdf.hpp)
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "models/thruster_rigid_body.hpp"

namespace jetddp {

// The satellite's thrusters: 2 main, 16 steering.
inline constexpr int kSatelliteThrusters = 18;
// The satellite as a thruster rigid body.
using SatelliteModel = ThrusterRigidBody<kSatelliteThrusters>;

// Frame names of the thrusters in the paper's control order (URDF links "thruster_<name>").
inline std::vector<std::string> satelliteThrusterOrder() {
  std::vector<std::string> names = {"bot_0", "top_0"};
  for (const char* side : {"bot", "top"})
    for (int i = 1; i <= 8; ++i) names.push_back(std::string(side) + "_" + std::to_string(i));
  return names;
}

// The push direction of a thruster frame with roll-pitch-yaw (URDF: R = Rz(y) Ry(p) Rx(r)).
inline Thruster thrusterFromFrame(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return Thruster{xyz, (R * Eigen::Vector3d(0.0, 0.0, -1.0)).normalized()};
}

// The shipped satellite: the paper's mass and inertia, thruster frames of the public model
// (main thrusters on the z axis, steering thrusters on two rings at z = -2 and z = 1.5).
inline SatelliteModel defaultSatellite() {
  struct Frame {
    double x, y, z, roll, pitch, yaw;
  };
  // bot_0, top_0, bot_1..bot_8, top_1..top_8.
  const Frame frames[kSatelliteThrusters] = {
      {0, 0, -2.4, 0, -3.1415, 0},     {0, 0, 1.7, 0, 0, 0},
      {1.0, -1.2, -2, 1.57, 0, 1.57},  {-1.0, 1.2, -2, 0, -1.57, 0},
      {0.9, 1.4, -2, -1.57, 0, 0},     {-0.9, -1.4, -2, 1.57, 0, 0},
      {0.9, -1.4, -2, 1.57, 0, 0},     {-0.9, 1.4, -2, -1.57, 0, 0},
      {1.0, 1.2, -2, 0, 1.57, 0},      {-1.0, -1.2, -2, 0, -1.57, 0},
      {1.0, -1.2, 1.5, 1.57, 0, 1.57}, {-1.0, 1.2, 1.5, 0, -1.57, 0},
      {0.9, 1.4, 1.5, -1.57, 0, 0},    {-0.9, -1.4, 1.5, 1.57, 0, 0},
      {0.9, -1.4, 1.5, 1.57, 0, 0},    {-0.9, 1.4, 1.5, -1.57, 0, 0},
      {1.0, 1.2, 1.5, 0, 1.57, 0},     {-1.0, -1.2, 1.5, 0, -1.57, 0}};
  SatelliteModel sat;
  sat.mass = 5000.0;
  sat.inertia = Eigen::Vector3d(12500.0, 12500.0, 32000.0).asDiagonal();
  const std::vector<std::string> names = satelliteThrusterOrder();
  for (int i = 0; i < kSatelliteThrusters; ++i) {
    const Frame& f = frames[i];
    sat.thrusters[i] = thrusterFromFrame({f.x, f.y, f.z}, {f.roll, f.pitch, f.yaw});
    sat.thrusters[i].name = names[i];
  }
  sat.validate();
  return sat;
}

}  // namespace jetddp
