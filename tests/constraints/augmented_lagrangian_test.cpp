// The augmented-Lagrangian solver against known answers: an LQR with a linear terminal equality
// against the KKT solution of the whole problem, a double integrator whose terminal inequality
// has a closed-form optimum (active and inactive), exact zeros of an L1 loss surviving a
// constrained solve, an infeasible problem reported as such, and the refusals.
#include "solvers/augmented_lagrangian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "constraints/autodiff_constraint.hpp"
#include "constraints/state_bounds_constraint.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "solvers/nlopt_shooting.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

using Model = Discretized<DoubleIntegrator<2>>;
using Problem = ShootingProblem<Model>;
using Space = Model::StateSpace;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

constexpr int kKnots = 30;
constexpr double kDt = 0.1;
const Vec4 kQ(1.0, 2.0, 0.1, 0.2);
const Vec4 kQf(5.0, 4.0, 0.5, 0.5);
const Eigen::Vector2d kR(0.3, 0.7);
const Vec4 kTarget(0.3, -0.2, 0.0, 0.1);

// x_{N-1} - target = 0.
struct ReachTarget {
  Vec4 target;
  template <class T>
  Eigen::Matrix<T, 4, 1> operator()(int, const Eigen::Matrix<T, 4, 1>& x,
                                    const Eigen::Matrix<T, 2, 1>&) const {
    return x - target.cast<T>();
  }
};

Problem makeLqr() {
  Problem p(Model{{}, Integrator::ExplicitEuler}, kKnots, kDt, Vec4(1.0, -1.0, 0.5, 0.0));
  p.running.push_back(std::make_shared<StateTrackingCost<Space, 2>>(Vec4::Zero(), kQ));
  p.running.push_back(std::make_shared<ControlLossCost<4, 4, 2>>(
      kR, ElementwiseLoss<2>(LossKind::L2, {1.0}, {0.0}, 0.0)));
  p.terminal.push_back(std::make_shared<StateTrackingCost<Space, 2>>(Vec4::Zero(), kQf));
  p.terminal_constraints.push_back(std::make_shared<AutoDiffConstraint<ReachTarget, Space, 2, 4>>(
      ReachTarget{kTarget}, ConstraintType::Equality, "reach"));
  return p;
}

// The whole problem as one QP in U (n = 2 (N-1)): x_t = a_t + M_t U, so
//   J = 1/2 U'HU + g'U + const,   E U = e  (x_{N-1} = target),
// and its KKT system [H E'; E 0] [U; nu] = [-g; e] solved directly.
struct KktSolution {
  Eigen::VectorXd U, nu;
};
KktSolution kktSolution(const Vec4& x0) {
  const int n = 2 * (kKnots - 1);
  Mat4 A = Mat4::Identity();
  A.topRightCorner<2, 2>() = kDt * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();
  B.bottomRows<2>() = kDt * Eigen::Matrix2d::Identity();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  Vec4 a = x0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4, n);
  for (int t = 0; t + 1 < kKnots; ++t) {
    H += 2.0 * kDt * M.transpose() * kQ.asDiagonal() * M;
    g += 2.0 * kDt * M.transpose() * kQ.asDiagonal() * a;
    H.block<2, 2>(2 * t, 2 * t) += 2.0 * kDt * Eigen::Matrix2d(kR.asDiagonal());
    Eigen::MatrixXd next = A * M;
    next.block<4, 2>(0, 2 * t) += B;
    M = next;
    a = A * a;
  }
  H += 2.0 * M.transpose() * kQf.asDiagonal() * M;
  g += 2.0 * M.transpose() * kQf.asDiagonal() * a;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 4, n + 4);
  K.topLeftCorner(n, n) = H;
  K.topRightCorner(n, 4) = M.transpose();
  K.bottomLeftCorner(4, n) = M;
  Eigen::VectorXd rhs(n + 4);
  rhs << -g, kTarget - a;
  const Eigen::VectorXd z = K.fullPivLu().solve(rhs);
  return {z.head(n), z.tail(4)};
}

TEST(AugmentedLagrangian, LinearEqualityMatchesTheKktSolution) {
  const Problem p = makeLqr();
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ddp;
  // Each inner solve must take the Newton step of its multipliers, whose predicted decrease
  // shrinks with the violation (about 1e-20 at the end): no stop on the model before it.
  o.gradient_tolerance = 1e-30;
  o.cost_tolerance = 1e-30;
  o.stationarity_tolerance = 1e-9;
  AugmentedLagrangianOptions al;
  al.constraint_tolerance = 1e-11;
  AugmentedLagrangianSolver<Model> solver(p, o, al);
  const SolverResult& r = solver.solve();
  ASSERT_TRUE(r.converged()) << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.constraint_violation, 1e-11);
  EXPECT_GE(r.outer_iterations, 2);
  const KktSolution kkt = kktSolution(p.x0);
  double worst = 0.0;
  for (int t = 0; t + 1 < kKnots; ++t)
    worst =
        std::max(worst, (solver.solution().U[t] - kkt.U.segment<2>(2 * t)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-8);
  // The multipliers are the KKT system's: J + nu'(x_{N-1} - target) is stationary.
  const Eigen::Map<const Vec4> lambda(solver.multipliers(0).at(kKnots - 1));
  EXPECT_LT((lambda - kkt.nu).cwiseAbs().maxCoeff(), 1e-6 * kkt.nu.cwiseAbs().maxCoeff());
  EXPECT_NEAR(r.multiplier_norm, kkt.nu.cwiseAbs().maxCoeff(), 1e-6 * r.multiplier_norm);
  // The reported cost is J itself, no penalty.
  EXPECT_DOUBLE_EQ(r.cost, p.cost(solver.solution()));
  // Every inner iteration carries its violation; the history is numbered on.
  ASSERT_EQ(static_cast<int>(r.history.size()), r.iterations);
  for (int i = 0; i < r.iterations; ++i) EXPECT_EQ(r.history[i].iteration, i + 1);
  EXPECT_LE(r.history.back().constraint_violation, 1e-11);
  EXPECT_GT(r.history.front().constraint_violation, 1e-3);
}

// p1_{N-1} >= p_min, with J = sum_t dt r |u_t|^2 from x0 = (0, 0, v0, 0). Explicit Euler gives
//   p1_{N-1} = (N-1) dt v0 + dt^2 sum_s (N-2-s) u1_s,
// so when the drift falls short the constraint is active and the minimum-energy controls are
//   u1_s = c (N-2-s),  c = (p_min - (N-1) dt v0) / (dt^2 sum_s (N-2-s)^2),  lambda = 2 r c / dt,
// and when it does not, u = 0 and lambda = 0.
struct AtLeast {
  double p_min;
  template <class T>
  Eigen::Matrix<T, 1, 1> operator()(int, const Eigen::Matrix<T, 4, 1>& x,
                                    const Eigen::Matrix<T, 2, 1>&) const {
    return Eigen::Matrix<T, 1, 1>(p_min - x[0]);
  }
};

Problem minimumEnergy(double p_min, double v0, double r) {
  Problem p(Model{{}, Integrator::ExplicitEuler}, kKnots, kDt, Vec4(0.0, 0.0, v0, 0.0));
  p.running.push_back(std::make_shared<ControlLossCost<4, 4, 2>>(
      Eigen::Vector2d::Constant(r), ElementwiseLoss<2>(LossKind::L2, {1.0}, {0.0}, 0.0)));
  p.terminal_constraints.push_back(std::make_shared<AutoDiffConstraint<AtLeast, Space, 2, 1>>(
      AtLeast{p_min}, ConstraintType::Inequality, "at_least"));
  return p;
}

TEST(AugmentedLagrangian, TerminalInequalityHasTheClosedFormOptimum) {
  const double v0 = 0.5, r = 0.4;
  const double drift = (kKnots - 1) * kDt * v0;  // 1.45
  for (const double p_min : {2.0, 1.0}) {
    const Problem p = minimumEnergy(p_min, v0, r);
    SolverOptions o = tightOptions();
    o.stationarity_tolerance = 1e-9;
    AugmentedLagrangianOptions al;
    al.constraint_tolerance = 1e-10;
    AugmentedLagrangianSolver<Model> solver(p, o, al);
    const SolverResult& res = solver.solve();
    ASSERT_TRUE(res.converged()) << p_min << ": " << res.message;
    double sum = 0.0;
    for (int s = 0; s + 1 < kKnots; ++s) sum += (kKnots - 2.0 - s) * (kKnots - 2.0 - s);
    const double c = p_min > drift ? (p_min - drift) / (kDt * kDt * sum) : 0.0;
    double worst = 0.0;
    for (int s = 0; s + 1 < kKnots; ++s) {
      worst = std::max(worst, std::abs(solver.solution().U[s][0] - c * (kKnots - 2.0 - s)));
      worst = std::max(worst, std::abs(solver.solution().U[s][1]));
    }
    EXPECT_LT(worst, 1e-7) << "p_min " << p_min;
    const double lambda = solver.multipliers(0).at(kKnots - 1)[0];
    EXPECT_NEAR(lambda, 2.0 * r * c / kDt, 1e-6 * std::max(1.0, 2.0 * r * c / kDt))
        << "p_min " << p_min;
    if (p_min < drift) {
      EXPECT_EQ(res.outer_iterations, 1);  // inactive from the start: one inner solve
      EXPECT_EQ(res.constraint_violation, 0.0);
    }
  }
}

// An L1 loss kept exact by the kinked subproblem, a running tracking cost that pulls p1 towards
// 1.0 through a wall p1 <= 0.6 (a running state bound), and the rest state at the wall as a
// terminal equality: the cart rests against the wall with its controls exactly 0.0.
TEST(AugmentedLagrangian, ExactZerosSurviveAConstrainedSolve) {
  Problem p(Model{{}, Integrator::ExplicitEuler}, 80, 0.05, Vec4(0.0, 0.0, 0.0, 0.0));
  p.running.push_back(std::make_shared<StateTrackingCost<Space, 2>>(Vec4(1.0, 0.5, 0.0, 0.0),
                                                                    Vec4(1.0, 1.0, 0.0, 0.0)));
  p.running.push_back(std::make_shared<ControlLossCost<4, 4, 2>>(
      Eigen::Vector2d::Constant(1e-3), ElementwiseLoss<2>(LossKind::L1, {1e-3}, {0.05})));
  p.terminal_constraints.push_back(std::make_shared<AutoDiffConstraint<ReachTarget, Space, 2, 4>>(
      ReachTarget{Vec4(0.6, 0.5, 0.0, 0.0)}, ConstraintType::Equality, "reach"));
  p.constraints.push_back(stateBounds<Space, 2, 1>({0}, Eigen::Matrix<double, 1, 1>(-1.0),
                                                   Eigen::Matrix<double, 1, 1>(0.6), "wall"));
  p.setControlBounds(Eigen::Vector2d::Constant(-5.0), Eigen::Vector2d::Constant(5.0));
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.loss_model = LossModel::Exact;
  AugmentedLagrangianSolver<Model> solver(p, o);
  const SolverResult& r = solver.solve();
  ASSERT_TRUE(r.converged()) << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.constraint_violation, 1e-6);
  int exact = 0, at_wall = 0;
  double p1_max = -INFINITY;
  for (int t = 0; t + 1 < p.knots; ++t) {
    exact += (solver.solution().U[t].array() == 0.0).count();
    p1_max = std::max(p1_max, solver.solution().X[t][0]);
    at_wall += solver.solution().X[t][0] > 0.6 - 1e-4;
    EXPECT_LE(solver.solution().U[t].cwiseAbs().maxCoeff(), 5.0 + 1e-12);
  }
  EXPECT_GE(exact, 60) << "of 158 controls";
  EXPECT_EQ(r.history.back().zeros_exact, exact);
  EXPECT_LE(p1_max, 0.6 + 1e-6);
  EXPECT_GE(at_wall, 10);  // the wall is active over a stretch of knots
  EXPECT_LE((solver.solution().X.back() - Vec4(0.6, 0.5, 0.0, 0.0)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(AugmentedLagrangian, AnUnreachableTargetIsInfeasible) {
  Problem p = minimumEnergy(10.0, 0.0, 1.0);
  p.setControlBounds(Eigen::Vector2d::Constant(-0.01), Eigen::Vector2d::Constant(0.01));
  SolverOptions o;
  o.kind = SolverKind::BoxDdp;
  AugmentedLagrangianSolver<Model> solver(p, o);
  const SolverResult& r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::Infeasible) << r.message;
  // The best the bounds allow: u = 0.01 throughout reaches 0.01 dt^2 sum_s (N-2-s).
  const double reach = 0.01 * kDt * kDt * (kKnots - 2) * (kKnots - 1) / 2.0;
  EXPECT_NEAR(r.constraint_violation, 10.0 - reach, 1e-6);
  EXPECT_NE(r.message.find("violated"), std::string::npos) << r.message;
}

// NLopt's constrained single shooting on the same two problems: LD_SLSQP with the equality
// (the KKT solution again), LD_MMA with the inequality (the closed form again).
TEST(AugmentedLagrangian, NloptWithConstraintsReachesTheSameOptima) {
  const Problem lqr = makeLqr();
  NloptOptions o;
  o.algorithm = "LD_SLSQP";
  o.ftol_rel = 1e-15;
  o.constraint_tolerance = 1e-9;
  NloptShootingSolver<Model> slsqp(lqr, o);
  const SolverResult r = slsqp.solve();
  ASSERT_TRUE(r.converged()) << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.constraint_violation, 1e-9);
  const KktSolution kkt = kktSolution(lqr.x0);
  double worst = 0.0;
  for (int t = 0; t + 1 < kKnots; ++t)
    worst =
        std::max(worst, (slsqp.solution().U[t] - kkt.U.segment<2>(2 * t)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-5);
  // The least-squares multipliers of the stationarity check are the KKT system's.
  EXPECT_NEAR(r.multiplier_norm, kkt.nu.cwiseAbs().maxCoeff(), 1e-3 * r.multiplier_norm);

  const double v0 = 0.5, r_weight = 0.4, p_min = 2.0;
  const Problem reach = minimumEnergy(p_min, v0, r_weight);
  double sum = 0.0;
  for (int s = 0; s + 1 < kKnots; ++s) sum += (kKnots - 2.0 - s) * (kKnots - 2.0 - s);
  const double c = (p_min - (kKnots - 1) * kDt * v0) / (kDt * kDt * sum);
  NloptShootingSolver<Model> inequality(reach, o);
  const SolverResult q = inequality.solve();
  ASSERT_TRUE(q.converged()) << q.message;
  worst = 0.0;
  for (int s = 0; s + 1 < kKnots; ++s)
    worst = std::max(worst, std::abs(inequality.solution().U[s][0] - c * (kKnots - 2.0 - s)));
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(q.multiplier_norm, 2.0 * r_weight * c / kDt, 1e-4 * q.multiplier_norm);
  // LD_MMA takes the inequality too; where it stops short its status says so (the Lagrangian's
  // residual above the tolerance), and a converged claim holds the closed form.
  o.algorithm = "LD_MMA";
  NloptShootingSolver<Model> mma(reach, o);
  const SolverResult m = mma.solve();
  EXPECT_LE(m.constraint_violation, 1e-9);
  worst = 0.0;
  for (int s = 0; s + 1 < kKnots; ++s)
    worst = std::max(worst, std::abs(mma.solution().U[s][0] - c * (kKnots - 2.0 - s)));
  if (m.converged())
    EXPECT_LT(worst, 1e-4) << m.message;
  else
    EXPECT_NE(m.message.find("of the Lagrangian"), std::string::npos) << m.message;

  // Algorithms without constraints, and MMA with an equality, are refused by name.
  o.algorithm = "LD_LBFGS";
  EXPECT_THROW(NloptShootingSolver<Model>(lqr, o), InvalidInput);
  o.algorithm = "LD_MMA";
  try {
    NloptShootingSolver<Model> refused(lqr, o);
    FAIL() << "LD_MMA took an equality";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("use LD_SLSQP"), std::string::npos) << e.what();
  }
}

TEST(AugmentedLagrangian, SolversRefuseTheWrongProblem) {
  const Problem constrained = makeLqr();
  try {
    DdpSolver<Model> ddp(constrained, SolverOptions());
    FAIL() << "DdpSolver took a constrained problem";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("AugmentedLagrangianSolver"), std::string::npos);
  }
  Problem plain = constrained;
  plain.terminal_constraints.clear();
  EXPECT_THROW(AugmentedLagrangianSolver<Model>(plain, SolverOptions()), InvalidInput);
  AugmentedLagrangianOptions bad;
  bad.penalty_scale = 1.0;
  try {
    AugmentedLagrangianSolver<Model> s(constrained, SolverOptions(), bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("penalty_scale"), std::string::npos);
  }
  Problem null_term = constrained;
  null_term.constraints.push_back(nullptr);
  EXPECT_THROW(null_term.validate(), InvalidInput);
}

}  // namespace
}  // namespace jetddp
