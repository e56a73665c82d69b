// Pendulum swing-up: from hanging (theta = 0) to upright (theta = pi) at rest.
//
//   T = 100 knots, dt = 0.05 s, RK4, Q = 0 running, Qf = 100 I, |u| <= 5 N m, control cost
//   lambda * sum l(u; beta) (defaults of problems/control_loss_settings.hpp).
//
//   auto problem = jetddp::makePendulumSwingUp();
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/integrators.hpp"
#include "models/pendulum.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// A torque-limited pendulum swing-up (docs/problems.md), its defaults.
struct PendulumSwingUpSettings {
  int knots = 100;                          // N
  double dt = 0.05;                         // s
  Integrator integrator = Integrator::RK4;  // the step
  double terminal_weight = 100.0;           // Qf = this times I on (theta, thetadot)
  double torque_limit = 5.0;                // N m: |u| <= this
  ControlLossSettings control;              // the control loss (huber 25, beta 1e-3)
  Pendulum model;                           // mass, length, damping (models/pendulum.hpp)
};

using PendulumModel = Discretized<Pendulum>;             // the pendulum stepped by RK4
using PendulumProblem = ShootingProblem<PendulumModel>;  // its problem

// Upright and at rest: (theta, thetadot) = (pi, 0).
inline Eigen::Vector2d pendulumGoal() { return Eigen::Vector2d(M_PI, 0.0); }

// Solved with the library's defaults (BoxFDDP, up to 1000 iterations, gradient tolerance 1e-5,
// cost tolerance 1e-6, regularisation 0.1, the smoothing continuation of 5 stages).
inline SolverOptions pendulumSwingUpSolverOptions() { return SolverOptions{}; }

// The swing-up of `s` from hanging at rest; InvalidInput naming a bad setting.
inline PendulumProblem makePendulumSwingUp(const PendulumSwingUpSettings& s = {}) {
  require(s.torque_limit > 0.0, "pendulum: torque limit must be > 0, got ", s.torque_limit);
  PendulumProblem problem(PendulumModel{s.model, s.integrator}, s.knots, s.dt,
                          Eigen::Vector2d::Zero());
  using Space = PendulumModel::StateSpace;
  problem.running.push_back(std::make_shared<ControlLossCost<2, 2, 1>>(
      Eigen::Matrix<double, 1, 1>::Zero(), s.control.makeLoss<1>()));
  problem.terminal.push_back(std::make_shared<StateTrackingCost<Space, 1>>(
      pendulumGoal(), Eigen::Vector2d::Constant(s.terminal_weight)));
  problem.setControlBounds(Eigen::Matrix<double, 1, 1>(-s.torque_limit),
                           Eigen::Matrix<double, 1, 1>(s.torque_limit));
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<PendulumModel>;
}  // namespace jetddp
#endif
