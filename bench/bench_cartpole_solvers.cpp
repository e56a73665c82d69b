// Time per solver iteration on the paper's cart-pole (T = 200 knots, |u| <= 30 N, Huber
// beta 1e-3, lambda 25; and L2). Each benchmark run solves from zero controls for a fixed number of
// iterations (stopping rules off); the `per_iteration` counter is wall time per solver
// iteration, derivatives, backward pass and line search included.
//
//   build/bench/bench_cartpole_solvers --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "bench/time_per_iteration.hpp"
#include "problems/cart_pole_swingup.hpp"

namespace {

void cartPoleIterations(benchmark::State& state, jetddp::SolverKind kind, jetddp::LossKind loss,
                        jetddp::CurvatureModel curvature = jetddp::CurvatureModel::Exact) {
  jetddp::CartPoleSwingUpSettings s;
  s.control.loss = loss;
  s.control.curvature = curvature;
  timePerIteration(state, jetddp::makeCartPoleSwingUp(s), kind, 0.1, 100);
}

}  // namespace

BENCHMARK_CAPTURE(cartPoleIterations, fddp_huber, jetddp::SolverKind::Fddp, jetddp::LossKind::Huber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, ilqr_huber, jetddp::SolverKind::Ilqr, jetddp::LossKind::Huber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, ddp_huber, jetddp::SolverKind::Ddp, jetddp::LossKind::Huber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, boxfddp_huber, jetddp::SolverKind::BoxFddp,
                  jetddp::LossKind::Huber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, boxfddp_huber_secant, jetddp::SolverKind::BoxFddp,
                  jetddp::LossKind::Huber, jetddp::CurvatureModel::Secant)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, fddp_huber_secant, jetddp::SolverKind::Fddp,
                  jetddp::LossKind::Huber, jetddp::CurvatureModel::Secant)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPoleIterations, fddp_l2, jetddp::SolverKind::Fddp, jetddp::LossKind::L2)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
