// Google Benchmark helper: time per solver iteration of a DDP-family solve.
//
// Each benchmark run solves `problem` from zero controls for exactly `iterations` iterations
// (stopping rules off); the `per_iteration` counter is wall time per solver iteration,
// derivatives, backward pass and every line-search rollout included, `rollouts_per_iteration`
// the line search's trials per iteration (a time per iteration that grows with them is the
// line search's doing, not the iteration's).
//
//   timePerIteration(state, problem, jetddp::SolverKind::BoxFddp, 10.0, 20);
#pragma once

#include <benchmark/benchmark.h>

#include "solvers/ddp_solver.hpp"

template <class Problem>
void timePerIteration(benchmark::State& state, const Problem& problem, jetddp::SolverKind kind,
                      double reg_init, int iterations) {
  jetddp::SolverOptions o;
  o.kind = kind;
  o.reg_init = reg_init;
  o.max_iterations = iterations;
  o.gradient_tolerance = 0.0;
  o.cost_tolerance = 0.0;
  jetddp::DdpSolver<typename Problem::Model> solver(problem, o);
  double done = 0;
  double rollouts = 0;
  for (auto _ : state) {
    const jetddp::SolverResult r = solver.solve();
    done += r.iterations;
    rollouts += r.phases.rollouts;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["rollouts_per_iteration"] = rollouts / done;
  state.counters["per_iteration"] =
      benchmark::Counter(done, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
