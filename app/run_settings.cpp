#include "app/run_settings.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "losses/elementwise_loss.hpp"
#include "models/integrators.hpp"
#include "solvers/solver_option_fields.hpp"

namespace jetddp {

namespace {

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string joined(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + format(x);
  return out;
}

// "1000; satellite=200, valkyrie=500": the most common value of the problems' defaults, then
// the problems that differ.
std::string perProblem(const std::vector<ProblemEntry>& entries,
                       const std::function<std::string(const ProblemEntry&)>& value) {
  std::map<std::string, std::vector<std::string>> by_value;
  for (const ProblemEntry& e : entries) by_value[value(e)].push_back(e.name);
  if (by_value.empty()) return "";
  auto common = by_value.begin();
  for (auto it = by_value.begin(); it != by_value.end(); ++it)
    if (it->second.size() > common->second.size()) common = it;
  std::string out = common->first;
  std::string others;
  for (const ProblemEntry& e : entries) {
    const std::string v = value(e);
    if (v != common->first) others += (others.empty() ? "" : ", ") + e.name + "=" + v;
  }
  return others.empty() ? out : out + "; " + others;
}

std::string defaultOf(const std::vector<ProblemEntry>& entries,
                      const std::function<std::string(const ProblemDefaults&)>& field) {
  return perProblem(entries,
                    [&](const ProblemEntry& e) { return field(e.defaults(e.default_loss)); });
}

std::string lambdaHelp(const std::vector<ProblemEntry>& entries) {
  return perProblem(entries, [](const ProblemEntry& e) {
    std::string out;
    for (LossKind loss : LossKind::all())
      out += (out.empty() ? "" : " ") + to_string(loss) + "=" +
             joined(e.defaults(loss).control.lambdaOrDefault());
    return "(" + out + ")";
  });
}

// The paper's cart-pole when it is registered (the program), else the first problem (a
// user's own program over its own problems: app/problem_from_factory.hpp).
std::string defaultProblemName() {
  const std::vector<ProblemEntry>& all = problemRegistry();
  const bool cartpole = std::any_of(all.begin(), all.end(),
                                    [](const ProblemEntry& e) { return e.name == "cartpole"; });
  return cartpole || all.empty() ? "cartpole" : all.front().name;
}

std::string problemHelp() {
  std::string out;
  for (const ProblemEntry& e : problemRegistry())
    out += (out.empty() ? "" : "; ") + e.name + ": " + e.description;
  return out;
}

// A bounds flag: numbers, -inf / inf for no bound, never NaN.
std::vector<double> boundsFlag(const ArgParser& args, const std::string& flag,
                               const std::vector<double>& fallback) {
  if (!args.has(flag)) return fallback;
  std::vector<double> out;
  for (const std::string& item : splitList(args.value(flag, ""))) {
    const double v = parseNumber(item, flag);
    if (std::isnan(v)) throw UsageError(flag + ": 'nan' is not a bound (inf: none)");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(flag + ": needs at least one number");
  return out;
}

bool isProblemFlag(const std::string& flag, const ProblemEntry& entry) {
  return std::any_of(entry.flags.begin(), entry.flags.end(),
                     [&](const FlagSpec& f) { return f.name == flag; });
}

}  // namespace

void declareRunFlags(ArgParser& args, const std::string& command, const ProblemEntry* only) {
  // The defaults and problem flags of every problem, or of `only`.
  const std::vector<ProblemEntry> one =
      only ? std::vector<ProblemEntry>{*only} : std::vector<ProblemEntry>{};
  const std::vector<ProblemEntry>& entries = only ? one : problemRegistry();
  args.declare({"--problem", "P", only ? only->name + ": " + only->description : problemHelp(),
                only ? only->name : defaultProblemName()});
  if (command != "compare")
    args.declare(
        {"--solver", "S",
         "ddp | ilqr | fddp | boxddp | boxfddp | lbfgs | nlopt:<ALGORITHM> (any "
         "gradient-based NLopt algorithm, e.g. nlopt:LD_MMA)",
         defaultOf(entries, [](const ProblemDefaults& d) { return to_string(d.options.kind); })});
  args.declare(
      {"--solver-options", "NAME=V[,..]",
       "any SolverOptions field by name, after the flags above (" + solverOptionNames() + ")", ""});
  args.declare(
      {"--loss", "L",
       "control loss: " + lossNames(" | ") + " (l1l2: the elastic net lambda |u| + lambda2 u^2)",
       perProblem(entries, [](const ProblemEntry& e) { return to_string(e.default_loss); })});
  args.declare(
      {"--beta", "B[,B..]", "loss shape, one value or one per control",
       defaultOf(entries, [](const ProblemDefaults& d) { return joined(d.control.beta); })});
  args.declare({"--lambda", "L[,L..]",
                "loss weight, one value or one per control; default per "
                "problem and loss: " +
                    lambdaHelp(entries),
                ""});
  args.declare({"--lambda2", "L[,L..]",
                "the elastic net's quadratic weight (--loss l1l2 only), one value or one per "
                "control",
                format(kDefaultLambda2)});
  args.declare(
      {"--hessian-floor", "H", "smallest loss curvature in Q_uu", format(kDefaultHessianFloor)});
  args.declare({"--curvature", "C",
                "loss curvature in Q_uu: exact (the paper) or secant (l'(u)/u outside beta: "
                "fewer backtracking steps)",
                "exact"});
  args.declare({"--loss-model", "M",
                "how the DDP family models an l1, smoothl1 or huber loss: exact (kept exact in "
                "the backward-pass subproblem: exact zeros), taylor (its floored second-order "
                "model, as in the paper) or auto (exact for l1 only)",
                "auto"});
  args.declare({"--T", "N", "number of knots", defaultOf(entries, [](const ProblemDefaults& d) {
                  return std::to_string(d.knots);
                })});
  args.declare({"--dt", "DT", "time step in s",
                defaultOf(entries, [](const ProblemDefaults& d) { return format(d.dt); })});
  args.declare(
      {"--integrator", "I", "euler | semi-implicit-euler | rk4 (fixed for the rigid bodies)",
       defaultOf(entries, [](const ProblemDefaults& d) { return to_string(d.integrator); })});
  args.declare({"--umin", "U[,U..]", "lower control bounds, one value or one per control",
                defaultOf(entries, [](const ProblemDefaults& d) { return joined(d.umin); })});
  args.declare(
      {"--umax", "U[,U..]",
       "upper control bounds; the box solvers and lbfgs enforce them, the others with --clamp",
       defaultOf(entries, [](const ProblemDefaults& d) { return joined(d.umax); })});
  args.declare({"--max-iter", "N", "iteration limit (NLopt: 5 evaluations per iteration)",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return std::to_string(d.options.max_iterations);
                })});
  args.declare({"--gradient-tol", "G",
                "stop when the expected improvement < G; NLopt: projected gradient needed to "
                "call a stop converged",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return format(d.options.gradient_tolerance);
                })});
  args.declare({"--cost-tol", "C", "stop when an accepted step changes J by < C max(1, |J|)",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return format(d.options.cost_tolerance);
                })});
  args.declare({"--stationarity-tol", "S",
                "a stop is converged only when the projected gradient of J(u) has fallen to S "
                "times its value at the initial controls (DDP family), stalled otherwise",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return format(d.options.stationarity_tolerance);
                })});
  args.declare({"--threads", "N",
                "threads that compute the knots of each iteration (0: the cores available; the "
                "result is the same for every N, bitwise; grid: the cores / --jobs)",
                "0"});
  args.declare(
      {"--reg-init", "R", "initial regularisation",
       defaultOf(entries, [](const ProblemDefaults& d) { return format(d.options.reg_init); })});
  args.declare({"--smoothing-stages", "N",
                "smoothing continuation: solve up to N versions with the sparse loss smoothed "
                "(widths a sixth of the control range times RHO^k) before the problem itself "
                "(0: off; never from --init FILE or grid --warm-start)",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return std::to_string(d.options.smoothing_stages);
                })});
  args.declare({"--smoothing-ratio", "RHO", "width ratio of successive smoothing stages, in (0, 1)",
                format(SolverOptions{}.smoothing_ratio)});
  args.declare({"--smoothing-tol", "C",
                "a smoothing stage ends when a step changes its cost by less than C (relative)",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return format(d.options.smoothing_tolerance);
                })});
  args.declare({"--smoothing-always", "",
                "the smoothing continuation also where a running task cost curves the state at "
                "the start (a tracking cost; skipped there by default)",
                ""});
  args.declare({"--smoothing-iter", "N", "iterations per smoothing stage at most",
                defaultOf(entries, [](const ProblemDefaults& d) {
                  return std::to_string(d.options.smoothing_stage_iterations);
                })});
  args.declare({"--nlopt-ftol", "F", "NLopt's relative function tolerance",
                format(NloptOptions{}.ftol_rel)});
  args.declare({"--lbfgs-memory", "M", "L-BFGS correction pairs (NLopt)",
                std::to_string(NloptOptions{}.lbfgs_memory)});
  args.declare({"--init", "G",
                "initial guess: rollout (the problem's controls rolled out from x0), hold (x0 at "
                "every knot), interpolate (x0 to the goal on the manifold) or FILE (a "
                "trajectory.csv of an earlier --out); fddp and boxfddp keep the guess's states "
                "and close the gaps, the single-shooting solvers roll out its controls",
                "rollout"});
  args.declare({"--groups", "A+B,C+D",
                "add a group lasso sum_g lambda_g ||u_g|| over these named groups of controls "
                "('+' within a group), kept exact by the DDP family: whole groups switch off at "
                "a knot",
                ""});
  args.declare(
      {"--group-lambda", "W[,W..]", "the group lasso's weights, one or one per group", "1"});
  args.declare({"--clamp", "", "clamp controls to their limits in the forward pass", ""});
  args.declare({"--zero-tol", "TOL", "tolerance of zero_controls_tol", "0.01"});
  args.declare(
      {"--task-tolerance", "E",
       "the task counts as reached when its error is at most E (the final state's "
       "distance from the goal, unless the problem measures its task otherwise)",
       perProblem(entries, [](const ProblemEntry& e) { return format(e.task_tolerance); })});
  args.declare({"--constraint-tol", "E",
                "a problem with constraints (--track-limit, --terminal-equality, ...) converges "
                "only with their violation (infinity norm of |h| and max(0, g)) at most E",
                "1e-06"});
  args.declare({"--max-outer-iter", "N",
                "outer iterations of the augmented Lagrangian (each a warm-started inner solve) "
                "for a problem with constraints",
                "30"});
  args.declare({"--penalty-init", "RHO",
                "the augmented Lagrangian's first penalty on every constraint (raised tenfold "
                "while a violation falls less than fourfold)",
                "1"});
  args.declare({"--out", "DIR", "output directory", ""});
  args.declare({"--json", "", "the summary as JSON on stdout", ""});
  args.declare({"--verbose", "", "one line per iteration on stderr (DDP family)", ""});
  args.declare({"--help", "", "this text", ""});
  if (only) {
    for (const FlagSpec& f : only->flags) args.declare(f);
    return;
  }
  // Problem flags: the same name may serve several problems (--target, --urdf).
  std::map<std::string, std::pair<FlagSpec, std::string>> problem_flags;
  std::vector<std::string> order;
  for (const ProblemEntry& e : entries)
    for (const FlagSpec& f : e.flags) {
      auto [it, fresh] = problem_flags.try_emplace(f.name, f, std::string());
      if (fresh) order.push_back(f.name);
      it->second.second += (it->second.second.empty() ? "" : "; ") + e.name + ": " + f.help +
                           (f.fallback.empty() ? "" : " (default " + f.fallback + ")");
    }
  for (const std::string& name : order) {
    FlagSpec f = problem_flags.at(name).first;
    f.help = problem_flags.at(name).second;
    f.fallback.clear();
    args.declare(f);
  }
}

const ProblemEntry& chosenProblem(const ArgParser& args) {
  return findProblem(args.value("--problem", defaultProblemName()));
}

RunSettings readRunSettings(const ArgParser& args, const ProblemEntry& problem,
                            bool loss_from_caller) {
  // Flags of other problems are mistakes, not options to ignore.
  for (const std::string& flag : args.givenFlags()) {
    bool someones = false;
    for (const ProblemEntry& e : problemRegistry()) someones = someones || isProblemFlag(flag, e);
    if (someones && !isProblemFlag(flag, problem))
      throw UsageError(flag + " does not apply to --problem " + problem.name);
  }
  const auto parsed = [](const auto& parse, const std::string& text) {
    try {
      return parse(text);
    } catch (const InvalidInput& e) {
      throw UsageError(e.what());
    }
  };
  RunSettings s;
  s.problem = problem.name;
  const LossKind loss = loss_from_caller || !args.has("--loss")
                            ? problem.default_loss
                            : parsed(parseLossKind, args.value("--loss", ""));
  const ProblemDefaults d = problem.defaults(loss);
  s.solver = args.has("--solver") ? SolverChoice::parse(args.value("--solver", ""))
                                  : SolverChoice::of(d.options.kind);
  s.options = d.options;
  const int max_iter = args.integer("--max-iter", d.options.max_iterations, 1, kMaxIterations);
  s.options.max_iterations = max_iter;
  s.options.gradient_tolerance =
      args.number("--gradient-tol", d.options.gradient_tolerance, nonNegative());
  s.options.cost_tolerance = args.number("--cost-tol", d.options.cost_tolerance, nonNegative());
  s.options.stationarity_tolerance =
      args.number("--stationarity-tol", d.options.stationarity_tolerance, {0.0, 1.0});
  s.options.reg_init = args.number("--reg-init", d.options.reg_init, {0.0, d.options.reg_max});
  s.options.clamp_controls = args.has("--clamp");
  s.options.threads = args.integer("--threads", 0, 0, kMaxKnotThreads);
  s.threads_given = args.has("--threads");
  s.options.smoothing_stages =
      args.integer("--smoothing-stages", d.options.smoothing_stages, 0, 100);
  s.options.smoothing_ratio =
      args.number("--smoothing-ratio", d.options.smoothing_ratio, {1e-6, 1.0 - 1e-6});
  s.options.smoothing_tolerance =
      args.number("--smoothing-tol", d.options.smoothing_tolerance, {0.0, 1.0});
  s.options.smoothing_stage_iterations =
      args.integer("--smoothing-iter", d.options.smoothing_stage_iterations, 1, kMaxIterations);
  s.options.smoothing_always = d.options.smoothing_always || args.has("--smoothing-always");
  if (args.has("--verbose")) s.options.log = &std::cerr;
  // NLopt counts objective evaluations, several per quasi-Newton iteration (64-bit: no
  // overflow for large limits).
  s.nlopt.max_evaluations = static_cast<int>(std::min<long long>(5LL * max_iter, INT_MAX));
  s.nlopt.gradient_tolerance = s.options.gradient_tolerance;
  s.nlopt.ftol_rel = args.number("--nlopt-ftol", s.nlopt.ftol_rel, {0.0, 1.0});
  s.nlopt.lbfgs_memory = args.integer("--lbfgs-memory", s.nlopt.lbfgs_memory, 1, 1000);
  s.control = d.control;
  s.control.loss = loss;
  if (!loss_from_caller) {
    s.control.beta = args.numbers("--beta", s.control.beta, positive());
    s.control.lambda = args.numbers("--lambda", s.control.lambdaOrDefault(), nonNegative());
  }
  if (args.has("--lambda2") && !loss.takesLambda2() && !loss_from_caller)
    throw UsageError("--lambda2 applies to --loss l1l2 only, not " + to_string(loss));
  if (loss.takesLambda2() || loss_from_caller)
    s.control.lambda2 = args.numbers("--lambda2", {kDefaultLambda2}, nonNegative());
  s.control.hessian_floor = args.number("--hessian-floor", kDefaultHessianFloor, nonNegative());
  s.control.curvature = parsed(parseCurvatureModel, args.value("--curvature", "exact"));
  s.options.loss_model = parsed(parseLossModel, args.value("--loss-model", "auto"));
  s.knots = args.integer("--T", d.knots, 2, problem.max_knots);
  s.dt = args.number("--dt", d.dt, positive());
  if (args.has("--integrator") && !problem.integrator_choice)
    throw UsageError("--integrator does not apply to --problem " + problem.name +
                     " (it integrates with " + to_string(d.integrator) + ")");
  s.integrator = args.has("--integrator") ? parsed(parseIntegrator, args.value("--integrator", ""))
                                          : d.integrator;
  s.integrator_label = problem.integrator_label;
  s.zero_tol = args.number("--zero-tol", 1e-2, nonNegative());
  s.task_tolerance = args.number("--task-tolerance", problem.task_tolerance, nonNegative());
  s.constraints.constraint_tolerance =
      args.number("--constraint-tol", s.constraints.constraint_tolerance, positive());
  s.constraints.penalty_initial =
      args.number("--penalty-init", s.constraints.penalty_initial, positive());
  s.constraints.max_outer_iterations =
      args.integer("--max-outer-iter", s.constraints.max_outer_iterations, 1, 100000);
  s.groups = args.value("--groups", "");
  if (args.has("--groups") && s.groups.empty())
    throw UsageError("--groups needs at least one group");
  if (args.has("--group-lambda") && s.groups.empty())
    throw UsageError("--group-lambda applies with --groups only");
  s.group_lambda = args.numbers("--group-lambda", {1.0}, nonNegative());
  s.json = args.has("--json");
  s.out = args.value("--out", "");
  s.init = InitChoice::parse(args.value("--init", "rollout"));
  s.umin = boundsFlag(args, "--umin", d.umin);
  s.umax = boundsFlag(args, "--umax", d.umax);
  const std::size_t n = std::max(s.umin.size(), s.umax.size());
  for (std::size_t i = 0;
       i < n && (s.umin.size() == 1 || s.umax.size() == 1 || s.umin.size() == s.umax.size()); ++i) {
    const double lo = s.umin[std::min(i, s.umin.size() - 1)];
    const double hi = s.umax[std::min(i, s.umax.size() - 1)];
    if (lo > hi)
      throw UsageError(concat("--umin ", lo, " is above --umax ", hi, " for control ", i));
  }
  // Last: any SolverOptions field by name, over the flags above.
  s.solver_options = args.value("--solver-options", "");
  parsed(
      [&](const std::string& text) {
        setSolverOptions(s.options, text);
        return 0;
      },
      s.solver_options);
  try {
    s.options.validate();
  } catch (const InvalidInput& e) {
    if (s.solver_options.empty()) throw;
    throw UsageError(concat("--solver-options: ", e.what()));
  }
  s.nlopt.validate();
  return s;
}

}  // namespace jetddp
