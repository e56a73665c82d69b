// Where a DDP iteration's time goes, per built-in problem: each problem's default solve (its
// own solver settings, from zero controls), with the phases the solver times itself
// (SolverResult::phases) divided by the iterations, and the derivatives split into the
// dynamics Jets (Fx, Fu at every knot) and the cost blocks (the running terms' derivatives at
// every knot), timed apart along the solution. Counters, all per iteration:
//
//   per_iteration   wall time of the solve / iterations
//   derivatives     dynamics and cost derivatives at every knot (and the gaps)
//     dynamics_jets   of which the dynamics' Jets (the split measured along the solution)
//     cost_blocks     of which the running costs' blocks
//   backward        backward passes (with regularisation retries)
//   line_search     the rollouts of the line search; rollouts = their count per iteration
//   stationarity    the projected-gradient measure (costate recursion)
//   rest            support tracking, records (per_iteration less the four phases)
//
// --threads is SolverOptions::threads (0: the cores available); run with 1 and 2 to see what
// threads buy:
//
//   build/bench/bench_phase_profile --benchmark_repetitions=5 --benchmark_report_aggregates_only
//   build/bench/bench_phase_profile --threads 1
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench/threads_flag.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/quadrotor_flight.hpp"
#include "problems/satellite_tracking.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/ddp_solver.hpp"

namespace {

int g_threads = 0;  // --threads

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The dynamics' and the running costs' derivatives along `traj`, timed apart (seconds).
template <class Model>
void splitDerivatives(const jetddp::ShootingProblem<Model>& problem,
                      const jetddp::TrajectoryOf<Model>& traj, double& dynamics_s, double& cost_s) {
  using Traits = jetddp::ModelTraits<Model>;
  using Dynamics = jetddp::DynamicsDerivatives<Model>;
  typename Traits::MatXX Fx;
  typename Traits::MatXU Fu;
  jetddp::StateOf<Model> next;
  auto blocks = std::make_unique<jetddp::CostDerivatives<Traits::NX, Traits::NDX, Traits::NU>>();
  const int last = problem.knots - 1;
  Clock::time_point start = Clock::now();
  for (int t = 0; t < last; ++t) {
    Dynamics::firstOrder(problem.model, traj.X[t], traj.U[t], problem.dt, next, Fx, Fu);
    benchmark::DoNotOptimize(Fx.data());
  }
  dynamics_s = since(start);
  start = Clock::now();
  for (int t = 0; t < last; ++t) {
    blocks->setZero();
    for (const auto& term : problem.running)
      term->addDerivatives(t, traj.X[t], traj.U[t], problem.dt, *blocks);
    benchmark::DoNotOptimize(blocks->Lx.data());
  }
  cost_s = since(start);
}

template <class Model>
void profile(benchmark::State& state, const jetddp::ShootingProblem<Model>& problem,
             jetddp::SolverOptions options) {
  options.threads = g_threads;
  jetddp::DdpSolver<Model> solver(problem, options);
  double iterations = 0, wall = 0, derivatives = 0, backward = 0, line_search = 0, stationarity = 0,
         rollouts = 0, dynamics = 0, cost = 0;
  for (auto _ : state) {
    const jetddp::SolverResult& r = solver.solve();
    iterations += r.iterations;
    wall += r.wall_time_s;
    derivatives += r.phases.derivatives_s;
    backward += r.phases.backward_s;
    line_search += r.phases.line_search_s;
    stationarity += r.phases.stationarity_s;
    rollouts += r.phases.rollouts;
    state.PauseTiming();
    double d = 0, c = 0;
    splitDerivatives(problem, solver.solution(), d, c);
    dynamics += d;
    cost += c;
    state.ResumeTiming();
  }
  const double runs = static_cast<double>(state.iterations());
  const double per = iterations > 0 ? 1.0 / iterations : 0.0;
  // The split is of one evaluation along the solution; a solve evaluates the derivatives
  // about once per iteration, so its share of `derivatives` is scaled by their ratio.
  const double split = dynamics + cost > 0 ? derivatives * per / (dynamics + cost) : 0.0;
  state.counters["iterations"] = iterations / runs;
  state.counters["per_iteration"] = wall * per;
  state.counters["derivatives"] = derivatives * per;
  state.counters["dynamics_jets"] = dynamics * split;
  state.counters["cost_blocks"] = cost * split;
  state.counters["backward"] = backward * per;
  state.counters["line_search"] = line_search * per;
  state.counters["rollouts"] = rollouts * per;
  state.counters["stationarity"] = stationarity * per;
  state.counters["rest"] = (wall - derivatives - backward - line_search - stationarity) * per;
}

void cartPole(benchmark::State& state) {
  profile(state, jetddp::makeCartPoleSwingUp(), jetddp::cartPoleSwingUpSolverOptions());
}
void satellite(benchmark::State& state) {
  profile(state, jetddp::makeSatelliteTracking(), jetddp::satelliteTrackingSolverOptions());
}
void quadrotor(benchmark::State& state) {
  profile(state, jetddp::makeQuadrotorFlight(), jetddp::quadrotorFlightSolverOptions());
}
void valkyrie(benchmark::State& state) {
  const auto tree = jetddp::loadValkyrie(jetddp::defaultValkyrieUrdf(), "");
  profile(
      state,
      jetddp::makeTreeReach<38>(tree, jetddp::valkyrieReachSettings(jetddp::LossKind::PseudoHuber)),
      jetddp::valkyrieReachSolverOptions());
}

}  // namespace

BENCHMARK(cartPole)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(satellite)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(quadrotor)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(valkyrie)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  g_threads = takeThreadsFlag(argc, argv, 0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
