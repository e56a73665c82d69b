#include "app/path_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/grid_axis.hpp"
#include "app/lambda_cells.hpp"
#include "app/run_settings.hpp"
#include "io/output_files.hpp"

namespace jetddp {

namespace {

void declarePathFlags(ArgParser& args) {
  args.declare(
      {"--lambda", "AXIS", "the path's lambdas: list L1,L2,.. or log range FIRST:LAST:COUNT", ""});
  args.declare({"--upwards", "",
                "sweep from the smallest lambda up (default: from the largest down, where the "
                "sparse solutions warm-start the denser problems well)",
                ""});
  args.declare({"--both-directions", "",
                "sweep back too (its first lambda cold, each from the next one's solution) and "
                "keep each lambda's lower-cost solve",
                ""});
  args.declare({"--out", "DIR", "writes DIR/path.csv", "path"});
  args.declare({"--quiet", "", "no progress on stderr", ""});
  declareRunFlags(args, "path");
}

std::string pathUsage() {
  ArgParser args;
  declarePathFlags(args);
  return std::string(R"(usage: jetddp path --lambda AXIS [flags]

Solves one problem along a path of loss weights lambda (one loss, one beta), from the largest
lambda down (--upwards: from the smallest up): the first cold (with the problem's smoothing
continuation), each next one warm-started from the solution kept at the previous lambda.
Writes DIR/path.csv, one row per lambda in the sweep's order:
  )") + kPathHeader +
         R"(
(start: cold, forward or backward - the sweep whose solve is kept; solves: solves spent on the
lambda). scripts/plot_run.py DIR draws the Pareto figure (task cost against zero controls,
lambda as colour) to DIR/pareto.png.

)" + args.help() +
         R"(
Exit code 0 when every lambda has its row (the status column says how each ended; the last line
on stderr counts the converged ones), 2 on bad usage (nothing written), 1 on other errors.
)";
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

int runPathCommand(int argc, const char* const* argv, int first) {
  return runCommand(
      "path", declarePathFlags, pathUsage, argc, argv, first, [&](const ArgParser& args) {
        if (!args.has("--lambda"))
          throw UsageError(
              "--lambda is required (a list L1,L2,.. or a log range FIRST:LAST:COUNT)");
        if (args.has("--json"))
          throw UsageError("--json does not apply to path (the rows go to DIR/path.csv)");
        const ProblemEntry& entry = chosenProblem(args);
        const PathSweep sweep =
            pathSweep(args, entry, parseGridAxis(args.value("--lambda", ""), "--lambda"),
                      args.has("--upwards"));
        const RunSettings& settings = sweep.settings;
        const std::vector<double>& lambdas = sweep.lambdas;
        const std::string out = settings.out.empty() ? "path" : settings.out;
        const bool quiet = args.has("--quiet");

        // Nothing is touched before the inputs are known to be good: the first lambda's problem
        // is built here (bad values, a missing URDF fail now).
        RunSettings first_cell = settings;
        first_cell.control.lambda = {lambdas.front()};
        entry.prepare(args, first_cell);

        PathOptions options;
        options.both_directions = args.has("--both-directions");
        if (!quiet)
          options.progress = [](const PathCell& c, int done, int total) {
            std::cerr << pathProgressLine("jetddp path", c, done, total) << std::flush;
          };
        const PathResult path =
            solveLambdaPath(lambdas, programPathCells(args, entry, settings), options);

        std::ostringstream csv;
        csv << kPathHeader << '\n';
        int converged = 0;
        for (const PathCell& c : path.cells) {
          csv << pathCsvRow(c);
          converged += c.summary.converged ? 1 : 0;
        }
        const std::filesystem::path dir = makeOutputDirectory(out);
        writeFileAtomically(dir / "path.csv", csv.str());
        if (!quiet)
          std::cerr << "jetddp path: " << path.cells.size() << " lambdas, " << path.solves
                    << " solves in " << shortNumber(path.time_s) << " s (" << converged
                    << " converged); " << (dir / "path.csv").string() << "\n";
        return 0;
      });
}

}  // namespace jetddp
