#include "app/grid_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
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
#include "app/run_settings.hpp"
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

std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) { g_interrupted.store(true); }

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
  c.add("version", JETDDP_VERSION);
  c.add("problem", s.problem);
  c.add("solver", s.solver);
  c.add("T", std::to_string(s.knots));
  c.add("dt", shortest(s.dt));
  c.add("integrator", s.integrator);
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
  c.add("init", s.init);
  c.add("clamp", s.options.clamp_controls ? "1" : "0");
  c.add("zero_tol", shortest(s.zero_tol));
  c.add("nlopt_ftol", shortest(s.nlopt.ftol_rel));
  c.add("lbfgs_memory", std::to_string(s.nlopt.lbfgs_memory));
  c.add("warm_start", warm ? "1" : "0");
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

}  // namespace

int runGridCommand(int argc, const char* const* argv, int first) {
  return reportingErrors("grid", [&] {
    ArgParser args;
    declareGridFlags(args);
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << gridUsage();
      return 0;
    }
    if (args.has("--json"))
      throw UsageError("--json does not apply to grid (the rows go to --out as CSV)");
    if (args.has("--verbose"))
      throw UsageError(
          "--verbose does not apply to grid (cells run in parallel; --quiet hides "
          "the progress)");
    const ProblemEntry& entry = chosenProblem(args);
    RunSettings settings = readRunSettings(args, entry, true);
    checkSolverName(settings.solver);
    const int jobs = args.integer("--jobs", 1, 1, 256);
    const std::string out = settings.out.empty() ? "grid.csv" : settings.out;
    const bool warm = args.has("--warm-start");

    std::vector<LossKind> losses;
    for (const std::string& name : splitList(args.value("--loss", to_string(entry.default_loss)))) {
      try {
        losses.push_back(parseLossKind(name));
      } catch (const InvalidInput& e) {
        throw UsageError(e.what());
      }
    }
    if (losses.empty()) throw UsageError("--loss needs at least one loss");
    const std::vector<double> betas = args.has("--beta")
                                          ? parseGridAxis(args.value("--beta", ""), "--beta")
                                          : settings.control.beta;
    std::vector<Cell> cells;
    for (LossKind loss : losses) {
      std::vector<double> lambdas;
      lambdas = args.has("--lambda") ? parseGridAxis(args.value("--lambda", ""), "--lambda")
                                     : entry.defaults(loss).control.lambdaOrDefault();
      for (double beta : betas)
        for (double lambda : lambdas) cells.push_back({loss, beta, lambda});
    }

    const GridConfiguration configuration = gridConfiguration(args, entry, settings, warm);
    const ResumedGrid earlier =
        args.has("--resume") ? readGridForResume(out, configuration) : ResumedGrid{};
    if (!earlier.note.empty()) std::cerr << "jetddp grid: " << earlier.note << "\n";
    const std::set<std::string>& have = earlier.keys;
    std::vector<bool> skip(cells.size(), false);
    int to_solve = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      skip[i] = have.count(cells[i].key()) > 0;
      to_solve += skip[i] ? 0 : 1;
    }
    // Nothing is touched before the inputs are known to be good: the first cell's problem is
    // built here (bad values, a missing URDF fail now). Rows then go to a temporary file
    // beside `out` (holding the earlier rows with --resume) that replaces `out` only when the
    // grid is complete, or, when interrupted, if that loses nothing (see below).
    if (!cells.empty()) {
      RunSettings first_cell = settings;
      first_cell.control.loss = cells[0].loss;
      first_cell.control.beta = {cells[0].beta};
      first_cell.control.lambda = {cells[0].lambda};
      entry.prepare(args, first_cell);
    }
    const std::string temporary =
        out + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
    struct RemoveUnlessKept {
      std::string path;
      bool keep = false;
      ~RemoveUnlessKept() {
        std::error_code ignored;
        if (!keep) std::filesystem::remove(path, ignored);
      }
    } cleanup{temporary};
    std::ofstream file(temporary, std::ios::trunc);
    if (!file.good()) throw OutputError(concat("cannot write ", out));
    file << configuration.line() << '\n' << kGridHeader << '\n' << earlier.rows << std::flush;

    // Tasks: single cells, or with --warm-start the runs of cells that share loss and beta
    // (solved in order along lambda, each from the previous solution).
    std::vector<std::pair<std::size_t, std::size_t>> tasks;  // [begin, end) of cells
    for (std::size_t i = 0; i < cells.size();) {
      std::size_t j = i + 1;
      while (warm && j < cells.size() && cells[j].loss == cells[i].loss &&
             cells[j].beta == cells[i].beta)
        ++j;
      tasks.push_back({i, j});
      i = j;
    }

    std::vector<std::string> rows(cells.size());
    std::vector<bool> done(cells.size(), false);
    std::mutex mutex;
    std::condition_variable changed;
    std::atomic<std::size_t> next_task{0};
    std::atomic<int> converged_cells{0};
    std::string worker_error;

    auto solveCell = [&](std::size_t i, std::vector<double>& previous) {
      RunSettings cell = settings;
      cell.control.loss = cells[i].loss;
      cell.control.beta = {cells[i].beta};
      cell.control.lambda = {cells[i].lambda};
      // Each cell builds its own problem (its loss differs), so cells share nothing mutable.
      const PreparedProblem problem = entry.prepare(args, cell);
      const ProblemRun run =
          problem.solve(cell.solver, warm ? previous : std::vector<double>{},
                        [](const IterationRecord&) { return !g_interrupted.load(); });
      if (run.result.status == SolverStatus::StoppedByCallback) return std::string();  // no row
      previous = run.controls;
      if (run.summary.converged) ++converged_cells;
      return gridRow(cells[i].loss, cells[i].beta, cells[i].lambda, run.summary);
    };

    auto worker = [&] {
      try {
        for (std::size_t t; !g_interrupted.load() && (t = next_task++) < tasks.size();) {
          std::vector<double> previous;
          // A warm-started run goes from its largest lambda down, like jetddp path: a warm
          // start stays in its neighbour's basin, and the sparse ones serve the denser problems
          // well while the dense ones do not (docs/lambda_paths.md). Rows keep the cell order.
          std::vector<std::size_t> order;
          for (std::size_t i = tasks[t].first; i < tasks[t].second; ++i) order.push_back(i);
          std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return cells[a].lambda > cells[b].lambda;
          });
          for (std::size_t i : order) {
            if (g_interrupted.load()) break;
            const std::string row = skip[i] ? std::string() : solveCell(i, previous);
            if (!skip[i] && row.empty()) break;  // interrupted mid-cell
            const std::lock_guard<std::mutex> lock(mutex);
            rows[i] = row;
            done[i] = true;
            changed.notify_all();
          }
        }
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (worker_error.empty()) worker_error = e.what();
        g_interrupted.store(true);
        changed.notify_all();
      }
    };

    g_interrupted.store(false);
    auto* previous_handler = std::signal(SIGINT, onInterrupt);
    std::vector<std::thread> pool;
    for (int k = 0; k < std::min<int>(jobs, static_cast<int>(tasks.size())); ++k)
      pool.emplace_back(worker);

    // Write rows in cell order as the prefix completes.
    Progress progress(to_solve, args.has("--quiet"));
    std::size_t written = 0;
    int solved = 0;
    {
      std::unique_lock<std::mutex> lock(mutex);
      while (written < cells.size()) {
        changed.wait_for(lock, std::chrono::milliseconds(200));
        while (written < cells.size() && done[written]) {
          if (!skip[written]) {
            file << rows[written] << std::flush;
            ++solved;
          }
          ++written;
        }
        progress.update(solved);
        if (g_interrupted.load()) break;
      }
    }
    for (auto& thread : pool) thread.join();
    // Cells finished after the interrupt, still in order.
    while (written < cells.size() && done[written]) {
      if (!skip[written]) {
        file << rows[written];
        ++solved;
      }
      ++written;
    }
    file.close();
    std::signal(SIGINT, previous_handler);
    if (!file.good()) throw OutputError(concat("cannot write ", out));
    if (!worker_error.empty()) throw InvalidInput(worker_error);
    progress.update(solved, true);
    const bool complete = written == cells.size();
    // An interrupted grid replaces `out` only when that loses nothing (a new file, or
    // --resume: the earlier rows are in the temporary file); an earlier result of another run
    // stays as it was and the rows solved go beside it.
    std::error_code exists_error;
    const bool replace =
        complete || args.has("--resume") || !std::filesystem::exists(out, exists_error);
    const std::string target = replace ? out : out + ".interrupted";
    std::error_code ec;
    std::filesystem::rename(temporary, target, ec);
    if (ec) throw OutputError(concat("cannot write ", target, ": ", ec.message()));
    cleanup.keep = true;
    if (!complete) {
      std::cerr << "jetddp grid: interrupted; " << solved << " of " << to_solve
                << " cells written to " << target
                << (replace ? " (rerun with --resume to finish)"
                            : concat(" (", out, " is unchanged; move ", target,
                                     " there and rerun with --resume to finish)"))
                << "\n";
      return 130;
    }
    if (!args.has("--quiet"))
      std::cerr << "jetddp grid: " << solved << " cells solved (" << converged_cells.load()
                << " converged)"
                << (to_solve < static_cast<int>(cells.size())
                        ? concat(", ", cells.size() - static_cast<std::size_t>(to_solve),
                                 " already in the file")
                        : std::string())
                << "; " << out << "\n";
    return 0;
  });
}

}  // namespace jetddp
