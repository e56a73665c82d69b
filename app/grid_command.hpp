// `jetddp grid`: a (loss, beta, lambda) grid of solves on one problem, one CSV row per cell.
//
//   jetddp grid --problem cartpole --loss huber,pseudohuber --beta 1e-3:1:4 --lambda 1e-2:1e2:5
//               --jobs 2 --out grid.csv [--resume] [--warm-start]
// Cells run on a thread pool (each its own problem and solver, so the rows do not depend on
// --jobs) and are written in cell order as soon as every earlier cell is done; Ctrl-C keeps
// the rows written and --resume skips them. Progress on stderr: a bar when it is a terminal,
// a line every few seconds otherwise.
#pragma once

namespace jetddp {

// jetddp grid with argv[first ..]; the exit code (docs/program.md).
int runGridCommand(int argc, const char* const* argv, int first);

}  // namespace jetddp
