// BoxQP time per solve for n = 1, 18 (satellite thrusters), 38 (Valkyrie joints): random
// positive definite H, about half the bounds active at the solution, cold and warm start.
//
//   build/bench/bench_box_qp --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <random>

#include "solvers/box_qp.hpp"

namespace {

template <int N>
void boxQp(benchmark::State& state) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = n(rng);
  const Eigen::Matrix<double, N, N> H =
      A * A.transpose() / N + Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, 1> g;
  for (int i = 0; i < N; ++i) g[i] = 2.0 * n(rng);
  const Eigen::Matrix<double, N, 1> lo = Eigen::Matrix<double, N, 1>::Constant(-1.0);
  const Eigen::Matrix<double, N, 1> hi = Eigen::Matrix<double, N, 1>::Constant(1.0);
  const bool warm = state.range(0) != 0;
  jetddp::BoxQP<N> qp;
  const Eigen::Matrix<double, N, 1> solution =
      qp.solve(H, g, lo, hi, Eigen::Matrix<double, N, 1>::Zero()).x;
  for (auto _ : state) {
    const auto& r = qp.solve(H, g, lo, hi, warm ? solution : Eigen::Matrix<double, N, 1>::Zero());
    benchmark::DoNotOptimize(r.x.data());
  }
}

}  // namespace

BENCHMARK_TEMPLATE(boxQp, 1)->ArgName("warm")->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(boxQp, 18)->ArgName("warm")->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(boxQp, 38)->ArgName("warm")->Arg(0)->Arg(1);

BENCHMARK_MAIN();
