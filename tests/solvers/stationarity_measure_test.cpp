// The stationarity measure (solvers/stationarity_measure.hpp): the projected gradient of J(U)
// from the costate recursion against central differences of J, and its own-workspace pass at
// any controls (one knot at a time, or split over threads) against the pass over a solver's
// derivative buffers, bit for bit.
#include "solvers/stationarity_measure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "problems/cart_pole_swingup.hpp"
#include "solvers/smoothing_continuation.hpp"

namespace jetddp {
namespace {

std::vector<Eigen::Matrix<double, 1, 1>> randomControls(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  std::vector<Eigen::Matrix<double, 1, 1>> U(static_cast<std::size_t>(count));
  for (auto& v : U) v[0] = u(rng);
  return U;
}

TEST(StationarityMeasure, IsTheInfinityNormOfTheGradientOfJ) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;  // smooth, unbounded: the projected gradient is dJ/dU
  s.knots = 40;
  CartPoleProblem problem = makeCartPoleSwingUp(s);
  problem.has_bounds = false;
  const auto stages = buildCostStages(problem, SolverOptions{}, false);
  StationarityMeasure<CartPoleModel> measure(problem.knots, 0.0);
  auto U = randomControls(problem.knots - 1, 7);
  const double norm = measure.gradientAt(problem, stages.back(), U, false);
  // Central differences of J(U) = the rollout's cost, one control at a time.
  double largest = 0.0;
  Trajectory<4, 1> traj(problem.knots);
  for (std::size_t t = 0; t < U.size(); ++t) {
    const double h = 1e-6;
    double J[2];
    for (int side = 0; side < 2; ++side) {
      traj.U = U;
      traj.U[t][0] += side == 0 ? h : -h;
      problem.rollout(traj);
      J[side] = problem.cost(traj);
    }
    largest = std::max(largest, std::abs((J[0] - J[1]) / (2 * h)));
  }
  EXPECT_NEAR(norm, largest, 1e-6 * largest);
  EXPECT_GT(norm, 0.0);
}

TEST(StationarityMeasure, ItsOwnPassEqualsThePassOverTheSolversBuffers) {
  for (LossKind loss : {LossKind::L1, LossKind::Huber, LossKind::L2}) {
    CartPoleSwingUpSettings s;
    s.control.loss = loss;
    const CartPoleProblem problem = makeCartPoleSwingUp(s);
    SolverOptions o;
    o.loss_model = LossModel::Exact;
    const auto stages = buildCostStages(problem, o, true);
    auto U = randomControls(problem.knots - 1, 11);
    for (auto& u : U) u = problem.clamp(u);
    U[5].setZero();  // at the kink
    U[9][0] = 30.0;  // at a bound
    Trajectory<4, 1> traj(problem.knots);
    traj.U = U;
    problem.rollout(traj);
    TrajectoryDerivatives<CartPoleModel> derivatives(problem.knots, false);
    ASSERT_TRUE(derivatives.compute(problem, stages.back(), traj, true));
    StationarityMeasure<CartPoleModel> measure(problem.knots, 0.0);
    const double from_buffers =
        measure.projectedGradientNorm(problem, stages.back(), derivatives, traj.U, true);
    EXPECT_EQ(measure.gradientAt(problem, stages.back(), U, true), from_buffers) << to_string(loss);
    // Its knots split over threads (a measure made for 3): the same bits for 2 and 3 blocks,
    // and for more blocks than it was made for (capped at 3).
    StationarityMeasure<CartPoleModel> split(problem.knots, 0.0, 3);
    for (int blocks : {2, 3, 8})
      EXPECT_EQ(split.gradientAt(problem, stages.back(), U, true, blocks), from_buffers)
          << to_string(loss) << ", " << blocks << " blocks";
    // Relative to itself at the same controls: exactly 1.
    measure.reset();
    EXPECT_EQ(measure.relative(problem, stages.back(), derivatives, traj.U, true, U), 1.0);
    EXPECT_EQ(measure.gradientNorm(), from_buffers);
  }
}

}  // namespace
}  // namespace jetddp
