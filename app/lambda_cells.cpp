#include "app/lambda_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/work_limits.hpp"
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

PathSweep pathSweep(const ArgParser& args, const ProblemEntry& entry, std::vector<double> lambdas,
                    bool upwards) {
  PathSweep sweep;
  RunSettings& settings = sweep.settings;
  settings = readRunSettings(args, entry, true);
  LossKind loss = entry.default_loss;
  if (args.has("--loss")) {
    try {
      loss = parseLossKind(args.value("--loss", ""));
    } catch (const InvalidInput& e) {
      throw UsageError(e.what());
    }
  }
  const ProblemDefaults defaults = entry.defaults(loss);
  settings.control.loss = loss;
  settings.control.beta = args.numbers("--beta", defaults.control.beta, positive());
  if (lambdas.empty()) throw UsageError("--lambda: a path needs at least one lambda");
  if (lambdas.size() > kMaxAxisValues)
    throw UsageError(concat("--lambda: ", lambdas.size(), " lambdas, more than the ",
                            kMaxAxisValues, " a path may have"));
  for (double l : lambdas)
    if (!std::isfinite(l) || l < 0.0)
      throw UsageError(concat("--lambda: each must be finite and >= 0, got ", l));
  // The sweep's order; why downwards by default: a warm start stays in its neighbour's
  // basin, and the sparse basins found at large lambda stay good as lambda falls, while the
  // dense ones of small lambda do not as it rises (docs/lambda_paths.md).
  std::sort(lambdas.begin(), lambdas.end());
  lambdas.erase(std::unique(lambdas.begin(), lambdas.end()), lambdas.end());
  if (!upwards) std::reverse(lambdas.begin(), lambdas.end());
  sweep.lambdas = std::move(lambdas);
  return sweep;
}

PathCell pathCellOf(ProblemRun run, double lambda) {
  PathCell out;
  out.lambda = lambda;
  out.summary = std::move(run.summary);
  out.controls = std::move(run.controls);
  out.states = std::move(run.states);
  out.gains = std::move(run.gains);
  out.nx = run.nx;
  out.nu = run.nu;
  out.ndx = run.ndx;
  out.history = std::move(run.result.history);
  out.trajectory_csv = std::move(run.trajectory_csv);
  out.scene_json = std::move(run.scene_json);
  return out;
}

std::string summaryJsonWith(const SolveSummary& summary, const std::string& fields) {
  const std::string json = summaryJson(summary);
  const std::size_t close = json.rfind('}');
  const std::size_t last = json.find_last_not_of(" \n", close - 1);
  return json.substr(0, last + 1) + fields + "\n" + json.substr(close);
}

std::vector<OutputFile> cellFolderFiles(const std::filesystem::path& dir, const PathCell& cell,
                                        const std::string& extra_name, const std::string& extra) {
  std::vector<OutputFile> files = {
      {dir / "trajectory.csv", cell.trajectory_csv ? cell.trajectory_csv() : std::string()},
      {dir / "iterations.csv", iterationsCsv(cell.history)}};
  if (!cell.scene_json.empty()) files.push_back({dir / "scene.json", cell.scene_json});
  if (!extra_name.empty()) files.push_back({dir / extra_name, extra});
  files.push_back({dir / "summary.json", summaryJson(cell.summary)});
  return files;
}

void writeCellFolder(const std::string& dir, const PathCell& cell, const std::string& extra_name,
                     const std::string& extra) {
  std::vector<OutputFile> files = cellFolderFiles(dir, cell, extra_name, extra);
  makeOutputDirectory(dir);
  writeFilesTogether(files);
}

const char* const kPathHeader =
    "lambda,start,solves,status,converged,iterations,cost,task_cost,control_cost,zero_controls,"
    "exact_zero_controls,num_controls,final_state_error,solve_time_s,bounds_violation,"
    "task_reached,repriced";

namespace {
std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

std::string pathProgressLine(const std::string& who, const PathCell& c, int done, int total) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: %d/%d  lambda %.4g (%s)  %s, %d iterations, cost %.4g, %zu zeros\n",
                who.c_str(), done, total, c.lambda, c.start.c_str(), c.summary.status.c_str(),
                c.summary.iterations, c.summary.cost, c.summary.zero_controls);
  return line;
}

std::string pathCsvRow(const PathCell& c) {
  const SolveSummary& s = c.summary;
  std::ostringstream out;
  out << number(c.lambda) << ',' << c.start << ',' << c.solves << ',' << s.status << ','
      << (s.converged ? 1 : 0) << ',' << s.iterations << ',' << number(s.cost) << ','
      << number(s.task_cost) << ',' << number(s.control_cost) << ',' << s.zero_controls << ','
      << s.exact_zero_controls << ',' << s.num_controls << ',' << number(s.final_state_error) << ','
      << number(s.solve_time_s) << ',' << number(s.bounds_violation) << ','
      << (s.taskJudged() ? (s.taskReached() ? "1" : "0") : "") << ',' << (c.repriced ? 1 : 0)
      << '\n';
  return out.str();
}

}  // namespace jetddp
