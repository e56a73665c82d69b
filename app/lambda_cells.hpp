// The program's PathCellSolver (solvers/lambda_path.hpp): a built-in problem with the run's
// settings at a given lambda (the same for every control), solved by the run's solver; a
// warm cell with warmStartOptions (app/run_solver.hpp). Serves `jetddp path`,
// `jetddp solve --target-zeros / --max-task-cost` and jetddp.path in Python.
//
//   PathCellSolver cells = jetddp::programPathCells(args, entry, settings);
//   PathCell c = cells(25.0, {});
#pragma once

#include <filesystem>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "io/output_files.hpp"
#include "solvers/lambda_path.hpp"

namespace jetddp {

// The path cells of a program problem: each cell solves it at a lambda with these settings.
PathCellSolver programPathCells(const ArgParser& args, const ProblemEntry& entry,
                                const RunSettings& settings);

// The settings and order of `jetddp path` (and jetddp.path in Python): the run settings with
// the loss and beta of --loss and --beta (each cell sets its lambda), and `lambdas` sorted,
// without repeats, largest first unless `upwards`. UsageError on no lambda or a negative one.
struct PathSweep {
  RunSettings settings;         // the cells' settings
  std::vector<double> lambdas;  // in solving order
};
// The sweep of the comment above.
PathSweep pathSweep(const ArgParser& args, const ProblemEntry& entry, std::vector<double> lambdas,
                    bool upwards);

// A program solve as a PathCell (summary, controls, history, trajectory text).
PathCell pathCellOf(ProblemRun run, double lambda = 0.0);

// The summary JSON of `summary` with `fields` (",\n  \"name\": value" lines) added last.
std::string summaryJsonWith(const SolveSummary& summary, const std::string& fields);

// The files of a cell's run folder `dir`: summary.json, trajectory.csv, iterations.csv,
// scene.json (when the model has a scene) and `extra_name` with `extra` when given.
std::vector<OutputFile> cellFolderFiles(const std::filesystem::path& dir, const PathCell& cell,
                                        const std::string& extra_name = "",
                                        const std::string& extra = "");

// --out DIR of a cell: cellFolderFiles written together (io/output_files.hpp: all replaced at
// once, or none).
void writeCellFolder(const std::string& dir, const PathCell& cell,
                     const std::string& extra_name = "", const std::string& extra = "");

// "<who>: 3/25  lambda 10 (forward)  converged, 68 iterations, cost 0.6097, 88 zeros\n".
std::string pathProgressLine(const std::string& who, const PathCell& cell, int done, int total);

// "lambda,start,solves,status,..." and one row per cell: the columns of path.csv (after the
// solve's numbers: bounds_violation, task_reached 1 / 0 / empty when not judged, and repriced 1
// for a warm start the solve left as it was).
extern const char* const kPathHeader;
// One row of path.csv (kPathHeader's columns, newline-terminated).
std::string pathCsvRow(const PathCell& cell);

}  // namespace jetddp
