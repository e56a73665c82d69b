// What `jetddp solve` reports: the summary (JSON and text) and its output files.
//
// JSON field names are a public contract (issue 2): problem, solver, loss, beta, lambda,
// status, converged, iterations, cost, task_cost, control_cost, final_state_error,
// zero_controls, zero_controls_tol, num_controls, max_abs_control, solve_time_s, and more.
// Files under --out DIR: summary.json, trajectory.csv (t,x0..,u0..; the last knot has no
// control), iterations.csv (one row per solver iteration).
//
//   jetddp::SolveSummary s = ...;
//   std::cout << jetddp::summaryText(s);
//   jetddp::writeFile(dir / "summary.json", jetddp::summaryJson(s));
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/solver_status.hpp"
#include "core/trajectory.hpp"

namespace jetddp {

struct SolveSummary {
  std::string problem, solver, loss, curvature, integrator;
  std::vector<double> beta, lambda;
  int knots = 0;
  double dt = 0.0;
  bool clamp = false;
  std::string status, message;
  bool converged = false;
  int iterations = 0;
  int evaluations = 0;
  double cost = 0.0, task_cost = 0.0, control_cost = 0.0;
  double final_state_error = 0.0;
  std::vector<double> final_state, goal;
  std::size_t zero_controls = 0, zero_controls_tol = 0, num_controls = 0;
  double zero_tolerance = 1e-2;
  double max_abs_control = 0.0;
  double bounds_violation = 0.0;  // largest amount by which a control leaves its box
  std::vector<double> umin, umax;
  double solve_time_s = 0.0, time_per_iteration_s = 0.0;
  // Problem-specific fields (name, values), e.g. the satellite's thruster impulses.
  std::vector<std::pair<std::string, std::vector<double>>> extras;
  std::vector<std::pair<std::string, std::vector<std::string>>> name_extras;  // e.g. joint names
};

std::string summaryJson(const SolveSummary& s);
std::string summaryText(const SolveSummary& s);
std::string iterationsCsv(const std::vector<IterationRecord>& history);

// A file or directory that cannot be written (exit code 1, not a usage error).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `text` to `path`; OutputError naming the path when it cannot.
void writeFile(const std::filesystem::path& path, const std::string& text);
// Creates `dir` (and parents); OutputError naming it when it cannot.
std::filesystem::path makeOutputDirectory(const std::string& dir);

template <int NX, int NU>
std::string trajectoryCsv(const Trajectory<NX, NU>& traj, double dt) {
  std::string out = "t";
  for (int i = 0; i < NX; ++i) out += ",x" + std::to_string(i);
  for (int i = 0; i < NU; ++i) out += ",u" + std::to_string(i);
  out += "\n";
  char buf[32];
  for (int t = 0; t < traj.knots(); ++t) {
    std::snprintf(buf, sizeof buf, "%.6g", t * dt);
    out += buf;
    for (int i = 0; i < NX; ++i) {
      std::snprintf(buf, sizeof buf, ",%.17g", traj.X[t][i]);
      out += buf;
    }
    for (int i = 0; i < NU; ++i) {
      if (t + 1 < traj.knots()) {
        std::snprintf(buf, sizeof buf, ",%.17g", traj.U[t][i]);
        out += buf;
      } else {
        out += ",";
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace jetddp
