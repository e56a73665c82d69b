#include "app/mpc_command.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

#include "app/run_settings.hpp"
#include "app/work_limits.hpp"
#include "io/output_files.hpp"

namespace jetddp {

namespace {

std::string problemsWithMpc() {
  std::string out;
  for (const ProblemEntry& e : problemRegistry())
    if (e.mpc) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

// "cartpole=200, pendulum=100, satellite=100": a default of each problem with a closed loop.
std::string perMpcProblem(const std::function<std::string(const ProblemEntry&)>& value) {
  std::string out;
  for (const ProblemEntry& e : problemRegistry())
    if (e.mpc) out += (out.empty() ? "" : ", ") + e.name + "=" + value(e);
  return out;
}

}  // namespace

void declareMpcFlags(ArgParser& args) {
  args.declare(
      {"--horizon", "N", "knots of the receding horizon",
       perMpcProblem([](const ProblemEntry& e) { return std::to_string(e.mpc_horizon); })});
  args.declare({"--duration", "S", "simulated time in s",
                perMpcProblem([](const ProblemEntry& e) { return concat(e.mpc_duration); })});
  args.declare({"--iterations", "K", "solver iterations per control cycle", "3"});
  args.declare({"--max-time", "S", "wall-time budget per cycle in s", "none"});
  args.declare(
      {"--mass-error", "F", "the plant's masses and inertias are (1 + F) times the model's", "0"});
  args.declare(
      {"--noise", "SIGMA", "standard deviation of Gaussian noise on every applied input", "0"});
  args.declare({"--seed", "N", "seed of the noise", "1"});
  args.declare(
      {"--push", "F[,F..]", "an extra input, one value or one per control, for one cycle", ""});
  args.declare({"--push-time", "S", "when the push acts", "none"});
  args.declare({"--regularization", "R",
                "restart (every cycle from --reg-init) or carry (from where the last cycle "
                "ended); default per problem: satellite carry, others restart",
                ""});
  args.declare({"--out", "DIR", "write summary.json and closed_loop.csv here", ""});
  declareRunFlags(args, "mpc");
}

std::string mpcUsage() {
  ArgParser args;
  declareMpcFlags(args);
  return R"(usage: jetddp mpc [flags]

Closed-loop simulation: at every control step, re-solve the problem from the measured state,
warm-started from the last solution and within a budget, apply the first control to a plant
that may differ from the model, integrate, repeat. Problems: )" +
         problemsWithMpc() + R"(.

)" + args.help() +
         R"(
With --out DIR: summary.json and closed_loop.csv (scripts/plot_run.py DIR draws them).
Exit code: 0 goal reached, 3 missed, 2 bad usage, 1 other errors.
)";
}

MpcRun closedLoopRun(const ProblemEntry& entry, const ArgParser& args, RunSettings* used) {
  for (const char* flag : {"--T", "--init"})
    if (args.has(flag))
      throw UsageError(std::string(flag) +
                       " does not apply to mpc (the horizon is --horizon; "
                       "each cycle starts from the last solution)");
  if (!entry.mpc)
    throw UsageError("mpc: --problem " + entry.name + " has no closed loop (choose one of " +
                     problemsWithMpc() + ")");
  RunSettings settings = readRunSettings(args, entry);
  if (!settings.groups.empty())
    throw UsageError("--groups does not apply to mpc (its problems are built per cycle)");
  if (settings.solver.isNlopt())
    throw UsageError("mpc: --solver " + settings.solver.name + " is not a DDP-family solver");
  MpcSettings m;
  m.horizon = args.integer("--horizon", entry.mpc_horizon, 2, entry.max_knots);
  settings.knots = m.horizon;
  // At most 1e4 s: a million control cycles of the cart-pole (dt 0.01 s), minutes of work.
  m.duration = args.number("--duration", entry.mpc_duration, {0.0, 1e4, true});
  // Cycles are counted before any is run: --dt 1e-6 with --duration 1e4 would ask for 1e10.
  const double cycles = std::round(m.duration / settings.dt);
  if (cycles > kMaxMpcCycles)
    throw UsageError(concat("--duration ", m.duration, " / --dt ", settings.dt, " = ",
                            static_cast<long long>(std::min(cycles, 1e18)),
                            " control cycles, more than the ",
                            static_cast<long long>(kMaxMpcCycles), " an mpc run may have"));
  m.iterations = args.integer("--iterations", m.iterations, 1, 100000);
  m.max_time = args.number("--max-time", m.max_time, {0.0, HUGE_VAL, true});
  m.mass_error = args.number("--mass-error", 0.0, {-1.0, 100.0, true});
  m.noise = args.number("--noise", 0.0, nonNegative());
  m.seed = static_cast<unsigned long long>(args.integer("--seed", 1, 0, INT_MAX));
  m.push = args.numbers("--push", {});
  m.push_time = args.number("--push-time", m.push.empty() ? -1.0 : 0.0, nonNegative());
  const std::string reg =
      args.value("--regularization", entry.mpc_carry_regularization ? "carry" : "restart");
  if (reg != "carry" && reg != "restart")
    throw UsageError("--regularization: expected restart or carry, got '" + reg + "'");
  m.carry_regularization = reg == "carry";
  MpcRun run = entry.mpc(args, settings, m);
  if (used != nullptr) *used = std::move(settings);
  return run;
}

std::vector<OutputFile> closedLoopFiles(const std::filesystem::path& dir, const MpcRun& run) {
  std::vector<OutputFile> files = {{dir / "closed_loop.csv", run.closed_loop_csv}};
  if (!run.scene_json.empty()) files.push_back({dir / "scene.json", run.scene_json});
  files.push_back({dir / "summary.json", run.summary_json});
  return files;
}

int runMpcCommand(int argc, const char* const* argv, int first) {
  return runCommand("mpc", declareMpcFlags, mpcUsage, argc, argv, first,
                    [&](const ArgParser& args) {
                      RunSettings settings;
                      const MpcRun run = closedLoopRun(chosenProblem(args), args, &settings);
                      if (!settings.out.empty())
                        writeFilesTogether(closedLoopFiles(makeOutputDirectory(settings.out), run));
                      std::cout << (settings.json ? run.summary_json : run.summary_text);
                      return run.goal_reached ? 0 : 3;
                    });
}

}  // namespace jetddp
