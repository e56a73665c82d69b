// `jetddp solve --select-joints` (alias --select-controls): the controls a task needs at all,
// by reweighted L1 across warm-started solves (solvers/control_selection.hpp), then a refit
// on the selected ones. Prints the refit's summary with the selection's lines (JSON: the
// summary with selected_controls, selection_rounds, selection_solves, selection_time_s).
// The selection itself serves the command and Python's jetddp.solve(p, select_joints=True).
//
//   jetddp solve --problem valkyrie --loss l1 --select-joints
//   SelectionRun run = selectionFor(args, entry, settings);   // run.names, run.text()
#pragma once

#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "solvers/control_selection.hpp"

namespace jetddp {

// --select-joints (--select-controls), --select-rounds, --select-groups.
void declareSelectionFlags(ArgParser& args);
// Whether `args` asks for the selection (--select-joints or --select-controls).
bool asksForSelection(const ArgParser& args);

// A finished control selection.
struct SelectionRun {
  ControlSelection selection;      // the rounds and the refit (selection.final)
  std::vector<std::string> names;  // the selected controls' names
  std::string text() const;        // the refit's summary and the selection's lines
  std::string json() const;        // the refit's summary.json with the selection's fields
};

// Needs --loss l1 and one --lambda > 0 (UsageError otherwise, before any solve).
SelectionRun selectionFor(const ArgParser& args, const ProblemEntry& entry,
                          const RunSettings& settings);

// The command's part: the selection, its run folder (--out), its text or JSON; the exit code.
int solveWithSelection(const ArgParser& args, const ProblemEntry& entry,
                       const RunSettings& settings);

}  // namespace jetddp
