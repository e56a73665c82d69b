// A run folder: the files `jetddp solve --out DIR` writes, for any model.
//
//   DIR/summary.json     the summary (io/run_summary.hpp)
//   DIR/trajectory.csv   t, states, controls per knot (io/trajectory_csv.hpp)
//   DIR/iterations.csv   one row per solver iteration (cost, gap, regularisation, step,
//                        expected improvement, stopping measure, time, stationarity, support:
//                        zeros within beta and exact, at a bound, changes)
// Each file is written to a temporary file and renamed into place when complete, so an
// interrupted run leaves the previous files intact. `scripts/plot_run.py DIR` draws it.
//
//   jetddp::writeRunFolder("runs/unicycle", summary, problem, solver.solution(), result.history);
#pragma once

#include <string>
#include <vector>

#include "core/model_names.hpp"
#include "core/solver_status.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"
#include "io/trajectory_csv.hpp"

namespace jetddp {

template <class Problem>
void writeRunFolder(const std::string& dir, const SolveSummary& summary, const Problem& problem,
                    const Trajectory<Problem::NX, Problem::NU>& traj,
                    const std::vector<IterationRecord>& history) {
  // Everything is formatted before the first file is touched.
  const std::string json = summaryJson(summary);
  const std::string trajectory =
      trajectoryCsv(traj, problem.dt, stateNamesOf(problem.model), controlNamesOf(problem.model));
  const std::string iterations = iterationsCsv(history);
  const std::filesystem::path path = makeOutputDirectory(dir);
  writeFileAtomically(path / "trajectory.csv", trajectory);
  writeFileAtomically(path / "iterations.csv", iterations);
  writeFileAtomically(path / "summary.json", json);
}

}  // namespace jetddp
