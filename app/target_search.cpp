#include "app/target_search.hpp"

#include <cmath>
#include <sstream>

#include "app/lambda_cells.hpp"

namespace jetddp {

void declareTargetFlags(ArgParser& args) {
  args.declare({"--target-zeros", "F",
                "find the smallest lambda (one for every control) whose converged solution has "
                "at least the fraction F of its controls zero (|u - u_ref| <= beta), within "
                "0.01 of F or the nearest count achievable; a warm-started search in log lambda "
                "from --lambda",
                ""});
  args.declare({"--exact", "", "--target-zeros counts exact zeros (u - u_ref == 0.0)", ""});
  args.declare({"--max-task-cost", "C",
                "find the largest lambda whose converged solution has task cost <= C (within "
                "1%); with --target-zeros: the bound on the task cost of the solution found",
                ""});
  args.declare({"--ignore-task", "",
                "--target-zeros accepts solutions that miss the problem's task (by default a "
                "solution must reach it: e.g. the cart-pole's final state within 0.05 of the "
                "goal)",
                ""});
  args.declare({"--max-solves", "N", "solve budget of --target-zeros / --max-task-cost", "40"});
}

bool asksForTarget(const ArgParser& args) {
  return args.has("--target-zeros") || args.has("--max-task-cost");
}

LambdaTarget targetOf(const ArgParser& args) {
  LambdaTarget t;
  if (args.has("--target-zeros")) {
    t.kind = LambdaTarget::ZeroFraction;
    t.value = args.number("--target-zeros", 0.6, {0.0, 1.0});
    if (args.has("--max-task-cost"))
      t.task_cost_bound = args.number("--max-task-cost", 0.0, nonNegative());
    t.require_task_reached = !args.has("--ignore-task");
  } else {
    t.kind = LambdaTarget::MaxTaskCost;
    t.value = args.number("--max-task-cost", 0.0, nonNegative());
  }
  if (args.has("--exact") && t.kind != LambdaTarget::ZeroFraction)
    throw UsageError("--exact applies to --target-zeros only");
  if (args.has("--ignore-task") && t.kind != LambdaTarget::ZeroFraction)
    throw UsageError("--ignore-task applies to --target-zeros only");
  t.exact = args.has("--exact");
  t.max_solves = args.integer("--max-solves", 40, 1, 1000);
  return t;
}

std::string TargetSearch::text() const {
  std::ostringstream out;
  out << summaryText(shown().summary) << "  target         ";
  if (target.kind == LambdaTarget::ZeroFraction) {
    out << "zero fraction >= " << target.value
        << (target.exact ? " (exact zeros)" : " (|u - u_ref| <= beta)");
    if (std::isfinite(target.task_cost_bound)) out << ", task cost <= " << target.task_cost_bound;
    const bool judged = shown().summary.taskJudged();
    out << (!target.require_task_reached ? ", the task not required"
            : judged                     ? ", the task reached"
                                         : ", the task not judged by this problem");
  } else
    out << "task cost <= " << target.value;
  out << "\n  search         "
      << (search.met ? (search.close ? "met" : "met (nearest achievable)") : "not met") << ": "
      << search.message << "; " << search.solves << " solves in " << search.time_s << " s";
  if (search.met)
    out << "; lambda " << search.lambda << ", measure " << target.measure(search.best);
  out << "\n";
  return out.str();
}

std::string TargetSearch::json() const {
  std::ostringstream fields;
  fields.precision(17);
  fields << ",\n  \"target_met\": " << (search.met ? "true" : "false")
         << ",\n  \"target_close\": " << (search.close ? "true" : "false")
         << ",\n  \"target_lambda\": " << (search.met ? search.lambda : 0.0)
         << ",\n  \"target_measure\": " << target.measure(shown())
         << ",\n  \"target_solves\": " << search.solves
         << ",\n  \"target_time_s\": " << search.time_s;
  return summaryJsonWith(shown().summary, fields.str());
}

std::string TargetSearch::searchCsv() const {
  std::ostringstream cells;
  cells << kPathHeader << '\n';
  for (const PathCell& c : search.cells) cells << pathCsvRow(c);
  return cells.str();
}

TargetSearch searchForTarget(const ProblemEntry& entry, const ArgParser& args,
                             const RunSettings& settings) {
  TargetSearch t;
  t.target = targetOf(args);
  if (settings.control.lambda.size() != 1)
    throw UsageError(
        concat("--target-zeros and --max-task-cost search one lambda for every control: "
               "--lambda needs one starting value, got ",
               settings.control.lambda.size()));
  const double lambda0 = settings.control.lambda[0] > 0.0 ? settings.control.lambda[0] : 1.0;
  entry.prepare(args, settings);  // bad values fail before any solve
  t.search = searchLambda(programPathCells(args, entry, settings), t.target, lambda0);
  return t;
}

}  // namespace jetddp
