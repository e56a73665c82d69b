#include "app/solve_command.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "app/lambda_cells.hpp"
#include "app/run_settings.hpp"
#include "app/selection_run.hpp"
#include "app/target_search.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

namespace {
void declareSolveFlags(ArgParser& args) {
  declareTargetFlags(args);
  declareSelectionFlags(args);
  declareRunFlags(args, "solve");
}

}  // namespace

std::string solveUsage() {
  ArgParser args;
  declareSolveFlags(args);
  return R"(usage: jetddp solve [flags]

Solves a reference optimal control problem with a sparsity-inducing control loss.
With no flags: the cart-pole swing-up of the paper (200 knots, dt 0.01 s, |u| <= 30 N) with
BoxFDDP, Huber loss beta 1e-3, lambda 25.

)" + args.help() +
         R"(
With --out DIR: summary.json, trajectory.csv (t, states, controls, named by the model; the
last knot's controls are nan), iterations.csv; scripts/plot_run.py DIR draws them.
With --target-zeros or --max-task-cost: the summary of the lambda found, the search's lines
(lambda, solves, time), and with --out DIR also DIR/search.csv (every solve, as path.csv).
Exit code: 0 converged (and the target met), 3 stopped without converging or the target not
met, 2 bad usage, 1 other errors.
)";
}

namespace {
// The lambda search; prints the found cell's summary with the search's lines (or, JSON: the
// summary with target fields), writes its run folder, and every solve to DIR/search.csv.
int solveForTarget(const ArgParser& args, const ProblemEntry& entry, const RunSettings& settings) {
  const TargetSearch t = searchForTarget(entry, args, settings);
  if (!settings.out.empty()) writeCellFolder(settings.out, t.shown(), "search.csv", t.searchCsv());
  std::cout << (settings.json ? t.json() : t.text());
  return t.succeeded() ? 0 : 3;
}
}  // namespace

int runSolveCommand(int argc, const char* const* argv, int first) {
  return runCommand(
      "solve", declareSolveFlags, solveUsage, argc, argv, first, [&](const ArgParser& args) {
        const ProblemEntry& entry = chosenProblem(args);
        const RunSettings settings = readRunSettings(args, entry);
        const bool select = asksForSelection(args);
        if (select && asksForTarget(args))
          throw UsageError("--select-joints and a lambda target exclude each other");
        if (select) return solveWithSelection(args, entry, settings);
        for (const char* flag : {"--select-rounds", "--select-groups"})
          if (args.has(flag))
            throw UsageError(std::string(flag) + " applies to --select-joints only");
        if (asksForTarget(args)) return solveForTarget(args, entry, settings);
        for (const char* flag : {"--exact", "--max-solves"})
          if (args.has(flag))
            throw UsageError(std::string(flag) +
                             " applies to --target-zeros or --max-task-cost only");
        if (args.has("--ignore-task"))
          throw UsageError("--ignore-task applies to --target-zeros only");
        const PreparedProblem problem = entry.prepare(args, settings);
        const ProblemRun run = problem.solve(settings.solver, {}, nullptr);
        if (!settings.out.empty()) {
          // Everything is formatted before the first file is replaced.
          const std::string json = summaryJson(run.summary);
          const std::string trajectory = run.trajectory_csv();
          const std::string iterations = iterationsCsv(run.result.history);
          std::vector<OutputFile> files = {{settings.out + "/trajectory.csv", trajectory},
                                           {settings.out + "/iterations.csv", iterations}};
          if (!run.scene_json.empty())
            files.push_back({settings.out + "/scene.json", run.scene_json});
          files.push_back({settings.out + "/summary.json", json});
          makeOutputDirectory(settings.out);
          writeFilesTogether(files);
        }
        std::cout << (settings.json ? summaryJson(run.summary) : summaryText(run.summary));
        return run.summary.converged ? 0 : 3;
      });
}

}  // namespace jetddp
