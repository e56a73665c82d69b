#include "app/lambda_cells.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

PathCellSolver programPathCells(const ArgParser& args, const ProblemEntry& entry,
                                const RunSettings& settings) {
  // The ArgParser outlives every solve of the command that made it.
  const ArgParser* parsed = &args;
  return [parsed, &entry, settings](double lambda, const std::vector<double>& start) {
    RunSettings cell = settings;
    cell.control.lambda = {lambda};
    const PreparedProblem problem = entry.prepare(*parsed, cell);
    return pathCellOf(problem.solve(cell.solver, start, nullptr), lambda);
  };
}

PathCell pathCellOf(ProblemRun run, double lambda) {
  PathCell out;
  out.lambda = lambda;
  out.summary = std::move(run.summary);
  out.controls = std::move(run.controls);
  out.history = std::move(run.result.history);
  out.trajectory_csv = std::move(run.trajectory_csv);
  return out;
}

std::string summaryJsonWith(const SolveSummary& summary, const std::string& fields) {
  const std::string json = summaryJson(summary);
  const std::size_t close = json.rfind('}');
  const std::size_t last = json.find_last_not_of(" \n", close - 1);
  return json.substr(0, last + 1) + fields + "\n" + json.substr(close);
}

void writeCellFolder(const std::string& dir, const PathCell& cell, const std::string& extra_name,
                     const std::string& extra) {
  const std::string json = summaryJson(cell.summary);
  const std::string trajectory = cell.trajectory_csv ? cell.trajectory_csv() : std::string();
  const std::string iterations = iterationsCsv(cell.history);
  const std::filesystem::path path = makeOutputDirectory(dir);
  writeFileAtomically(path / "trajectory.csv", trajectory);
  writeFileAtomically(path / "iterations.csv", iterations);
  if (!extra_name.empty()) writeFileAtomically(path / extra_name, extra);
  writeFileAtomically(path / "summary.json", json);
}

const char* const kPathHeader =
    "lambda,start,solves,status,converged,iterations,cost,task_cost,control_cost,zero_controls,"
    "exact_zero_controls,num_controls,final_state_error,solve_time_s";

namespace {
std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

std::string pathCsvRow(const PathCell& c) {
  const SolveSummary& s = c.summary;
  std::ostringstream out;
  out << number(c.lambda) << ',' << c.start << ',' << c.solves << ',' << s.status << ','
      << (s.converged ? 1 : 0) << ',' << s.iterations << ',' << number(s.cost) << ','
      << number(s.task_cost) << ',' << number(s.control_cost) << ',' << s.zero_controls << ','
      << s.exact_zero_controls << ',' << s.num_controls << ',' << number(s.final_state_error) << ','
      << number(s.solve_time_s) << '\n';
  return out.str();
}

}  // namespace jetddp
