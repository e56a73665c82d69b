// BoxFDDP time per iteration on the satellite tracking problem (T = 1400 knots, 18 thrusters,
// Huber beta 1, lambda 1e-3; docs/problems.md, section 5), derivatives, box QPs and line search
// included; and one tangent-space step Jacobian (12 x 30) with Jets.
//
//   build/bench/bench_satellite --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "bench/time_per_iteration.hpp"
#include "problems/satellite_tracking.hpp"

namespace {

void satelliteBoxFddp(benchmark::State& state) {
  timePerIteration(state, jetddp::makeSatelliteTracking(), jetddp::SolverKind::BoxFddp, 10.0, 20);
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
BENCHMARK(satelliteJacobian);

BENCHMARK_MAIN();
