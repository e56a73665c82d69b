// On a linear-quadratic problem DDP and iLQR are exact in one iteration: the first
// iteration must reproduce the Riccati solution computed here independently.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

using Model = Discretized<DoubleIntegrator<2>>;
using Problem = ShootingProblem<Model>;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

constexpr int kKnots = 30;
constexpr double kDt = 0.1;
const Vec4 kQ(1.0, 2.0, 0.1, 0.2);
const Vec4 kQf(50.0, 40.0, 5.0, 5.0);
const Eigen::Vector2d kR(0.3, 0.7);

Problem makeLqr() {
  Problem p(Model{{}, Integrator::ExplicitEuler}, kKnots, kDt, Vec4(1.0, -1.0, 0.5, 0.0));
  using Space = Model::StateSpace;
  p.running.push_back(std::make_shared<StateTrackingCost<Space, 2>>(Vec4::Zero(), kQ));
  // R as the control cost; no loss (lambda 0) and no floor, so the problem is exactly LQ.
  p.running.push_back(std::make_shared<ControlLossCost<4, 4, 2>>(
      kR, ElementwiseLoss<2>(LossKind::L2, {1.0}, {0.0}, 0.0)));
  p.terminal.push_back(std::make_shared<StateTrackingCost<Space, 2>>(Vec4::Zero(), kQf));
  return p;
}

// Riccati recursion for V_t(x) = x^T P_t x with
// J = sum dt (x^T Q x + u^T R u) + x_N^T Qf x_N,  x+ = A x + B u.
std::vector<Eigen::Vector2d> riccatiControls(const Vec4& x0) {
  Mat4 A = Mat4::Identity();
  A.topRightCorner<2, 2>() = kDt * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();
  B.bottomRows<2>() = kDt * Eigen::Matrix2d::Identity();
  Mat4 P = kQf.asDiagonal();
  std::vector<Eigen::Matrix<double, 2, 4>> K(kKnots - 1);
  for (int t = kKnots - 2; t >= 0; --t) {
    const Eigen::Matrix2d S = kDt * Eigen::Matrix2d(kR.asDiagonal()) + B.transpose() * P * B;
    K[t] = S.ldlt().solve(B.transpose() * P * A);
    P = kDt * Mat4(kQ.asDiagonal()) + A.transpose() * P * (A - B * K[t]);
  }
  std::vector<Eigen::Vector2d> U(kKnots - 1);
  Vec4 x = x0;
  for (int t = 0; t + 1 < kKnots; ++t) {
    U[t] = -K[t] * x;
    x = A * x + B * U[t];
  }
  return U;
}

void expectOneIterationIsExact(SolverKind kind) {
  const Problem p = makeLqr();
  SolverOptions o = tightOptions();
  o.kind = kind;
  o.reg_init = 0.0;
  o.reg_min = 1e-14;
  o.max_iterations = 1;
  DdpSolver<Model> solver(p, o);
  const SolverResult r = solver.solve();
  ASSERT_EQ(r.iterations, 1);
  EXPECT_EQ(r.history[0].step_length, 1.0);
  const auto U = riccatiControls(p.x0);
  double worst = 0.0;
  for (int t = 0; t + 1 < kKnots; ++t)
    worst = std::max(worst, (solver.solution().U[t] - U[t]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-8) << to_string(kind);

  // A second iteration finds nothing left to improve and says so.
  o.max_iterations = 10;
  DdpSolver<Model> again(p, o);
  const SolverResult r2 = again.solve();
  EXPECT_EQ(r2.status, SolverStatus::Converged) << r2.message;
  EXPECT_EQ(r2.iterations, 2);
  EXPECT_LT(r2.history.back().stop_measure, 1e-12);
}

TEST(Lqr, DdpIsExactInOneIteration) { expectOneIterationIsExact(SolverKind::Ddp); }
TEST(Lqr, IlqrIsExactInOneIteration) { expectOneIterationIsExact(SolverKind::Ilqr); }
TEST(Lqr, FddpIsExactInOneIteration) { expectOneIterationIsExact(SolverKind::Fddp); }

TEST(Lqr, FeedbackGainsMatchRiccati) {
  const Problem p = makeLqr();
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ilqr;
  o.reg_init = 0.0;
  o.reg_min = 1e-14;
  o.max_iterations = 1;
  DdpSolver<Model> solver(p, o);
  solver.solve();
  // Gain at t = 0 against the Riccati recursion (u = -K x, here u = K dx).
  Mat4 A = Mat4::Identity();
  A.topRightCorner<2, 2>() = kDt * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();
  B.bottomRows<2>() = kDt * Eigen::Matrix2d::Identity();
  Mat4 P = kQf.asDiagonal();
  Eigen::Matrix<double, 2, 4> K;
  for (int t = kKnots - 2; t >= 0; --t) {
    const Eigen::Matrix2d S = kDt * Eigen::Matrix2d(kR.asDiagonal()) + B.transpose() * P * B;
    K = S.ldlt().solve(B.transpose() * P * A);
    P = kDt * Mat4(kQ.asDiagonal()) + A.transpose() * P * (A - B * K);
  }
  EXPECT_LT((solver.feedbackGain(0) + K).cwiseAbs().maxCoeff(), 1e-8);
}

}  // namespace
}  // namespace jetddp
