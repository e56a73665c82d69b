// The built-in problems of the program, each registered once by its own file in
// app/problems/: name, description, its own flags, its recommended settings, and a factory.
//
// The commands (solve, compare, grid, path, mpc) know no problem by name: they look the entry up,
// read the settings with its defaults (app/run_settings.hpp), and call prepare() to build the
// problem; the returned PreparedProblem solves it with any solver, as often as asked. Each
// problem's file instantiates the solvers for its model once (app/run_solver.hpp), so adding
// a problem is one file (plus its line in app/CMakeLists.txt).
//
//   JETDDP_REGISTER_PROBLEM(cartPoleEntry);            // in app/problems/cartpole.cpp
//   const ProblemEntry& e = jetddp::findProblem("cartpole");
//   PreparedProblem p = e.prepare(args, settings);
//   ProblemRun run = p.solve(SolverChoice::parse("boxfddp"), {}, {});
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/mpc_settings.hpp"
#include "core/solver_status.hpp"
#include "io/run_summary.hpp"
#include "losses/loss_kind.hpp"
#include "models/integrators.hpp"
#include "problems/control_loss_settings.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

struct RunSettings;
struct SolverChoice;

// What a problem uses when a flag is not given.
struct ProblemDefaults {
  SolverOptions options;        // kind, iteration limit, tolerances, regularisation
  ControlLossSettings control;  // loss, beta, lambda (for that loss)
  int knots = 0;                // --T + 1
  double dt = 0.0;              // --dt
  Integrator integrator = Integrator::ExplicitEuler;  // --integrator
  std::vector<double> umin;                           // the control bounds (empty: none)
  std::vector<double> umax;                           // (their upper side)
};

// The outcome of one solve, with the model's types erased.
struct ProblemRun {
  SolveSummary summary;          // what the program reports
  SolverResult result;           // the solver's own result
  int nx = 0;                    // state size
  int ndx = 0;                   // its tangent size
  int nu = 0;                    // control size
  std::vector<double> states;    // X, knot-major (knots x nx values)
  std::vector<double> controls;  // U, knot-major ((knots - 1) x nu values; for warm starts)
  // The DDP family's feedback gains K_t (u = u_t + K_t (x (-) x_t)), knot-major, each
  // nu x ndx row-major; empty for NLopt.
  std::vector<double> gains;
  std::function<std::string()> trajectory_csv;  // the trajectory.csv text
  std::string scene_json;  // the model's scene (view/scene.hpp) for scene.json; empty: none
};

// Called after every iteration of a solve (DDP family) or objective evaluation (NLopt) with
// its record; returning false stops the solve (status stopped_by_callback). Empty: none.
using IterationCallback = std::function<bool(const IterationRecord&)>;

// A problem made from the flags, ready to solve (its model's types inside the function).
struct PreparedProblem {
  std::string scene_json;  // what jetddp view draws (view/scene.hpp); empty: none
  // `start`: initial controls, knot-major ((knots - 1) x nu values) or empty (the problem's
  // own initial guess).
  std::function<ProblemRun(const SolverChoice& solver, const std::vector<double>& start,
                           const IterationCallback& callback)>
      solve;
};

// A problem of the program: its name, flags, defaults and how to make and solve it.
struct ProblemEntry {
  std::string name;                         // --problem NAME
  std::string description;                  // one line, for the help
  LossKind default_loss = LossKind::Huber;  // --loss when not given
  bool integrator_choice = true;            // false: --integrator does not apply (fixed scheme)
  // What the summary names as the integrator; empty: the scheme's name (the problem's or
  // --integrator's). A model that integrates itself (app/problem_from_factory.hpp) says so.
  std::string integrator_label;
  std::vector<FlagSpec> flags;  // flags of this problem only (e.g. --urdf)
  // The largest --T: every knot holds its derivative blocks, so memory grows with T times the
  // model's size squared; the bound keeps a typo from allocating without limit.
  int max_knots = 100000;
  // The task counts as reached when its measure (the final state error, or the problem's own:
  // SummaryExtras::task_measure) is at most this (--task-tolerance overrides; NaN: not judged).
  double task_tolerance = NAN;
  std::function<ProblemDefaults(LossKind)> defaults;  // the defaults for a loss
  // The problem of the flags and settings (UsageError naming a bad flag).
  std::function<PreparedProblem(const ArgParser&, const RunSettings&)> prepare;
  // Closed-loop simulation (jetddp mpc) with the defaults below; empty: not offered.
  std::function<MpcRun(const ArgParser&, const RunSettings&, const MpcSettings&)> mpc;
  int mpc_horizon = 0;                    // default knots of the receding horizon
  double mpc_duration = 0.0;              // default simulated time, s
  bool mpc_carry_regularization = false;  // default of jetddp mpc --regularization
};

// Registration at static initialisation; the entries in name order.
void registerProblem(ProblemEntry entry);
// Every registered problem, in name order.
const std::vector<ProblemEntry>& problemRegistry();
// UsageError listing the known names when `name` is not one.
const ProblemEntry& findProblem(const std::string& name);

// Registers factory() (a function returning a ProblemEntry) at static initialisation.
#define JETDDP_REGISTER_PROBLEM(factory)                                          \
  namespace {                                                                     \
  const bool registered_##factory = (::jetddp::registerProblem(factory()), true); \
  }

}  // namespace jetddp
