// Lambda paths and target searches: the support log of a solve (counts recomputed from the
// solution), the path's warm-start chaining and two-direction choice, the safeguarded search
// on a synthetic response with a known answer, and a real cart-pole path against cold solves.
#include "solvers/lambda_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/control_selection.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/lambda_search.hpp"
#include "solvers/path_cells.hpp"
#include "solvers/support_tracker.hpp"

namespace jetddp {
namespace {

TEST(SupportTracker, CountsEachStateAndThePatternChanges) {
  using C = Eigen::Vector2d;
  // Control 0: beta 0.1 around 0; control 1: beta 0.5 around 1; bounds [-1, 1] and [0, 2];
  // zeros within beta (a Huber-type loss).
  SupportTracker<2> s(3, C(0.1, 0.5), C(0.0, 1.0), C(-1.0, 0.0), C(1.0, 2.0), true, false);
  std::vector<C> U = {C(0.0, 1.0), C(0.05, 2.0), C(-1.0, 0.2)};
  s.reset(U);
  EXPECT_EQ(s.counts().changed, 0);
  const SupportCounts& c = s.update(U);
  EXPECT_EQ(c.exact_zero, 2);   // (0,0) and (0,1)
  EXPECT_EQ(c.within_beta, 3);  // and 0.05
  EXPECT_EQ(c.at_bound, 2);     // 2.0 at upper, -1.0 at lower (0.2 is free)
  EXPECT_EQ(c.changed, 0);
  U[0][0] = 0.07;  // exact zero -> within beta: still zero, no change of the pattern
  U[1][1] = 1.9;   // upper bound -> free
  U[2][1] = 0.0;   // free -> lower bound
  U[1][0] = 0.3;   // zero -> free
  const SupportCounts& d = s.update(U);
  EXPECT_EQ(d.exact_zero, 1);
  EXPECT_EQ(d.within_beta, 2);
  EXPECT_EQ(d.at_bound, 2);
  EXPECT_EQ(d.changed, 3);
  EXPECT_EQ(s.update(U).changed, 0);
}

TEST(SupportTracker, ExactZerosArePatternZerosOnlyWhenExact) {
  using C = Eigen::Matrix<double, 1, 1>;
  // An L1-type pattern: 1e-9 is within beta but not a zero of the pattern.
  SupportTracker<1> s(2, C(1e-3), C(0.0), C(-1.0), C(1.0), true, true);
  std::vector<C> U = {C(0.0), C(0.5)};
  s.reset(U);
  U[0][0] = 1e-9;  // zero -> free (for the pattern), still within beta for the log
  U[1][0] = 0.0;   // free -> zero
  const SupportCounts& c = s.update(U);
  EXPECT_EQ(c.changed, 2);
  EXPECT_EQ(c.within_beta, 2);
  EXPECT_EQ(c.exact_zero, 1);
}

TEST(SupportLog, RecordsMatchTheSolutionAndConvergenceWaitsForASettledSupport) {
  const CartPoleProblem problem = makeCartPoleSwingUp();
  DdpSolver<CartPoleModel> solver(problem, cartPoleSwingUpSolverOptions());
  const SolverResult& r = solver.solve();
  ASSERT_TRUE(r.converged()) << r.message;
  const IterationRecord& last = r.history.back();
  EXPECT_EQ(static_cast<std::size_t>(last.zeros_within_beta),
            countZeroControls(solver.solution().U, Eigen::Matrix<double, 1, 1>(1e-3)));
  EXPECT_EQ(last.support_changes, 0);
  int bound = 0, changes = 0;
  for (const auto& u : solver.solution().U) bound += std::abs(u[0]) >= 30.0 ? 1 : 0;
  EXPECT_EQ(last.at_bound, bound);
  for (const auto& rec : r.history) changes += rec.support_changes;
  EXPECT_GT(changes, 0);  // the support did move on the way
}

// A synthetic cell: the zero fraction 0.5 + log10(lambda) / 4 of 200 controls (clamped), task
// cost lambda^2, converged; controls record the lambda they were solved at (the warm start).
PathCell syntheticCell(double lambda, const std::vector<double>& start) {
  PathCell c;
  const double f = std::min(1.0, std::max(0.0, 0.5 + std::log10(lambda) / 4.0));
  c.summary.num_controls = 200;
  c.summary.zero_controls = static_cast<std::size_t>(std::floor(200 * f));
  c.summary.exact_zero_controls = c.summary.zero_controls / 2;
  c.summary.task_cost = lambda * lambda;
  c.summary.converged = true;
  c.summary.status = "converged";
  // A warm start from a larger lambda lands 1% lower, from a smaller one 1% higher.
  const double from = start.empty() ? lambda : start[0];
  c.summary.cost = lambda * (from > lambda ? 0.99 : from < lambda ? 1.01 : 1.0);
  c.controls = {lambda};
  return c;
}

TEST(LambdaPath, ChainsWarmStartsAndKeepsTheBetterDirection) {
  std::vector<std::vector<double>> starts;
  const PathCellSolver cells = [&](double lambda, const std::vector<double>& start) {
    starts.push_back(start);
    return syntheticCell(lambda, start);
  };
  PathOptions o;
  o.both_directions = true;
  const PathResult p = solveLambdaPath({1.0, 2.0, 4.0}, cells, o);
  ASSERT_EQ(p.cells.size(), 3u);
  EXPECT_EQ(p.solves, 6);
  // Forward: cold, from 1, from 2; backward: cold at 4, from 4, from 2.
  ASSERT_EQ(starts.size(), 6u);
  EXPECT_TRUE(starts[0].empty());
  EXPECT_EQ(starts[1], std::vector<double>{1.0});
  EXPECT_EQ(starts[2], std::vector<double>{2.0});
  EXPECT_TRUE(starts[3].empty());
  EXPECT_EQ(starts[4], std::vector<double>{4.0});
  EXPECT_EQ(starts[5], std::vector<double>{2.0});
  // The backward solves (from larger lambdas) are 1% lower at 1 and 2; at 4 the cold one is.
  EXPECT_EQ(p.cells[0].start, "backward");
  EXPECT_DOUBLE_EQ(p.cells[0].summary.cost, 0.99);
  EXPECT_EQ(p.cells[1].start, "backward");
  EXPECT_DOUBLE_EQ(p.cells[1].summary.cost, 1.98);
  EXPECT_EQ(p.cells[2].start, "cold");  // 4.0 cold below 4.04 from 2
  EXPECT_DOUBLE_EQ(p.cells[2].summary.cost, 4.0);
  EXPECT_EQ(p.cells[2].solves, 2);
}

TEST(LambdaSearch, FindsTheSmallestLambdaReachingAZeroFraction) {
  LambdaTarget t;
  t.kind = LambdaTarget::ZeroFraction;
  t.value = 0.6;
  const LambdaSearch s = searchLambda(syntheticCell, t, 25.0);
  ASSERT_TRUE(s.met) << s.message;
  // 0.5 + log10(l)/4 >= 0.6  <=>  l >= 10^0.4 = 2.512 (counts are floors of 200 f: 120 at 0.6).
  EXPECT_GE(s.lambda, std::pow(10.0, 0.4) * (1 - 1e-9));
  EXPECT_LE(t.measure(s.best), 0.61);
  EXPECT_GE(t.measure(s.best), 0.6);
  EXPECT_TRUE(s.close);
  EXPECT_LE(s.solves, t.max_solves);
  EXPECT_EQ(static_cast<int>(s.cells.size()), s.solves);
}

TEST(LambdaSearch, FindsTheLargestLambdaWithinATaskCostAndSaysWhenNoneMeets) {
  LambdaTarget t;
  t.kind = LambdaTarget::MaxTaskCost;
  t.value = 2.0;  // lambda^2 <= 2: lambda <= sqrt(2)
  const LambdaSearch s = searchLambda(syntheticCell, t, 0.01);
  ASSERT_TRUE(s.met) << s.message;
  EXPECT_LE(s.lambda, std::sqrt(2.0));
  EXPECT_GE(s.lambda * s.lambda, 2.0 * 0.99);
  // No zero fraction above 1: the search stops at its bound, not met.
  LambdaTarget none;
  none.value = 1.0;
  none.lambda_max = 50.0;  // the fraction reaches 1 only at lambda 100
  const LambdaSearch n = searchLambda(syntheticCell, none, 1.0);
  EXPECT_FALSE(n.met);
  EXPECT_TRUE(std::isnan(n.lambda));
  EXPECT_NE(n.message.find("no lambda"), std::string::npos) << n.message;
  // A cell that did not converge never meets a target.
  const PathCellSolver failing = [](double lambda, const std::vector<double>& start) {
    PathCell c = syntheticCell(lambda, start);
    c.summary.converged = false;
    return c;
  };
  EXPECT_FALSE(searchLambda(failing, t, 0.01).met);
}

// Issue 24: a zero target is met only by a solve that does its task. Zeros need lambda >=
// 10^0.4 = 2.51 (target 0.6); the task cost lambda^2 bounded by 4 allows lambda <= 2: no lambda
// does both, and the search says why. A bound of 9 lets 2.51 through.
TEST(LambdaSearch, AZeroTargetIsMetOnlyBySolvesThatDoTheirTask) {
  LambdaTarget t;
  t.value = 0.6;
  t.task_cost_bound = 4.0;
  const LambdaSearch s = searchLambda(syntheticCell, t, 25.0);
  EXPECT_FALSE(s.met) << s.message;
  EXPECT_TRUE(std::isnan(s.lambda));
  EXPECT_NE(s.message.find("misses its task (task cost "), std::string::npos) << s.message;
  EXPECT_NE(s.message.find(" > 4)"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("with the zeros but not the task"), std::string::npos) << s.message;
  t.task_cost_bound = 9.0;
  const LambdaSearch b = searchLambda(syntheticCell, t, 25.0);
  ASSERT_TRUE(b.met) << b.message;
  EXPECT_GE(b.lambda, std::pow(10.0, 0.4) * (1 - 1e-9));
  EXPECT_LE(b.best.summary.task_cost, 9.0);
  EXPECT_TRUE(b.close);

  // The problem's own task check: the final error lambda / 10 within 1 (lambda <= 10); 80%
  // zeros need lambda >= 10^1.2 = 15.8. Not met by default; met when the task is not required.
  const PathCellSolver judged = [](double lambda, const std::vector<double>& start) {
    PathCell c = syntheticCell(lambda, start);
    c.summary.task_error = lambda / 10.0;
    c.summary.task_tolerance = 1.0;
    return c;
  };
  LambdaTarget dense;
  dense.value = 0.8;
  const LambdaSearch d = searchLambda(judged, dense, 1.0);
  EXPECT_FALSE(d.met) << d.message;
  EXPECT_NE(d.message.find("misses its task (task not reached: final state error "),
            std::string::npos)
      << d.message;
  for (const PathCell& c : d.cells) EXPECT_FALSE(dense.meets(c) && !c.summary.taskReached());
  dense.require_task_reached = false;
  const LambdaSearch i = searchLambda(judged, dense, 1.0);
  ASSERT_TRUE(i.met) << i.message;
  EXPECT_GE(i.lambda, std::pow(10.0, 1.2) * (1 - 1e-9));
  EXPECT_FALSE(i.best.summary.taskReached());
}

// Issue 27: a start far outside the bounds brackets from the nearest bound (and says so); a
// bound every lambda meets is the answer, stated; unconverged cells tell neither side.
TEST(LambdaSearch, BracketsFromAnyStartAndSaysWhatItTried) {
  LambdaTarget t;
  t.value = 0.6;
  const LambdaSearch s = searchLambda(syntheticCell, t, 1e-300);
  ASSERT_TRUE(s.met) << s.message;
  EXPECT_GE(s.lambda, std::pow(10.0, 0.4) * (1 - 1e-9));
  EXPECT_NE(s.message.find("started at 1e-08, the search's bound nearest to 1e-300"),
            std::string::npos)
      << s.message;
  EXPECT_NE(s.message.find("solves from lambda 1e-08 to "), std::string::npos) << s.message;

  LambdaTarget loose;
  loose.kind = LambdaTarget::MaxTaskCost;
  loose.value = 1e300;  // every lambda meets it: the largest the search may try is the answer
  const LambdaSearch l = searchLambda(syntheticCell, loose, 1.0);
  ASSERT_TRUE(l.met) << l.message;
  EXPECT_EQ(l.lambda, loose.lambda_max);
  EXPECT_NE(l.message.find("every converged lambda up to the search's bound 1e+08 meets"),
            std::string::npos)
      << l.message;

  // Between 10 and 1000 the solves fail: the bracket steps over them to 1e4.
  const PathCellSolver gap = [](double lambda, const std::vector<double>& start) {
    PathCell c = syntheticCell(lambda, start);
    c.summary.converged = !(lambda > 10.0 && lambda < 1e3 * 1.5);
    return c;
  };
  LambdaTarget dense;
  dense.value = 0.97;  // 0.5 + log10(l)/4 >= 0.97: l >= 10^1.88 = 75.9, inside the gap
  dense.max_solves = 60;
  const LambdaSearch g = searchLambda(gap, dense, 1.0);
  ASSERT_TRUE(g.met) << g.message;
  EXPECT_GE(g.lambda, 1e3 * 1.5);
  EXPECT_NE(g.message.find("not converged"), std::string::npos) << g.message;
}

// The cart-pole from large to small lambda: each warm-started cell converges and is no worse
// than its cold solve by more than 0.5% (docs/lambda_paths.md: the full 25-lambda path).
TEST(LambdaPath, CartPoleDownwardPathIsAsGoodAsColdSolves) {
  auto factory = [](double lambda) {
    CartPoleSwingUpSettings s;
    s.control.lambda = {lambda};
    return makeCartPoleSwingUp(s);
  };
  const auto cells =
      ddpPathCells<CartPoleModel>(factory, cartPoleSwingUpSolverOptions(), cartPoleGoal());
  const std::vector<double> lambdas = {25.0, 10.0, 4.0};
  const PathResult path = solveLambdaPath(lambdas, cells);
  for (std::size_t k = 0; k < lambdas.size(); ++k) {
    const PathCell cold = cells(lambdas[k], {});
    const PathCell& warm = path.cells[k];
    EXPECT_TRUE(warm.summary.converged) << lambdas[k] << ": " << warm.summary.message;
    EXPECT_LE(warm.summary.cost, cold.summary.cost * 1.005) << lambdas[k];
    EXPECT_EQ(warm.start, k == 0 ? "cold" : "forward");
    if (k > 0) {
      EXPECT_LT(warm.summary.iterations, cold.summary.iterations) << lambdas[k];
    }
  }
}

// A synthetic weighted solve: control j is a_j - lambda_j at each of 10 knots while positive,
// else exactly 0 (soft thresholding); the warm start is recorded.
struct SoftThreshold {
  std::vector<double> a = {5.0, 4.0, 1.2, 1.1, 0.5};
  std::vector<std::vector<double>> lambdas_seen;
  PathCell operator()(const std::vector<double>& lambdas, const std::vector<double>&) {
    lambdas_seen.push_back(lambdas);
    PathCell c;
    c.summary.knots = 11;
    c.summary.converged = true;
    for (int t = 0; t < 10; ++t)
      for (std::size_t j = 0; j < a.size(); ++j) {
        const double l = lambdas.size() == 1 ? lambdas[0] : lambdas[j];
        c.controls.push_back(std::max(0.0, a[j] - l));
      }
    return c;
  }
};

TEST(ControlSelection, ReweightingKeepsTheControlsTheTaskUsesMost) {
  SoftThreshold solver;
  SelectionOptions o;
  o.lambda = 1.0;
  const ControlSelection s = selectControls(std::ref(solver), 0, o);
  // Round 1 (lambda 1): a - 1 = 4, 3, 0.2, 0.1, 0 -> 4 used; the reweighting then prices the
  // small ones out: their weights grow by median / (n + eps median).
  ASSERT_EQ(s.selected.size(), 5u);
  EXPECT_EQ(s.rounds.front().selected, 4);
  EXPECT_EQ(s.selected, (std::vector<bool>{true, true, false, false, false}));
  EXPECT_EQ(s.rounds.back().selected, 2);
  EXPECT_NE(s.message.find("2 of 5 controls selected"), std::string::npos) << s.message;
  // Weights: capped at cap_factor * lambda; the refit gives refit_factor * lambda to the kept.
  for (const auto& r : s.rounds)
    for (double w : r.lambdas) EXPECT_LE(w, o.cap_factor * o.lambda);
  const std::vector<double>& refit = solver.lambdas_seen.back();
  EXPECT_EQ(refit, (std::vector<double>{0.3, 0.3, 1e3, 1e3, 1e3}));
  EXPECT_EQ(s.solves, static_cast<int>(s.rounds.size()) + 1);
  EXPECT_DOUBLE_EQ(s.final.controls[0], 5.0 - 0.3);
  // A group is selected as a unit: control 4 (never used) rides with control 0, one weight.
  SoftThreshold grouped;
  o.groups = {{0, 4}};
  const ControlSelection g = selectControls(std::ref(grouped), 5, o);
  EXPECT_EQ(g.selected, (std::vector<bool>{true, true, false, false, true}));
  for (const auto& r : g.rounds) EXPECT_EQ(r.lambdas[0], r.lambdas[4]);
  o.groups = {{0, 7}};
  EXPECT_THROW(selectControls(std::ref(grouped), 5, o), InvalidInput);
}

}  // namespace
}  // namespace jetddp
