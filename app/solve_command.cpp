#include "app/solve_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/arg_parser.hpp"
#include "app/summary.hpp"
#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/double_integrator_reach.hpp"
#include "problems/pendulum_swingup.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

const char* solveUsage() {
  return R"(usage: jetddp solve [flags]

Solves a reference optimal control problem with a sparsity-inducing control loss.
With no flags: the cart-pole swing-up of the spec (200 knots, dt 0.01 s, |u| <= 30 N) with
BoxFDDP, Huber loss beta 1e-3, lambda 25.

  --problem P        cartpole | pendulum | double-integrator      (default cartpole)
  --solver S         ddp | ilqr | fddp | boxddp | boxfddp         (default boxfddp)
  --loss L           l2 | l1 | smoothl1 | huber | pseudohuber     (default huber)
  --beta B[,B..]     loss shape, one value or one per control     (default 1e-3)
  --lambda L[,L..]   loss weight; default per loss: huber 25, pseudohuber 25,
                     smoothl1 0.023, l1 0.025, l2 1e-3
  --hessian-floor H  smallest loss curvature in Q_uu              (default 1e-6)
  --curvature C      loss curvature in Q_uu: exact (the paper) or secant (l'(u)/u
                     outside beta: fewer backtracking steps)     (default exact)
  --T N              number of knots                              (default per problem)
  --dt DT            time step in s                               (default per problem)
  --integrator I     euler | semi-implicit-euler | rk4            (default per problem)
  --max-iter N       iteration limit                              (default 1000)
  --gradient-tol G   stop when the expected improvement < G       (default 1e-5)
  --cost-tol C       stop when an accepted step changes J by < C*max(1,|J|) (default 1e-6)
  --reg-init R       initial regularisation                       (default 0.1)
  --umin U[,U..]     lower control bounds, one or one per control (default per problem)
  --umax U[,U..]     upper control bounds (cart-pole +-30 N, pendulum +-5, double
                     integrator +-2); the box solvers enforce them, fddp with --clamp
  --clamp            clamp controls to their limits in the forward pass
  --zero-tol TOL     tolerance of zero_controls_tol               (default 1e-2)
  --out DIR          write summary.json, trajectory.csv, iterations.csv into DIR
  --json             print the summary as JSON on stdout
  --verbose          print one line per iteration on stderr
  --help             this text

Exit code: 0 converged, 3 stopped without converging, 2 bad usage, 1 other errors.
)";
}

namespace {

struct CommonSettings {
  std::string problem;
  SolverOptions options;
  ControlLossSettings control;
  double zero_tol = 1e-2;
  bool json = false;
  std::string out;
  std::vector<double> umin, umax;  // empty: the problem's own bounds
};

// Replaces the problem's bounds by --umin/--umax where given.
template <class Problem>
Problem withBounds(Problem problem, const CommonSettings& c) {
  auto expand = [](const std::vector<double>& v, const char* flag,
                   const typename Problem::Control& fallback) {
    if (v.empty()) return fallback;
    if (v.size() != 1 && v.size() != static_cast<std::size_t>(Problem::NU))
      throw UsageError(concat(flag, " needs ", perControlCount(Problem::NU), ", got ", v.size()));
    typename Problem::Control out;
    for (int i = 0; i < Problem::NU; ++i) out[i] = v.size() == 1 ? v[0] : v[i];
    return out;
  };
  if (!c.umin.empty() || !c.umax.empty())
    problem.setControlBounds(expand(c.umin, "--umin", problem.lower),
                             expand(c.umax, "--umax", problem.upper));
  return problem;
}

template <class Problem>
SolveSummary solveAndSummarize(const Problem& original, const typename Problem::State& goal,
                               const CommonSettings& c, const std::string& integrator) {
  using Model = typename Problem::Model;
  const Problem problem = withBounds(original, c);
  DdpSolver<Model> solver(problem, c.options);
  const SolverResult result = solver.solve();
  const auto& traj = solver.solution();
  const auto breakdown = problem.breakdown(traj);
  const auto loss = c.control.makeLoss<Problem::NU>();

  SolveSummary s;
  s.problem = c.problem;
  s.solver = to_string(c.options.kind);
  s.loss = to_string(c.control.loss);
  s.curvature = to_string(c.control.curvature);
  s.beta = c.control.beta;
  s.lambda = c.control.lambdaOrDefault();
  s.integrator = integrator;
  s.knots = problem.knots;
  s.dt = problem.dt;
  s.clamp = c.options.clamp_controls;
  s.status = to_string(result.status);
  s.message = result.message;
  s.converged = result.converged();
  s.iterations = result.iterations;
  s.cost = result.cost;
  s.task_cost = breakdown.task;
  s.control_cost = breakdown.control;
  const auto error = Problem::StateSpace::difference(goal, traj.X.back());
  s.final_state_error = error.norm();
  for (int i = 0; i < Problem::NX; ++i) {
    s.final_state.push_back(traj.X.back()[i]);
    s.goal.push_back(goal[i]);
  }
  s.zero_controls = countZeroControls(traj.U, loss.beta());
  s.zero_controls_tol = countSmallControls(traj.U, c.zero_tol);
  s.zero_tolerance = c.zero_tol;
  s.num_controls = traj.U.size() * Problem::NU;
  for (const auto& u : traj.U) {
    s.max_abs_control = std::max(s.max_abs_control, u.cwiseAbs().maxCoeff());
    if (problem.has_bounds)
      s.bounds_violation = std::max({s.bounds_violation, (problem.lower - u).maxCoeff(),
                                     (u - problem.upper).maxCoeff()});
  }
  for (int i = 0; i < Problem::NU && problem.has_bounds; ++i) {
    s.umin.push_back(problem.lower[i]);
    s.umax.push_back(problem.upper[i]);
  }
  s.solve_time_s = result.wall_time_s;
  s.time_per_iteration_s = result.iterations ? result.wall_time_s / result.iterations : 0.0;

  if (!c.out.empty()) {
    const std::filesystem::path dir(c.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    require(!ec, "cannot create output directory ", dir.string(), ": ", ec.message());
    writeFile(dir / "summary.json", summaryJson(s));
    writeFile(dir / "trajectory.csv", trajectoryCsv(traj, problem.dt));
    writeFile(dir / "iterations.csv", iterationsCsv(result.history));
  }
  return s;
}

template <class Settings>
void applyHorizon(const ArgParser& args, Settings& s) {
  s.knots = args.integer("--T", s.knots);
  s.dt = args.number("--dt", s.dt);
  if (args.has("--integrator")) s.integrator = parseIntegrator(args.value("--integrator", ""));
}

}  // namespace

int runSolveCommand(int argc, const char* const* argv, int first) {
  ArgParser args;
  for (const char* flag : {"--problem", "--solver", "--loss", "--beta", "--lambda", "--T", "--dt",
                           "--integrator", "--max-iter", "--gradient-tol", "--cost-tol",
                           "--reg-init", "--hessian-floor", "--curvature", "--zero-tol", "--out", "--umin",
                           "--umax"})
    args.declareValue(flag);
  for (const char* flag : {"--clamp", "--json", "--verbose", "--help"}) args.declareSwitch(flag);

  CommonSettings c;
  SolveSummary summary;
  try {
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << solveUsage();
      return 0;
    }
    c.problem = args.value("--problem", "cartpole");
    c.options.kind = parseSolverKind(args.value("--solver", "boxfddp"));
    c.options.max_iterations = args.integer("--max-iter", 1000);
    c.options.gradient_tolerance = args.number("--gradient-tol", 1e-5);
    c.options.cost_tolerance = args.number("--cost-tol", 1e-6);
    c.options.reg_init = args.number("--reg-init", 0.1);
    c.options.clamp_controls = args.has("--clamp");
    if (args.has("--verbose")) c.options.log = &std::cerr;
    c.control.loss = parseLossKind(args.value("--loss", "huber"));
    c.control.beta = args.numbers("--beta", {1e-3});
    c.control.lambda = args.numbers("--lambda", {});
    c.control.hessian_floor = args.number("--hessian-floor", kDefaultHessianFloor);
    c.control.curvature = parseCurvatureModel(args.value("--curvature", "exact"));
    c.zero_tol = args.number("--zero-tol", 1e-2);
    c.json = args.has("--json");
    c.out = args.value("--out", "");
    c.umin = args.numbers("--umin", {});
    c.umax = args.numbers("--umax", {});
    require(c.zero_tol >= 0.0, "--zero-tol must be >= 0, got ", c.zero_tol);

    if (c.problem == "cartpole") {
      CartPoleSwingUpSettings s;
      s.control = c.control;
      applyHorizon(args, s);
      summary = solveAndSummarize(makeCartPoleSwingUp(s), cartPoleGoal(), c, to_string(s.integrator));
    } else if (c.problem == "pendulum") {
      PendulumSwingUpSettings s;
      s.control = c.control;
      applyHorizon(args, s);
      summary = solveAndSummarize(makePendulumSwingUp(s), pendulumGoal(), c, to_string(s.integrator));
    } else if (c.problem == "double-integrator") {
      DoubleIntegratorReachSettings s;
      s.control = c.control;
      applyHorizon(args, s);
      summary = solveAndSummarize(makeDoubleIntegratorReach(s), doubleIntegratorGoal(), c,
                                  to_string(s.integrator));
    } else {
      throw UsageError("unknown problem '" + c.problem +
                       "': expected one of cartpole, pendulum, double-integrator");
    }
  } catch (const UsageError& e) {
    std::cerr << "jetddp solve: " << e.what() << " (see jetddp solve --help)\n";
    return 2;
  } catch (const InvalidInput& e) {
    // Bad values reach the library's validation: still the user's input.
    const bool io = std::string(e.what()).rfind("cannot", 0) == 0;
    std::cerr << "jetddp solve: " << e.what() << (io ? "\n" : " (see jetddp solve --help)\n");
    return io ? 1 : 2;
  }

  std::cout << (c.json ? summaryJson(summary) : summaryText(summary));
  return summary.converged ? 0 : 3;
}

}  // namespace jetddp
