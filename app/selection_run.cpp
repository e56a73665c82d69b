#include "app/selection_run.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/lambda_cells.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"
#include "solvers/control_selection.hpp"

namespace jetddp {

namespace {

std::string quotedList(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", \"" : "\"") + names[i] + "\"";
  return out + "]";
}

// "a+b,c+d": groups of control names joined by '+', separated by ','; UsageError naming an
// unknown name (with the known ones) or a control in two groups.
std::vector<std::vector<int>> parseGroups(const std::string& text,
                                          const std::vector<std::string>& names) {
  std::vector<std::vector<int>> groups;
  std::vector<bool> used(names.size(), false);
  for (const std::string& group : splitList(text)) {
    std::vector<int> members;
    std::stringstream ss(group);
    for (std::string name; std::getline(ss, name, '+');) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw UsageError("--select-groups: no control named '" + name + "' (controls: " + known +
                         ")");
      }
      const std::size_t j = static_cast<std::size_t>(it - names.begin());
      if (used[j]) throw UsageError("--select-groups: control '" + name + "' is in two groups");
      used[j] = true;
      members.push_back(static_cast<int>(j));
    }
    if (members.empty()) throw UsageError("--select-groups: an empty group in '" + text + "'");
    groups.push_back(members);
  }
  if (groups.empty()) throw UsageError("--select-groups needs at least one group (a+b,c+d)");
  return groups;
}

}  // namespace

void declareSelectionFlags(ArgParser& args) {
  args.declare({"--select-joints", "",
                "(alias --select-controls) the controls the task needs at all: reweighted L1 "
                "across warm-started solves (needs --loss l1), then a refit on the selected ones",
                ""});
  args.declare({"--select-controls", "", "same as --select-joints", ""});
  args.declare({"--select-rounds", "N", "reweighting rounds of --select-joints at most", "8"});
  args.declare({"--select-groups", "A+B,C+D",
                "--select-joints selects these groups of controls (named, '+' within a group) "
                "as units; the others alone",
                ""});
}

bool asksForSelection(const ArgParser& args) {
  return args.has("--select-joints") || args.has("--select-controls");
}

SelectionRun selectionFor(const ArgParser& args, const ProblemEntry& entry,
                          const RunSettings& settings) {
  if (settings.control.loss != LossKind::L1)
    throw UsageError(
        "--select-joints needs --loss l1 (its exact zeros decide the selection), got " +
        to_string(settings.control.loss));
  if (settings.control.lambda.size() != 1)
    throw UsageError(
        concat("--select-joints starts from one lambda for every control: --lambda "
               "needs one value, got ",
               settings.control.lambda.size()));
  SelectionOptions options;
  options.lambda = settings.control.lambda[0];
  if (!(options.lambda > 0.0)) throw UsageError("--select-joints needs --lambda > 0");
  options.max_rounds = args.integer("--select-rounds", options.max_rounds, 1, 100);
  // Bad values fail before any solve; one iteration names the controls for --select-groups.
  RunSettings probe = settings;
  probe.options.max_iterations = 1;
  probe.options.smoothing_stages = 0;
  const std::vector<std::string> control_names =
      entry.prepare(args, probe).solve(probe.solver, {}, nullptr).summary.control_names;
  if (args.has("--select-groups"))
    options.groups = parseGroups(args.value("--select-groups", ""), control_names);
  const ArgParser* parsed = &args;
  const WeightedCellSolver cells = [parsed, &entry, settings](const std::vector<double>& lambdas,
                                                              const std::vector<double>& start) {
    RunSettings cell = settings;
    cell.control.lambda = lambdas;
    return pathCellOf(entry.prepare(*parsed, cell).solve(cell.solver, start, nullptr));
  };
  SelectionRun run;
  run.selection = selectControls(cells, 0, options);
  const ControlSelection& selection = run.selection;
  const int nu = static_cast<int>(selection.selected.size());
  const SolveSummary& s = selection.final.summary;
  for (int j = 0; j < nu; ++j)
    if (selection.selected[static_cast<std::size_t>(j)])
      run.names.push_back(j < static_cast<int>(s.control_names.size()) ? s.control_names[j]
                                                                       : "u" + std::to_string(j));
  return run;
}

std::string SelectionRun::json() const {
  std::ostringstream fields;
  fields << ",\n  \"selected_controls\": " << quotedList(names)
         << ",\n  \"selection_rounds\": " << selection.rounds.size()
         << ",\n  \"selection_solves\": " << selection.solves
         << ",\n  \"selection_time_s\": " << selection.time_s;
  return summaryJsonWith(selection.final.summary, fields.str());
}

std::string SelectionRun::text() const {
  std::ostringstream out;
  out << summaryText(selection.final.summary) << "  selection      " << selection.message << "; "
      << selection.solves << " solves in " << selection.time_s << " s\n"
      << "  selected       ";
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i];
  out << "\n  per round      ";
  for (std::size_t r = 0; r < selection.rounds.size(); ++r)
    out << (r ? ", " : "") << selection.rounds[r].selected;
  out << " controls used\n";
  return out.str();
}

int solveWithSelection(const ArgParser& args, const ProblemEntry& entry,
                       const RunSettings& settings) {
  const SelectionRun run = selectionFor(args, entry, settings);
  if (!settings.out.empty()) writeCellFolder(settings.out, run.selection.final);
  std::cout << (settings.json ? run.json() : run.text());
  return run.selection.final.summary.converged ? 0 : 3;
}

}  // namespace jetddp
