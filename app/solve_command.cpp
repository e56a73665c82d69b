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
  ArgParser args;
  declareRunFlags(args);
  RunSettings settings;
  SolveSummary summary;
  try {
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << solveUsage();
      return 0;
    }
    settings = readRunSettings(args);
    checkSolverName(settings.solver);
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
  } catch (const UsageError& e) {
    std::cerr << "jetddp solve: " << e.what() << " (see jetddp solve --help)\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "jetddp solve: " << e.what() << "\n";
    return 1;
  } catch (const InvalidInput& e) {
    // Bad values reach the library's validation: still the user's input.
    std::cerr << "jetddp solve: " << e.what() << " (see jetddp solve --help)\n";
    return 2;
  }
  std::cout << (settings.json ? summaryJson(summary) : summaryText(summary));
  return summary.converged ? 0 : 3;
}

}  // namespace jetddp
