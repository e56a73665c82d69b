// The closed loop of `jetddp mpc`, for any problem: a receding-horizon controller
// (solvers/receding_horizon.hpp) on the model, a plant that may differ from it, noise and a
// push on the applied input. Included by the problem files in app/problems/.
//
// Per cycle k (t = k dt): move the references (window(k)), solve from the measured state
// within the budget, apply u_k + noise (+ push), integrate the plant. Measured: final error
// |reference(K) (-) x_K|, tracking cost dt sum_k |reference(k) (-) x_k|^2, zeros of the
// commanded controls (|u - u_ref| <= beta, and exactly u == u_ref), solve time per cycle
// (median, p99, max) and the real-time factor (simulated time / total solve time).
//
//   MpcRun run = closedLoop(problem, plant, settings, mpc, reference, window, guess, 0.05);
#pragma once

#include <algorithm>
#include <chrono>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/mpc_settings.hpp"
#include "app/run_settings.hpp"
#include "app/scoped_interrupt.hpp"
#include "core/model_names.hpp"
#include "costs/control_loss_cost.hpp"
#include "io/json_writer.hpp"
#include "losses/sparsity.hpp"
#include "solvers/receding_horizon.hpp"

namespace jetddp {

namespace detail {
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}
}  // namespace detail

// `reference(k)`: the state the loop should be at at cycle k (its error and tracking cost);
// `window(k)`: moves the problem's references before cycle k (or does nothing);
// `guess`: controls of the first solve (empty: zeros); `goal_tolerance`: final error that
// counts as the goal reached.
template <class Problem, class Plant, class Reference, class Window>
MpcRun closedLoop(const Problem& problem, const Plant& plant, const RunSettings& s,
                  const MpcSettings& m, Reference reference, Window window,
                  const std::vector<typename Problem::Control>& guess, double goal_tolerance) {
  using Model = typename Problem::Model;
  using Space = typename Problem::StateSpace;
  using Control = typename Problem::Control;
  using State = typename Problem::State;
  constexpr int NX = Problem::NX, NU = Problem::NU;
  using Clock = std::chrono::steady_clock;
  const double dt = problem.dt;
  const int cycles = static_cast<int>(std::llround(m.duration / dt));
  require(cycles >= 1, "mpc: --duration ", m.duration, " s is shorter than one step of ", dt, " s");
  Control push = Control::Zero();
  if (!m.push.empty()) {
    require(m.push.size() == 1 || m.push.size() == static_cast<std::size_t>(NU),
            "mpc: --push needs ", perControlCount(NU), ", got ", m.push.size());
    for (int i = 0; i < NU; ++i) push[i] = m.push.size() == 1 ? m.push[0] : m.push[i];
  }
  Control beta = Control::Zero(), u_ref = Control::Zero();
  for (const auto& term : problem.running)
    if (const auto* c = dynamic_cast<const ControlLossCost<NX, Problem::NDX, NU>*>(term.get())) {
      beta = c->loss().beta();
      u_ref = c->reference();
      break;
    }

  // The first solve runs to convergence (the program's settings); then the per-cycle budget.
  window(0);
  DdpSolver<Model> offline(problem, s.options);
  offline.setCallback([](const IterationRecord&) { return ScopedInterrupt::pending() == 0; });
  typename Problem::TrajectoryType first(problem.knots);
  if (guess.size() == first.U.size()) first.U = guess;
  const auto offline_start = Clock::now();
  const SolverResult initial = offline.solve(first, false);
  throwIfInterrupted();
  const double initial_time = std::chrono::duration<double>(Clock::now() - offline_start).count();
  SolverOptions per_cycle = s.options;
  per_cycle.max_iterations = m.iterations;
  per_cycle.max_time_s = m.max_time;
  per_cycle.log = nullptr;
  RecedingHorizon<Model> mpc(problem, per_cycle, m.carry_regularization);
  mpc.start(offline.solution());

  std::mt19937_64 rng(m.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::vector<std::string> xn = stateNamesOf(problem.model),
                                 un = controlNamesOf(problem.model);
  std::ostringstream csv;
  csv.precision(17);
  csv << "t";
  for (const auto& n : xn) csv << ',' << n;
  for (const auto& n : un) csv << ',' << n;
  csv << ",iterations,solve_time_s,status\n";

  State x = problem.x0;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(cycles));
  double tracking = 0.0, max_abs = 0.0, violation = 0.0;
  std::size_t zeros = 0, exact = 0, converged = 0, total_iterations = 0;
  for (int k = 0; k < cycles; ++k) {
    throwIfInterrupted();  // between cycles: each is a short, bounded solve
    window(k);
    const auto t0 = Clock::now();
    const Control u = mpc.control(x);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    const SolverResult& r = mpc.lastResult();
    converged += r.converged() ? 1 : 0;
    total_iterations += static_cast<std::size_t>(r.iterations);
    Control applied = u;
    if (m.noise > 0.0)
      for (int i = 0; i < NU; ++i) applied[i] += m.noise * noise(rng);
    if (k == static_cast<int>(std::llround(m.push_time / dt))) applied += push;
    csv << k * dt;
    for (int i = 0; i < NX; ++i) csv << ',' << x[i];
    for (int i = 0; i < NU; ++i) csv << ',' << u[i];
    csv << ',' << r.iterations << ',' << times.back() << ',' << to_string(r.status) << '\n';
    for (int i = 0; i < NU; ++i) {
      const double e = std::abs(u[i] - u_ref[i]);
      zeros += inZeroWell(u[i], u_ref[i], beta[i]) ? 1 : 0;
      exact += e == 0.0 ? 1 : 0;
    }
    max_abs = std::max(max_abs, u.cwiseAbs().maxCoeff());
    if (problem.has_bounds)
      violation =
          std::max({violation, (problem.lower - u).maxCoeff(), (u - problem.upper).maxCoeff()});
    tracking += dt * Space::difference(reference(k), x).squaredNorm();
    x = plant.step(x, applied, dt);
    require(x.allFinite(), "mpc: the plant's state became non-finite at t = ", (k + 1) * dt, " s");
  }
  csv << cycles * dt;
  for (int i = 0; i < NX; ++i) csv << ',' << x[i];
  for (int i = 0; i < NU; ++i) csv << ",nan";
  csv << ",0,0,end\n";

  const double final_error = Space::difference(reference(cycles), x).norm();
  double total = 0.0;
  for (double t : times) total += t;
  MpcRun run;
  run.goal_reached = final_error <= goal_tolerance;
  JsonWriter w;
  w.field("problem", s.problem)
      .field("solver", s.solver.name)
      .field("loss", to_string(s.control.loss))
      .field("beta", s.control.beta)
      .field("lambda", s.control.lambdaOrDefault())
      .field("horizon", problem.knots)
      .field("dt", dt)
      .field("cycles", cycles)
      .field("iterations_per_cycle", m.iterations)
      .field("max_time_per_cycle_s", m.max_time)
      .field("mass_error", m.mass_error)
      .field("noise", m.noise)
      .field("seed", static_cast<long long>(m.seed))
      .field("push", m.push)
      .field("push_time", m.push_time)
      .field("regularization", m.carry_regularization ? "carry" : "restart")
      .field("initial_status", to_string(initial.status))
      .field("initial_iterations", initial.iterations)
      .field("initial_solve_time_s", initial_time)
      .field("final_state", std::vector<double>(x.data(), x.data() + NX))
      .field("final_error", final_error)
      .field("goal_tolerance", goal_tolerance)
      .field("goal_reached", run.goal_reached)
      .field("tracking_cost", tracking)
      .field("num_controls", static_cast<std::size_t>(cycles) * NU)
      .field("zero_controls", zeros)
      .field("exact_zero_controls", exact)
      .field("max_abs_control", max_abs)
      .field("bounds_violation", violation)
      .field("umin", std::vector<double>(problem.lower.data(), problem.lower.data() + NU))
      .field("umax", std::vector<double>(problem.upper.data(), problem.upper.data() + NU))
      .field("cycles_converged", converged)
      .field("mean_iterations", static_cast<double>(total_iterations) / cycles)
      .field("solve_time_median_s", detail::percentile(times, 0.5))
      .field("solve_time_p99_s", detail::percentile(times, 0.99))
      .field("solve_time_max_s", detail::percentile(times, 1.0))
      .field("solve_time_total_s", total)
      .field("realtime_factor", total > 0.0 ? cycles * dt / total : INFINITY)
      .field("state_names", xn)
      .field("control_names", un);
  run.summary_json = w.str() + "\n";
  // Budgeted cycles stop at their iteration budget by design: the count that converged
  // within it is reported as such, not as a failure rate.
  std::string pushed;
  for (double v : m.push) pushed += (pushed.empty() ? "" : ", ") + concat(v);
  std::ostringstream text;
  text.precision(4);
  text << "JetDDP mpc: " << s.solver.name << " on " << s.problem << ", horizon " << problem.knots
       << " knots, " << cycles << " cycles of " << dt << " s (" << cycles * dt << " s)\n"
       << "  plant          masses and inertias x " << 1.0 + m.mass_error << " (mass error "
       << m.mass_error << "); input noise "
       << (m.noise > 0.0 ? concat("sigma ", m.noise, " in each input's unit (seed ", m.seed, ")")
                         : std::string("none"))
       << "; "
       << (m.push.empty() ? std::string("no push")
                          : concat("push [", pushed, "] at ", m.push_time, " s"))
       << "\n"
       << "  first solve    " << to_string(initial.status) << " after " << initial.iterations
       << " iterations (" << initial_time << " s)\n"
       << "  goal           " << (run.goal_reached ? "reached" : "missed") << ": final error "
       << final_error << (run.goal_reached ? " <= " : " > ") << goal_tolerance << "; tracking cost "
       << tracking << "\n"
       << "  controls       " << zeros << " of " << static_cast<std::size_t>(cycles) * NU
       << " within beta of the reference, " << exact << " exactly; max |u| " << max_abs
       << ", bounds violation " << violation << "\n"
       << "  per cycle      " << static_cast<double>(total_iterations) / cycles
       << " iterations of a budget of " << m.iterations << " (" << converged << " of " << cycles
       << " cycles converged within it; the others used it all, as budgeted); solve time "
       << "median " << 1e6 * detail::percentile(times, 0.5) << " us, p99 "
       << 1e6 * detail::percentile(times, 0.99) << " us, max "
       << 1e6 * detail::percentile(times, 1.0) << " us\n"
       << "  real time      " << (total > 0.0 ? cycles * dt / total : INFINITY)
       << " x faster than real time (" << total << " s of solves for " << cycles * dt << " s)\n";
  run.summary_text = text.str();
  run.closed_loop_csv = csv.str();
  return run;
}

}  // namespace jetddp
