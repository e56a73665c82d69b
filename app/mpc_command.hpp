// `jetddp mpc`: closed-loop simulation of a built-in problem with a receding-horizon solver.
//
//   jetddp mpc --problem cartpole --mass-error 0.1 --noise 0.5 --out runs/mpc
// Prints (or with --json writes as JSON) the closed-loop summary; with --out DIR writes
// summary.json and closed_loop.csv (t, states, controls, iterations, solve_time_s, status per
// cycle), drawn by scripts/plot_run.py DIR. Exit code 0 when the loop reaches the problem's
// goal, 3 when it does not, 2 bad usage, 1 other errors.
#pragma once

#include <string>

namespace jetddp {

int runMpcCommand(int argc, const char* const* argv, int first);
std::string mpcUsage();

}  // namespace jetddp
