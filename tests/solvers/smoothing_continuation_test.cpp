// The smoothing continuation (SolverOptions::smoothing_stages) with the recommended cart-pole
// options (the support polish included): the seven sparse settings of
// docs/sparse_convergence.md reach their best known optimum (bench/best_known_costs.csv,
// scripts/best_known.py: the lowest cost of every solver and setting with 5000 iterations, and
// its zeros) within 0.1% of its cost and with at least 97% of its zeros (exact ones for L1),
// converged, in at most 250 iterations; the paper's settings do not. Also: the smoothed copies of
// each loss keep its far-field slope, stages leave no trace in the reported cost, and warm starts
// skip the continuation.
#include <gtest/gtest.h>

#include <cmath>

#include "costs/control_loss_cost.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/receding_horizon.hpp"

namespace jetddp {
namespace {

struct Setting {
  LossKind loss;
  double lambda;
  double best_known;  // bench/best_known_costs.csv
  int zeros;          // of that optimum: |u| <= beta, exact ones for L1
};

// The best known costs, rounded up in the 5th digit (the table holds them in full).
const Setting kSettings[] = {
    {LossKind::Huber, 25.0, 0.32815, 153},      {LossKind::Huber, 7.0, 0.091936, 153},
    {LossKind::SmoothL1, 0.023, 0.30192, 153},  {LossKind::SmoothL1, 0.01, 0.13133, 153},
    {LossKind::PseudoHuber, 25.0, 0.32814, 90}, {LossKind::PseudoHuber, 9.0, 0.11820, 90},
    {LossKind::L1, 0.025, 0.32816, 153},
};

CartPoleProblem problemOf(const Setting& s) {
  CartPoleSwingUpSettings c;
  c.control.loss = s.loss;
  c.control.lambda = {s.lambda};
  return makeCartPoleSwingUp(c);
}

TEST(SmoothingContinuation, EverySparseSettingReachesItsBestKnownOptimum) {
  for (const Setting& s : kSettings) {
    DdpSolver<CartPoleModel> solver(problemOf(s), cartPoleSwingUpSolverOptions());
    const SolverResult& r = solver.solve();
    const std::string what = to_string(s.loss) + " " + std::to_string(s.lambda);
    EXPECT_EQ(r.status, SolverStatus::Converged) << what << ": " << r.message;
    // Measured 133-224 iterations (docs/sparse_convergence.md, section 6).
    EXPECT_LE(r.iterations, 250) << what;
    EXPECT_LE(r.cost, s.best_known * 1.001) << what;
    int zeros = 0;
    for (const auto& u : solver.solution().U)
      zeros += (s.loss == LossKind::L1 ? u[0] == 0.0 : std::abs(u[0]) <= 1e-3) ? 1 : 0;
    EXPECT_GE(zeros, 0.97 * s.zeros) << what;
    const Eigen::Vector4d& x = solver.solution().X.back();
    EXPECT_NEAR(x[1], M_PI, 1e-2) << what;
    // The reported cost is the problem's own, not a smoothed stage's.
    EXPECT_NEAR(r.cost, solver.problem().cost(solver.solution()), 1e-12) << what;
  }
}

// The paper's settings stop 3-15% above for Huber 25 (measured 0.3776 after 728 iterations).
// Every iteration says which stage it belongs to: 1 .. S while smoothed, then 0 (the problem
// itself), never back; the figure marks the changes.
TEST(SmoothingContinuation, IterationsRecordTheirStage) {
  DdpSolver<CartPoleModel> solver(problemOf(kSettings[0]), cartPoleSwingUpSolverOptions());
  const SolverResult& r = solver.solve();
  ASSERT_FALSE(r.history.empty());
  EXPECT_EQ(r.history.front().smoothing_stage, 1);
  EXPECT_EQ(r.history.back().smoothing_stage, 0);
  int stages_seen = 1;
  for (std::size_t k = 1; k < r.history.size(); ++k) {
    const int before = r.history[k - 1].smoothing_stage, now = r.history[k].smoothing_stage;
    EXPECT_TRUE(now == before || now == before + 1 || (before > 0 && now == 0)) << k;
    stages_seen += now != before ? 1 : 0;
  }
  EXPECT_GE(stages_seen, 3);
  EXPECT_LE(stages_seen, cartPoleSwingUpSolverOptions().smoothing_stages + 1);
  SolverOptions plain = cartPoleSwingUpSolverOptions();
  plain.smoothing_stages = 0;
  DdpSolver<CartPoleModel> unsmoothed(problemOf(kSettings[0]), plain);
  for (const IterationRecord& e : unsmoothed.solve().history) EXPECT_EQ(e.smoothing_stage, 0);
}

TEST(SmoothingContinuation, ThePaperSettingsStopHigher) {
  const Setting& huber = kSettings[0];
  DdpSolver<CartPoleModel> paper(problemOf(huber), paperCartPoleSwingUpSolverOptions());
  const SolverResult& r = paper.solve();
  EXPECT_GT(r.cost, huber.best_known * 1.05);
  EXPECT_GT(r.iterations, 300);
}

// L1: more than half of the controls exactly 0.0 at a cost below L-BFGS's best (0.4146).
TEST(SmoothingContinuation, L1HasExactZerosForHalfTheControls) {
  DdpSolver<CartPoleModel> solver(problemOf(kSettings[6]), cartPoleSwingUpSolverOptions());
  const SolverResult& r = solver.solve();
  int exact = 0;
  for (const auto& u : solver.solution().U) exact += u[0] == 0.0 ? 1 : 0;
  EXPECT_GE(2 * exact, 199) << exact;
  EXPECT_LT(r.cost, 0.4146);
}

// Smoothed copies: wider well, the same slope far from zero; L2 has none.
TEST(SmoothingContinuation, SmoothedLossesKeepTheirFarSlope) {
  using Cost = ControlLossCost<4, 4, 1>;
  const Eigen::Matrix<double, 1, 1> width(10.0), zero(0.0), far(25.0);
  const Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (LossKind kind : {LossKind::L1, LossKind::SmoothL1, LossKind::Huber, LossKind::PseudoHuber}) {
    const Cost cost(zero, ElementwiseLoss<1>(kind, {1e-3}, {2.0}));
    const auto smoothed = cost.smoothed(width);
    ASSERT_NE(smoothed, nullptr) << to_string(kind);
    CostDerivatives<4, 4, 1> original_d, smoothed_d;
    original_d.setZero();
    smoothed_d.setZero();
    cost.addDerivatives(0, x, far, 1.0, original_d);
    smoothed->addDerivatives(0, x, far, 1.0, smoothed_d);
    // PseudoHuber approaches its slope only asymptotically: at 2.5 widths within 8%.
    const double tolerance = kind == LossKind::PseudoHuber ? 0.08 : 1e-12;
    EXPECT_NEAR(smoothed_d.Lu[0], original_d.Lu[0], tolerance * std::abs(original_d.Lu[0]))
        << to_string(kind);
    // Inside the widened well the smoothed loss is far below the original one.
    const Eigen::Matrix<double, 1, 1> small(1.0);
    EXPECT_LT(smoothed->value(0, x, small), 0.2 * cost.value(0, x, small)) << to_string(kind);
  }
  const Cost l2(zero, ElementwiseLoss<1>(LossKind::L2, {1e-3}, {2.0}));
  EXPECT_EQ(l2.smoothed(width), nullptr);
  const Cost huber(zero, ElementwiseLoss<1>(LossKind::Huber, {1e-3}, {2.0}));
  EXPECT_EQ(huber.smoothed(Eigen::Matrix<double, 1, 1>(0.0)), nullptr);
}

// Warm starts skip the continuation and keep the last stage's exact loss model.
TEST(SmoothingContinuation, WarmStartOptionsSkipIt) {
  const SolverOptions cold = cartPoleSwingUpSolverOptions();
  const SolverOptions warm = warmStartOptions(problemOf(kSettings[0]), cold);
  EXPECT_EQ(warm.smoothing_stages, 0);
  EXPECT_EQ(warm.loss_model, LossModel::Exact);
  DdpSolver<CartPoleModel> first(problemOf(kSettings[0]), cold);
  first.solve();
  DdpSolver<CartPoleModel> again(problemOf(kSettings[0]), warm);
  const SolverResult& r = again.solve(first.solution(), true);
  EXPECT_LE(r.iterations, 20);
  EXPECT_LE(r.cost, kSettings[0].best_known * 1.005);
}

}  // namespace
}  // namespace jetddp
