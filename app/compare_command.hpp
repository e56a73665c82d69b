// `jetddp compare`: several solvers on the identical problem, side by side.
//
//   jetddp compare --problem cartpole --solvers boxfddp,fddp,ddp,lbfgs [solve flags]
// Prints a table (solver, status, iterations, evaluations, cost, task cost, stationarity,
// bound violation, task reached, zero controls, time), writes compare.csv and
// convergence_<solver>.csv (iteration, time_s, cost) under --out (default jetddp_compare).
// Exit code 0 when every solver converged, 3 when one did not, 2 bad usage, 1 output errors.
//
// The comparison itself serves the command and Python's jetddp.compare alike, for any problem
// entry (a built-in one or a user's model):
//
//   ArgParser args;  declareCompareFlags(args);  args.parse(argc, argv, 2);
//   Comparison c = compareSolvers(findProblem("cartpole"), args);
//   std::cout << c.table << c.notes;  writeFilesTogether(comparisonFiles("out", c));
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "core/solver_status.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

// Several solvers' solves of one problem, side by side.
struct Comparison {
  RunSettings settings;              // the run settings every solver shared
  std::vector<std::string> solvers;  // the names asked for, in order
  std::vector<SolveSummary> rows;    // one per solver
  // The earlier solver each one is the same computation as on this problem (fddp and ilqr
  // from a rollout, a box solver and its plain twin without finite bounds): solved once; "".
  std::vector<std::string> same_as;
  std::vector<std::vector<IterationRecord>> histories;  // one per solver
  std::string table;                                    // the printed table
  std::string notes;                                    // one line per solver solved as its twin
};

// --solvers and the run flags of every command (app/run_settings.hpp).
void declareCompareFlags(ArgParser& args);

// Every solver of --solvers on the problem `entry` builds from `args`; `each` is called after
// every iteration of every solve (false stops that solve). Throws UsageError / InvalidInput on
// bad settings before any solve.
Comparison compareSolvers(const ProblemEntry& entry, const ArgParser& args,
                          const IterationCallback& each = {});

// compare.csv and convergence_<solver>.csv under `dir`.
std::vector<OutputFile> comparisonFiles(const std::filesystem::path& dir, const Comparison& c);

// `jetddp compare [flags]`: argv[first..] its flags; the exit code.
int runCompareCommand(int argc, const char* const* argv, int first);
// `jetddp compare --help`.
std::string compareUsage();

}  // namespace jetddp
