#include "app/solve_command.hpp"

#include <filesystem>
#include <iostream>
#include <string>

#include "app/run_settings.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

namespace {
void declareSolveFlags(ArgParser& args) { declareRunFlags(args, "solve"); }
}  // namespace

std::string solveUsage() {
  ArgParser args;
  declareSolveFlags(args);
  return R"(usage: jetddp solve [flags]

Solves a reference optimal control problem with a sparsity-inducing control loss.
With no flags: the cart-pole swing-up of the spec (200 knots, dt 0.01 s, |u| <= 30 N) with
BoxFDDP, Huber loss beta 1e-3, lambda 25.

)" + args.help() +
         R"(
With --out DIR: summary.json, trajectory.csv (t, states, controls, named by the model; the
last knot's controls are nan), iterations.csv; scripts/plot_run.py DIR draws them.
Exit code: 0 converged, 3 stopped without converging, 2 bad usage, 1 other errors.
)";
}

int runSolveCommand(int argc, const char* const* argv, int first) {
  return reportingErrors("solve", [&] {
    ArgParser args;
    declareSolveFlags(args);
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << solveUsage();
      return 0;
    }
    const ProblemEntry& entry = chosenProblem(args);
    const RunSettings settings = readRunSettings(args, entry);
    checkSolverName(settings.solver);
    const PreparedProblem problem = entry.prepare(args, settings);
    const ProblemRun run = problem.solve(settings.solver, {}, nullptr);
    if (!settings.out.empty()) {
      // Everything is formatted before the first file is replaced.
      const std::string json = summaryJson(run.summary);
      const std::string trajectory = run.trajectory_csv();
      const std::string iterations = iterationsCsv(run.result.history);
      const std::filesystem::path dir = makeOutputDirectory(settings.out);
      writeFileAtomically(dir / "trajectory.csv", trajectory);
      writeFileAtomically(dir / "iterations.csv", iterations);
      writeFileAtomically(dir / "summary.json", json);
    }
    std::cout << (settings.json ? summaryJson(run.summary) : summaryText(run.summary));
    return run.summary.converged ? 0 : 3;
  });
}

}  // namespace jetddp
