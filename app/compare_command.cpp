#include "app/compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_settings.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

void declareCompareFlags(ArgParser& args) {
  args.declare({"--solvers", "LIST",
                "comma-separated: ddp, ilqr, fddp, boxddp, boxfddp, lbfgs, nlopt:<ALGORITHM>",
                "boxfddp,fddp,ddp,lbfgs"});
  declareRunFlags(args, "compare");
}

std::string compareUsage() {
  ArgParser args;
  declareCompareFlags(args);
  return R"(usage: jetddp compare --solvers S1,S2,... [flags]

Runs each solver on the identical problem and compares them.

)" + args.help() +
         R"(
Writes compare.csv and convergence_<solver>.csv under --out (default jetddp_compare), once
every solve has finished. Two solvers that are the same computation on the problem (fddp and
ilqr, boxfddp and boxddp from a rollout; a box solver and its plain twin without finite
bounds) are solved once; compare.csv's same_as column and a note name the twin. Exit code 0 when every solver converged, 3 when one did not (its
status says why), 2 on bad usage, 1 on other errors.
)";
}

namespace {

std::string fileSafe(std::string name) {
  for (char& c : name)
    if (c == ':' || c == '/') c = '_';
  return name;
}

std::string taskWord(const SolveSummary& s) {
  return s.taskJudged() ? (s.taskReached() ? "reached" : "missed") : "-";
}

// One column per question a user asks of each solver: did it stop properly (status, the
// stationarity: the same relative projected gradient for every solver), at what cost, within
// the bounds (their largest violation), with the task reached, how sparse, how fast.
std::string table(const std::vector<SolveSummary>& rows) {
  // A problem with constraints gets their violation too (infinity norm of |h| and max(0, g)).
  const bool constrained = !rows.empty() && !rows.front().constraints.empty();
  std::string out;
  char line[320];
  std::snprintf(line, sizeof line, "%-26s %-20s %6s %7s %13s %11s %9s %9s %8s %7s %9s%s\n",
                "solver", "status", "iters", "evals", "cost", "task_cost", "station.", "bound_vio",
                "task", "zeros", "time_s", constrained ? " constr_vio" : "");
  out += line;
  for (const auto& s : rows) {
    std::snprintf(line, sizeof line, "%-26s %-20s %6d %7d %13.6e %11.3e %9.2e %9.2e %8s %7zu %9.4f",
                  s.solver.c_str(), s.status.c_str(), s.iterations, s.evaluations, s.cost,
                  s.task_cost, s.stationarity, s.bounds_violation, taskWord(s).c_str(),
                  s.zero_controls, s.solve_time_s);
    out += line;
    if (constrained) {
      std::snprintf(line, sizeof line, " %10.2e", s.constraint_violation);
      out += line;
    }
    out += "\n";
  }
  return out;
}

std::string compareCsv(const std::vector<SolveSummary>& rows,
                       const std::vector<std::string>& same) {
  std::ostringstream out;
  out.precision(17);
  out << "solver,status,converged,iterations,evaluations,cost,task_cost,control_cost,"
         "final_state_error,zero_controls,zero_controls_tol,num_controls,max_abs_control,"
         "bounds_violation,solve_time_s,stationarity,gradient_norm,task_error,task_reached,"
         "constraint_violation,same_as\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SolveSummary& s = rows[i];
    out << s.solver << ',' << s.status << ',' << (s.converged ? 1 : 0) << ',' << s.iterations << ','
        << s.evaluations << ',' << s.cost << ',' << s.task_cost << ',' << s.control_cost << ','
        << s.final_state_error << ',' << s.zero_controls << ',' << s.zero_controls_tol << ','
        << s.num_controls << ',' << s.max_abs_control << ',' << s.bounds_violation << ','
        << s.solve_time_s << ',' << s.stationarity << ',' << s.gradient_norm << ',' << s.task_error
        << ',' << (s.taskJudged() ? (s.taskReached() ? "1" : "0") : "") << ','
        << s.constraint_violation << ',' << same[i] << '\n';
  }
  return out.str();
}

bool hasFiniteBound(const RunSettings& s) {
  for (const auto* bounds : {&s.umin, &s.umax})
    for (double b : *bounds)
      if (std::isfinite(b)) return true;
  return false;
}

// For each solver, the earlier one it computes identically on this problem (SolverVariant),
// or "" (NLopt solvers are never the same as a DDP one).
std::vector<std::string> sameComputations(const std::vector<SolverChoice>& solvers,
                                          const RunSettings& s) {
  std::vector<std::string> same(solvers.size());
  const bool bounded = hasFiniteBound(s), gaps = s.init.keepsStates();
  for (std::size_t i = 0; i < solvers.size(); ++i) {
    if (solvers[i].isNlopt()) continue;
    const SolverVariant v = effectiveVariant(solvers[i].kind, bounded, gaps);
    for (std::size_t j = 0; j < i && same[i].empty(); ++j)
      if (same[j].empty() && !solvers[j].isNlopt() && solvers[j].name != solvers[i].name &&
          effectiveVariant(solvers[j].kind, bounded, gaps) == v)
        same[i] = solvers[j].name;
  }
  return same;
}

std::string whySame(SolverKind ka, SolverKind kb, const RunSettings& s) {
  std::string why;
  if (isMultipleShooting(ka) != isMultipleShooting(kb))
    why = "a feasible start (--init " + s.init.name() + "): no gaps to close";
  if (isBoxConstrained(ka) != isBoxConstrained(kb))
    why += std::string(why.empty() ? "" : "; ") + "no finite control bound";
  return why;
}

std::string convergenceCsv(const std::vector<IterationRecord>& history) {
  std::ostringstream out;
  out.precision(17);
  out << "iteration,time_s,cost\n";
  for (const auto& r : history) out << r.iteration << ',' << r.time_s << ',' << r.cost << '\n';
  return out.str();
}

}  // namespace

Comparison compareSolvers(const ProblemEntry& entry, const ArgParser& args,
                          const IterationCallback& each) {
  Comparison c;
  c.settings = readRunSettings(args, entry);
  const RunSettings& settings = c.settings;
  std::vector<SolverChoice> solvers;
  for (const std::string& name : splitList(args.value("--solvers", "boxfddp,fddp,ddp,lbfgs")))
    solvers.push_back(SolverChoice::parse(name));
  if (solvers.empty()) throw UsageError("--solvers needs at least one solver");
  c.same_as = sameComputations(solvers, settings);
  const PreparedProblem problem = entry.prepare(args, settings);
  for (std::size_t i = 0; i < solvers.size(); ++i) {
    c.solvers.push_back(solvers[i].name);
    if (!c.same_as[i].empty()) {  // its twin's result, under its own name
      const std::size_t twin = static_cast<std::size_t>(
          std::find_if(solvers.begin(), solvers.end(),
                       [&](const SolverChoice& s) { return s.name == c.same_as[i]; }) -
          solvers.begin());
      c.rows.push_back(c.rows[twin]);
      c.rows.back().solver = solvers[i].name;
      c.histories.push_back(c.histories[twin]);
      c.notes +=
          solvers[i].name + " is the same computation as " + c.same_as[i] + " on this problem (" +
          whySame(solvers[i].kind, parseSolverKind(c.same_as[i]), settings) + "): solved once\n";
      continue;
    }
    ProblemRun run = problem.solve(solvers[i], {}, each);
    c.rows.push_back(run.summary);
    c.histories.push_back(std::move(run.result.history));
  }
  c.table = "jetddp compare on " + settings.problem + ", loss " + to_string(settings.control.loss) +
            "\n" + table(c.rows);
  return c;
}

std::vector<OutputFile> comparisonFiles(const std::filesystem::path& dir, const Comparison& c) {
  std::vector<OutputFile> files;
  for (std::size_t i = 0; i < c.solvers.size(); ++i)
    files.push_back(
        {dir / ("convergence_" + fileSafe(c.solvers[i]) + ".csv"), convergenceCsv(c.histories[i])});
  files.push_back({dir / "compare.csv", compareCsv(c.rows, c.same_as)});
  return files;
}

int runCompareCommand(int argc, const char* const* argv, int first) {
  return runCommand(
      "compare", declareCompareFlags, compareUsage, argc, argv, first, [&](const ArgParser& args) {
        // Every solve runs before any file is touched: a run that fails part way leaves the
        // previous run's files as they were.
        const Comparison c = compareSolvers(chosenProblem(args), args);
        const RunSettings& settings = c.settings;
        writeFilesTogether(comparisonFiles(
            makeOutputDirectory(settings.out.empty() ? "jetddp_compare" : settings.out), c));
        if (settings.json) {
          std::cout << "[\n";
          for (std::size_t i = 0; i < c.rows.size(); ++i) {
            std::string json = summaryJson(c.rows[i]);
            json.pop_back();  // the trailing newline
            std::cout << json << (i + 1 < c.rows.size() ? ",\n" : "\n");
          }
          std::cout << "]\n";
        } else {
          std::cout << c.table;
        }
        // With --json the notes go to stderr: stdout stays one JSON document.
        (settings.json ? std::cerr : std::cout) << c.notes;
        // The program's exit-code contract: 0 only when every solver converged.
        const bool all_converged = std::all_of(c.rows.begin(), c.rows.end(),
                                               [](const SolveSummary& r) { return r.converged; });
        return all_converged ? 0 : 3;
      });
}

}  // namespace jetddp
