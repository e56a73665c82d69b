// `jetddp solve --select-joints` (alias --select-controls): the controls a task needs at all,
// by reweighted L1 across warm-started solves (solvers/control_selection.hpp), then a refit
// on the selected ones. Prints the refit's summary with the selection's lines (JSON: the
// summary with selected_controls, selection_rounds, selection_solves, selection_time_s).
//
//   jetddp solve --problem valkyrie --loss l1 --select-joints
#pragma once

#include "app/arg_parser.hpp"
#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"

namespace jetddp {

int solveWithSelection(const ArgParser& args, const ProblemEntry& entry,
                       const RunSettings& settings);

}  // namespace jetddp
