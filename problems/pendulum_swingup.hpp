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

struct PendulumSwingUpSettings {
  int knots = 100;
  double dt = 0.05;
  Integrator integrator = Integrator::RK4;
  double terminal_weight = 100.0;
  double torque_limit = 5.0;
  ControlLossSettings control;
  Pendulum model;
};

using PendulumModel = Discretized<Pendulum>;
using PendulumProblem = ShootingProblem<PendulumModel>;

inline Eigen::Vector2d pendulumGoal() { return Eigen::Vector2d(M_PI, 0.0); }

// Solved with the library's defaults, the cart-pole's settings (BoxFDDP, up to 1000
// iterations, gradient tolerance 1e-5, cost tolerance 1e-6, regularisation 0.1).
inline SolverOptions pendulumSwingUpSolverOptions() { return SolverOptions{}; }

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
