// `jetddp compare`: several solvers on the identical problem, side by side.
//
//   jetddp compare --problem cartpole --solvers boxfddp,fddp,ddp,lbfgs [solve flags]
// Prints a table (solver, status, iterations, evaluations, cost, task cost, zero controls,
// time), writes compare.csv and convergence_<solver>.csv (iteration, time_s, cost) under
// --out (default jetddp_compare). Exit code 0 when every solver ran (whatever its status),
// 2 bad usage, 1 output errors.
#pragma once

#include <string>

namespace jetddp {

int runCompareCommand(int argc, const char* const* argv, int first);
std::string compareUsage();

}  // namespace jetddp
