// What threads buy, measured in pairs: each benchmark iteration runs the same work on one thread
// and on N (--threads N, default 2; SolverOptions::threads), one right after the other and in
// alternating order, so that both see the same moment of a shared machine. On a virtual machine
// whose second vCPU is worth more at some moments than at others, two separate runs of the same
// binary can give anything from 0.8x to 1.9x (docs/threads.md); the ratio of a pair is what
// the scale issue's targets are stated in. Counters (per DDP iteration; per cycle for MPC):
//
//   one_ms, n_ms   the one-thread and the N-thread time
//   ratio          n_ms / one_ms   (the satellite's target: <= 0.55; the MPC cycle's: <= 0.6)
//   speedup        one_ms / n_ms   (Valkyrie's target: >= 1.6)
//
// The two runs must give the same bits (the same iterations and cost, the same MPC controls);
// a benchmark stops with an error when they do not. `--threads 1` pairs one thread with one
// thread: its ratios show what the pairing itself measures on the machine (1 +- its noise).
// Google Benchmark's median over --benchmark_repetitions is then a median of pairs:
//
//   build/bench/bench_thread_ratio --benchmark_repetitions=9 --benchmark_report_aggregates_only
//     satelliteKnots  the ceiling: the satellite's knot derivatives alone (TrajectoryDerivatives::
//                   compute along its 1400-knot start, no serial part), twenty pairs; what the
//                   machine gives perfectly parallel work of this kind at that moment (0.5 on
//                   two free cores), against which the solves' ratios are read
//     satellite     the default solve (1400 knots), two pairs per repetition
//     valkyrie      the default PseudoHuber reach (76 states, 21 knots), ten pairs
//     satelliteMpc  the satellite's 100-knot window, 3 iterations a cycle, 200 cycles (p50s)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/satellite_window.hpp"
#include "bench/threads_flag.hpp"
#include "problems/satellite_tracking.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/receding_horizon.hpp"
#include "solvers/smoothing_continuation.hpp"
#include "solvers/trajectory_derivatives.hpp"

namespace {

int g_threads = 2;  // --threads

using Clock = std::chrono::steady_clock;

void reportPair(benchmark::State& state, double one_s, double n_s) {
  state.counters["one_ms"] = 1e3 * one_s;
  state.counters["n_ms"] = 1e3 * n_s;
  state.counters["ratio"] = n_s / one_s;
  state.counters["speedup"] = one_s / n_s;
}

// Default solves of `problem` on 1 and g_threads threads, in pairs; time per DDP iteration.
template <class Model>
void solvePairs(benchmark::State& state, const jetddp::ShootingProblem<Model>& problem,
                jetddp::SolverOptions options) {
  options.threads = 1;
  jetddp::DdpSolver<Model> one(problem, options);
  options.threads = g_threads;
  jetddp::DdpSolver<Model> many(problem, options);
  double one_s = 0.0, many_s = 0.0;
  long pairs = 0;
  for (auto _ : state) {
    // Alternate which goes first: a machine getting slower or faster within a pair then
    // favours neither.
    const bool one_first = pairs++ % 2 == 0;
    const jetddp::SolverResult& a = one_first ? one.solve() : many.solve();
    const jetddp::SolverResult& b = one_first ? many.solve() : one.solve();
    const jetddp::SolverResult& r1 = one_first ? a : b;
    const jetddp::SolverResult& rn = one_first ? b : a;
    if (r1.iterations != rn.iterations || r1.cost != rn.cost || r1.iterations == 0) {
      state.SkipWithError("1 and N threads gave different solves (or none)");
      return;
    }
    one_s += r1.wall_time_s / r1.iterations;
    many_s += rn.wall_time_s / rn.iterations;
  }
  if (pairs > 0) reportPair(state, one_s / pairs, many_s / pairs);
}

void satellite(benchmark::State& state) {
  solvePairs(state, jetddp::makeSatelliteTracking(), jetddp::satelliteTrackingSolverOptions());
}

void valkyrie(benchmark::State& state) {
  const auto tree = jetddp::loadValkyrie(jetddp::defaultValkyrieUrdf(), "");
  solvePairs(
      state,
      jetddp::makeTreeReach<38>(tree, jetddp::valkyrieReachSettings(jetddp::LossKind::PseudoHuber)),
      jetddp::valkyrieReachSolverOptions());
}

double median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// bench_mpc's satellite cycle (bench/satellite_window.hpp) with two controllers in lockstep, one
// thread and N: both compute the control at the same state each cycle (the same bits, checked), the
// plant takes it.
void satelliteMpc(benchmark::State& state) {
  SatelliteWindow w(100);
  jetddp::SolverOptions o = jetddp::satelliteTrackingSolverOptions();
  o.max_iterations = 3;
  o.threads = 1;
  jetddp::RecedingHorizon<jetddp::SatelliteModel> one(w.problem, o);
  o.threads = g_threads;
  jetddp::RecedingHorizon<jetddp::SatelliteModel> many(w.problem, o);
  std::vector<double> one_s, many_s;
  one_s.reserve(1 << 16);
  many_s.reserve(1 << 16);
  jetddp::RigidBodyState x = w.problem.x0;
  int k = 0;
  one.start(w.offline);
  many.start(w.offline);
  for (auto _ : state) {
    if (k == w.last()) {  // the end of the reference: start over
      k = 0;
      x = w.full.front();
      one.start(w.offline);
      many.start(w.offline);
    }
    w.moveTo(k);
    const bool one_first = k % 2 == 0;
    auto& first = one_first ? one : many;
    auto& second = one_first ? many : one;
    const auto t0 = Clock::now();
    const Eigen::Matrix<double, 18, 1> u_first = first.control(x);
    const auto t1 = Clock::now();
    const Eigen::Matrix<double, 18, 1> u_second = second.control(x);
    const auto t2 = Clock::now();
    if (u_first != u_second) {
      state.SkipWithError("1 and N threads gave different controls");
      return;
    }
    const double d1 = std::chrono::duration<double>(t1 - t0).count();
    const double d2 = std::chrono::duration<double>(t2 - t1).count();
    one_s.push_back(one_first ? d1 : d2);
    many_s.push_back(one_first ? d2 : d1);
    x = w.problem.model.step(x, u_first, w.problem.dt);
    ++k;
  }
  if (one_s.empty()) return;
  reportPair(state, median(one_s), median(many_s));
}

// The satellite's knot derivatives along its start (zero controls rolled out) on 1 and N threads,
// in pairs: every knot is independent, so this is the ratio a solve would reach with no serial
// part at all. The two must give the same bits (every knot's Fx, Fu, Lx and Lu, checked after
// the timed pairs).
void satelliteKnots(benchmark::State& state) {
  const auto problem = jetddp::makeSatelliteTracking();
  const auto stages =
      jetddp::buildCostStages(problem, jetddp::satelliteTrackingSolverOptions(), true);
  jetddp::TrajectoryOf<jetddp::SatelliteModel> traj(problem.knots);
  for (auto& u : traj.U) u.setZero();
  problem.rollout(traj);
  using Derivatives = jetddp::TrajectoryDerivatives<jetddp::SatelliteModel>;
  Derivatives one(problem.knots, false, 1);
  Derivatives many(problem.knots, false, g_threads);
  bool same = true;  // every run finite, and 1 and N threads alike
  const auto timed = [&](Derivatives& d) {
    const auto start = Clock::now();
    same = d.compute(problem, stages.back(), traj, true) && same;
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  timed(one);  // each loop times its first run to decide whether it splits (KnotLoop)
  timed(many);
  double one_s = 0.0, many_s = 0.0;
  long pairs = 0;
  for (auto _ : state) {
    const bool one_first = pairs++ % 2 == 0;
    const double a = timed(one_first ? one : many);
    const double b = timed(one_first ? many : one);
    one_s += one_first ? a : b;
    many_s += one_first ? b : a;
  }
  for (int t = 0; t < problem.knots - 1; ++t) {
    const auto &p = one.knot(t), &q = many.knot(t);
    if (p.Fx != q.Fx || p.Fu != q.Fu || p.L.Lx != q.L.Lx || p.L.Lu != q.L.Lu) same = false;
  }
  if (!same) {
    state.SkipWithError("1 and N threads gave different derivatives (or not finite ones)");
    return;
  }
  if (pairs > 0) reportPair(state, one_s / pairs, many_s / pairs);
}

}  // namespace

BENCHMARK(satelliteKnots)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK(satellite)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(valkyrie)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
BENCHMARK(satelliteMpc)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

int main(int argc, char** argv) {
  g_threads = takeThreadsFlag(argc, argv, 2);
  if (g_threads < 1) {
    std::fprintf(stderr, "bench_thread_ratio: --threads must be 1 or more, got %d\n", g_threads);
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
