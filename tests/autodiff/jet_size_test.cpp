// Models around the nested-Jet size limit of full DDP (NDX + NU = 15, 16, 17) compile with
// every solver and give exact derivatives. NDX + NU = 16 once crashed GCC 12 (an internal
// compiler error on the force-inlined second-order pass; autodiff/dynamics_derivatives.hpp).
#include <gtest/gtest.h>

#include <random>

#include "autodiff/derivative_check.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/quadrotor.hpp"
#include "models/thruster_rigid_body.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {
namespace {

using State = Eigen::Matrix<double, 13, 1>;

// A rigid body with NT thrusters: NDX + NU = 12 + NT.
template <int NT>
ThrusterRigidBody<NT> bodyWith() {
  ThrusterRigidBody<NT> b;
  b.mass = 2.0;
  b.inertia = Eigen::Vector3d(0.5, 0.7, 0.9).asDiagonal();
  for (int i = 0; i < NT; ++i) {
    const double a = 2.0 * M_PI * i / NT;
    b.thrusters[i] = Thruster{{std::cos(a), std::sin(a), 0.3 * i - 0.5},
                              Eigen::Vector3d(-std::sin(a), std::cos(a), 0.5).normalized()};
  }
  b.validate();
  return b;
}

State someState() {
  State x;
  x << 0.1, -0.2, 0.3, 0.1, 0.2, -0.3, 0.9, 0.5, -0.1, 0.2, 0.3, -0.4, 0.1;
  x.segment<4>(3).normalize();
  return x;
}

// Derivative checks plus one solve with each solver (a small reach, a few iterations).
template <class Model>
void checkModel(const Model& model, bool second_order) {
  constexpr int NU = Model::NU;
  using Control = Eigen::Matrix<double, NU, 1>;
  const Control u = Control::LinSpaced(0.2, 1.0);
  const DerivativeCheck first = checkDynamicsDerivatives(model, someState(), u, 0.05);
  EXPECT_TRUE(first.passed(1e-7)) << first.report();
  if (second_order) {
    const DerivativeCheck second = checkSecondOrderDerivatives(
        model, someState(), u, 0.05, Eigen::Matrix<double, 12, 1>::LinSpaced(-1.0, 1.0));
    EXPECT_TRUE(second.passed(1e-6)) << second.report();
  }
  ShootingProblem<Model> problem(model, 21, 0.05, someState());
  problem.running.push_back(std::make_shared<ControlLossCost<13, 12, NU>>(
      Control::Constant(1e-2), ElementwiseLoss<NU>(LossKind::Huber, {0.1}, {1.0})));
  State goal = someState();
  goal.head<3>() += Eigen::Vector3d(0.2, 0.0, -0.1);
  problem.terminal.push_back(std::make_shared<StateTrackingCost<RigidBodyStateSpace, NU>>(
      goal, Eigen::Matrix<double, 12, 1>::Constant(100.0)));
  problem.setControlBounds(Control::Constant(-5.0), Control::Constant(5.0));
  SolverOptions none;
  none.max_iterations = 0;
  const double initial = DdpSolver<Model>(problem, none).solve().cost;
  for (SolverKind kind : allSolverKinds()) {
    if (kind == SolverKind::Ddp && !second_order) continue;
    SolverOptions o;
    o.kind = kind;
    o.max_iterations = 30;
    DdpSolver<Model> solver(problem, o);
    const SolverResult r = solver.solve();
    // Fewer thrusters than degrees of freedom: the goal need not be reachable, but every
    // solver must make real progress from the zero-thrust rollout.
    EXPECT_TRUE(std::isfinite(r.cost)) << to_string(kind);
    EXPECT_LT(r.cost, 0.5 * initial) << to_string(kind) << ": " << r.message;
    EXPECT_NE(r.status, SolverStatus::NonFinite) << to_string(kind);
  }
}

TEST(JetSize, FifteenVariables) { checkModel(bodyWith<3>(), true); }
TEST(JetSize, SixteenVariablesTheQuadrotor) { checkModel(Quadrotor{}, true); }
TEST(JetSize, SeventeenVariablesHaveNoFullDdp) {
  checkModel(bodyWith<5>(), false);
  ShootingProblem<ThrusterRigidBody<5>> problem(bodyWith<5>(), 5, 0.05, someState());
  SolverOptions o;
  o.kind = SolverKind::Ddp;
  EXPECT_THROW((DdpSolver<ThrusterRigidBody<5>>(problem, o)), InvalidInput);
}

}  // namespace
}  // namespace jetddp
