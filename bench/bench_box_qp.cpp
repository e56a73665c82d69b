// BoxQP time per solve for n = 1, 18 (satellite thrusters), 38 (Valkyrie joints): random
// positive definite H, about half the bounds active at the solution, cold and warm start.
// choleskySolve: the gains' solve (solvers/cholesky_solve.hpp) of the backward pass, a factor
// of n controls against n x M right-hand sides (row-major): the satellite's K (18 x 12) and
// a half of Valkyrie's (38 x 38).
//
//   build/bench/bench_box_qp --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <random>

#include "solvers/box_qp.hpp"
#include "solvers/cholesky_solve.hpp"

namespace {

// A A^T / N + I for a standard normal A: positive definite, eigenvalues about 1 to 5.
template <int N>
Eigen::Matrix<double, N, N> randomPositiveDefinite(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = n(rng);
  return A * A.transpose() / N + Eigen::Matrix<double, N, N>::Identity();
}

template <int N>
void boxQp(benchmark::State& state) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Matrix<double, N, N> H = randomPositiveDefinite<N>(rng);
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

template <int N, int M>
void choleskySolve(benchmark::State& state) {
  std::mt19937 rng(6);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, N, N> L = randomPositiveDefinite<N>(rng);
  int size = N;  // at run time, as the QP's free count is
  benchmark::DoNotOptimize(size);
  if (!jetddp::choleskyFactorInPlace(L, size)) state.SkipWithError("not positive definite");
  Eigen::Matrix<double, N, M, Eigen::RowMajor> B0, B;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < M; ++j) B0(i, j) = n(rng);
  for (auto _ : state) {
    B = B0;
    jetddp::choleskySolveInPlace(L, size, B);
    benchmark::DoNotOptimize(B.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK_TEMPLATE(choleskySolve, 18, 12);
BENCHMARK_TEMPLATE(choleskySolve, 38, 38);
BENCHMARK_TEMPLATE(boxQp, 1)->ArgName("warm")->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(boxQp, 18)->ArgName("warm")->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(boxQp, 38)->ArgName("warm")->Arg(0)->Arg(1);

BENCHMARK_MAIN();
