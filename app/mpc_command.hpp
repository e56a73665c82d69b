// `jetddp mpc`: closed-loop simulation of a built-in problem with a receding-horizon solver.
//
//   jetddp mpc --problem cartpole --mass-error 0.1 --noise 0.5 --out runs/mpc
// Prints (or with --json writes as JSON) the closed-loop summary; with --out DIR writes
// summary.json and closed_loop.csv (t, states, controls, iterations, solve_time_s, status per
// cycle), drawn by scripts/plot_run.py DIR. Exit code 0 when the loop reaches the problem's
// goal, 3 when it does not, 2 bad usage, 1 other errors.
//
// The closed loop itself serves the command and Python's jetddp.mpc alike:
//
//   ArgParser args;  declareMpcFlags(args);  args.parse(argc, argv, 2);
//   MpcRun run = closedLoopRun(findProblem("cartpole"), args);
//   writeFilesTogether(closedLoopFiles("out", run));
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/mpc_settings.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "io/output_files.hpp"

namespace jetddp {

// The closed loop's flags (--horizon, --duration, --noise, ...) and the run flags.
void declareMpcFlags(ArgParser& args);

// The closed loop of `entry` (UsageError when it has none) with the settings of `args`;
// `used`, when given, receives the run settings (the horizon as knots).
MpcRun closedLoopRun(const ProblemEntry& entry, const ArgParser& args, RunSettings* used = nullptr);

// closed_loop.csv, scene.json (when the model has a scene) and summary.json under `dir`.
std::vector<OutputFile> closedLoopFiles(const std::filesystem::path& dir, const MpcRun& run);

// `jetddp mpc [flags]`: argv[first..] its flags; the exit code.
int runMpcCommand(int argc, const char* const* argv, int first);
// `jetddp mpc --help`.
std::string mpcUsage();

}  // namespace jetddp
