// The flags shared by `jetddp solve`, `compare` and `grid`, declared once with their help and
// defaults, and the settings read from them for the chosen problem.
//
// Defaults that differ per problem (iteration limit, tolerances, regularisation, loss, beta,
// lambda, horizon, bounds) come from the problem's registry entry (app/problem_registry.hpp),
// and the help lists them from there. Flags of a problem (e.g. --urdf) are rejected with
// another problem.
//
//   ArgParser args;  declareRunFlags(args);  args.parse(argc, argv, 2);
//   const ProblemEntry& problem = findProblem(args.value("--problem", "cartpole"));
//   RunSettings s = readRunSettings(args, problem);
#pragma once

#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/command_runner.hpp"
#include "app/init_choice.hpp"
#include "app/problem_registry.hpp"
#include "app/solver_choice.hpp"
#include "core/error.hpp"
#include "io/output_files.hpp"
#include "models/integrators.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/augmented_lagrangian_options.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// The largest --max-iter (and --iterations): a bound on the work, and on the memory of the
// per-iteration history, that a typo cannot exceed.
constexpr int kMaxIterations = 10000000;

// Every setting of a run, read from the flags over the problem's defaults.
struct RunSettings {
  std::string problem = "cartpole";  // --problem
  SolverChoice solver;               // --solver
  SolverOptions options;             // the DDP family's options
  NloptOptions nlopt;                // NLopt's
  // The outer loop of a problem with constraints (--constraint-tol, --max-outer-iter).
  AugmentedLagrangianOptions constraints;
  ControlLossSettings control;                        // --loss, --beta, --lambda, ...
  int knots = 0;                                      // --T + 1
  double dt = 0.0;                                    // --dt
  Integrator integrator = Integrator::ExplicitEuler;  // --integrator
  std::string integrator_label;                       // ProblemEntry::integrator_label
  std::vector<double> umin;     // the problem's bounds unless given (--umin, --umax)
  std::vector<double> umax;     // (their upper side)
  InitChoice init;              // --init
  double zero_tol = 1e-2;       // --zero-tol
  double task_tolerance = NAN;  // --task-tolerance or the problem's (ProblemEntry)
  // --groups / --group-lambda: a group lasso over named controls added to the running costs
  // ("a+b,c+d"; empty: none), one weight per group or one for all.
  std::string groups;
  std::vector<double> group_lambda;  // (the weights)
  bool threads_given = false;  // --threads was on the command line (else options.threads is 0)
  std::string solver_options;  // --solver-options NAME=VALUE,.. (solvers/solver_option_fields.hpp)
  bool json = false;           // --json: print summary.json instead of the text
  std::string out;             // --out DIR ("" : no run folder)
};

// `command` is "solve", "compare" or "grid": compare takes --solvers instead of --solver,
// grid takes axes for --loss, --beta and --lambda (declared by the command itself). The help
// gives every problem's defaults and flags, or with `only` that problem's alone.
void declareRunFlags(ArgParser& args, const std::string& command,
                     const ProblemEntry* only = nullptr);

// With `loss_from_caller`, --loss, --beta and --lambda are left to the caller (jetddp grid,
// whose values are lists and ranges).
RunSettings readRunSettings(const ArgParser& args, const ProblemEntry& problem,
                            bool loss_from_caller = false);

// The problem named by --problem (default cartpole).
const ProblemEntry& chosenProblem(const ArgParser& args);

}  // namespace jetddp
