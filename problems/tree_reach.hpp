// Reaching with one link of a kinematic tree while others hold their pose: the problem of
// the Valkyrie experiment (docs/problems.md, section 6) for any tree with NQ generalised
// coordinates.
//
//   model: JointSpaceDoubleIntegrator<NQ> (q_dd = u, explicit Euler), x0 = [q0, 0]
//   running (times dt):  sum_h w_hold c_hold(h)  +  w_limit c_limits  +  control loss
//   terminal:            w_reach |p_reach(q_N) - p*|^2 + sum_h w_hold c_hold(h)
//                        + w_limit c_limits + w_vel |qd_N|^2
//   bounds |u_i| <= control_limit
// Hold costs keep each hold link at its pose at q0 (costs/frame_pose_hold_cost.hpp); joint
// limits are the tree's, shrunk by limit_margin of the range on each side.
//
//   auto problem = jetddp::makeTreeReach<10>(tree, settings);
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "constraints/state_bounds_constraint.hpp"
#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/frame_pose_hold_cost.hpp"
#include "costs/frame_position_cost.hpp"
#include "costs/joint_limit_cost.hpp"
#include "costs/joint_velocity_cost.hpp"
#include "models/joint_space_double_integrator.hpp"
#include "models/kinematic_tree.hpp"
#include "problems/control_loss_settings.hpp"

namespace jetddp {

// A kinematic tree's reach (Valkyrie's of docs/problems.md, section 6), its settings.
struct TreeReachSettings {
  int knots = 21;                                    // T = 20 intervals
  double dt = 0.1;                                   // s
  std::vector<double> start;                         // q0, one value per coordinate
  std::string reach_link;                            // the link whose origin reaches ...
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // ... this point (m, world)
  std::vector<std::string> hold_links;               // links held at their pose at q0
  double reach_weight = 1e3;                         // terminal weight on the reach error
  double hold_weight = 1e3;                          // weight on the held links' drift
  double limit_weight = 1e3;                         // the soft joint-limit penalty's
  double limit_margin = 0.01;                        // the limits shrunk by this of the range
  // The joint limits as constraints (lo <= q <= hi at every knot, the terminal one included;
  // the augmented Lagrangian) instead of the soft penalty of limit_weight.
  bool hard_joint_limits = false;
  double velocity_weight = 1e3;  // terminal weight on the joint velocities (at rest)
  double control_limit = 50.0;   // |qdd_i| <= this
  ControlLossSettings control;   // the loss on the joint accelerations
};

// A reach over NQ coordinates: state (q, qd), control qdd.
template <int NQ>
using TreeReachProblem = ShootingProblem<JointSpaceDoubleIntegrator<NQ>>;

// x0 = (q0, 0) of `s`; InvalidInput when q0 has not NQ values.
template <int NQ>
Eigen::Matrix<double, 2 * NQ, 1> treeReachStart(const TreeReachSettings& s) {
  require(static_cast<int>(s.start.size()) == NQ, "tree reach: the start posture has ",
          s.start.size(), " values, expected ", NQ);
  Eigen::Matrix<double, 2 * NQ, 1> x0 = Eigen::Matrix<double, 2 * NQ, 1>::Zero();
  for (int i = 0; i < NQ; ++i) x0[i] = s.start[static_cast<std::size_t>(i)];
  return x0;
}

// The reach of `s` on `tree` (the file header has its terms); InvalidInput naming the culprit.
template <int NQ>
TreeReachProblem<NQ> makeTreeReach(const std::shared_ptr<const KinematicTree>& tree,
                                   const TreeReachSettings& s) {
  require(tree != nullptr, "tree reach: no kinematic tree");
  require(tree->coordinates() == NQ, "tree reach: the tree has ", tree->coordinates(),
          " generalised coordinates, expected ", NQ);
  require(std::isfinite(s.control_limit) && s.control_limit > 0.0,
          "tree reach: control limit must be finite and > 0, got ", s.control_limit);
  const Eigen::Matrix<double, 2 * NQ, 1> x0 = treeReachStart<NQ>(s);
  const Eigen::Matrix<double, NQ, 1> q0 = x0.template head<NQ>();
  JointSpaceDoubleIntegrator<NQ> model;
  model.coordinate_names = tree->coordinateNames();
  TreeReachProblem<NQ> problem(model, s.knots, s.dt, x0);
  auto limits = std::make_shared<JointLimitCost<NQ>>(*tree, s.limit_weight, s.limit_margin);
  if (s.hard_joint_limits) {
    std::array<int, NQ> index;
    Eigen::Matrix<double, NQ, 1> lo, hi;
    for (int i = 0; i < NQ; ++i) {
      index[static_cast<std::size_t>(i)] = i;
      lo[i] = tree->lower(i);  // +-inf for the floating base and continuous joints: no row
      hi[i] = tree->upper(i);
    }
    using Space = typename TreeReachProblem<NQ>::StateSpace;
    auto hard = stateBounds<Space, NQ, NQ>(index, lo, hi, "joint_limits");
    problem.constraints.push_back(hard);
    problem.terminal_constraints.push_back(hard);
  }
  for (const std::string& link : s.hold_links) {
    auto hold = std::make_shared<FramePoseHoldCost<NQ>>(tree, link, q0, s.hold_weight);
    problem.running.push_back(hold);
    problem.terminal.push_back(hold);
  }
  if (!s.hard_joint_limits) problem.running.push_back(limits);
  problem.running.push_back(std::make_shared<ControlLossCost<2 * NQ, 2 * NQ, NQ>>(
      Eigen::Matrix<double, NQ, 1>::Zero(), s.control.makeLoss<NQ>()));
  problem.terminal.push_back(
      std::make_shared<FramePositionCost<NQ>>(tree, s.reach_link, s.target, s.reach_weight));
  if (!s.hard_joint_limits) problem.terminal.push_back(limits);
  problem.terminal.push_back(std::make_shared<JointVelocityCost<NQ>>(s.velocity_weight));
  problem.setControlBounds(Eigen::Matrix<double, NQ, 1>::Constant(-s.control_limit),
                           Eigen::Matrix<double, NQ, 1>::Constant(s.control_limit));
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<JointSpaceDoubleIntegrator<38>>;
extern template class DdpSolver<JointSpaceDoubleIntegrator<10>>;
}  // namespace jetddp
#endif
