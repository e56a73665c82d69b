// Turns a typed problem into the program's type-erased PreparedProblem: bounds from the
// flags applied, any solver by name (DDP family or NLopt), the summary of every solve.
// Included only by the problem files in app/problems/, so each model's solvers are compiled
// once, in its own translation unit.
//
//   return preparedProblem(makeCartPoleSwingUp(s), cartPoleGoal(), settings, NoExtras{});
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/problem_registry.hpp"
#include "app/run_settings.hpp"
#include "app/scoped_interrupt.hpp"
#include "costs/group_lasso_cost.hpp"
#include "io/solver_options_json.hpp"
#include "io/summarize.hpp"
#include "io/trajectory_csv.hpp"
#include "models/integrators.hpp"
#include "solvers/augmented_lagrangian.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/nlopt_shooting.hpp"
#include "solvers/warm_start.hpp"
#include "view/scene.hpp"

namespace jetddp {

// The solve's callback, stopping the solve too once SIGINT / SIGTERM / SIGHUP came
// (app/scoped_interrupt.hpp); the solve then throws Interrupted.
inline IterationCallback stopOnSignal(const IterationCallback& callback) {
  return [callback](const IterationRecord& record) {
    return ScopedInterrupt::pending() == 0 && (!callback || callback(record));
  };
}

// Problem-specific summary fields (the satellite's impulses, Valkyrie's moving joints).
struct SummaryExtras {
  std::vector<std::pair<std::string, std::vector<double>>> numbers;     // name, values
  std::vector<std::pair<std::string, std::vector<std::string>>> names;  // name, strings
  // The task's own measure when it is not the final state error (Valkyrie: the palm's
  // distance from its target), judged against RunSettings::task_tolerance; empty: none.
  std::string task_measure;
  double task_error = 0.0;  // its value at the solution
};

// The problem's scene (view/scene.hpp), checked against its sizes, on every run it solves:
// run folders get their scene.json from ProblemRun::scene_json.
template <class Problem>
PreparedProblem withScene(PreparedProblem prepared, const Scene& scene) {
  scene.validate(Problem::NX, Problem::NU);
  auto json = std::make_shared<const std::string>(sceneJson(scene));
  prepared.scene_json = *json;
  auto solve = std::move(prepared.solve);
  prepared.solve = [solve, json](const SolverChoice& solver, const std::vector<double>& start,
                                 const IterationCallback& callback) {
    ProblemRun run = solve(solver, start, callback);
    run.scene_json = *json;
    return run;
  };
  return prepared;
}

// A problem's upper control bounds as an array (the scenes' plume and arrow scales).
template <class Problem>
std::array<double, Problem::NU> upperBounds(const Problem& problem) {
  std::array<double, Problem::NU> out{};
  for (int i = 0; i < Problem::NU; ++i)
    out[static_cast<std::size_t>(i)] = problem.has_bounds ? problem.upper[i] : INFINITY;
  return out;
}

// --umin/--umax: one value for every control or one per control.
template <class Control>
Control boundsFrom(const std::vector<double>& v, const char* flag) {
  constexpr int NU = Control::RowsAtCompileTime;
  if (v.size() != 1 && v.size() != static_cast<std::size_t>(NU))
    throw UsageError(concat(flag, " needs ", perControlCount(NU), ", got ", v.size()));
  Control out;
  for (int i = 0; i < NU; ++i) out[i] = v.size() == 1 ? v[0] : v[i];
  return out;
}

namespace detail {
template <class Settings, class = void>
struct HasIntegratorChoice : std::false_type {};
template <class Settings>
struct HasIntegratorChoice<Settings, std::void_t<decltype(std::declval<Settings&>().integrator)>>
    : std::true_type {};
}  // namespace detail

// The defaults that a problem's settings struct (control, knots, dt and, where the problem
// has a choice, an Integrator) gives; `fixed_integrator` is the scheme of the others.
template <class Settings>
ProblemDefaults defaultsOf(const Settings& s, const SolverOptions& options,
                           std::vector<double> umin, std::vector<double> umax,
                           Integrator fixed_integrator = Integrator::ExplicitEuler) {
  ProblemDefaults d;
  d.options = options;
  d.control = s.control;
  d.knots = s.knots;
  d.dt = s.dt;
  if constexpr (detail::HasIntegratorChoice<Settings>::value) {
    d.integrator = s.integrator;
  } else {
    d.integrator = fixed_integrator;
  }
  d.umin = std::move(umin);
  d.umax = std::move(umax);
  return d;
}

// The run's control loss, horizon and (where the problem has a choice) integrator, written
// into a problem's settings struct.
template <class Settings>
void takeRunSettings(Settings& s, const RunSettings& run) {
  s.control = run.control;
  s.knots = run.knots;
  s.dt = run.dt;
  if constexpr (detail::HasIntegratorChoice<Settings>::value) s.integrator = run.integrator;
}

// --umin/--umax applied to a problem (kept where not given).
template <class Problem>
void applyBounds(Problem& problem, const RunSettings& s) {
  using Control = typename Problem::Control;
  if (s.umin.empty() && s.umax.empty()) return;
  const Control lo = s.umin.empty() ? problem.lower : boundsFrom<Control>(s.umin, "--umin");
  const Control hi = s.umax.empty() ? problem.upper : boundsFrom<Control>(s.umax, "--umax");
  problem.setControlBounds(lo, hi);
}

// --groups: the group lasso over named controls, added to the problem's running costs.
template <class Problem>
void addGroupLasso(Problem& problem, const RunSettings& s) {
  if (s.groups.empty()) return;
  const std::vector<std::string> names = controlNamesOf(problem.model);
  std::vector<std::vector<int>> groups;
  for (const std::string& text : splitList(s.groups)) {
    std::vector<int> members;
    std::stringstream ss(text);
    for (std::string name; std::getline(ss, name, '+');) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw UsageError("--groups: no control named '" + name + "' (controls: " + known + ")");
      }
      members.push_back(static_cast<int>(it - names.begin()));
    }
    if (members.empty()) throw UsageError("--groups: an empty group in '" + s.groups + "'");
    groups.push_back(members);
  }
  if (s.group_lambda.size() != 1 && s.group_lambda.size() != groups.size())
    throw UsageError(concat("--group-lambda: expected 1 or ", groups.size(), " values, got ",
                            s.group_lambda.size()));
  try {
    problem.running.push_back(
        std::make_shared<GroupLassoCost<Problem::NX, Problem::NDX, Problem::NU>>(groups,
                                                                                 s.group_lambda));
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("--groups: ") + e.what());
  }
}

// `extras(problem, trajectory)` adds problem-specific fields; `guess` is the initial control
// sequence when the caller gives none (empty: zeros).
template <class Problem, class Extras>
PreparedProblem preparedProblem(Problem problem, const typename Problem::State& goal,
                                const RunSettings& s, Extras extras,
                                std::vector<typename Problem::Control> guess = {}) {
  using Model = typename Problem::Model;
  constexpr int NU = Problem::NU;
  applyBounds(problem, s);
  addGroupLasso(problem, s);
  problem.validate();
  auto shared = std::make_shared<const Problem>(std::move(problem));
  PreparedProblem prepared;
  prepared.solve = [shared, goal, s, extras, guess](const SolverChoice& solver,
                                                    const std::vector<double>& start,
                                                    const IterationCallback& callback) {
    const Problem& p = *shared;
    Trajectory<Problem::NX, NU> initial(p.knots);
    const std::size_t controls = initial.U.size();
    require(start.empty() || start.size() == controls * NU, "initial controls: got ", start.size(),
            " values, expected ", controls * NU);
    // --init: the states of hold, interpolate and a file are kept by FDDP and BoxFDDP.
    bool use_states = false, use_states_from_file = false;
    if (!start.empty()) {
      for (std::size_t t = 0; t < controls; ++t)
        for (int i = 0; i < NU; ++i) initial.U[t][i] = start[t * NU + i];
    } else if (s.init.kind == InitChoice::Rollout) {
      if (guess.size() == controls) initial.U = guess;
    } else if (s.init.kind != InitChoice::File) {
      initial = s.init.kind == InitChoice::Hold ? holdGuess(p) : interpolatedGuess(p, goal);
      if (guess.size() == controls) initial.U = guess;
      use_states = true;
    } else {
      initial = readTrajectoryCsv<Problem::NX, NU>(s.init.file, p.knots, stateNamesOf(p.model),
                                                   controlNamesOf(p.model));
      use_states = true;
      use_states_from_file = true;
    }
    ProblemRun run;
    auto trajectory = std::make_shared<Trajectory<Problem::NX, NU>>();
    std::string options_json;  // what the solve ran with, for summary.json
    if (!solver.isNlopt()) {
      // A warm start (grid --warm-start, --init FILE) already lies in a basin: no smoothing.
      SolverOptions options =
          !start.empty() || use_states_from_file ? warmStartOptions(p, s.options) : s.options;
      options.kind = solver.kind;
      const auto take = [&](auto& ddp) {
        ddp.setCallback(stopOnSignal(callback));
        run.result = ddp.solve(initial, use_states);
        throwIfInterrupted();
        *trajectory = ddp.solution();
        for (int t = 0; t + 1 < p.knots; ++t) {
          // Row-major, as numpy reads it.
          const auto& K = ddp.feedbackGain(t);
          for (int i = 0; i < K.rows(); ++i)
            for (int j = 0; j < K.cols(); ++j) run.gains.push_back(K(i, j));
        }
      };
      if (p.hasConstraints()) {
        options_json = solverOptionsJson(options, s.constraints);
        AugmentedLagrangianSolver<Model> al(p, options, s.constraints);
        take(al);
      } else {
        options_json = solverOptionsJson(options);
        DdpSolver<Model> ddp(p, options);
        take(ddp);
      }
    } else {
      NloptOptions options = s.nlopt;
      options.algorithm = solver.nlopt_algorithm;
      options.constraint_tolerance = s.constraints.constraint_tolerance;
      options_json = solverOptionsJson(options);
      NloptShootingSolver<Model> nlopt(p, options);
      nlopt.setCallback(stopOnSignal(callback));
      run.result = nlopt.solve(initial);
      throwIfInterrupted();
      *trajectory = nlopt.solution();
    }
    RunLabels labels;
    labels.solver_options_json = std::move(options_json);
    labels.task_tolerance = s.task_tolerance;
    if (p.hasConstraints()) labels.constraint_tolerance = s.constraints.constraint_tolerance;
    labels.problem = s.problem;
    labels.solver = solver.name;
    labels.integrator = s.integrator_label.empty() ? to_string(s.integrator) : s.integrator_label;
    labels.zero_tolerance = s.zero_tol;
    labels.clamp = s.options.clamp_controls;
    run.summary = summarize(p, run.result, *trajectory, goal, labels);
    run.summary.init = start.empty() ? s.init.name() : "warm-start";
    SummaryExtras more = extras(p, *trajectory);
    run.summary.extras = std::move(more.numbers);
    run.summary.name_extras = std::move(more.names);
    if (!more.task_measure.empty()) {
      run.summary.task_measure = more.task_measure;
      run.summary.task_error = more.task_error;
    }
    run.nx = Problem::NX;
    run.ndx = Problem::NDX;
    run.nu = NU;
    for (const auto& x : trajectory->X)
      run.states.insert(run.states.end(), x.data(), x.data() + Problem::NX);
    for (const auto& u : trajectory->U)
      run.controls.insert(run.controls.end(), u.data(), u.data() + NU);
    run.trajectory_csv = [shared, trajectory] {
      return trajectoryCsv(*trajectory, shared->dt, stateNamesOf(shared->model),
                           controlNamesOf(shared->model));
    };
    return run;
  };
  return prepared;
}

// No problem-specific fields.
struct NoExtras {
  // None.
  template <class Problem, class Traj>
  SummaryExtras operator()(const Problem&, const Traj&) const {
    return {};
  }
};

}  // namespace jetddp
