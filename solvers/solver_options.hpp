// Settings shared by the DDP-family solvers, with their defaults and validation.
//
// Regularisation (Levenberg-Marquardt on Q_uu and V_xx): start at reg_init; multiply by
// reg_factor when the backward pass fails (Q_uu not positive definite) or the line search
// only accepts its smallest step; divide by reg_factor after a step longer than
// step_decrease_threshold; kept within [reg_min, reg_max].
// Line search: alpha = 1, 1/2, ..., (1/2)^(line_search_steps - 1). A step is accepted when
// the actual decrease is at least armijo_fraction times the model's expected decrease
// (Crocoddyl's rule; with gaps open, a cost increase up to negative_step_factor times the
// expected change is accepted to close them).
// Stopping, once feasible: when the expected improvement of the full step falls below
// gradient_tolerance, or when an accepted step changes the cost by less than
// cost_tolerance * max(1, |J|), the solve is converged if the projected gradient has fallen
// to stationarity_tolerance times its value at the initial controls (ddp_solver.hpp,
// relativeStationarity), stalled otherwise; on a sparse problem both rules wait until the
// sparsity pattern has held for settle_iterations iterations (settle_support). Else
// max_iterations, or time_limit past max_time_s.
//
//   jetddp::SolverOptions o;  o.max_iterations = 1000;  o.reg_init = 0.1;
//   o.validate();   // the solver calls it; throws InvalidInput naming the field
#pragma once

#include <cmath>
#include <optional>
#include <ostream>

#include "core/error.hpp"
#include "core/knot_parallel.hpp"
#include "solvers/loss_model.hpp"
#include "solvers/solver_kind.hpp"

namespace jetddp {

// The library's defaults, for a model no one tuned (docs/sparse_convergence.md, section 4);
// each built-in problem recommends its own (problems/*: cartPoleSwingUpSolverOptions(),
// satelliteTrackingSolverOptions(), ...), which the program uses.
struct SolverOptions {
  // A preset of the algorithm's parts (solver_kind.hpp); `variant`, when set, combines them
  // freely instead, e.g. the box subproblem with the second-order terms:
  //   o.variant = jetddp::SolverVariant{true, true, false};
  SolverKind kind = SolverKind::BoxFddp;
  std::optional<SolverVariant> variant;  // the parts combined freely (overrides kind)
  // The parts the solve runs with: `variant` when set, else the preset of `kind`.
  SolverVariant resolvedVariant() const { return variant ? *variant : presetVariant(kind); }
  int max_iterations = 1000;         // the budget of DDP iterations (smoothing stages included)
  double gradient_tolerance = 1e-5;  // stop when the model's decrease falls below this
  double cost_tolerance = 1e-6;      // ... or a step changes J by less than this times max(1, |J|)
  // Either rule above is convergence only when the stationarity measure (SolverResult::
  // stationarity: the projected gradient of J(u) relative to its value at the initial controls)
  // is at most stationarity_tolerance, or the projected gradient itself at most
  // stationarity_absolute; otherwise stalled.
  double stationarity_tolerance = 5e-2;
  double stationarity_absolute = 1e-10;  // the projected gradient's own bound (inf-norm)
  // The reference of the relative measure: the gradient at the solve's initial controls, or
  // at zero controls (projected onto the bounds: the cold start) whatever the guess. Why the
  // latter for warm starts: a guess near a solution starts with a small gradient that cannot
  // fall a further 20-fold, so the relative measure would call a stationary point stalled;
  // measured against the cold start's gradient it is judged like a cold solve's result.
  bool stationarity_from_zero_controls = false;
  double reg_init = 0.1;     // the first regularisation of Q_uu and V_xx (file header)
  double reg_min = 1e-9;     // it never falls below this ...
  double reg_max = 1e9;      // ... and a solve that needs more stops (regularization_limit)
  double reg_factor = 10.0;  // the factor it grows (after a failed step) or shrinks by
  double step_decrease_threshold = 0.5;  // a full step this good lowers the regularisation
  int line_search_steps = 10;            // step lengths tried, halving from 1
  double armijo_fraction = 0.1;          // a step is accepted when it gives this share of its model
  // A step whose model predicts an increase (closing gaps) may raise J by at most this many
  // times the prediction.
  double negative_step_factor = 2.0;
  // How a kinked control loss (L1, SmoothL1, Huber: SparseControlPart::kinkedPart) enters the
  // backward pass: kept exact in the subproblem (solvers/kinked_qp.hpp), or its Taylor model
  // (loss_model.hpp; auto: exact for L1 only).
  LossModel loss_model = LossModel::Auto;
  // With a kinked loss kept exact, each step keeps every control on the pieces of the loss
  // that touch it (a control reaches a breakpoint in one iteration and crosses it in the next;
  // step_subproblem.hpp, pieceBox). Why: the backward pass's quadratic value function is
  // exact for the loss only while no later control leaves its piece; measured on the cart-pole
  // swing-up to tight tolerances, 537 -> 343 iterations (Huber 25), 632 -> 401 (SmoothL1 0.023),
  // 5000 (the limit) -> 466 (SmoothL1 0.01) (docs/sparse_convergence.md).
  bool steps_within_pieces = true;
  // Within pieces, a control on a breakpoint that its step moves off keeps, in the forward
  // pass, to the side it moves to (step_subproblem.hpp, sideOfBreakpoint): its feedback may
  // hold it on the breakpoint but not carry it across, where the loss's slope jumps and the
  // cost leaves the model at first order. Off by default until the stop on the settled pattern
  // is reworked: measured on the cart-pole it takes 216-239 iterations instead of 232-319 but
  // stops with 92.8-99.3% of the zeros instead of 95.4-100%; Valkyrie L1 reaches its best known
  // cost (0.13% above before) (docs/sparse_convergence.md, section 5).
  bool one_sided_breakpoints = false;
  // Smoothing continuation (beyond the paper): before the problem itself, solve up to
  // smoothing_stages versions of it whose sparsity-inducing losses are smoothed
  // (SparseControlPart::smoothed) to widths W rho^k, k = 0, 1, ..., each from where the last ended
  // and stopped early: its cost changes by less than smoothing_tolerance (relative), its
  // expected improvement falls below gradient_tolerance, or after
  // smoothing_stage_iterations. W = smoothing_width, or when 0 a sixth of each control's range
  // (all controls bounded; otherwise no smoothing). Iterations count towards max_iterations.
  // Why: the swing-up's sparse optimum is a narrow valley; the smoothed losses lead into its
  // basin (docs/sparse_convergence.md). 0 stages: off.
  // On by default for every model, except where a running task cost curves the state at the
  // start (a tracking cost: solvers/smoothing_continuation.hpp says why) unless
  // smoothing_always. Measured: a user's acrobot and planar arm end 2-400x below L-BFGS with
  // it and 16-20% above without (tests/solvers/user_models_vs_lbfgs_test.cpp); the satellite,
  // a tracking problem, takes 2-3x the iterations with it for the same optimum. The stage
  // tolerance 1e-6 and budget 200: stopped at 1e-3 or after 30 iterations a stage leaves the
  // solve in the wrong basin (the planar arm 0.38 instead of 0.19).
  int smoothing_stages = 5;
  double smoothing_ratio = 0.3;          // rho: each stage's width is rho times the last's
  double smoothing_width = 0.0;          // W; 0: a sixth of each control's range
  double smoothing_tolerance = 1e-6;     // a stage ends on this relative cost change ...
  int smoothing_stage_iterations = 200;  // ... or after this many iterations
  bool smoothing_always = false;         // also on tracking problems (see above)
  // Neither stopping rule (gradient_tolerance, cost_tolerance) stops a sparse solve before its
  // sparsity pattern (each control zero, at a bound, or free: solvers/support_tracker.hpp) has
  // held for settle_iterations consecutive iterations, each changing the state of at most
  // settle_fraction of the controls (rounded down: none of the cart-pole's 199; 25 of the
  // satellite's 25200, whose off thrusters cross beta = 1 N back and forth). Why: the last
  // controls of a sparse solve reach their zero or bound at cost changes below any useful
  // tolerance, and the regularised model underestimates that decrease; stopped without it, the
  // cart-pole swing-up reported 61-92% of its optimum's zeros. The budget still applies (a
  // max_iterations stop then says the pattern was still changing).
  bool settle_support = true;
  int settle_iterations = 7;      // iterations the pattern must hold
  double settle_fraction = 1e-3;  // share of the controls that may change state in each
  // An iteration whose accepted step is shorter than settle_min_step (none taken: 0) neither
  // holds the pattern nor, unless it changes it, resets the count: a crawl of steps of
  // 1/32-1/256 moves the last controls towards their zero too slowly for 7 iterations of it to
  // change the pattern, and is not a pattern that holds. 0 (the default): every iteration
  // counts. Where the support polish runs (below) it decides instead; elsewhere (a Taylor
  // model, polish_support off) measured on the cart-pole with one_sided_breakpoints and 1/16:
  // every kinked setting stops with >= 97% of its optimum's zeros, in 225-328 iterations.
  double settle_min_step = 0.0;
  // Where a sparse solve whose kinked loss is kept exact (the last stage's kinked subproblem)
  // meets either stopping rule, up to polish_steps steps of the support polish
  // (solvers/support_polish.hpp): projected Newton over the loss's pieces for the whole
  // control trajectory at once on the linearised dynamics, each step accepted on the true
  // cost. It replaces the wait for the pattern to hold there: the pattern the polish ends on is
  // the trajectory-wide model's optimum. Why: DDP's per-knot pieces and linear feedback cut
  // the last steps to 1/32-1/256 (docs/sparse_convergence.md, section 6). Measured on the
  // cart-pole: every setting converges in <= 224 iterations at its optimum's zeros (95.4% and
  // up to 319 iterations without); L1 on its optimum (153 exact zeros); the quadrotor at 390
  // of 390 zeros in 136 iterations. false: the stopping rules wait for the pattern to hold.
  bool polish_support = true;
  int polish_steps = 60;  // polish steps at most (each an iteration)
  // Project each trial control onto [lower, upper] in the forward pass (when the problem
  // has bounds). The backward pass does not know the bounds: the box solvers do.
  bool clamp_controls = false;
  // Wall-time budget of one solve in seconds (infinity: none), checked after each iteration;
  // the solve then stops with status time_limit, keeping the last accepted trajectory.
  double max_time_s = INFINITY;
  // Threads that compute the knots' derivatives (core/knot_parallel.hpp): 0 takes the cores
  // available (knotThreadsAvailable()), 1 computes them on the calling thread. The result is
  // bitwise the same for every count: each knot is computed by one thread, alone, and every
  // sum over knots is taken on the calling thread in knot order.
  int threads = 0;
  // A loop over the knots is split only when one thread takes at least this long over it (its
  // first run is timed; knot_parallel.hpp, KnotLoop): a parallel region costs microseconds.
  // 0 splits every loop over `threads` threads.
  double thread_min_work_s = KnotLoop::kDefaultMinWork;
  // ... and only when its knots took at least this long each (cheap knots cost more in the
  // transfers to the core that reads them than they save: KnotLoop).
  double thread_min_knot_work_s = KnotLoop::kDefaultMinKnotWork;
  // Two line-search trials are rolled out side by side on one thread when such a pair took
  // at most this many times one rollout (timed in the first searches: line_search.hpp). The
  // steps are the same either way; 0: never.
  double interleave_max_ratio = 1.5;
  // Print one line per iteration here when set.
  std::ostream* log = nullptr;

  // Throws InvalidInput naming the first field out of its range.
  void validate() const {
    const auto finiteNonNegative = [](double value, const char* name) {
      require(std::isfinite(value) && value >= 0.0, "SolverOptions: ", name,
              " must be finite and >= 0, got ", value);
    };
    require(max_iterations >= 0, "SolverOptions: max_iterations must be >= 0, got ",
            max_iterations);
    // Converged means a measure fell below a finite tolerance: an infinite one would call the
    // first iteration converged.
    finiteNonNegative(gradient_tolerance, "gradient_tolerance");
    finiteNonNegative(cost_tolerance, "cost_tolerance");
    finiteNonNegative(stationarity_tolerance, "stationarity_tolerance");
    finiteNonNegative(stationarity_absolute, "stationarity_absolute");
    require(reg_min > 0.0 && reg_min <= reg_max,
            "SolverOptions: need 0 < reg_min <= reg_max, got reg_min ", reg_min, ", reg_max ",
            reg_max);
    // Above reg_max every step is frozen to nothing, which the stopping rules would take for
    // convergence.
    require(reg_init >= 0.0 && reg_init <= reg_max,
            "SolverOptions: reg_init must be in [0, reg_max = ", reg_max, "], got ", reg_init);
    require(max_time_s > 0.0, "SolverOptions: max_time_s must be > 0, got ", max_time_s);
    require(reg_factor > 1.0, "SolverOptions: reg_factor must be > 1, got ", reg_factor);
    require(smoothing_stages >= 0 && smoothing_stages <= 100,
            "SolverOptions: smoothing_stages must be in [0, 100], got ", smoothing_stages);
    require(smoothing_ratio > 0.0 && smoothing_ratio < 1.0,
            "SolverOptions: smoothing_ratio must be in (0, 1), got ", smoothing_ratio);
    finiteNonNegative(smoothing_width, "smoothing_width");
    finiteNonNegative(smoothing_tolerance, "smoothing_tolerance");
    require(smoothing_stage_iterations >= 1,
            "SolverOptions: smoothing_stage_iterations must be >= 1, got ",
            smoothing_stage_iterations);
    require(settle_iterations >= 1 && settle_iterations <= 1000,
            "SolverOptions: settle_iterations must be in [1, 1000], got ", settle_iterations);
    require(settle_fraction >= 0.0 && settle_fraction < 1.0,
            "SolverOptions: settle_fraction must be in [0, 1), got ", settle_fraction);
    require(settle_min_step >= 0.0 && settle_min_step <= 1.0,
            "SolverOptions: settle_min_step must be in [0, 1], got ", settle_min_step);
    require(polish_steps >= 0 && polish_steps <= 10000,
            "SolverOptions: polish_steps must be in [0, 10000], got ", polish_steps);
    require(threads >= 0 && threads <= kMaxKnotThreads, "SolverOptions: threads must be in [0, ",
            kMaxKnotThreads, "] (0: the cores available), got ", threads);
    finiteNonNegative(thread_min_work_s, "thread_min_work_s");
    finiteNonNegative(thread_min_knot_work_s, "thread_min_knot_work_s");
    finiteNonNegative(interleave_max_ratio, "interleave_max_ratio");
    require(line_search_steps >= 1, "SolverOptions: line_search_steps must be >= 1, got ",
            line_search_steps);
    require(armijo_fraction > 0.0 && armijo_fraction < 1.0,
            "SolverOptions: armijo_fraction must be in (0, 1), got ", armijo_fraction);
  }
};

}  // namespace jetddp
