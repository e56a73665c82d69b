// Experiment A of the paper: the cart-pole swing-up (docs/problems.md, section 4).
//
//   T = 200 knots, dt = 0.01 s, explicit Euler, x0 = [0, 0, 0, 0], goal [0, pi, 0, 0],
//   Q = 0 on running knots, Qf = 100 I, |u| <= 30 N, control cost lambda * sum l(u; beta)
//   with R = 0 (default: Huber, beta 1e-3, lambda 25).
// Beyond the paper: a finite track, |p| <= track_limit at the knots 0 .. N-2, and the goal as a
// terminal equality instead of the penalty (terminal_equality), both constraints for
// solvers/augmented_lagrangian.hpp.
//
//   jetddp::CartPoleSwingUpSettings s;  s.control.loss = jetddp::LossKind::L2;
//   auto problem = jetddp::makeCartPoleSwingUp(s);
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "constraints/state_bounds_constraint.hpp"
#include "constraints/state_equality_constraint.hpp"
#include "core/error.hpp"
#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/cart_pole.hpp"
#include "models/integrators.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// The paper's cart-pole swing-up (docs/problems.md, section 4), its defaults.
struct CartPoleSwingUpSettings {
  int knots = 200;                                    // N
  double dt = 0.01;                                   // s
  Integrator integrator = Integrator::ExplicitEuler;  // the paper's
  double terminal_weight = 100.0;  // Qf = this times I on (p, theta, pdot, thetadot)
  double force_limit = 30.0;       // N: |u| <= this
  // Constraints (solved by the augmented Lagrangian): |p| <= track_limit at every knot
  // (infinite: none), and the goal reached exactly instead of the terminal penalty.
  double track_limit = INFINITY;   // m; infinite: no track constraint
  bool terminal_equality = false;  // the goal as an equality, without the terminal penalty
  ControlLossSettings control;     // the control loss (huber, beta 1e-3, lambda 25 by default)
  CartPole model;                  // masses and lengths (models/cart_pole.hpp)
};

using CartPoleModel = Discretized<CartPole>;             // the cart-pole stepped by an integrator
using CartPoleProblem = ShootingProblem<CartPoleModel>;  // its problem

// Upright and at rest at the origin: (p, theta, pdot, thetadot) = (0, pi, 0, 0).
inline Eigen::Vector4d cartPoleGoal() { return Eigen::Vector4d(0.0, M_PI, 0.0, 0.0); }

// The solver settings of the paper's public cart-pole configuration (docs/problems.md, section 4):
// BoxFDDP, up to 1000 iterations, gradient tolerance 1e-5 (also the pendulum's and the double
// integrator's, and SolverOptions' own defaults), and beyond the paper: 5 smoothing stages
// (widths 10, 3, 0.9, 0.27, 0.081 N), each to a relative cost change of 1e-6, regularisation
// 1e-3 instead of the paper's 0.1, and a cost tolerance of 1e-7 instead of 1e-6 (at 1e-6 the
// last stage stops while the small controls of the off phases are still on their way to zero:
// Huber 25 ends with 6 zeros instead of 110, 0.1% above its best cost). Measured on the
// seven sparse settings of docs/sparse_convergence.md: every cost within 0.03% of the best
// known optimum and 95-100% of its zeros, in 133-319 iterations; the paper's settings (reg
// 0.1, no smoothing, Taylor models) stop 1-56% above, after 281-1000 iterations.
// paperCartPoleSwingUpSolverOptions() gives those.
inline SolverOptions cartPoleSwingUpSolverOptions() {
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 1000;
  o.gradient_tolerance = 1e-5;
  o.cost_tolerance = 1e-7;
  o.reg_init = 1e-3;
  o.smoothing_stages = 5;
  o.smoothing_tolerance = 1e-6;
  o.smoothing_stage_iterations = 200;
  return o;
}

// The paper's settings as the paper ran them: cost tolerance 1e-6, regularisation 0.1, no
// smoothing continuation, Taylor models of every loss.
inline SolverOptions paperCartPoleSwingUpSolverOptions() {
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.cost_tolerance = 1e-6;
  o.reg_init = 0.1;
  o.smoothing_stages = 0;
  o.loss_model = LossModel::Taylor;
  return o;
}

// The swing-up of `s` from hanging at rest: the control loss at every knot, the terminal
// penalty (or equality) and the force bounds; InvalidInput naming a bad setting.
inline CartPoleProblem makeCartPoleSwingUp(const CartPoleSwingUpSettings& s = {}) {
  require(s.force_limit > 0.0, "cart-pole: force limit must be > 0, got ", s.force_limit);
  CartPoleProblem problem(CartPoleModel{s.model, s.integrator}, s.knots, s.dt,
                          Eigen::Vector4d::Zero());
  using Space = CartPoleModel::StateSpace;
  problem.running.push_back(std::make_shared<ControlLossCost<4, 4, 1>>(
      Eigen::Matrix<double, 1, 1>::Zero(), s.control.makeLoss<1>()));
  if (s.terminal_equality)
    problem.terminal_constraints.push_back(stateEquality<Space, 1>(cartPoleGoal(), "goal"));
  else
    problem.terminal.push_back(std::make_shared<StateTrackingCost<Space, 1>>(
        cartPoleGoal(), Eigen::Vector4d::Constant(s.terminal_weight)));
  require(s.track_limit > 0.0, "cart-pole: track limit must be > 0, got ", s.track_limit);
  if (std::isfinite(s.track_limit))
    problem.constraints.push_back(
        stateBounds<Space, 1, 1>({0}, Eigen::Matrix<double, 1, 1>(-s.track_limit),
                                 Eigen::Matrix<double, 1, 1>(s.track_limit), "track_limit"));
  problem.setControlBounds(Eigen::Matrix<double, 1, 1>(-s.force_limit),
                           Eigen::Matrix<double, 1, 1>(s.force_limit));
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<CartPoleModel>;
}  // namespace jetddp
#endif
