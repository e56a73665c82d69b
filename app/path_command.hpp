// `jetddp path`: one problem solved along a lambda path, from the largest lambda down (or up),
// each solve warm-started from its neighbour's solution (solvers/lambda_path.hpp), one row per
// lambda in DIR/path.csv.
//
//   jetddp path --problem cartpole --loss huber --beta 1e-3 --lambda 1e-2:1e2:25
//               [--upwards] [--both-directions] --out runs/path
// `scripts/plot_run.py DIR` draws its Pareto figure (task cost against zeros, lambda as colour).
#pragma once

namespace jetddp {

// jetddp path with argv[first ..]; the exit code.
int runPathCommand(int argc, const char* const* argv, int first);

}  // namespace jetddp
