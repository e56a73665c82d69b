// BoxFDDP time per iteration on the satellite tracking problem (T = 1400 knots, 18 thrusters,
// Huber beta 1, lambda 1e-3; docs/problems.md, section 5), derivatives, box QPs and line search
// included; the same with the group lasso over the nine top/bottom thruster pairs (lambda_g
// 1e-3, kept exact: the group QP of solvers/group_qp.hpp at every knot; issue 25 asks for at
// most 1.5x the plain iteration); and one tangent-space step Jacobian (12 x 30) with Jets.
//
//   build/bench/bench_satellite --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "bench/time_per_iteration.hpp"
#include "costs/group_lasso_cost.hpp"
#include "problems/satellite_tracking.hpp"

namespace {

void satelliteBoxFddp(benchmark::State& state) {
  timePerIteration(state, jetddp::makeSatelliteTracking(), jetddp::SolverKind::BoxFddp, 10.0, 20);
}

// The nine pairs bot_i + top_i in the satellite's control order (bot_0, top_0, bot_1 .. bot_8,
// top_1 .. top_8), as `jetddp solve --problem satellite --groups bot_0+top_0,...`.
void satelliteGroupLassoBoxFddp(benchmark::State& state) {
  auto problem = jetddp::makeSatelliteTracking();
  std::vector<std::vector<int>> pairs{{0, 1}};
  for (int i = 1; i < 9; ++i) pairs.push_back({1 + i, 9 + i});
  problem.running.push_back(
      std::make_shared<jetddp::GroupLassoCost<13, 12, 18>>(pairs, std::vector<double>{1e-3}));
  timePerIteration(state, problem, jetddp::SolverKind::BoxFddp, 10.0, 20);
}

void satelliteJacobian(benchmark::State& state) {
  const jetddp::SatelliteModel model = jetddp::defaultSatellite();
  jetddp::RigidBodyState x = jetddp::defaultSatelliteReference(1).front();
  x.segment<3>(10) << 0.01, -0.02, 0.005;
  Eigen::Matrix<double, 18, 1> u = Eigen::Matrix<double, 18, 1>::Constant(10.0);
  jetddp::RigidBodyState next;
  Eigen::Matrix<double, 12, 12> Fx;
  Eigen::Matrix<double, 12, 18> Fu;
  for (auto _ : state) {
    jetddp::DynamicsDerivatives<jetddp::SatelliteModel>::firstOrder(model, x, u, 0.1, next, Fx, Fu);
    benchmark::DoNotOptimize(Fx.data());
    benchmark::DoNotOptimize(Fu.data());
  }
}

}  // namespace

BENCHMARK(satelliteBoxFddp)->Unit(benchmark::kMillisecond);
BENCHMARK(satelliteGroupLassoBoxFddp)->Unit(benchmark::kMillisecond);
BENCHMARK(satelliteJacobian);

BENCHMARK_MAIN();
