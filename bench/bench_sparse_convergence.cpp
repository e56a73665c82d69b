// Whole sparse solves with the default settings, against the best known optimum of each setting
// (bench/best_known_costs.csv, made by scripts/best_known.py: its cost and its zeros): the
// cart-pole swing-up of the paper (docs/problems.md, section 4: T = 200, beta 1e-3, |u| <= 30 N)
// with Huber 25 and 7, SmoothL1 0.023 and 0.01, PseudoHuber 25 and 9, L1 0.025; the satellite
// (docs/problems.md, section 5) with Huber at lambda 1e-5, 1e-3, 1e-1; the quadrotor flight
// (Huber 10); Valkyrie (docs/problems.md, section 6) with PseudoHuber 1000 and L1 1. Each
// benchmark iteration is one solve from zero controls with the problem's recommended options (as
// `jetddp solve` runs it). Counters: iterations, cost, gap_percent (100 (cost / best - 1)), zeros
// (|u| <= beta), exact_zeros (u == 0.0), zeros_percent (100 zeros / the optimum's; exact zeros
// for L1), converged (1/0).
//
//   build/bench/bench_sparse_convergence --benchmark_repetitions=5
//   (add --benchmark_report_aggregates_only for medians only)
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/quadrotor_flight.hpp"
#include "problems/satellite_tracking.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/ddp_solver.hpp"

namespace {

struct BestKnown {
  double cost;
  double zeros;        // |u| <= beta at that optimum
  double exact_zeros;  // u == 0.0
};

// setting -> best known optimum, from the CSV beside this file.
const std::map<std::string, BestKnown>& bestKnown() {
  static const std::map<std::string, BestKnown> table = [] {
    std::map<std::string, BestKnown> out;
    std::ifstream in(JETDDP_BEST_KNOWN_COSTS);
    if (!in) throw std::runtime_error(std::string("cannot read ") + JETDDP_BEST_KNOWN_COSTS);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header) {
        header = false;
        continue;
      }
      std::stringstream row(line);
      std::string setting, problem, loss, lambda, cost, zeros, exact;
      std::getline(row, setting, ',');
      std::getline(row, problem, ',');
      std::getline(row, loss, ',');
      std::getline(row, lambda, ',');
      std::getline(row, cost, ',');
      std::getline(row, zeros, ',');
      std::getline(row, exact, ',');
      out[setting] = {std::stod(cost), std::stod(zeros), std::stod(exact)};
    }
    return out;
  }();
  return table;
}

// `reference`: the loss's u_ref (zeros count |u - u_ref| <= beta, in u: losses/sparsity.hpp's
// inZeroWell); zero unless given.
template <class Problem, class Loss>
void solveAndReport(benchmark::State& state, const std::string& setting, const Problem& problem,
                    const jetddp::SolverOptions& options, const Loss& loss,
                    const typename Problem::Control& reference = Problem::Control::Zero()) {
  using Model = typename Problem::Model;
  const BestKnown& best = bestKnown().at(setting);
  jetddp::DdpSolver<Model> solver(problem, options);
  jetddp::SolverResult result;
  for (auto _ : state) {
    result = solver.solve();
    benchmark::DoNotOptimize(result.cost);
  }
  std::size_t exact = 0, within = 0;
  for (const auto& u : solver.solution().U)
    for (int i = 0; i < u.size(); ++i) {
      const double e = u[i] - reference[i];
      exact += e == 0.0 ? 1 : 0;
      within += jetddp::inZeroWell(u[i], reference[i], loss.beta()[i]) ? 1 : 0;
    }
  state.counters["iterations"] = result.iterations;
  state.counters["cost"] = result.cost;
  const double zeros = static_cast<double>(within);
  const bool l1 = loss.kind() == jetddp::LossKind::L1;
  state.counters["gap_percent"] = 100.0 * (result.cost / best.cost - 1.0);
  state.counters["zeros"] = zeros;
  state.counters["exact_zeros"] = static_cast<double>(exact);
  state.counters["zeros_percent"] =
      100.0 * (l1 ? static_cast<double>(exact) / best.exact_zeros : zeros / best.zeros);
  state.counters["converged"] = result.status == jetddp::SolverStatus::Converged ? 1 : 0;
}

void cartPole(benchmark::State& state, const char* setting, jetddp::LossKind loss, double lambda) {
  jetddp::CartPoleSwingUpSettings s;
  s.control.loss = loss;
  s.control.lambda = {lambda};
  solveAndReport(state, setting, jetddp::makeCartPoleSwingUp(s),
                 jetddp::cartPoleSwingUpSolverOptions(), s.control.makeLoss<1>());
}

void satellite(benchmark::State& state, const char* setting, double lambda) {
  jetddp::SatelliteTrackingSettings s;
  s.control.lambda = {lambda};
  solveAndReport(state, setting, jetddp::makeSatelliteTracking(s),
                 jetddp::satelliteTrackingSolverOptions(),
                 s.control.makeLoss<jetddp::kSatelliteThrusters>());
}

void quadrotor(benchmark::State& state) {
  const jetddp::QuadrotorFlightSettings s;
  solveAndReport(state, "quadrotor_huber_10", jetddp::makeQuadrotorFlight(s),
                 jetddp::quadrotorFlightSolverOptions(), s.control.makeLoss<4>(),
                 Eigen::Vector4d::Constant(s.model.hoverThrust()));
}

void valkyrie(benchmark::State& state, const char* setting, jetddp::LossKind loss) {
  static const auto tree = jetddp::loadValkyrie(jetddp::defaultValkyrieUrdf(), "");
  const jetddp::TreeReachSettings s = jetddp::valkyrieReachSettings(loss);
  solveAndReport(state, setting, jetddp::makeTreeReach<jetddp::kValkyrieCoordinates>(tree, s),
                 jetddp::valkyrieReachSolverOptions(),
                 s.control.makeLoss<jetddp::kValkyrieCoordinates>());
}

}  // namespace

using jetddp::LossKind;
BENCHMARK_CAPTURE(cartPole, huber_25, "cartpole_huber_25", LossKind::Huber, 25.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, huber_7, "cartpole_huber_7", LossKind::Huber, 7.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, smoothl1_0_023, "cartpole_smoothl1_0.023", LossKind::SmoothL1, 0.023)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, smoothl1_0_01, "cartpole_smoothl1_0.01", LossKind::SmoothL1, 0.01)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, pseudohuber_25, "cartpole_pseudohuber_25", LossKind::PseudoHuber, 25.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, pseudohuber_9, "cartpole_pseudohuber_9", LossKind::PseudoHuber, 9.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cartPole, l1_0_025, "cartpole_l1_0.025", LossKind::L1, 0.025)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(satellite, huber_1e_5, "satellite_huber_1e-5", 1e-5)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(satellite, huber_1e_3, "satellite_huber_1e-3", 1e-3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(satellite, huber_1e_1, "satellite_huber_1e-1", 1e-1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

BENCHMARK(quadrotor)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(valkyrie, pseudohuber_1000, "valkyrie_pseudohuber_1000", LossKind::PseudoHuber)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(valkyrie, l1_1, "valkyrie_l1_1", LossKind::L1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

BENCHMARK_MAIN();
