// The --verbose log of a DDP solve (SolverOptions::log): a header, then one row per iteration
// of IterationRecord (core/solver_status.hpp); "grad" is the stationarity measure, the last
// four columns the support (solvers/support_tracker.hpp).
//
//   jetddp::writeIterationLogHeader(options.log);
//   jetddp::writeIterationLogRow(options.log, record);   // no-ops when the stream is null
#pragma once

#include <cstdio>
#include <ostream>

#include "core/solver_status.hpp"

namespace jetddp {

// The log's column header (nothing when log is null).
inline void writeIterationLogHeader(std::ostream* log) {
  if (log == nullptr) return;
  *log << " iter  cost            gap       reg      step    dV_exp     grad       "
          "zeros  exact  bound  changed\n";
}

// One iteration's log line (nothing when log is null).
inline void writeIterationLogRow(std::ostream* log, const IterationRecord& r) {
  if (log == nullptr) return;
  char line[192];  // formatted on the stack: logging allocates nothing
  std::snprintf(line, sizeof line, "%5d  %.8e  %.2e  %.1e  %.4f  %.3e  %.3e  %5d  %5d  %5d  %7d\n",
                r.iteration, r.cost, r.gap, r.regularization, r.step_length, r.expected_improvement,
                r.stationarity, r.zeros_within_beta, r.zeros_exact, r.at_bound, r.support_changes);
  *log << line;
}

}  // namespace jetddp
