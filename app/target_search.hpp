// `jetddp solve --target-zeros F [--max-task-cost C] [--ignore-task] | --max-task-cost C`: the
// lambda that meets a sparsity target (a solution that does its task: reached where the problem
// judges it, task cost <= C when given) or a task-cost target (solvers/lambda_search.hpp), by
// warm-started solves of the program's problem; for the command and Python's
// jetddp.solve(p, target_zeros=F) alike, any entry.
//
//   ArgParser args;  declareTargetFlags(args);  declareRunFlags(args, "solve");
//   args.parse(argc, argv, 2);
//   const RunSettings settings = readRunSettings(args, entry);
//   TargetSearch t = searchForTarget(entry, args, settings);
//   std::cout << t.text();          // the shown cell's summary and the search's lines
//   t.shown().summary.converged, t.search.lambda, t.searchCsv()   // every solve, as path.csv
#pragma once

#include <string>

#include "app/arg_parser.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "solvers/lambda_search.hpp"

namespace jetddp {

// --target-zeros, --exact, --max-task-cost, --ignore-task, --max-solves.
void declareTargetFlags(ArgParser& args);
// Whether `args` asks for a lambda search.
bool asksForTarget(const ArgParser& args);
// The target of `args`, validated (UsageError naming the flag).
LambdaTarget targetOf(const ArgParser& args);

// A finished lambda search: its target, its solves and what they found.
struct TargetSearch {
  LambdaTarget target;  // what was searched for (targetOf)
  LambdaSearch search;  // every solve, the best that met the target
  // The cell the search reports: the best that met the target, else the last solved.
  const PathCell& shown() const { return search.met ? search.best : search.cells.back(); }
  // The shown cell's summary text followed by the target's and the search's lines.
  std::string text() const;
  // The shown cell's summary.json with target_met, target_close, target_lambda,
  // target_measure, target_solves and target_time_s.
  std::string json() const;
  // Every solve of the search, with path.csv's header and columns.
  std::string searchCsv() const;
  // Met, and the shown cell converged: the command's exit code 0.
  bool succeeded() const { return search.met && shown().summary.converged; }
};

// The search, from --lambda (one value, the start) on the problem `entry` builds. A signal
// under a ScopedInterrupt (app/scoped_interrupt.hpp) stops it at the running solve's next
// iteration with Interrupted.
TargetSearch searchForTarget(const ProblemEntry& entry, const ArgParser& args,
                             const RunSettings& settings);

}  // namespace jetddp
