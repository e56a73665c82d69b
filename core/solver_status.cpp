#include "core/solver_status.hpp"

namespace jetddp {

std::string to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged: return "converged";
    case SolverStatus::MaxIterations: return "max_iterations";
    case SolverStatus::LineSearchFailed: return "line_search_failed";
    case SolverStatus::RegularizationLimit: return "regularization_limit";
    case SolverStatus::NonFinite: return "non_finite";
    case SolverStatus::StoppedByCallback: return "stopped_by_callback";
    case SolverStatus::TimeLimit: return "time_limit";
    case SolverStatus::RoundoffLimited: return "roundoff_limited";
    case SolverStatus::Stalled: return "stalled";
    case SolverStatus::Infeasible: return "infeasible";
    case SolverStatus::Failed: return "failed";
  }
  return "unknown";
}

bool isSolverStatusName(const std::string& name) {
  for (int k = 0; k <= static_cast<int>(SolverStatus::Failed); ++k)
    if (name == to_string(static_cast<SolverStatus>(k))) return true;
  return false;
}

}  // namespace jetddp
