// Solver iterations allocate nothing: this program counts every global operator new and
// checks that the count does not move between the first and the last iteration (and between
// control cycles of a receding-horizon loop).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "costs/group_lasso_cost.hpp"
#include "problems/branch_robot_reach.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/double_integrator_reach.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/receding_horizon.hpp"
#include "tests/support/tight_options.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// A replaced global operator new/delete pair built on malloc/free is correct C++; GCC's
// -Wmismatched-new-delete cannot see that the pair is replaced together.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace jetddp {
namespace {

// Solves from zero controls (more than 10 iterations expected) and counts the allocations
// between the first and the last iteration's callback.
template <class Model>
long allocationsSolvingFromZero(DdpSolver<Model>& solver) {
  long at_first = -1, at_last = -1;
  solver.setCallback([&](const IterationRecord& r) {
    if (r.iteration == 1) at_first = g_allocations.load();
    at_last = g_allocations.load();
    return true;
  });
  const SolverResult r = solver.solve();
  EXPECT_GT(r.iterations, 10);
  return at_last - at_first;
}

long allocationsDuringIterations(SolverKind kind, bool infeasible_start,
                                 SolverOptions o = tightOptions(),
                                 LossKind loss = LossKind::Huber) {
  CartPoleSwingUpSettings s;
  s.control.loss = loss;
  const auto problem = makeCartPoleSwingUp(s);
  o.kind = kind;
  o.max_iterations = 40;
  o.reg_init = 0.1;
  o.gradient_tolerance = 0.0;
  o.cost_tolerance = 0.0;
  DdpSolver<CartPoleModel> solver(problem, o);
  long at_first = -1, at_last = -1;
  solver.setCallback([&](const IterationRecord& r) {
    if (r.iteration == 1) at_first = g_allocations.load();
    at_last = g_allocations.load();
    return true;
  });
  Trajectory<4, 1> guess(problem.knots);
  if (infeasible_start)
    for (int t = 0; t < problem.knots; ++t) guess.X[t] = (t / 199.0) * cartPoleGoal();
  const SolverResult r = solver.solve(guess, infeasible_start);
  EXPECT_GT(r.iterations, 10);
  EXPECT_GE(at_first, 0);
  return at_last - at_first;
}

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
  const long before = g_allocations.load();
  int* volatile p = new int(3);  // volatile: the compiler may not elide the pair
  delete p;
  EXPECT_EQ(g_allocations.load(), before + 1);
}

TEST(NoAllocation, FddpIterationsDoNotAllocate) {
  EXPECT_EQ(allocationsDuringIterations(SolverKind::Fddp, false), 0);
  EXPECT_EQ(allocationsDuringIterations(SolverKind::Fddp, true), 0);
}
TEST(NoAllocation, DdpIterationsDoNotAllocate) {
  EXPECT_EQ(allocationsDuringIterations(SolverKind::Ddp, false), 0);
}
TEST(NoAllocation, IlqrIterationsDoNotAllocate) {
  EXPECT_EQ(allocationsDuringIterations(SolverKind::Ilqr, false), 0);
}
// The recommended cart-pole options: five smoothing stages of 5 iterations each (stage
// changes included), then the kinked loss exact in the backward pass.
TEST(NoAllocation, SmoothingStagesAndExactKinksDoNotAllocate) {
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.smoothing_stage_iterations = 5;
  for (LossKind loss : {LossKind::Huber, LossKind::L1}) {
    EXPECT_EQ(allocationsDuringIterations(SolverKind::BoxFddp, false, o, loss), 0);
    EXPECT_EQ(allocationsDuringIterations(SolverKind::Fddp, false, o, loss), 0);
  }
}

// The group lasso's exact subproblem (group_qp.hpp) in the backward pass.
TEST(NoAllocation, GroupLassoIterationsDoNotAllocate) {
  DoubleIntegratorReachSettings s;
  s.control.loss = LossKind::L2;
  s.control.lambda = {0.05};
  DoubleIntegratorProblem problem = makeDoubleIntegratorReach(s);
  problem.running.push_back(std::make_shared<GroupLassoCost<4, 4, 2>>(
      std::vector<std::vector<int>>{{0, 1}}, std::vector<double>{0.5}));
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 20;
  o.gradient_tolerance = 0.0;
  o.cost_tolerance = 0.0;
  DdpSolver<DoubleIntegratorModel> solver(problem, o);
  EXPECT_EQ(allocationsSolvingFromZero(solver), 0);
}

// Kinematic-tree costs (chunked Jets over chains) and the box QP with 10 controls.
TEST(NoAllocation, TreeReachBoxFddpIterationsDoNotAllocate) {
  const auto tree = loadBranchRobot(std::string(JETDDP_TEST_DATA_DIR) + "/robots");
  TreeReachSettings s = branchRobotReachSettings(LossKind::PseudoHuber);
  s.target = {0.3, -0.2, 1.0};
  s.hold_weight = 1e3;
  const TreeReachProblem<10> problem = makeTreeReach<10>(tree, s);
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 20;
  o.gradient_tolerance = 0.0;
  o.cost_tolerance = 0.0;
  DdpSolver<JointSpaceDoubleIntegrator<10>> solver(problem, o);
  EXPECT_EQ(allocationsSolvingFromZero(solver), 0);
}

// A large state (76 coordinates) on two threads: the backward pass's products and gains by
// column halves between barriers (BackwardPass::teamed), the derivatives before it.
TEST(NoAllocation, ValkyrieOnTwoThreadsDoesNotAllocate) {
  const auto tree = loadValkyrie(std::string(JETDDP_TEST_DATA_DIR) + "/valkyrie/valkyrie.urdf", "");
  const auto problem = makeTreeReach<38>(tree, valkyrieReachSettings(LossKind::PseudoHuber));
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.threads = 2;
  o.thread_min_work_s = 0.0;  // split every loop, whatever this machine's speed
  o.max_iterations = 15;
  o.gradient_tolerance = 0.0;
  o.cost_tolerance = 0.0;
  DdpSolver<JointSpaceDoubleIntegrator<38>> solver(problem, o);
  EXPECT_EQ(allocationsSolvingFromZero(solver), 0);
}

}  // namespace
}  // namespace jetddp

namespace jetddp {
namespace {

// A receding-horizon loop: every control cycle (shift, new initial state, solve within the
// budget, first control) allocates nothing once running, BoxFDDP on the cart-pole.
TEST(NoAllocation, RecedingHorizonCyclesDoNotAllocate) {
  CartPoleSwingUpSettings settings;
  settings.knots = 50;
  CartPoleProblem problem = makeCartPoleSwingUp(settings);
  problem.x0 = cartPoleGoal() + Eigen::Vector4d(0.0, 0.2, 0.0, 0.0);  // balance from a tilt
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.reg_init = 0.1;
  o.max_iterations = 3;
  RecedingHorizon<CartPoleModel> mpc(problem, o);
  Trajectory<4, 1> guess(problem.knots);
  for (auto& x : guess.X) x = problem.x0;
  mpc.start(guess);
  Eigen::Vector4d x = problem.x0;
  long at_second = -1;
  for (int k = 0; k < 30; ++k) {
    if (k == 2) at_second = g_allocations.load();
    const Eigen::Matrix<double, 1, 1> u = mpc.control(x);
    x = problem.model.step(x, u, problem.dt);
  }
  EXPECT_EQ(g_allocations.load() - at_second, 0);
  EXPECT_TRUE(x.allFinite());
}

}  // namespace
}  // namespace jetddp
