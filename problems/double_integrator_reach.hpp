// Planar double integrator (D = 2) brought from rest at (1, -1) to rest at the origin.
//
//   T = 100 knots, dt = 0.05 s, explicit Euler (exact for this linear model), Q = 0 running,
//   Qf = 100 I, |u| <= 2 per axis, control cost lambda * sum l(u; beta).
//
//   auto problem = jetddp::makeDoubleIntegratorReach();
#pragma once

#include <Eigen/Core>
#include <memory>

#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// A planar point mass from (1, -1) to rest at the origin, its defaults.
struct DoubleIntegratorReachSettings {
  int knots = 100;                                    // N
  double dt = 0.05;                                   // s
  Integrator integrator = Integrator::ExplicitEuler;  // the step
  double terminal_weight = 100.0;                     // Qf = this times I on (x, y, xdot, ydot)
  double acceleration_limit = 2.0;                    // m/s^2: |u_i| <= this
  ControlLossSettings control;                        // the control loss (huber 25, beta 1e-3)
};

using DoubleIntegratorModel = Discretized<DoubleIntegrator<2>>;          // a 2-D point mass
using DoubleIntegratorProblem = ShootingProblem<DoubleIntegratorModel>;  // its problem

// At rest at the origin.
inline Eigen::Vector4d doubleIntegratorGoal() { return Eigen::Vector4d::Zero(); }

// Solved with the library's defaults (BoxFDDP, up to 1000 iterations, gradient tolerance 1e-5,
// cost tolerance 1e-6, regularisation 0.1, the smoothing continuation of 5 stages).
inline SolverOptions doubleIntegratorReachSolverOptions() { return SolverOptions{}; }

// The reach of `s`; InvalidInput naming a bad setting.
inline DoubleIntegratorProblem makeDoubleIntegratorReach(
    const DoubleIntegratorReachSettings& s = {}) {
  require(s.acceleration_limit > 0.0, "double integrator: acceleration limit must be > 0, got ",
          s.acceleration_limit);
  DoubleIntegratorProblem problem(DoubleIntegratorModel{{}, s.integrator}, s.knots, s.dt,
                                  Eigen::Vector4d(1.0, -1.0, 0.0, 0.0));
  using Space = DoubleIntegratorModel::StateSpace;
  problem.running.push_back(
      std::make_shared<ControlLossCost<4, 4, 2>>(Eigen::Vector2d::Zero(), s.control.makeLoss<2>()));
  problem.terminal.push_back(std::make_shared<StateTrackingCost<Space, 2>>(
      doubleIntegratorGoal(), Eigen::Vector4d::Constant(s.terminal_weight)));
  problem.setControlBounds(Eigen::Vector2d::Constant(-s.acceleration_limit),
                           Eigen::Vector2d::Constant(s.acceleration_limit));
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<DoubleIntegratorModel>;
}  // namespace jetddp
#endif
