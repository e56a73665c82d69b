#include "app/grid_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/grid_axis.hpp"
#include "app/grid_file.hpp"
#include "app/ordered_rows.hpp"
#include "app/run_settings.hpp"
#include "app/scoped_interrupt.hpp"
#include "app/work_limits.hpp"
#include "core/version.hpp"
#include "io/output_files.hpp"
#include "io/run_summary.hpp"

namespace jetddp {

namespace {

void declareGridFlags(ArgParser& args) {
  args.declare({"--loss", "L[,L..]", "losses of the grid", "the problem's"});
  args.declare({"--beta", "AXIS", "list B1,B2,.. or log range FIRST:LAST:COUNT", "the problem's"});
  args.declare({"--lambda", "AXIS", "list or log range", "the problem's for each loss"});
  args.declare({"--jobs", "N", "cells solved in parallel (results do not depend on N)", "1"});
  args.declare({"--out", "FILE.csv", "the results", "grid.csv"});
  args.declare(
      {"--resume", "", "keep the rows already in FILE.csv and solve only the missing cells", ""});
  args.declare({"--warm-start", "",
                "start each cell from the solution at the next larger lambda (same loss and beta; "
                "each such run is solved from its largest lambda down)",
                ""});
  args.declare({"--quiet", "", "no progress on stderr", ""});
  declareRunFlags(args, "grid");
}

std::string gridUsage() {
  ArgParser args;
  declareGridFlags(args);
  return std::string(R"(usage: jetddp grid [flags]

Solves one problem for every (loss, beta, lambda) of a grid and writes one CSV row per cell:
  )") + kGridHeader +
         R"(

)" + args.help() +
         R"(
Exit code 0 when every cell has its row: a cell that did not converge is a result of the study,
not a failure of the run (its status and converged columns say how it ended, and the last line
on stderr counts them). Ctrl-C stops after the running cells; the rows written are kept (exit
code 130). 2 on bad usage (nothing written), 1 on other errors.
)";
}

struct Cell {
  LossKind loss;
  double beta, lambda;
  std::string key() const { return gridCellKey(loss, beta, lambda); }
};

// The shortest text that reads back as exactly v ("0.05", not "0.050000000000000003").
std::string shortest(double v) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ",") + shortest(v);
  return out;
}

// Every setting that changes a cell's result (the cells' own loss, beta and lambda aside).
GridConfiguration gridConfiguration(const ArgParser& args, const ProblemEntry& entry,
                                    const RunSettings& s, bool warm) {
  GridConfiguration c;
  c.add("version", kVersion);
  c.add("problem", s.problem);
  c.add("solver", s.solver.name);
  c.add("T", std::to_string(s.knots));
  c.add("dt", shortest(s.dt));
  c.add("integrator", to_string(s.integrator));
  c.add("umin", joined(s.umin));
  c.add("umax", joined(s.umax));
  c.add("max_iter", std::to_string(s.options.max_iterations));
  c.add("gradient_tol", shortest(s.options.gradient_tolerance));
  c.add("cost_tol", shortest(s.options.cost_tolerance));
  c.add("stationarity_tol", shortest(s.options.stationarity_tolerance));
  c.add("reg_init", shortest(s.options.reg_init));
  c.add("lambda2", joined(s.control.lambda2));
  c.add("hessian_floor", shortest(s.control.hessian_floor));
  c.add("curvature", to_string(s.control.curvature));
  c.add("loss_model", to_string(s.options.loss_model));
  c.add("smoothing_stages", std::to_string(s.options.smoothing_stages));
  c.add("smoothing_ratio", shortest(s.options.smoothing_ratio));
  c.add("smoothing_tol", shortest(s.options.smoothing_tolerance));
  c.add("smoothing_iter", std::to_string(s.options.smoothing_stage_iterations));
  c.add("smoothing_always", s.options.smoothing_always ? "1" : "0");
  c.add("init", s.init.name());
  c.add("clamp", s.options.clamp_controls ? "1" : "0");
  c.add("zero_tol", shortest(s.zero_tol));
  c.add("nlopt_ftol", shortest(s.nlopt.ftol_rel));
  c.add("lbfgs_memory", std::to_string(s.nlopt.lbfgs_memory));
  c.add("warm_start", warm ? "1" : "0");
  if (!s.solver_options.empty()) c.add("solver_options", s.solver_options);  // as for groups
  if (!s.groups.empty()) {  // only then: earlier grid files stay resumable
    c.add("groups", s.groups);
    c.add("group_lambda", joined(s.group_lambda));
  }
  for (const FlagSpec& f : entry.flags) c.add(f.name.substr(2), args.value(f.name, f.fallback));
  return c;
}

std::string duration(double s) {
  char buf[32];
  if (s < 90)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  return buf;
}

class Progress {
 public:
  Progress(int total, bool quiet)
      : total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}

  void update(int done, bool final = false) {
    if (quiet_ || total_ == 0) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!final && since < (tty_ ? 0.2 : 5.0)) return;
    last_ = now;
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const std::string left = rate > 0 ? duration((total_ - done) / rate) + " left" : "";
    char line[160];
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = kWidth * done / total_;
      std::snprintf(line, sizeof line, "\r  grid [%s%s] %d/%d cells, %.2f cells/s, %s   ",
                    std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                    done, total_, rate, final ? "done" : left.c_str());
      std::cerr << line << (final ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "jetddp grid: %d/%d cells (%.0f%%), %.2f cells/s, %s\n",
                    done, total_, 100.0 * done / total_, rate, final ? "done" : left.c_str());
      std::cerr << line << std::flush;
    }
  }

 private:
  int total_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

// What a grid run solves: its cells in order, those already in the file (--resume), and the
// tasks the workers take (single cells, or with --warm-start the runs of cells that share loss
// and beta, solved along lambda from the previous solution).
struct GridPlan {
  std::vector<Cell> cells;
  std::vector<bool> skip;
  int to_solve = 0;
  std::vector<std::pair<std::size_t, std::size_t>> tasks;  // [begin, end) of cells
  GridConfiguration configuration;
  ResumedGrid earlier;
};

GridPlan planGrid(const ArgParser& args, const ProblemEntry& entry, const RunSettings& settings,
                  const std::string& out, bool warm) {
  GridPlan plan;
  std::vector<LossKind> losses;
  for (const std::string& name : splitList(args.value("--loss", to_string(entry.default_loss)))) {
    try {
      losses.push_back(parseLossKind(name));
    } catch (const InvalidInput& e) {
      throw UsageError(e.what());
    }
  }
  if (losses.empty()) throw UsageError("--loss needs at least one loss");
  for (std::size_t i = 0; i < losses.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (losses[i] == losses[j])
        throw UsageError(
            concat("--loss: ", to_string(losses[i]), " is given twice (each loss once)"));
  const std::vector<double> betas = args.has("--beta")
                                        ? parseGridAxis(args.value("--beta", ""), "--beta")
                                        : settings.control.beta;
  std::vector<std::vector<double>> lambdas;
  double cells = 0.0;
  for (LossKind loss : losses) {
    lambdas.push_back(args.has("--lambda") ? parseGridAxis(args.value("--lambda", ""), "--lambda")
                                           : entry.defaults(loss).control.lambdaOrDefault());
    cells += static_cast<double>(betas.size()) * static_cast<double>(lambdas.back().size());
  }
  // The product is checked before a cell is made: each axis alone is capped, their product
  // could still ask for billions of cells.
  requireGridCells(cells, concat(losses.size(), " losses x ", betas.size(), " betas x ",
                                 lambdas.front().size(), " lambdas"));
  for (std::size_t k = 0; k < losses.size(); ++k)
    for (double beta : betas)
      for (double lambda : lambdas[k]) plan.cells.push_back({losses[k], beta, lambda});
  plan.configuration = gridConfiguration(args, entry, settings, warm);
  if (args.has("--resume")) plan.earlier = readGridForResume(out, plan.configuration);
  plan.skip.assign(plan.cells.size(), false);
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    plan.skip[i] = plan.earlier.keys.count(plan.cells[i].key()) > 0;
    plan.to_solve += plan.skip[i] ? 0 : 1;
  }
  for (std::size_t i = 0; i < plan.cells.size();) {
    std::size_t j = i + 1;
    while (warm && j < plan.cells.size() && plan.cells[j].loss == plan.cells[i].loss &&
           plan.cells[j].beta == plan.cells[i].beta)
      ++j;
    plan.tasks.push_back({i, j});
    i = j;
  }
  return plan;
}

// The run's settings for one cell.
RunSettings cellSettings(const RunSettings& settings, const Cell& cell) {
  RunSettings s = settings;
  s.control.loss = cell.loss;
  s.control.beta = {cell.beta};
  s.control.lambda = {cell.lambda};
  return s;
}

// A temporary file beside `out`, removed at the end of the scope unless committed.
class GridFile {
 public:
  // `out` is checked first (io/output_files.hpp: a regular file or nothing, no input, a
  // symlink followed), so the rename at the end replaces nothing that is not ours.
  explicit GridFile(const std::string& out)
      : out_(outputTarget(out).string()),
        temporary_(out_ + ".tmp-" + std::to_string(static_cast<long long>(::getpid()))) {
    removeStaleTemporaries(out_);
    file_.open(temporary_, std::ios::trunc);
    if (!file_.good()) throw OutputError(concat("cannot write ", out));
  }
  ~GridFile() {
    std::error_code ignored;
    if (!committed_) std::filesystem::remove(temporary_, ignored);
  }
  std::ofstream& stream() { return file_; }
  const std::string& target() const { return out_; }

  // The commit step: the temporary file replaces `out` when the grid is complete, or when an
  // interrupted one loses nothing by it (a new file, or --resume: the earlier rows are in the
  // temporary file); otherwise an earlier result of another run stays as it was and the rows
  // go beside it, to `out`.interrupted (or .interrupted-2, -3, ...: an earlier interrupted
  // file is never replaced). Returns the path written.
  std::string commit(bool complete, bool resume) {
    file_.close();
    if (!file_.good()) throw OutputError(concat("cannot write ", out_));
    std::error_code exists_error;
    const bool replace = complete || resume || !std::filesystem::exists(out_, exists_error);
    if (replace) {
      outputTarget(out_);  // still ours to replace (nothing moved into its place meanwhile)
      if (::rename(temporary_.c_str(), out_.c_str()) != 0)
        throw OutputError(concat("cannot write ", out_, ": ", std::strerror(errno)));
      committed_ = true;
      return out_;
    }
    // link(2) fails on an existing name, so no earlier file is replaced (rename would).
    for (int k = 1; k <= 1000; ++k) {
      const std::string target = out_ + ".interrupted" + (k == 1 ? "" : concat("-", k));
      if (::link(temporary_.c_str(), target.c_str()) == 0) {
        ::unlink(temporary_.c_str());
        committed_ = true;
        return target;
      }
      if (errno != EEXIST)
        throw OutputError(concat("cannot write ", target, ": ", std::strerror(errno)));
    }
    throw OutputError(concat("cannot write ", out_, ".interrupted: 1000 earlier ones are there"));
  }

 private:
  std::string out_, temporary_;
  std::ofstream file_;
  bool committed_ = false;
};

}  // namespace

int runGridCommand(int argc, const char* const* argv, int first) {
  return runCommand(
      "grid", declareGridFlags, gridUsage, argc, argv, first, [&](const ArgParser& args) {
        if (args.has("--json"))
          throw UsageError("--json does not apply to grid (the rows go to --out as CSV)");
        if (args.has("--verbose"))
          throw UsageError(
              "--verbose does not apply to grid (cells run in parallel; --quiet hides "
              "the progress)");
        const ProblemEntry& entry = chosenProblem(args);
        const int jobs = args.integer("--jobs", 1, 1, 256);
        // The cells share the cores: each solve takes its part unless --threads says.
        RunSettings settings = readRunSettings(args, entry, true);
        if (!settings.threads_given)
          settings.options.threads = std::max(1, knotThreadsAvailable() / jobs);
        const std::string out = settings.out.empty() ? "grid.csv" : settings.out;
        const bool warm = args.has("--warm-start");
        const GridPlan plan = planGrid(args, entry, settings, out, warm);
        const std::vector<Cell>& cells = plan.cells;
        if (!plan.earlier.note.empty()) std::cerr << "jetddp grid: " << plan.earlier.note << "\n";
        // Nothing is touched before the inputs are known to be good: the first cell's problem is
        // built here (bad values, a missing URDF fail now). Rows then go to a temporary file
        // beside `out` (holding the earlier rows with --resume), committed at the end.
        if (!cells.empty()) entry.prepare(args, cellSettings(settings, cells[0]));
        GridFile file(out);
        file.stream() << plan.configuration.line() << '\n'
                      << kGridHeader << '\n'
                      << plan.earlier.rows << std::flush;

        OrderedRows rows(cells.size());
        std::atomic<std::size_t> next_task{0};
        std::atomic<int> converged_cells{0};
        // Why the workers stop early: Ctrl-C, or another worker's error (kept apart: only the
        // first is an interruption of the run).
        const ScopedInterrupt interrupt;
        std::atomic<bool> failed{false};
        std::mutex error_mutex;
        std::string worker_error;
        const auto stopping = [&] { return interrupt.requested() || failed.load(); };

        // One cell's row, or "" when the solve was stopped (no row for it).
        auto solveCell = [&](std::size_t i, std::vector<double>& previous) {
          const RunSettings cell = cellSettings(settings, cells[i]);
          // Each cell builds its own problem (its loss differs), so cells share nothing mutable.
          const PreparedProblem problem = entry.prepare(args, cell);
          const ProblemRun run = problem.solve(cell.solver, warm ? previous : std::vector<double>{},
                                               [&](const IterationRecord&) { return !stopping(); });
          if (run.result.status == SolverStatus::StoppedByCallback) return std::string();
          previous = run.controls;
          if (run.summary.converged) ++converged_cells;
          return gridRow(cells[i].loss, cells[i].beta, cells[i].lambda, run.summary);
        };

        auto worker = [&] {
          try {
            for (std::size_t t; !stopping() && (t = next_task++) < plan.tasks.size();) {
              std::vector<double> previous;
              // A warm-started run goes from its largest lambda down, like jetddp path: a warm
              // start stays in its neighbour's basin, and the sparse ones serve the denser problems
              // well while the dense ones do not (docs/lambda_paths.md). Rows keep the cell order.
              std::vector<std::size_t> order;
              for (std::size_t i = plan.tasks[t].first; i < plan.tasks[t].second; ++i)
                order.push_back(i);
              std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                return cells[a].lambda > cells[b].lambda;
              });
              for (std::size_t i : order) {
                if (stopping()) break;
                std::string row = plan.skip[i] ? std::string() : solveCell(i, previous);
                if (!plan.skip[i] && row.empty()) break;  // stopped mid-cell
                rows.deliver(i, std::move(row));
              }
            }
          } catch (const Interrupted&) {
            // A signal stopped this worker's solve: its cell gets no row; the others finish
            // theirs and stop.
          } catch (const std::exception& e) {
            {
              const std::lock_guard<std::mutex> lock(error_mutex);
              if (worker_error.empty()) worker_error = e.what();
            }
            failed.store(true);
            rows.wake();
          }
        };

        std::vector<std::thread> pool;
        for (int k = 0; k < std::min<int>(jobs, static_cast<int>(plan.tasks.size())); ++k)
          pool.emplace_back(worker);
        // The ordered writer: rows in cell order as the prefix completes.
        Progress progress(plan.to_solve, args.has("--quiet"));
        const auto solved_cell = [&](std::size_t i) { return !plan.skip[i]; };
        int solved = 0;
        while (!rows.complete() && !stopping()) {
          solved += rows.waitAndWrite(file.stream(), solved_cell, std::chrono::milliseconds(200));
          progress.update(solved);
        }
        for (auto& thread : pool) thread.join();
        solved += rows.writeReady(file.stream(), solved_cell);  // finished after the interrupt
        if (failed.load()) throw InvalidInput(worker_error);
        progress.update(solved, true);
        const bool complete = rows.complete();
        const std::string target = file.commit(complete, args.has("--resume"));
        if (!complete) {
          const bool replaced = target == file.target();
          std::cerr << "jetddp grid: interrupted; " << solved << " of " << plan.to_solve
                    << " cells written to " << target
                    << (replaced ? " (rerun with --resume to finish)"
                                 : concat(" (", out, " is unchanged; move ", target,
                                          " there and rerun with --resume to finish)"))
                    << "\n";
          return 128 + (ScopedInterrupt::pending() != 0 ? ScopedInterrupt::pending() : SIGINT);
        }
        if (!args.has("--quiet"))
          std::cerr << "jetddp grid: " << solved << " cells solved (" << converged_cells.load()
                    << " converged)"
                    << (plan.to_solve < static_cast<int>(cells.size())
                            ? concat(", ", cells.size() - static_cast<std::size_t>(plan.to_solve),
                                     " already in the file")
                            : std::string())
                    << "; " << out << "\n";
        return 0;
      });
}

}  // namespace jetddp
