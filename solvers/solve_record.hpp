// What a solve leaves behind, kept without allocating inside the iterations: the history of its
// iterations (one IterationRecord each, written to the --verbose log as it is added), the wall
// clock of the solve, and its SolverResult with a message formatted into a fixed buffer.
//
//   jetddp::SolveRecord record(options.max_iterations);
//   record.start(options.log);
//   record.add(iteration, options.log);                 // every iteration
//   bool ok = record.timed(&SolvePhaseTimes::backward_s, [&] { return pass.run(...); });
//   const SolverResult& r = record.finish(outcome, SolverStatus::Converged, "cost %g", cost);
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <type_traits>
#include <vector>

#include "core/solver_status.hpp"
#include "solvers/iteration_log.hpp"

namespace jetddp {

// The measures of a finished solve that its SolverResult reports.
struct SolveOutcome {
  int evaluations = 0;               // cost evaluations
  double cost = 0.0;                 // J at the end
  double gap_without_history = 0.0;  // the gap when no iteration was recorded
  double stationarity = NAN;         // SolverResult::stationarity
  double gradient_norm = NAN;        // SolverResult::gradient_norm
};

// The history, phase times and result of one solve, buffers made once (file header).
class SolveRecord {
 public:
  // Histories grow with the iterations done; the first few thousand need no reallocation.
  explicit SolveRecord(int max_iterations) {
    const std::size_t reserve = static_cast<std::size_t>(std::min(max_iterations, 4096)) + 1;
    history_.reserve(reserve);
    result_.history.reserve(reserve);
    result_.message.reserve(sizeof message_);
  }

  // A new solve: the clock and counters reset, the log's header written.
  void start(std::ostream* log) {
    start_ = Clock::now();
    phases_ = SolvePhaseTimes();
    history_.clear();
    writeIterationLogHeader(log);
  }
  // Seconds since start.
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // One iteration: kept, and logged when log is set.
  void add(const IterationRecord& record, std::ostream* log) {
    history_.push_back(record);
    writeIterationLogRow(log, record);
  }
  // The result as finished.
  const SolverResult& result() const { return result_; }

  // Runs `work` and adds its wall time to the phase `field` (two clock reads, about 40 ns).
  template <class Work>
  auto timed(double SolvePhaseTimes::*field, Work&& work) {
    const Clock::time_point begin = Clock::now();
    if constexpr (std::is_void_v<decltype(work())>) {
      work();
      phases_.*field += std::chrono::duration<double>(Clock::now() - begin).count();
    } else {
      auto value = work();
      phases_.*field += std::chrono::duration<double>(Clock::now() - begin).count();
      return value;
    }
  }
  // One more backward pass (the regularisation's retries included).
  void countBackwardPass() { ++phases_.backward_passes; }
  // Adds trials rolled out side by side (LineSearchStep::side_by_side).
  void countSideBySide(int trials) { phases_.side_by_side += trials; }
  // Adds seconds to one phase's time.
  void addPhaseTime(double SolvePhaseTimes::*field, double seconds) { phases_.*field += seconds; }

  // The result of the solve: its status, the message (printf-style, formatted into a fixed
  // buffer and copied into a string reserved in the constructor), the outcome's measures, the
  // history and the wall time. The gap is the last iteration's.
  template <class... Args>
  const SolverResult& finish(const SolveOutcome& outcome, SolverStatus status, const char* format,
                             Args... args) {
    if constexpr (sizeof...(Args) == 0) {
      std::snprintf(message_, sizeof message_, "%s", format);
    } else {
      std::snprintf(message_, sizeof message_, format, args...);
    }
    result_.status = status;
    result_.message.assign(message_);
    result_.iterations = static_cast<int>(history_.size());
    result_.evaluations = outcome.evaluations;
    result_.cost = outcome.cost;
    result_.gap = history_.empty() ? outcome.gap_without_history : history_.back().gap;
    result_.stationarity = outcome.stationarity;
    result_.gradient_norm = outcome.gradient_norm;
    result_.history.assign(history_.begin(), history_.end());
    result_.wall_time_s = seconds();
    result_.phases = phases_;
    result_.phases.rollouts = std::max(0, outcome.evaluations - 1);  // the first is the start's
    return result_;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<IterationRecord> history_;
  SolverResult result_;
  Clock::time_point start_;  // of the current solve
  SolvePhaseTimes phases_;   // of the current solve
  char message_[256] = {};
};

}  // namespace jetddp
