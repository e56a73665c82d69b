// A quadrotor flying from hover to a hover pose, with sparse deviations from hover thrust.
//
//   T = 101 knots, dt = 0.02 s (2 s), semi-implicit Euler on SE(3) (models/quadrotor.hpp).
//   x0 = hover at the origin, level; goal: hover at `target` (m) with yaw `target_yaw` (rad)
//   about z, at rest. Terminal cost Qf (x_N - goal)^T (x_N - goal) on the tangent difference
//   (position and attitude 1e3, velocities 1e2); running cost dt * lambda * l(f - f_hover;
//   beta) per rotor, R = 0; rotor thrusts bounded to [0, max_thrust] (default 2.5 x hover).
//   Default loss: Huber, beta 1e-2 N, lambda 10: rotors hold hover except for short bursts.
//
//   jetddp::QuadrotorFlightSettings s;  s.target = {1.0, 0.5, 0.3};
//   jetddp::QuadrotorProblem problem = jetddp::makeQuadrotorFlight(s);
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/quadrotor.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// A quadrotor's flight from hover at the origin to hover at a target pose, its defaults.
struct QuadrotorFlightSettings {
  int knots = 101;                        // N
  double dt = 0.02;                       // s
  Eigen::Vector3d target{1.0, 0.5, 0.3};  // m: where it ends, hovering
  double target_yaw = 0.5;                // rad
  double pose_weight = 1e3;               // terminal weight on position and attitude
  double velocity_weight = 1e2;           // ... and on the velocities
  double max_thrust_factor = 2.5;         // upper rotor bound, in units of the hover thrust
  Quadrotor model;                        // mass, arm, inertia (models/quadrotor.hpp)
  // Huber (beta 1e-2 N, lambda 10) on each rotor's deviation from the hover thrust.
  ControlLossSettings control = [] {
    ControlLossSettings c;
    c.loss = LossKind::Huber;
    c.beta = {1e-2};
    c.lambda = {10.0};
    return c;
  }();
};

using QuadrotorProblem = ShootingProblem<Quadrotor>;  // its problem (SE(3) state)

// Hover at `position` with yaw `yaw`, at rest.
inline Eigen::Matrix<double, 13, 1> quadrotorHover(const Eigen::Vector3d& position, double yaw) {
  Eigen::Matrix<double, 13, 1> x = Eigen::Matrix<double, 13, 1>::Zero();
  x.head<3>() = position;
  x[5] = std::sin(0.5 * yaw);
  x[6] = std::cos(0.5 * yaw);
  return x;
}

// Hover at the target of `s`.
inline Eigen::Matrix<double, 13, 1> quadrotorFlightGoal(const QuadrotorFlightSettings& s = {}) {
  return quadrotorHover(s.target, s.target_yaw);
}

// The solver settings this problem is solved with by default (BoxFDDP: the rotor bounds).
inline SolverOptions quadrotorFlightSolverOptions() {
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 500;
  o.gradient_tolerance = 1e-5;
  o.cost_tolerance = 1e-7;
  o.reg_init = 1e-3;
  return o;
}

// The flight of `s`: the rotor loss about hover, the terminal pose and velocity penalty, rotor
// bounds [0, max_thrust_factor hover]; InvalidInput naming a bad setting.
inline QuadrotorProblem makeQuadrotorFlight(const QuadrotorFlightSettings& s = {}) {
  s.model.validate();
  require(s.max_thrust_factor > 1.0, "quadrotor: max_thrust_factor must be > 1 (above hover), got ",
          s.max_thrust_factor);
  require(s.target.allFinite() && std::isfinite(s.target_yaw),
          "quadrotor: the target must be finite");
  QuadrotorProblem problem(s.model, s.knots, s.dt, quadrotorHover(Eigen::Vector3d::Zero(), 0.0));
  using Space = RigidBodyStateSpace;
  const Eigen::Vector4d hover = Eigen::Vector4d::Constant(s.model.hoverThrust());
  problem.running.push_back(std::make_shared<ControlLossCost<13, 12, 4>>(
      Eigen::Vector4d::Zero(), s.control.makeLoss<4>(), hover));
  Eigen::Matrix<double, 12, 1> Qf;
  Qf << Eigen::Matrix<double, 6, 1>::Constant(s.pose_weight),
      Eigen::Matrix<double, 6, 1>::Constant(s.velocity_weight);
  problem.terminal.push_back(
      std::make_shared<StateTrackingCost<Space, 4>>(quadrotorFlightGoal(s), Qf));
  problem.setControlBounds(Eigen::Vector4d::Zero(), s.max_thrust_factor * hover);
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<Quadrotor>;
}  // namespace jetddp
#endif
