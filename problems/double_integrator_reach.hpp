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

struct DoubleIntegratorReachSettings {
  int knots = 100;
  double dt = 0.05;
  Integrator integrator = Integrator::ExplicitEuler;
  double terminal_weight = 100.0;
  double acceleration_limit = 2.0;
  ControlLossSettings control;
};

using DoubleIntegratorModel = Discretized<DoubleIntegrator<2>>;
using DoubleIntegratorProblem = ShootingProblem<DoubleIntegratorModel>;

inline Eigen::Vector4d doubleIntegratorGoal() { return Eigen::Vector4d::Zero(); }

// Solved with the library's defaults, the cart-pole's settings (BoxFDDP, up to 1000
// iterations, gradient tolerance 1e-5, cost tolerance 1e-6, regularisation 0.1).
inline SolverOptions doubleIntegratorReachSolverOptions() { return SolverOptions{}; }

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
