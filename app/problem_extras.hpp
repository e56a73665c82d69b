// Problem-specific fields of the summary, beyond the common ones.
//
// Satellite: per-thruster impulse (sum over knots of |u| dt, N s, in control order), and the
// position / orientation errors against the reference at the last knot and at each stage end
// (every 350 knots).
//   auto extras = jetddp::problemExtras(problem, trajectory, references);
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "problems/satellite_tracking.hpp"

namespace jetddp {

using SummaryExtras = std::vector<std::pair<std::string, std::vector<double>>>;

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
  return {{"thruster_impulse_Ns", impulse},
          {"final_position_error_m", {final_error.head<3>().norm()}},
          {"final_orientation_error_rad", {final_error.segment<3>(3).norm()}},
          {"stage_end_position_error_m", stage_position},
          {"stage_end_orientation_error_rad", stage_orientation}};
}

}  // namespace jetddp
