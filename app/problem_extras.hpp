// Problem-specific fields of the summary, beyond the common ones.
//
// Satellite: per-thruster impulse (sum over knots of |u| dt, N s, in control order), and the
// position / orientation errors against the reference at the last knot and at each stage end
// (every 350 knots).
// Tree reach (Valkyrie), from problems/tree_reach_report.hpp: active_joints (count) and
// active_joint_names, palm_error (m), feet_drift_m and feet_rotation_drift (per held link),
// hold_links, joint_limit_violation, max_joint_speed, coordinate_names (state order).
//   auto extras = jetddp::problemExtras(problem, trajectory, references);
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "problems/satellite_tracking.hpp"
#include "problems/tree_reach_report.hpp"

namespace jetddp {

struct SummaryExtras {
  std::vector<std::pair<std::string, std::vector<double>>> numbers;
  std::vector<std::pair<std::string, std::vector<std::string>>> names;
};

template <class Problem, class Traj, class Goal>
SummaryExtras problemExtras(const Problem&, const Traj&, const Goal&) {
  return {};
}

inline SummaryExtras problemExtras(const SatelliteProblem& problem,
                                   const Trajectory<13, kSatelliteThrusters>& traj,
                                   const RigidBodyState& goal) {
  std::vector<double> impulse(kSatelliteThrusters, 0.0);
  for (const auto& u : traj.U)
    for (int i = 0; i < kSatelliteThrusters; ++i) impulse[i] += std::abs(u[i]) * problem.dt;
  const auto final_error = RigidBodyStateSpace::difference(goal, traj.X.back());
  // The reference at the stage ends comes from the running tracking term.
  std::vector<double> stage_position, stage_orientation;
  const auto* tracking = dynamic_cast<const StateTrackingCost<RigidBodyStateSpace, kSatelliteThrusters>*>(
      problem.running.front().get());
  for (int end = 349; tracking != nullptr && end < problem.knots; end += 350) {
    const auto d = RigidBodyStateSpace::difference(tracking->reference(end), traj.X[end]);
    stage_position.push_back(d.head<3>().norm());
    stage_orientation.push_back(d.segment<3>(3).norm());
  }
  SummaryExtras extras;
  extras.numbers = {{"thruster_impulse_Ns", impulse},
                    {"final_position_error_m", {final_error.head<3>().norm()}},
                    {"final_orientation_error_rad", {final_error.segment<3>(3).norm()}},
                    {"stage_end_position_error_m", stage_position},
                    {"stage_end_orientation_error_rad", stage_orientation}};
  return extras;
}

template <int NQ>
SummaryExtras problemExtras(const TreeReachProblem<NQ>& problem, const Trajectory<2 * NQ, NQ>& traj,
                            const Eigen::Matrix<double, 2 * NQ, 1>&) {
  const TreeReachReport r = treeReachReport(problem, traj);
  SummaryExtras extras;
  extras.numbers = {{"active_joints", {static_cast<double>(r.active_joints.size())}},
                    {"palm_error", {r.reach_error}},
                    {"feet_drift_m", r.hold_drift},
                    {"feet_rotation_drift", r.hold_rotation_drift},
                    {"joint_limit_violation", {r.joint_limit_violation}},
                    {"max_joint_speed", {r.max_speed}}};
  extras.names = {{"active_joint_names", r.active_joints},
                  {"hold_links", r.hold_links},
                  {"coordinate_names", r.coordinate_names}};
  return extras;
}

}  // namespace jetddp
