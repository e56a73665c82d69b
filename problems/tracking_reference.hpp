// Per-knot rigid-body references: read from CSV, or generated from hold-then-ramp stages.
//
// CSV (like com_tracking_reference.csv): '#' comment lines, one header line naming the 13
// columns px py pz qx qy qz qw vx vy vz wx wy wz (read by name, in any order; a missing,
// repeated or unknown name is refused), then one row per knot of finite numbers. The
// quaternion is normalised; errors name the file and line ("no column 'qw'", "px is not
// finite").
// Stages: starting from `start`, stage k holds its start pose for `hold` knots, then ramps to
// the next pose over `ramp` knots: position linearly, orientation by slerp; velocities zero.
//
//   auto refs = jetddp::loadRigidBodyReference("com_tracking_reference.csv");
//   auto gen  = jetddp::stagedReference(start, {{{0,0,0}, {0,-M_PI/2,0}}, ...}, 50, 300, 1400);
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rigid_body_state_space.hpp"
#include "io/csv_table.hpp"

namespace jetddp {

// (px py pz, qx qy qz qw, vx vy vz, wx wy wz): a pose, its velocity and angular velocity.
using RigidBodyState = Eigen::Matrix<double, 13, 1>;

// The reference in a table read from `path` (named in messages).
inline std::vector<RigidBodyState> rigidBodyReference(const CsvTable& table) {
  const std::string& path = table.source;
  static const char* const kNames[13] = {"px", "py", "pz", "qx", "qy", "qz", "qw",
                                         "vx", "vy", "vz", "wx", "wy", "wz"};
  // By name: a file with its columns in another order means the same reference (read by
  // position it would track a pose 2e6 times off).
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const std::string& name = table.header[c];
    require(std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames), "reference ",
            path, ": unknown column '", name,
            "' (expected px,py,pz,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz)");
    for (std::size_t d = 0; d < c; ++d)
      require(table.header[d] != name, "reference ", path, ": column '", name, "' is given twice");
  }
  int column[13];
  for (int i = 0; i < 13; ++i) {
    const auto at = std::find(table.header.begin(), table.header.end(), kNames[i]);
    require(at != table.header.end(), "reference ", path, ": no column '", kNames[i], "'");
    column[i] = static_cast<int>(at - table.header.begin());
  }
  std::vector<RigidBodyState> refs;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    RigidBodyState x;
    for (int i = 0; i < 13; ++i) {
      x[i] = table.rows[r][static_cast<std::size_t>(column[i])];
      require(std::isfinite(x[i]), "reference ", path, " line ", table.lines[r], ": ", kNames[i],
              " is not finite");
    }
    const double norm = x.segment<4>(3).norm();
    require(norm > 1e-9, "reference ", path, " line ", table.lines[r], ": zero quaternion");
    x.segment<4>(3) /= norm;
    refs.push_back(x);
  }
  require(!refs.empty(), "reference ", path, ": no data rows");
  return refs;
}

// The reference CSV at `path` (the file header has its columns); InvalidInput naming the line.
inline std::vector<RigidBodyState> loadRigidBodyReference(const std::string& path) {
  CsvTable table;
  try {
    table = readCsvTable(path);  // header row, comments, CRLF; errors name file and line
  } catch (const InvalidInput& e) {
    throw InvalidInput(concat("reference ", e.what()));
  }
  return rigidBodyReference(table);
}

// A target pose of a stage: position change and rotation (axis * angle, body frame) relative
// to the stage's start.
struct StageMotion {
  Eigen::Vector3d translation;  // m
  Eigen::Vector3d rotation;     // axis * angle, rad
};

// `knots` knots of the staged reference of the file header (the last pose held to the end).
inline std::vector<RigidBodyState> stagedReference(const RigidBodyState& start,
                                                   const std::vector<StageMotion>& stages, int hold,
                                                   int ramp, int knots) {
  require(hold >= 0 && ramp > 0, "staged reference: need hold >= 0 and ramp > 0");
  require(knots >= 1, "staged reference: needs at least one knot");
  std::vector<Eigen::Vector3d> positions = {start.head<3>()};
  std::vector<Eigen::Quaterniond> orientations = {
      Eigen::Quaterniond(start[6], start[3], start[4], start[5]).normalized()};
  for (const StageMotion& s : stages) {
    positions.push_back(positions.back() + s.translation);
    const double angle = s.rotation.norm();
    const Eigen::Quaterniond dq =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.rotation / angle))
                  : Eigen::Quaterniond::Identity();
    orientations.push_back(orientations.back() * dq);
  }
  const int length = hold + ramp;
  std::vector<RigidBodyState> refs(static_cast<std::size_t>(knots), RigidBodyState::Zero());
  for (int t = 0; t < knots; ++t) {
    int s = t / length;
    const int tau = t - s * length;
    double fraction = tau <= hold ? 0.0 : static_cast<double>(tau - hold) / ramp;
    if (s >= static_cast<int>(stages.size())) {  // after the last stage: hold its end pose
      s = static_cast<int>(stages.size());
      fraction = 0.0;
    }
    const std::size_t a = static_cast<std::size_t>(s);
    const std::size_t b = std::min(a + 1, positions.size() - 1);
    RigidBodyState& x = refs[static_cast<std::size_t>(t)];
    x.head<3>() = (1.0 - fraction) * positions[a] + fraction * positions[b];
    const Eigen::Quaterniond q = orientations[a].slerp(fraction, orientations[b]);
    x.segment<4>(3) << q.x(), q.y(), q.z(), q.w();
  }
  return refs;
}

}  // namespace jetddp
