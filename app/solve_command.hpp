// `jetddp solve`: build one of the reference problems, solve it, report.
//
// Exit codes: 0 converged, 3 solved but not converged (the status says why),
// 2 bad usage (one line on stderr), 1 any other error (e.g. an unwritable --out).
//
//   jetddp solve --problem cartpole --solver fddp --loss huber --beta 1e-3 --lambda 25 --json
#pragma once

#include <string>

namespace jetddp {

// jetddp solve with argv[first ..]; the exit code.
int runSolveCommand(int argc, const char* const* argv, int first);
// Its help text.
std::string solveUsage();

}  // namespace jetddp
