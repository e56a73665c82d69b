// The flags shared by `jetddp solve` and `jetddp compare`, and the reference problems they
// build.
//
//   ArgParser args;  declareRunFlags(args);  args.parse(argc, argv, 2);
//   RunSettings s = readRunSettings(args);
//   withProblem(args, s, [&](const auto& problem, const auto& goal, const std::string& integrator) {
//     ...  // problem: a ShootingProblem of the chosen model, bounds from --umin/--umax applied
//   });
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/summary.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "problems/control_loss_settings.hpp"
#include "problems/double_integrator_reach.hpp"
#include "problems/pendulum_swingup.hpp"
#include "problems/satellite_tracking.hpp"
#include "problems/valkyrie_reach.hpp"
#include "solvers/nlopt_shooting.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

struct RunSettings {
  std::string problem = "cartpole";
  std::string solver = "boxfddp";  // a SolverKind name, "lbfgs" or "nlopt:<ALGORITHM>"
  SolverOptions options;
  NloptOptions nlopt;
  ControlLossSettings control;
  double zero_tol = 1e-2;
  bool json = false;
  std::string out;
  std::vector<double> umin, umax;  // empty: the problem's own bounds
  std::string urdf, reference;     // satellite: model and tracking reference files
  std::string srdf, group = "whole_body";  // valkyrie: joint group of the robot
  std::vector<double> target;      // valkyrie: palm target (3 values), empty: the spec's
};

void declareRunFlags(ArgParser& args);
// With `loss_from_caller`, --loss, --beta and --lambda are left to the caller (jetddp grid,
// whose values are lists and ranges).
RunSettings readRunSettings(const ArgParser& args, bool loss_from_caller = false);
// The control weight a problem uses when --lambda is not given (empty: the per-loss defaults
// of control_loss_settings.hpp).
std::vector<double> problemDefaultLambda(const std::string& problem, LossKind loss);
// The flag help shared by both commands.
const char* runFlagsHelp();

// The NLopt algorithm of a solver name ("lbfgs" -> "LD_LBFGS", "nlopt:LD_MMA" -> "LD_MMA"),
// or "" for the DDP family.
std::string nloptAlgorithmOf(const std::string& solver);
// Throws UsageError unless `solver` names a DDP-family solver or a gradient NLopt algorithm.
void checkSolverName(const std::string& solver);

// Runs a command's body and turns its errors into the program's exit codes: usage errors
// and invalid values (the library's validation of the user's input) give 2 and one line on
// stderr, unwritable output gives 1; otherwise the body's own code.
template <class Body>
int reportingErrors(const char* command, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << " (see jetddp " << command
              << " --help)\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << "\n";
    return 1;
  } catch (const InvalidInput& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << " (see jetddp " << command
              << " --help)\n";
    return 2;
  }
}

// Replaces the problem's bounds by --umin/--umax where given.
template <class Problem>
Problem withBounds(Problem problem, const RunSettings& s) {
  auto expand = [](const std::vector<double>& v, const char* flag,
                   const typename Problem::Control& fallback) {
    if (v.empty()) return fallback;
    if (v.size() != 1 && v.size() != static_cast<std::size_t>(Problem::NU))
      throw UsageError(concat(flag, " needs ", perControlCount(Problem::NU), ", got ", v.size()));
    typename Problem::Control out;
    for (int i = 0; i < Problem::NU; ++i) out[i] = v.size() == 1 ? v[0] : v[i];
    return out;
  };
  if (!s.umin.empty() || !s.umax.empty())
    problem.setControlBounds(expand(s.umin, "--umin", problem.lower),
                             expand(s.umax, "--umax", problem.upper));
  return problem;
}

template <class Settings>
void applyHorizon(const ArgParser& args, Settings& s) {
  s.knots = args.integer("--T", s.knots);
  s.dt = args.number("--dt", s.dt);
  if (args.has("--integrator")) s.integrator = parseIntegrator(args.value("--integrator", ""));
}

// Builds the problem named by --problem and calls f(problem, goal, integrator name).
template <class F>
void withProblem(const ArgParser& args, const RunSettings& run, F&& f) {
  if (run.problem == "cartpole") {
    CartPoleSwingUpSettings s;
    s.control = run.control;
    applyHorizon(args, s);
    f(withBounds(makeCartPoleSwingUp(s), run), cartPoleGoal(), to_string(s.integrator));
  } else if (run.problem == "pendulum") {
    PendulumSwingUpSettings s;
    s.control = run.control;
    applyHorizon(args, s);
    f(withBounds(makePendulumSwingUp(s), run), pendulumGoal(), to_string(s.integrator));
  } else if (run.problem == "double-integrator") {
    DoubleIntegratorReachSettings s;
    s.control = run.control;
    applyHorizon(args, s);
    f(withBounds(makeDoubleIntegratorReach(s), run), doubleIntegratorGoal(),
      to_string(s.integrator));
  } else if (run.problem == "satellite") {
    SatelliteTrackingSettings s;
    s.control = run.control;
    s.urdf = run.urdf;
    s.reference_csv = run.reference;
    s.knots = args.integer("--T", s.knots);
    s.dt = args.number("--dt", s.dt);
    if (args.has("--integrator"))
      throw UsageError("the satellite integrates with semi-implicit Euler on SE(3) only");
    std::vector<RigidBodyState> references;
    const SatelliteProblem problem = withBounds(makeSatelliteTracking(s, &references), run);
    f(problem, references.back(), "semi-implicit-euler");
  } else if (run.problem == "valkyrie") {
    TreeReachSettings s = valkyrieReachSettings(run.control.loss);
    s.control = run.control;
    s.knots = args.integer("--T", s.knots);
    s.dt = args.number("--dt", s.dt);
    if (args.has("--integrator"))
      throw UsageError("the valkyrie double integrator uses explicit Euler only");
    if (!run.target.empty()) {
      if (run.target.size() != 3)
        throw UsageError(concat("--target needs 3 values (x,y,z in m), got ", run.target.size()));
      s.target = {run.target[0], run.target[1], run.target[2]};
    }
    const std::string urdf = run.urdf.empty() ? defaultValkyrieUrdf() : run.urdf;
    if (urdf.empty())
      throw UsageError(
          "valkyrie: ../shared/reference/valkyrie/valkyrie_sim.urdf not found; pass --urdf PATH "
          "(and --srdf PATH for the joint group)");
    const ValkyrieProblem problem =
        withBounds(makeTreeReach<kValkyrieCoordinates>(loadValkyrie(urdf, run.srdf, run.group), s), run);
    f(problem, problem.x0, "euler");
  } else {
    throw UsageError("unknown problem '" + run.problem +
                     "': expected one of cartpole, pendulum, double-integrator, satellite, valkyrie");
  }
}

}  // namespace jetddp
