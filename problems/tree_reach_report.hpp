// What a tree-reach solution did (docs/problems.md, section 6), from the problem's own terms.
//
//   coordinate_names     the NQ generalised coordinates, in state order
//   active_joints        coordinates whose speed |qd_i| exceeds 1e-3 at some knot, by name
//   reach_error          |p_reach(q_N) - p*| (m), the palm error
//   hold_drift           per held link, max over knots of |p(q_t) - p0| (m)
//   hold_rotation_drift  per held link, max over knots of |e(R0, R(q_t))| = |sin(angle)|
//   joint_limit_violation  largest excursion beyond the URDF limits (rad or m), 0 inside
//   max_speed            largest |qd_i| over knots and coordinates
//
//   jetddp::TreeReachReport r = jetddp::treeReachReport(problem, solver.solution());
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "problems/tree_reach.hpp"

namespace jetddp {

// Speed above which a coordinate counts as moving (docs/problems.md, section 6).
constexpr double kActiveJointSpeed = 1e-3;

// The file header's measures of one tree-reach solution.
struct TreeReachReport {
  std::vector<std::string> coordinate_names;  // all NQ, in state order
  std::vector<std::string> active_joints;     // moving faster than kActiveJointSpeed somewhere
  double reach_error = NAN;                   // m, the palm error (NaN: no reach term)
  std::vector<std::string> hold_links;        // the held links, in the problem's order
  std::vector<double> hold_drift;             // m, per held link
  std::vector<double> hold_rotation_drift;    // |sin(angle)|, per held link
  double joint_limit_violation = 0.0;         // rad or m beyond the URDF limits, 0 inside
  double max_speed = 0.0;                     // the largest |qd_i|
};

// The report of `traj` on `problem` (its reach, hold and limit terms read back).
template <int NQ>
TreeReachReport treeReachReport(const TreeReachProblem<NQ>& problem,
                                const Trajectory<2 * NQ, NQ>& traj) {
  TreeReachReport r;
  const KinematicTree* tree = nullptr;
  for (const auto& term : problem.terminal)
    if (const auto* reach = dynamic_cast<const FramePositionCost<NQ>*>(term.get())) {
      tree = &reach->tree();
      r.reach_error = reach->distance(traj.X.back());
    }
  for (int i = 0; i < NQ; ++i)
    r.coordinate_names.push_back(tree != nullptr ? tree->coordinateNames()[i]
                                                 : "q" + std::to_string(i));
  std::vector<double> speed(NQ, 0.0);
  for (const auto& x : traj.X)
    for (int i = 0; i < NQ; ++i) {
      speed[i] = std::max(speed[i], std::abs(x[NQ + i]));
      if (tree != nullptr && tree->limited(i))
        r.joint_limit_violation =
            std::max({r.joint_limit_violation, tree->lower(i) - x[i], x[i] - tree->upper(i)});
    }
  for (int i = 0; i < NQ; ++i) {
    r.max_speed = std::max(r.max_speed, speed[i]);
    if (speed[i] > kActiveJointSpeed) r.active_joints.push_back(r.coordinate_names[i]);
  }
  for (const auto& term : problem.running)
    if (const auto* hold = dynamic_cast<const FramePoseHoldCost<NQ>*>(term.get())) {
      double p = 0.0, a = 0.0;
      for (const auto& x : traj.X) {
        const Eigen::Vector2d d = hold->drift(x);
        p = std::max(p, d[0]);
        a = std::max(a, d[1]);
      }
      r.hold_drift.push_back(p);
      r.hold_rotation_drift.push_back(a);
      r.hold_links.push_back(tree != nullptr ? tree->linkName(hold->link()) : term->name());
    }
  return r;
}

}  // namespace jetddp
