// Solvers report why they stopped, and never claim success with NaNs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "problems/cart_pole_swingup.hpp"
#include "problems/double_integrator_reach.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

// x+ = x + dt u, but NaN once |u| > 1: steps that go there must be rejected.
struct FragileIntegrator {
  static constexpr int NX = 1, NU = 1;
  double nan_from = 1.0;
  template <class T>
  Eigen::Matrix<T, 1, 1> step(const Eigen::Matrix<T, 1, 1>& x, const Eigen::Matrix<T, 1, 1>& u,
                              double dt) const {
    Eigen::Matrix<T, 1, 1> out;
    out[0] = x[0] + dt * u[0];
    if (std::abs(valueOf(u[0])) > nan_from)
      out[0] = out[0] * std::numeric_limits<double>::quiet_NaN();
    return out;
  }
};

ShootingProblem<FragileIntegrator> fragileProblem(double nan_from) {
  ShootingProblem<FragileIntegrator> p(FragileIntegrator{nan_from}, 10, 0.1,
                                       Eigen::Matrix<double, 1, 1>(0.0));
  using Space = EuclideanSpace<1>;
  p.running.push_back(std::make_shared<ControlLossCost<1, 1, 1>>(
      Eigen::Matrix<double, 1, 1>(1e-3), ElementwiseLoss<1>(LossKind::L2, {1.0}, {0.0})));
  p.terminal.push_back(std::make_shared<StateTrackingCost<Space, 1>>(
      Eigen::Matrix<double, 1, 1>(5.0), Eigen::Matrix<double, 1, 1>(100.0)));
  return p;
}

TEST(SolverStatus, RejectsStepsIntoNaNAndStaysFinite) {
  // Reaching x = 5 in 0.9 s needs |u| ~ 5.6 > 1: every full step would produce NaN.
  DdpSolver<FragileIntegrator> solver(fragileProblem(1.0));
  const SolverResult r = solver.solve();
  EXPECT_TRUE(std::isfinite(r.cost));
  for (const auto& u : solver.solution().U) EXPECT_LE(std::abs(u[0]), 1.0);
  EXPECT_NE(r.status, SolverStatus::NonFinite);
  EXPECT_FALSE(r.message.empty());
}

TEST(SolverStatus, NonFiniteInitialRolloutIsReported) {
  DdpSolver<FragileIntegrator> solver(fragileProblem(-1.0));  // NaN for every control
  const SolverResult r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::NonFinite);
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.message, "the initial guess gives a non-finite cost or rollout");
}

TEST(SolverStatus, MaxIterationsAndCallbackStop) {
  const auto problem = makeCartPoleSwingUp();
  SolverOptions o = tightOptions();
  o.max_iterations = 3;
  o.reg_init = 0.1;
  DdpSolver<CartPoleModel> limited(problem, o);
  const SolverResult r = limited.solve();
  EXPECT_EQ(r.status, SolverStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 3);
  // Three iterations into a sparse solve the pattern is still moving, and the message says so.
  EXPECT_EQ(r.message.rfind("reached the iteration limit 3 with the sparsity pattern still "
                            "changing",
                            0),
            0u)
      << r.message;

  o.max_iterations = 100;
  DdpSolver<CartPoleModel> stopped(problem, o);
  int calls = 0;
  stopped.setCallback([&](const IterationRecord& rec) {
    ++calls;
    EXPECT_EQ(rec.iteration, calls);
    return rec.iteration < 5;
  });
  const SolverResult s = stopped.solve();
  EXPECT_EQ(s.status, SolverStatus::StoppedByCallback);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(s.iterations, 5);
}

TEST(SolverStatus, HistoryRecordsEveryIteration) {
  DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp());
  const SolverResult r = solver.solve();
  ASSERT_EQ(static_cast<int>(r.history.size()), r.iterations);
  // The library's defaults smooth the loss first (stages 1..5, each a cost of its own that
  // starts above where the wider one ended): J never rises within a stage.
  EXPECT_EQ(r.history.front().smoothing_stage, 1);
  EXPECT_EQ(r.history.back().smoothing_stage, 0);
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    if (r.history[i].smoothing_stage == r.history[i - 1].smoothing_stage) {
      EXPECT_LE(r.history[i].cost, r.history[i - 1].cost + 1e-12) << "feasible FDDP increased J";
    }
    EXPECT_GE(r.history[i].time_s, r.history[i - 1].time_s);
  }
  EXPECT_GT(r.wall_time_s, 0.0);
}

TEST(SolverOptions, RejectBadValuesNamingThem) {
  SolverOptions o = tightOptions();
  o.reg_factor = 1.0;
  try {
    DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(), o);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "SolverOptions: reg_factor must be > 1, got 1");
  }
  SolverOptions bad_iter;
  bad_iter.max_iterations = -1;
  EXPECT_THROW(DdpSolver<CartPoleModel>(makeCartPoleSwingUp(), bad_iter), InvalidInput);
  EXPECT_THROW(parseSolverKind("newton"), InvalidInput);
}

TEST(SolverStatus, ClampKeepsControlsInsideBounds) {
  DoubleIntegratorReachSettings s;
  s.acceleration_limit = 0.5;
  SolverOptions o = tightOptions();
  o.clamp_controls = true;
  DdpSolver<DoubleIntegratorModel> solver(makeDoubleIntegratorReach(s), o);
  solver.solve();
  for (const auto& u : solver.solution().U) EXPECT_LE(u.cwiseAbs().maxCoeff(), 0.5);
}

// Settings under which "converged" would mean nothing are refused: tolerances must be finite,
// the initial regularisation at most reg_max (above it every step is frozen to nothing).
TEST(SolverOptions, RefusesSettingsThatWouldFakeConvergence) {
  SolverOptions o;
  o.gradient_tolerance = INFINITY;
  EXPECT_THROW(o.validate(), InvalidInput);
  o = SolverOptions{};
  o.cost_tolerance = INFINITY;
  EXPECT_THROW(o.validate(), InvalidInput);
  o = SolverOptions{};
  o.reg_init = 1e300;
  EXPECT_THROW(o.validate(), InvalidInput);
  o.reg_init = o.reg_max;
  EXPECT_NO_THROW(o.validate());
}

}  // namespace
}  // namespace jetddp
