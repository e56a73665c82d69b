// How the time per BoxFDDP iteration grows: with the horizon (the satellite at 350 .. 5600
// knots, the cart-pole at 100 .. 6400) and with the state (a joint-space double integrator of
// 6, 12, 24 and 38 coordinates: 12 .. 76 states, as many controls, 50 knots, Huber controls).
// Each run solves from zero controls for 10 iterations, stopping rules off; `per_iteration` is
// wall time per iteration (derivatives, backward pass, rollouts), `rollouts_per_iteration` the
// line search's trials per iteration. A DDP iteration is linear in
// the horizon and cubic in the state at worst (the backward pass's products);
// scripts/plot_scaling.py fits the log-log slopes and draws docs/images/scaling.png:
//
//   build/bench/bench_scaling --benchmark_format=json > scaling.json
//   scripts/plot_scaling.py scaling.json docs/images/scaling.png
// GCC 12 warns, at -O3, that a loop in Eigen's matrix-vector kernel would run 2^61 times in a
// branch of these fixed-size products that is never taken (iteration count from a size of
// -1); the kernel is Eigen's, the warning a false positive.
#pragma GCC diagnostic ignored "-Waggressive-loop-optimizations"
#include <benchmark/benchmark.h>

#include "bench/time_per_iteration.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/joint_space_double_integrator.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/control_loss_settings.hpp"
#include "problems/satellite_tracking.hpp"

namespace {

constexpr int kIterations = 10;

void satelliteHorizon(benchmark::State& state) {
  jetddp::SatelliteTrackingSettings s;
  s.knots = static_cast<int>(state.range(0));
  timePerIteration(state, jetddp::makeSatelliteTracking(s), jetddp::SolverKind::BoxFddp, 10.0,
                   kIterations);
}

void cartPoleHorizon(benchmark::State& state) {
  jetddp::CartPoleSwingUpSettings s;
  s.knots = static_cast<int>(state.range(0));
  timePerIteration(state, jetddp::makeCartPoleSwingUp(s), jetddp::SolverKind::BoxFddp, 1e-3,
                   kIterations);
}

// NQ coordinates from rest at 0.1 rad each to rest at 0, |u| <= 10, Huber controls
// (beta 1e-3, lambda 1e-2), terminal weight 100.
template <int NQ>
void stateSize(benchmark::State& state) {
  using Model = jetddp::JointSpaceDoubleIntegrator<NQ>;
  using Space = typename jetddp::ModelTraits<Model>::StateSpace;
  constexpr int NX = 2 * NQ;
  Eigen::Matrix<double, NX, 1> start = Eigen::Matrix<double, NX, 1>::Zero();
  start.template head<NQ>().setConstant(0.1);
  jetddp::ShootingProblem<Model> problem(Model{}, 50, 0.05, start);
  jetddp::ControlLossSettings control;
  control.loss = jetddp::LossKind::Huber;
  control.beta = {1e-3};
  control.lambda = {1e-2};
  problem.running.push_back(std::make_shared<jetddp::ControlLossCost<NX, NX, NQ>>(
      Eigen::Matrix<double, NQ, 1>::Zero(), control.makeLoss<NQ>()));
  problem.terminal.push_back(std::make_shared<jetddp::StateTrackingCost<Space, NQ>>(
      Eigen::Matrix<double, NX, 1>::Zero(), Eigen::Matrix<double, NX, 1>::Constant(100.0)));
  problem.setControlBounds(Eigen::Matrix<double, NQ, 1>::Constant(-10.0),
                           Eigen::Matrix<double, NQ, 1>::Constant(10.0));
  timePerIteration(state, problem, jetddp::SolverKind::BoxFddp, 1e-3, kIterations);
  state.counters["states"] = NX;
}

}  // namespace

BENCHMARK(satelliteHorizon)
    ->Arg(350)
    ->Arg(700)
    ->Arg(1400)
    ->Arg(2800)
    ->Arg(5600)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(cartPoleHorizon)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Arg(800)
    ->Arg(1600)
    ->Arg(3200)
    ->Arg(6400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_TEMPLATE(stateSize, 6)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(stateSize, 12)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(stateSize, 24)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(stateSize, 38)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
