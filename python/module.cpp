// The compiled part of the Python package jetddp (python/jetddp/): the program's own problem
// entries, flag parsing and solves, with numpy results. The package's Python code
// (python/jetddp/*.py) turns keyword arguments into the program's flags, so settings, defaults
// and error messages are the program's.
//
//   _jetddp.solve(handle, ["--loss", "l1", "--max-iter", "50"], None, None)
//     -> {"summary_json": ..., "X": (knots, nx), "U": (knots - 1, nu), "K": (knots - 1, nu, ndx),
//         "history": {column: array}, ...}
//
// The GIL is released while C++ works; a Python callback (and Ctrl-C) is served between
// iterations with the GIL taken for that moment only.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "app/compare_command.hpp"
#include "app/grid_file.hpp"
#include "app/lambda_cells.hpp"
#include "app/mpc_command.hpp"
#include "app/run_settings.hpp"
#include "app/scoped_interrupt.hpp"
#include "app/selection_run.hpp"
#include "app/target_search.hpp"
#include "app/work_limits.hpp"
#include "core/data_files.hpp"
#include "core/version.hpp"
#include "python/problem_handle.hpp"
#include "view/view_page.hpp"

namespace py = pybind11;

namespace jetddp::python {
namespace {

// The flags `declare` declares and the entry's own, parsed (no --out, --json: Python has
// Result.save and the summary; no --problem: the factory names it).
template <class Declare>
ArgParser parsedWith(const ProblemHandle& h, const std::vector<std::string>& flags,
                     Declare&& declare) {
  ArgParser args;
  declare(args);
  for (const FlagSpec& f : h.entry.flags) args.declare(f);
  std::vector<const char*> argv = {"jetddp", "solve"};
  for (const std::string& f : flags) {
    // A C string ends at a NUL: T="2\x000" would silently be T = 2.
    if (f.find('\0') != std::string::npos)
      throw UsageError(
          concat("a setting's value holds a NUL byte: '", f.substr(0, f.find('\0')), "\\x00...'"));
    argv.push_back(f.c_str());
  }
  args.parse(static_cast<int>(argv.size()), argv.data(), 2);
  if (args.has("--out"))
    throw UsageError("out= does not apply in Python: Result.save(DIR) writes the run folder");
  if (args.has("--json")) throw UsageError("json= does not apply in Python: see Result.summary");
  if (args.has("--problem"))
    throw UsageError("problem= does not apply: the factory (jetddp.cartpole, ...) names it");
  return args;
}

// The run flags of `jetddp solve`: one solve's settings.
ArgParser parsedFlags(const ProblemHandle& h, const std::vector<std::string>& flags) {
  return parsedWith(h, flags, [](ArgParser& a) { declareRunFlags(a, "solve"); });
}

bool onMainThread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

// Runs the program's own code (a comparison, a closed loop, a lambda search) with the GIL
// released and Ctrl-C served as the program serves it: on the main thread the program's
// handlers stand in for Python's while it runs (app/scoped_interrupt.hpp: the running solve
// stops at its next iteration), and Interrupted becomes KeyboardInterrupt.
template <class Work>
auto interruptibly(Work&& work) {
  std::optional<ScopedInterrupt> handlers;
  if (onMainThread()) handlers.emplace();
  py::gil_scoped_release released;
  return work();
}

// Set by jetddp.grid when it is interrupted or a cell fails: every solve running in its worker
// threads stops at its next iteration (Python's own signal check reaches the main thread only),
// so the pool can be joined at once and nothing runs on while the interpreter exits.
std::atomic<bool> g_cancel_solves{false};

// Solves with the GIL released. The callback, if any, and Python's signal check run between
// iterations with the GIL held; a Python error there stops the solve and is raised after it.
ProblemRun solveReleased(const PreparedProblem& problem, const SolverChoice& solver,
                         const std::vector<double>& start, const py::object& callback) {
  std::unique_ptr<py::error_already_set> error;
  bool cancelled = false;
  const bool watched = !callback.is_none();
  auto last_check = std::chrono::steady_clock::now();
  const IterationCallback serve = [&](const IterationRecord& r) {
    if (g_cancel_solves.load()) {
      cancelled = true;
      return false;
    }
    // Without a callback the GIL is taken only every 50 ms, for Ctrl-C: a thread busy in
    // Python would otherwise delay every iteration by up to its switch interval (5 ms).
    if (!watched) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_check < std::chrono::milliseconds(50)) return true;
      last_check = now;
    }
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!watched) return true;
      py::dict record;
      forEachIterationField([&](const char* name, auto field) { record[name] = r.*field; });
      // scipy's convention: a callback returning True stops the solve.
      return !py::bool_(callback(record));
    } catch (py::error_already_set& e) {
      error = std::make_unique<py::error_already_set>(std::move(e));
      return false;
    }
  };
  ProblemRun run;
  {
    py::gil_scoped_release released;
    run = problem.solve(solver, start, serve);
  }
  if (error) throw *error;
  if (cancelled) {
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    "jetddp: the solve was cancelled (jetddp.grid stopped)");
    throw py::error_already_set();
  }
  return run;
}

py::array_t<double> matrix(const std::vector<double>& values, std::size_t rows, std::size_t cols) {
  py::array_t<double> out({rows, cols});
  if (!values.empty()) std::memcpy(out.mutable_data(), values.data(), values.size() * 8);
  return out;
}

py::dict historyOf(const std::vector<IterationRecord>& h) {
  py::dict out;
  forEachIterationField([&](const char* name, auto field) {
    // Counts as int64, the rest float64.
    using Value = std::decay_t<decltype(h.front().*field)>;
    using Column = std::conditional_t<std::is_integral_v<Value>, std::int64_t, double>;
    py::array_t<Column> a(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) a.mutable_at(i) = h[i].*field;
    out[name] = a;
  });
  return out;
}

// Initial controls from a (knots - 1, nu) array; its size is checked against the problem by
// the solve ("initial controls: got 10 values, expected 199").
std::vector<double> startOf(const py::object& init, int knots) {
  if (init.is_none()) return {};
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(init);
  if (!a) throw UsageError("init: expected a numpy array of controls, shape (knots - 1, nu)");
  if (a.ndim() != 2 || a.shape(0) != knots - 1)
    throw UsageError(concat("init: expected shape (", knots - 1, ", nu) (knots - 1 rows), got ",
                            a.ndim() == 2 ? concat("(", a.shape(0), ", ", a.shape(1), ")")
                                          : concat(a.ndim(), " dimensions")));
  const double* p = a.data();
  std::vector<double> start(p, p + a.size());
  for (double v : start)
    if (!std::isfinite(v)) throw UsageError("init: the controls hold a NaN or an infinity");
  return start;
}

// What jetddp.Result is made of: summary, arrays, the run folder's texts.
py::dict resultOf(const PathCell& cell) {
  const std::size_t knots = static_cast<std::size_t>(cell.summary.knots);
  const std::size_t nu = static_cast<std::size_t>(cell.nu);
  py::dict out;
  out["summary_json"] = summaryJson(cell.summary);
  out["summary_text"] = summaryText(cell.summary);
  out["trajectory_csv"] = cell.trajectory_csv ? cell.trajectory_csv() : std::string();
  out["iterations_csv"] = iterationsCsv(cell.history);
  out["scene_json"] = cell.scene_json;
  out["X"] = matrix(cell.states, knots, static_cast<std::size_t>(cell.nx));
  out["U"] = matrix(cell.controls, knots - 1, nu);
  if (cell.gains.empty()) {
    out["K"] = py::none();
  } else {
    py::array_t<double> K({knots - 1, nu, static_cast<std::size_t>(cell.ndx)});
    std::memcpy(K.mutable_data(), cell.gains.data(), cell.gains.size() * 8);
    out["K"] = K;
  }
  out["history"] = historyOf(cell.history);
  return out;
}

py::dict solve(const ProblemHandle& h, const std::vector<std::string>& flags,
               const py::object& init, const py::object& callback) {
  const ArgParser args = parsedFlags(h, flags);
  const RunSettings settings = readRunSettings(args, h.entry);
  const std::vector<double> start = startOf(init, settings.knots);
  const PreparedProblem problem = h.entry.prepare(args, settings);
  return resultOf(pathCellOf(solveReleased(problem, settings.solver, start, callback)));
}

// `jetddp solve --target-zeros F | --max-task-cost C` (app/target_search.hpp): the shown
// cell as a result, the search's outcome and every solve as path.csv rows.
py::dict search(const ProblemHandle& h, const std::vector<std::string>& flags) {
  const ArgParser args = parsedWith(h, flags, [](ArgParser& a) {
    declareTargetFlags(a);
    declareRunFlags(a, "solve");
  });
  if (!asksForTarget(args)) throw UsageError("search: give target_zeros= or max_task_cost=");
  const RunSettings settings = readRunSettings(args, h.entry);
  const TargetSearch t = interruptibly([&] { return searchForTarget(h.entry, args, settings); });
  py::dict out = resultOf(t.shown());
  out["summary_json"] = t.json();
  out["summary_text"] = t.text();
  py::list rows;
  for (const PathCell& cell : t.search.cells) rows.append(pathCsvRow(cell));
  out["search_rows"] = rows;
  out["search_csv"] = t.searchCsv();
  return out;
}

// `jetddp solve --select-joints` (app/selection_run.hpp): the refit as a result, the selected
// controls' names and the rounds.
py::dict select(const ProblemHandle& h, const std::vector<std::string>& flags) {
  const ArgParser args = parsedWith(h, flags, [](ArgParser& a) {
    declareSelectionFlags(a);
    declareRunFlags(a, "solve");
  });
  if (!asksForSelection(args)) throw UsageError("select: give select_joints=True");
  const RunSettings settings = readRunSettings(args, h.entry);
  const SelectionRun run = interruptibly([&] { return selectionFor(args, h.entry, settings); });
  py::dict out = resultOf(run.selection.final);
  out["summary_json"] = run.json();
  out["summary_text"] = run.text();
  out["selected"] = run.names;
  py::list rounds;
  for (const SelectionRound& r : run.selection.rounds) rounds.append(r.selected);
  out["rounds"] = rounds;
  return out;
}

// `jetddp compare` (app/compare_command.hpp): every summary, the table, compare.csv and the
// convergence files by name.
py::dict compare(const ProblemHandle& h, const std::vector<std::string>& flags) {
  const ArgParser args = parsedWith(h, flags, [](ArgParser& a) { declareCompareFlags(a); });
  const Comparison c = interruptibly([&] { return compareSolvers(h.entry, args); });
  py::list summaries, histories, files;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    summaries.append(summaryJson(c.rows[i]));
    histories.append(historyOf(c.histories[i]));
  }
  for (const OutputFile& f : comparisonFiles("", c))
    files.append(py::make_tuple(f.path.string(), py::bytes(f.text)));
  py::dict out;
  out["solvers"] = c.solvers;
  out["summaries"] = summaries;
  out["same_as"] = c.same_as;
  out["histories"] = histories;
  out["table"] = c.table;
  out["notes"] = c.notes;
  out["files"] = files;
  return out;
}

// `jetddp mpc` (app/mpc_command.hpp): the closed loop's summary and files.
py::dict mpc(const ProblemHandle& h, const std::vector<std::string>& flags) {
  const ArgParser args = parsedWith(h, flags, [](ArgParser& a) { declareMpcFlags(a); });
  const MpcRun run = interruptibly([&] { return closedLoopRun(h.entry, args); });
  py::list files;
  for (const OutputFile& f : closedLoopFiles("", run))
    files.append(py::make_tuple(f.path.string(), py::bytes(f.text)));
  py::dict out;
  out["summary_json"] = run.summary_json;
  out["summary_text"] = run.summary_text;
  out["closed_loop_csv"] = run.closed_loop_csv;
  out["goal_reached"] = run.goal_reached;
  out["files"] = files;
  return out;
}

// The settings of one cell as `jetddp grid` makes them: the run settings of the problem's
// default loss, then the cell's loss, beta and lambda.
RunSettings cellSettings(const ProblemHandle& h, const ArgParser& args, const std::string& loss,
                         double beta, double lambda) {
  RunSettings cell = readRunSettings(args, h.entry, true);
  cell.control.loss = parseLossKind(loss);
  if (!(beta > 0.0) || !std::isfinite(beta))
    throw UsageError(concat("betas: each must be finite and > 0, got ", beta));
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw UsageError(concat("lambdas: each must be finite and >= 0, got ", lambda));
  cell.control.beta = {beta};
  cell.control.lambda = {lambda};
  return cell;
}

// One cell solved; the row as the grid file holds it. With `solve` false only built (a bad
// setting fails before any cell is solved).
std::string solveCell(const ProblemHandle& h, const std::vector<std::string>& flags,
                      const std::string& loss, double beta, double lambda, bool solve) {
  const ArgParser args = parsedFlags(h, flags);
  const RunSettings cell = cellSettings(h, args, loss, beta, lambda);
  const PreparedProblem problem = h.entry.prepare(args, cell);
  if (!solve) return std::string();
  const ProblemRun run = solveReleased(problem, cell.solver, {}, py::none());
  return gridRow(cell.control.loss, beta, lambda, run.summary);
}

// `jetddp path` (app/path_command.cpp): the rows of path.csv in the order of `lambdas` after
// the sweep's sorting (largest first unless `upwards`); with `progress` a line on stderr after
// every solve. Ctrl-C stops the path after the solve running.
py::list path(const ProblemHandle& h, const std::vector<std::string>& flags,
              std::vector<double> lambdas, bool upwards, bool both_directions, bool progress) {
  const ArgParser args = parsedFlags(h, flags);
  const PathSweep sweep = pathSweep(args, h.entry, std::move(lambdas), upwards);
  RunSettings first = sweep.settings;
  first.control.lambda = {sweep.lambdas.front()};
  h.entry.prepare(args, first);  // bad settings fail before any solve
  struct Stopped {};
  std::unique_ptr<py::error_already_set> error;
  PathOptions options;
  options.both_directions = both_directions;
  options.progress = [&](const PathCell& cell, int done, int total) {
    // Printed from C++: a Python call would take a pending Ctrl-C before its first line.
    if (progress) std::cerr << pathProgressLine("jetddp.path", cell, done, total) << std::flush;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      error = std::make_unique<py::error_already_set>(std::move(e));
      throw Stopped{};  // out of solveLambdaPath, after this solve
    }
  };
  PathResult result;
  try {
    py::gil_scoped_release released;
    result =
        solveLambdaPath(sweep.lambdas, programPathCells(args, h.entry, sweep.settings), options);
  } catch (const Stopped&) {
    throw *error;
  }
  py::list rows;
  for (const PathCell& cell : result.cells) rows.append(pathCsvRow(cell));
  return rows;
}

// Builds the problem (bad settings, a missing URDF fail here, before any solve).
void check(const ProblemHandle& h, const std::vector<std::string>& flags) {
  const ArgParser args = parsedFlags(h, flags);
  const RunSettings settings = readRunSettings(args, h.entry);
  h.entry.prepare(args, settings);
}

// The settings of this problem alone: its defaults and its own flags.
std::string flagHelp(const ProblemHandle& h) {
  ArgParser args;
  declareRunFlags(args, "solve", &h.entry);
  return args.help();
}

}  // namespace
}  // namespace jetddp::python

PYBIND11_MODULE(_jetddp, m) {
  using namespace jetddp;
  using jetddp::python::ProblemHandle;
  m.doc() = "JetDDP's compiled core; use the package jetddp.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, concat("jetddp: ", e.what()).c_str());
    }
  });
  py::class_<ProblemHandle>(m, "ProblemHandle")
      .def_property_readonly("name", [](const ProblemHandle& h) { return h.entry.name; })
      .def_property_readonly("description",
                             [](const ProblemHandle& h) { return h.entry.description; })
      .def_property_readonly("default_loss",
                             [](const ProblemHandle& h) { return to_string(h.entry.default_loss); })
      .def("__repr__",
           [](const ProblemHandle& h) { return "<jetddp problem entry '" + h.entry.name + "'>"; });
  m.def("builtin_problems", [] {
    std::vector<ProblemHandle> out;
    for (const ProblemEntry& e : problemRegistry()) out.push_back({e});
    return out;
  });
  m.def("solve", &python::solve, py::arg("handle"), py::arg("flags"), py::arg("init"),
        py::arg("callback"));
  m.def("solve_cell", &python::solveCell, py::arg("handle"), py::arg("flags"), py::arg("loss"),
        py::arg("beta"), py::arg("lam"), py::arg("solve") = true);
  m.def("path", &python::path, py::arg("handle"), py::arg("flags"), py::arg("lambdas"),
        py::arg("upwards"), py::arg("both_directions"), py::arg("progress"));
  m.def("search", &python::search, py::arg("handle"), py::arg("flags"));
  m.def("select", &python::select, py::arg("handle"), py::arg("flags"));
  m.def("compare", &python::compare, py::arg("handle"), py::arg("flags"));
  m.def("mpc", &python::mpc, py::arg("handle"), py::arg("flags"));
  m.def("check", &python::check, py::arg("handle"), py::arg("flags"));
  m.def("flag_help", &python::flagHelp, py::arg("handle"));
  m.def("data_file", &findDataFile, py::arg("relative"));
  // jetddp.view: a run folder's page (view/view_page.hpp), written atomically to `out` (empty:
  // the folder's view.html); returns the path written.
  m.def(
      "view_folder",
      [](const std::string& folder, const std::string& out, int cell, const std::string& label) {
        ViewRun run = loadRunFolder(folder, cell);
        if (!label.empty()) run.label = label;
        const std::string html = viewPageHtml(run);
        const std::string path =
            out.empty() ? (std::filesystem::path(run.folder) / "view.html").string() : out;
        writeFileAtomically(path, html);
        return path;
      },
      py::arg("folder"), py::arg("out"), py::arg("cell") = -1, py::arg("label") = "");
  m.def("data_directories", &dataDirectories);
  m.def(
      "cancel_solves", [](bool on) { python::g_cancel_solves.store(on); }, py::arg("on"),
      "Stops every running solve at its next iteration (on=True) until called with False.");
  // Result.save, jetddp.grid's CSV, figures: files replaced together, as the program does
  // (io/output_files.hpp: only regular files replaced, never an input, all or none). Each
  // item is (path, bytes); directories are made first.
  m.def(
      "write_files",
      [](const std::vector<std::pair<std::string, py::bytes>>& items) {
        std::vector<OutputFile> files;
        for (const auto& [path, bytes] : items) {
          if (path.find('\0') != std::string::npos)
            throw OutputError("a file name with a NUL byte");
          files.push_back({path, std::string(bytes)});
        }
        for (const OutputFile& f : files)
          if (f.path.has_parent_path()) makeOutputDirectory(f.path.parent_path().string());
        const py::gil_scoped_release release;
        writeFilesTogether(files);
      },
      py::arg("files"));
  // The bounds of app/work_limits.hpp, for jetddp.grid's own checks.
  m.attr("max_grid_cells") = kMaxGridCells;
  m.attr("max_axis_values") = kMaxAxisValues;
  m.attr("grid_header") = std::string(kGridHeader);
  m.attr("path_header") = std::string(kPathHeader);
  m.attr("__version__") = std::string(kVersion);
}
