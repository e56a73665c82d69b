// Receding-horizon control cycles (solvers/receding_horizon.hpp): shift, new initial state,
// BoxFDDP within its iteration budget, first control; the plant integrated in between.
//   cartpoleBalance/1, /3   cart-pole balancing from a 0.3 rad tilt, 50-knot horizon,
//                           1 or 3 iterations per cycle (plant: pole 10% heavier)
//   satelliteTracking/3     the satellite tracking its reference with a 100-knot window
//                           moving one knot per cycle, 3 iterations per cycle
// Counters: p50_us, p99_us, max_us over the cycles timed (the time per benchmark iteration is
// one cycle).
//
//   build/bench/bench_mpc --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "bench/satellite_window.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/satellite_tracking.hpp"
#include "solvers/receding_horizon.hpp"

namespace {

using Clock = std::chrono::steady_clock;

void reportPercentiles(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const auto at = [&](double p) {
    return us[std::min(us.size() - 1,
                       static_cast<std::size_t>(p * static_cast<double>(us.size())))];
  };
  state.counters["p50_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = us.back();
}

void cartpoleBalance(benchmark::State& state) {
  jetddp::CartPoleSwingUpSettings settings;
  settings.knots = 50;
  jetddp::CartPoleProblem problem = jetddp::makeCartPoleSwingUp(settings);
  const Eigen::Vector4d start = jetddp::cartPoleGoal() + Eigen::Vector4d(0.0, 0.3, 0.0, 0.0);
  problem.x0 = start;
  jetddp::SolverOptions o;  // BoxFDDP, regularisation 0.1
  o.max_iterations = static_cast<int>(state.range(0));
  jetddp::RecedingHorizon<jetddp::CartPoleModel> mpc(problem, o);
  jetddp::Trajectory<4, 1> hold(problem.knots);
  for (auto& x : hold.X) x = start;
  jetddp::CartPoleModel plant = problem.model;
  plant.model.pole_mass *= 1.1;
  std::vector<double> us;
  us.reserve(1 << 20);
  Eigen::Vector4d x = start;
  int cycle = 0;
  mpc.start(hold);
  for (auto _ : state) {
    if (cycle++ % 500 == 0) {  // restart from the tilt now and then: balancing, not resting
      x = start;
      mpc.start(hold);
    }
    const auto t0 = Clock::now();
    const Eigen::Matrix<double, 1, 1> u = mpc.control(x);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    x = plant.step(x, u, problem.dt);
  }
  reportPercentiles(state, us);
}

void satelliteTracking(benchmark::State& state) {
  SatelliteWindow w(100);
  jetddp::SolverOptions o = jetddp::satelliteTrackingSolverOptions();
  o.max_iterations = static_cast<int>(state.range(0));
  jetddp::RecedingHorizon<jetddp::SatelliteModel> mpc(w.problem, o);
  std::vector<double> us;
  us.reserve(1 << 16);
  jetddp::RigidBodyState x = w.problem.x0;
  int k = 0;
  mpc.start(w.offline);
  for (auto _ : state) {
    if (k == w.last()) {  // the end of the reference: start over
      k = 0;
      x = w.full.front();
      mpc.start(w.offline);
    }
    w.moveTo(k);
    const auto t0 = Clock::now();
    const Eigen::Matrix<double, 18, 1> u = mpc.control(x);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    x = w.problem.model.step(x, u, w.problem.dt);
    ++k;
  }
  reportPercentiles(state, us);
}

}  // namespace

BENCHMARK(cartpoleBalance)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(satelliteTracking)->Arg(3)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
