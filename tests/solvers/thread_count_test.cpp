// The same solve on 1, 2 and 3 threads (SolverOptions::threads, every loop split:
// thread_min_work_s = 0: the line search's trials in pairs too) gives the same result bitwise,
// on every built-in problem: status, iterations, cost evaluations, cost and every state and
// control of the solution (core/knot_parallel.hpp, solvers/line_search.hpp).
// 3 threads on a 2-core machine also checks a partition that is not the cores'.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <vector>

#include "problems/branch_robot_reach.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/double_integrator_reach.hpp"
#include "problems/pendulum_swingup.hpp"
#include "problems/quadrotor_flight.hpp"
#include "problems/satellite_tracking.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/same_bits.hpp"

namespace jetddp {
namespace {

// Solves `problem` with `threads` threads, every loop split when more than one.
template <class Model>
Trajectory<ModelTraits<Model>::NX, ModelTraits<Model>::NU> solved(
    const ShootingProblem<Model>& problem, SolverOptions options, int threads, bool gaps,
    SolverResult& result) {
  options.threads = threads;
  options.thread_min_work_s = threads > 1 ? 0.0 : options.thread_min_work_s;
  return solveForBits(problem, options, gaps, result);
}

template <class Model>
void expectSameOnEveryThreadCount(const ShootingProblem<Model>& problem,
                                  const SolverOptions& options, bool gaps = false) {
  SolverResult one;
  const auto reference = solved(problem, options, 1, gaps, one);
  ASSERT_GT(one.iterations, 0);
  ASSERT_TRUE(std::isfinite(one.cost));
  for (const int threads : {2, 3}) {
    SolverResult r;
    const auto traj = solved(problem, options, threads, gaps, r);
    EXPECT_EQ(r.status, one.status) << threads << " threads: " << r.message;
    EXPECT_EQ(r.iterations, one.iterations) << threads << " threads";
    // The line search's trials in pairs count only the trials the serial search examines.
    EXPECT_EQ(r.evaluations, one.evaluations) << threads << " threads";
    EXPECT_EQ(std::memcmp(&r.cost, &one.cost, sizeof(double)), 0)
        << threads << " threads: cost " << r.cost << " against " << one.cost;
    EXPECT_TRUE(bitwiseEqual(traj.U, reference.U)) << threads << " threads: controls differ";
    EXPECT_TRUE(bitwiseEqual(traj.X, reference.X)) << threads << " threads: states differ";
  }
}

TEST(ThreadCount, CartPoleBoxFddpWithSmoothing) {
  expectSameOnEveryThreadCount(makeCartPoleSwingUp(), cartPoleSwingUpSolverOptions());
}

TEST(ThreadCount, CartPoleFullDdpSecondOrderTensors) {
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.kind = SolverKind::Ddp;
  o.smoothing_stages = 0;
  o.max_iterations = 40;
  expectSameOnEveryThreadCount(makeCartPoleSwingUp(), o);
}

TEST(ThreadCount, CartPoleFddpFromStatesWithGaps) {
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.kind = SolverKind::Fddp;
  o.smoothing_stages = 0;
  o.max_iterations = 60;
  expectSameOnEveryThreadCount(makeCartPoleSwingUp(), o, true);
}

TEST(ThreadCount, Pendulum) {
  expectSameOnEveryThreadCount(makePendulumSwingUp(), pendulumSwingUpSolverOptions());
}

TEST(ThreadCount, DoubleIntegrator) {
  expectSameOnEveryThreadCount(makeDoubleIntegratorReach(), doubleIntegratorReachSolverOptions());
}

TEST(ThreadCount, Quadrotor) {
  expectSameOnEveryThreadCount(makeQuadrotorFlight(), quadrotorFlightSolverOptions());
}

TEST(ThreadCount, SatelliteShortHorizon) {
  SatelliteTrackingSettings s;
  s.knots = 300;
  SolverOptions o = satelliteTrackingSolverOptions();
  o.max_iterations = 12;
  expectSameOnEveryThreadCount(makeSatelliteTracking(s), o);
}

TEST(ThreadCount, ValkyriePseudoHuber) {
  const auto tree = loadValkyrie(defaultValkyrieUrdf(), "");
  SolverOptions o = valkyrieReachSolverOptions();
  o.max_iterations = 15;
  expectSameOnEveryThreadCount(
      makeTreeReach<38>(tree, valkyrieReachSettings(LossKind::PseudoHuber)), o);
}

// The large-state backward pass on two threads with the other step subproblems: the kinked QP
// of an exact L1 (BoxFDDP), and Newton steps (FDDP, no bounds), both from states with gaps.
TEST(ThreadCount, ValkyrieL1KinkedAndNewtonSteps) {
  const auto tree = loadValkyrie(defaultValkyrieUrdf(), "");
  SolverOptions o = valkyrieReachSolverOptions();
  o.max_iterations = 12;
  o.smoothing_stages = 0;
  expectSameOnEveryThreadCount(makeTreeReach<38>(tree, valkyrieReachSettings(LossKind::L1)), o,
                               true);
  o.kind = SolverKind::Fddp;
  expectSameOnEveryThreadCount(
      makeTreeReach<38>(tree, valkyrieReachSettings(LossKind::PseudoHuber)), o, true);
}

TEST(ThreadCount, BranchRobot) {
  const auto tree = loadBranchRobot();
  expectSameOnEveryThreadCount(makeTreeReach<10>(tree, branchRobotReachSettings(LossKind::Huber)),
                               SolverOptions{});
}

// The first run is on the calling thread (and timed); later runs split [0, n) into the
// fixed blocks, each on a thread of its own.
TEST(KnotLoop, FirstRunOnCallerThenFixedBlocksOnDistinctThreads) {
  KnotLoop loop(2, 0.0);
  std::vector<std::array<int, 3>> blocks;
  const auto record = [&](int begin, int end) {
#ifdef _OPENMP
    const int thread = omp_get_thread_num();
#else
    const int thread = 0;
#endif
#pragma omp critical
    blocks.push_back({begin, end, thread});
  };
  loop.run(10, record);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0], (std::array<int, 3>{0, 10, 0}));
  blocks.clear();
  loop.run(10, record);
  std::sort(blocks.begin(), blocks.end());
#ifdef _OPENMP
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0][0], 0);
  EXPECT_EQ(blocks[0][1], 5);
  EXPECT_EQ(blocks[1][0], 5);
  EXPECT_EQ(blocks[1][1], 10);
  EXPECT_NE(blocks[0][2], blocks[1][2]) << "both blocks ran on one thread";
#else
  ASSERT_EQ(blocks.size(), 1u);
#endif
}

// The work decides: a loop whose first run exceeds the total floor splits only when each knot
// also took the per-knot floor (cheap knots stay on the calling thread, KnotLoop's header).
TEST(KnotLoop, SplitsOnlyWhenEachKnotTakesItsFloor) {
  const auto busy = [](int begin, int end) {  // about 20 us a knot
    for (int t = begin; t < end; ++t) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
      while (std::chrono::steady_clock::now() < until) {
      }
    }
  };
  KnotLoop cheap_knots(2, 1e-6, 1.0);  // 1 s a knot: never reached
  cheap_knots.run(10, busy);
  EXPECT_EQ(cheap_knots.blocks(), 1);
  KnotLoop heavy_knots(2, 1e-6, 1e-6);
  heavy_knots.run(10, busy);
  EXPECT_EQ(heavy_knots.blocks(), 2);
  KnotLoop forced(2, 0.0, 1.0);  // min_work_s 0 splits every loop, whatever its knots
  forced.run(10, [](int, int) {});
  EXPECT_EQ(forced.blocks(), 2);
}

// An exception in a block reaches the caller (it may not leave a parallel region).
TEST(KnotLoop, ExceptionInABlockIsRethrownOnTheCaller) {
  KnotLoop loop(2, 0.0);
  loop.run(8, [](int, int) {});
  EXPECT_THROW(loop.run(8,
                        [](int begin, int) {
                          if (begin > 0) throw InvalidInput("knot block failed");
                        }),
               InvalidInput);
}

TEST(ThreadCount, ThreadsOutOfRangeNamed) {
  SolverOptions o;
  o.threads = -1;
  EXPECT_THROW(
      {
        try {
          o.validate();
        } catch (const InvalidInput& e) {
          EXPECT_NE(std::string(e.what()).find("threads must be in [0, 1024]"), std::string::npos)
              << e.what();
          throw;
        }
      },
      InvalidInput);
}

}  // namespace
}  // namespace jetddp
