// The line search's trials side by side on one thread (solvers/line_search.hpp): alpha and
// alpha / 2 rolled out in one loop take the same steps, bit for bit, as one trial after the
// other. Each solve runs once with them forced (SolverOptions::interleave_max_ratio large: any
// measured pair qualifies) and once without (0), on one thread; status, iterations, cost
// evaluations, cost and every state and control must agree, and the forced run must have used
// pairs (phases.side_by_side), so that the comparison tests something.
#include <gtest/gtest.h>

#include <cstring>

#include "problems/cart_pole_swingup.hpp"
#include "problems/pendulum_swingup.hpp"
#include "problems/satellite_tracking.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/same_bits.hpp"

namespace jetddp {
namespace {

// Solves on one thread with the given ratio.
template <class Model>
Trajectory<ModelTraits<Model>::NX, ModelTraits<Model>::NU> solved(
    const ShootingProblem<Model>& problem, SolverOptions options, double ratio, bool gaps,
    SolverResult& result) {
  options.threads = 1;
  options.interleave_max_ratio = ratio;
  return solveForBits(problem, options, gaps, result);
}

template <class Model>
void expectSameSteps(const ShootingProblem<Model>& problem, const SolverOptions& options,
                     bool gaps = false) {
  SolverResult serial, paired;
  const auto reference = solved(problem, options, 0.0, gaps, serial);
  const auto traj = solved(problem, options, 1e9, gaps, paired);
  ASSERT_GT(serial.iterations, 0);
  EXPECT_EQ(serial.phases.side_by_side, 0);
  EXPECT_GT(paired.phases.side_by_side, 0) << "no pair was rolled out side by side";
  EXPECT_EQ(paired.status, serial.status) << paired.message;
  EXPECT_EQ(paired.iterations, serial.iterations);
  EXPECT_EQ(paired.evaluations, serial.evaluations);
  EXPECT_EQ(std::memcmp(&paired.cost, &serial.cost, sizeof(double)), 0)
      << "cost " << paired.cost << " against " << serial.cost;
  EXPECT_TRUE(bitwiseEqual(traj.U, reference.U)) << "controls differ";
  EXPECT_TRUE(bitwiseEqual(traj.X, reference.X)) << "states differ";
}

TEST(SideBySideTrials, CartPoleBoxFddpWithSmoothing) {
  expectSameSteps(makeCartPoleSwingUp(), cartPoleSwingUpSolverOptions());
}

TEST(SideBySideTrials, CartPoleFddpFromStatesWithGaps) {
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.kind = SolverKind::Fddp;
  o.smoothing_stages = 0;
  o.max_iterations = 60;
  expectSameSteps(makeCartPoleSwingUp(), o, true);
}

TEST(SideBySideTrials, Pendulum) {
  expectSameSteps(makePendulumSwingUp(), pendulumSwingUpSolverOptions());
}

TEST(SideBySideTrials, SatelliteShortHorizon) {
  SatelliteTrackingSettings s;
  s.knots = 300;
  SolverOptions o = satelliteTrackingSolverOptions();
  o.max_iterations = 20;
  expectSameSteps(makeSatelliteTracking(s), o);
}

// The default decides by timing; never with 0, and the result is the serial one either way.
TEST(SideBySideTrials, DefaultRatioGivesTheSerialSteps) {
  SolverResult serial, by_default;
  const auto problem = makeCartPoleSwingUp();
  const auto reference = solved(problem, cartPoleSwingUpSolverOptions(), 0.0, false, serial);
  const auto traj = solved(problem, cartPoleSwingUpSolverOptions(),
                           SolverOptions{}.interleave_max_ratio, false, by_default);
  EXPECT_EQ(by_default.evaluations, serial.evaluations);
  EXPECT_TRUE(bitwiseEqual(traj.U, reference.U));
  EXPECT_EQ(SolverOptions{}.interleave_max_ratio, 1.5);
}

TEST(SideBySideTrials, NegativeRatioIsRejected) {
  SolverOptions o;
  o.interleave_max_ratio = -1.0;
  EXPECT_THROW(o.validate(), InvalidInput);
}

}  // namespace
}  // namespace jetddp
