// Valkyrie reach (docs/problems.md, section 6; 38 coordinates, 76 states, 21 knots): BoxFDDP time
// per iteration with L2 and PseudoHuber, and the structured derivatives behind it: the palm's 3 x
// 38 Jacobian with Jets over its 16 chain coordinates in Jet<double, 8> chunks against one dense
// Jet<double, 38> pass, and one foot pose-hold term's derivatives. The shipped robot
// (data/valkyrie).
//
//   build/bench/bench_valkyrie --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <numeric>

#include "bench/time_per_iteration.hpp"
#include "problems/valkyrie_reach.hpp"

namespace {

std::shared_ptr<const jetddp::KinematicTree> valkyrie() {
  return jetddp::loadValkyrie(jetddp::defaultValkyrieUrdf(), "");
}

Eigen::Matrix<double, 38, 1> startPosture() {
  const std::vector<double> q = jetddp::valkyrieStartPosture();
  return Eigen::Map<const Eigen::Matrix<double, 38, 1>>(q.data());
}

void valkyrieBoxFddp(benchmark::State& state, jetddp::LossKind loss) {
  const auto tree = valkyrie();
  timePerIteration(state, jetddp::makeTreeReach<38>(tree, jetddp::valkyrieReachSettings(loss)),
                   jetddp::SolverKind::BoxFddp, 1e-3, 10);
}

template <int W>
void palmJacobian(benchmark::State& state, bool chain_only) {
  const auto tree = valkyrie();
  const int palm = tree->linkIndex("rightPalm");
  std::vector<int> active(38);
  std::iota(active.begin(), active.end(), 0);
  if (chain_only) active = tree->chainCoordinates(palm);
  const Eigen::Matrix<double, 38, 1> q = startPosture();
  Eigen::Vector3d p;
  Eigen::Matrix<double, 3, 38> J;
  for (auto _ : state) {
    jetddp::sparseJacobian<3, 38, W>([&](const auto* qq) { return tree->linkPose(palm, qq).p; }, q,
                                     active, p, J);
    benchmark::DoNotOptimize(J.data());
  }
}

void palmJacobianChain(benchmark::State& state) { palmJacobian<8>(state, true); }
void palmJacobianDense(benchmark::State& state) { palmJacobian<38>(state, false); }

void footHold(benchmark::State& state) {
  const auto tree = valkyrie();
  const Eigen::Matrix<double, 38, 1> q0 = startPosture();
  const jetddp::FramePoseHoldCost<38> hold(tree, "leftFoot", q0, 1e3);
  Eigen::Matrix<double, 76, 1> x = Eigen::Matrix<double, 76, 1>::Zero();
  x.head<38>() = q0;
  x[8] += 0.01;
  auto d = std::make_unique<jetddp::CostDerivatives<76, 76, 38>>();
  for (auto _ : state) {
    d->setZero();
    benchmark::DoNotOptimize(
        hold.addDerivatives(0, x, Eigen::Matrix<double, 38, 1>::Zero(), 0.1, *d));
  }
}

}  // namespace

BENCHMARK_CAPTURE(valkyrieBoxFddp, l2, jetddp::LossKind::L2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(valkyrieBoxFddp, pseudohuber, jetddp::LossKind::PseudoHuber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(palmJacobianChain);
BENCHMARK(palmJacobianDense);
BENCHMARK(footHold);

BENCHMARK_MAIN();
