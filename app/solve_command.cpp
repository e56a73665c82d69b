#include "app/solve_command.hpp"

#include <filesystem>
#include <iostream>
#include <string>

#include "app/run_settings.hpp"
#include "app/run_solver.hpp"
#include "app/summary.hpp"

namespace jetddp {

std::string solveUsage() {
  return std::string(R"(usage: jetddp solve [flags]

Solves a reference optimal control problem with a sparsity-inducing control loss.
With no flags: the cart-pole swing-up of the spec (200 knots, dt 0.01 s, |u| <= 30 N) with
BoxFDDP, Huber loss beta 1e-3, lambda 25.

  --solver S         ddp | ilqr | fddp | boxddp | boxfddp | lbfgs | nlopt:<ALGORITHM>
                     (any gradient-based NLopt algorithm, e.g. nlopt:LD_MMA)  (default boxfddp)
)") + runFlagsHelp() +
         R"(
With --out DIR: summary.json, trajectory.csv (t,x0..,u0..), iterations.csv.
Exit code: 0 converged, 3 stopped without converging, 2 bad usage, 1 other errors.
)";
}

int runSolveCommand(int argc, const char* const* argv, int first) {
  return reportingErrors("solve", [&] {
    ArgParser args;
    declareRunFlags(args);
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << solveUsage();
      return 0;
    }
    const RunSettings settings = readRunSettings(args);
    checkSolverName(settings.solver);
    SolveSummary summary;
    withProblem(args, settings, [&](const auto& problem, const auto& goal,
                                    const std::string& integrator) {
      const auto run = runSolver(problem, goal, settings, settings.solver, integrator);
      summary = run.summary;
      if (!settings.out.empty()) {
        const std::filesystem::path dir = makeOutputDirectory(settings.out);
        writeFile(dir / "summary.json", summaryJson(summary));
        writeFile(dir / "trajectory.csv", trajectoryCsv(run.trajectory, problem.dt));
        writeFile(dir / "iterations.csv", iterationsCsv(run.result.history));
      }
    });
    std::cout << (settings.json ? summaryJson(summary) : summaryText(summary));
    return summary.converged ? 0 : 3;
  });
}

}  // namespace jetddp
