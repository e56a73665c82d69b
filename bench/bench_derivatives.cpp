// One cart-pole step Jacobian [Fx Fu] (4 x 5, explicit Euler): Jets vs the hand-derived
// analytic form vs central finite differences; and DDP's second-order contraction.
//
//   build/bench/bench_derivatives --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "autodiff/dynamics_derivatives.hpp"
#include "models/cart_pole.hpp"
#include "models/cart_pole_analytic.hpp"
#include "models/integrators.hpp"

namespace {

using Model = jetddp::Discretized<jetddp::CartPole>;
const Model kModel{jetddp::CartPole{}, jetddp::Integrator::ExplicitEuler};
const Eigen::Vector4d kX(0.1, 2.0, -0.3, 1.2);
const Eigen::Matrix<double, 1, 1> kU(3.0);
constexpr double kDt = 0.01;

void jet(benchmark::State& state) {
  Eigen::Vector4d next;
  Eigen::Matrix4d Fx;
  Eigen::Vector4d Fu;
  for (auto _ : state) {
    jetddp::DynamicsDerivatives<Model>::firstOrder(kModel, kX, kU, kDt, next, Fx, Fu);
    benchmark::DoNotOptimize(Fx.data());
    benchmark::DoNotOptimize(Fu.data());
  }
}

void analytic(benchmark::State& state) {
  Eigen::Matrix4d Fx;
  Eigen::Vector4d Fu;
  for (auto _ : state) {
    jetddp::cartPoleEulerJacobian(kModel.model, kX, kU[0], kDt, Fx, Fu);
    Eigen::Vector4d next = kModel.step(kX, kU, kDt);
    benchmark::DoNotOptimize(next.data());
    benchmark::DoNotOptimize(Fx.data());
    benchmark::DoNotOptimize(Fu.data());
  }
}

void centralDifferences(benchmark::State& state) {
  Eigen::Matrix<double, 4, 5> J;
  const double h = 1e-6;
  for (auto _ : state) {
    for (int j = 0; j < 5; ++j) {
      Eigen::Vector4d xp = kX, xm = kX;
      Eigen::Matrix<double, 1, 1> up = kU, um = kU;
      if (j < 4) {
        xp[j] += h;
        xm[j] -= h;
      } else {
        up[0] += h;
        um[0] -= h;
      }
      J.col(j) = (kModel.step(xp, up, kDt) - kModel.step(xm, um, kDt)) / (2 * h);
    }
    Eigen::Vector4d next = kModel.step(kX, kU, kDt);
    benchmark::DoNotOptimize(next.data());
    benchmark::DoNotOptimize(J.data());
  }
}

void secondOrderContraction(benchmark::State& state) {
  const Eigen::Vector4d lambda(1.0, -2.0, 0.5, 3.0);
  for (auto _ : state) {
    Eigen::Matrix4d Hxx = Eigen::Matrix4d::Zero();
    Eigen::Matrix<double, 1, 4> Hux = Eigen::Matrix<double, 1, 4>::Zero();
    Eigen::Matrix<double, 1, 1> Huu = Eigen::Matrix<double, 1, 1>::Zero();
    jetddp::DynamicsDerivatives<Model>::addSecondOrder(kModel, kX, kU, kDt, lambda, Hxx, Hux, Huu);
    benchmark::DoNotOptimize(Hxx.data());
    benchmark::DoNotOptimize(Hux.data());
  }
}

}  // namespace

BENCHMARK(jet);
BENCHMARK(analytic);
BENCHMARK(centralDifferences);
BENCHMARK(secondOrderContraction);

BENCHMARK_MAIN();
