// The derivatives a DDP iteration linearises with, at every knot of a trajectory:
//
//   x'_{t+1} = f(x_t, u_t),  Fx = df/ddx (NDX x NDX),  Fu = df/du (NDX x NU)   (Jets)
//   L = dt-weighted running cost blocks of the stage (Lx, Lu, Lxx, Lux, Luu; a zero L_ux and
//       the off-diagonal zeros of L_uu are not stored: core/knot_cost_blocks.hpp)
//   terminal blocks at x_{N-1} (weight 1);  full DDP: the tensors f_zz (secondOrder)
//   gaps  fbar_0 = x_0 (-) x0,  fbar_{t+1} = x_{t+1} (-) f(x_t, u_t)   (zero when feasible)
//
// The stage decides which running terms give their smooth part only (CostStage::exact_term).
// atKnot() is the per-knot step, shared with the stationarity measure's own pass
// (stationarity_measure.hpp). The knots are computed on `threads` threads (0: the cores
// available; core/knot_parallel.hpp), each knot by one thread into its own buffers, so the
// derivatives are bitwise the same for any count. Buffers are allocated once; compute()
// allocates nothing.
//
//   jetddp::TrajectoryDerivatives<Model> d(problem.knots, false, options.threads,
//                                          options.thread_min_work_s);
//   if (!d.compute(problem, stage, traj, true)) ...   // a non-finite value
//   d.knot(t).Fx;  d.terminal().Lx;  d.gapNorm();
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "core/knot_cost_blocks.hpp"
#include "core/knot_parallel.hpp"
#include "core/model_traits.hpp"
#include "core/shooting_problem.hpp"
#include "solvers/cost_stage.hpp"

namespace jetddp {

// Fx, Fu, the cost blocks and the gaps of every knot of a trajectory, buffers made once (file
// header).
template <class Model>
class TrajectoryDerivatives {
 public:
  using Traits = ModelTraits<Model>;  // the model's sizes and types (core/model_traits.hpp)
  using Dynamics = DynamicsDerivatives<Model>;  // the Jet passes of the dynamics
  using Blocks = CostDerivatives<Traits::NX, Traits::NDX, Traits::NU>;  // one knot's cost blocks

  // One knot's cost blocks as kept (core/knot_cost_blocks.hpp: compact or dense, by the sizes).
  using StoredBlocks = KnotCostBlocks<Traits::NX, Traits::NDX, Traits::NU>;

  // One knot's derivatives.
  struct Knot {
    typename Traits::MatXX Fx;  // df/ddx
    typename Traits::MatXU Fu;  // df/du
    StoredBlocks L;             // the running costs' blocks (times dt)
  };

  // second_order: also the tensors f_zz of full DDP (InvalidInput for a model too large for them).
  TrajectoryDerivatives(int knots, bool second_order, int threads = 1,
                        double thread_min_work_s = KnotLoop::kDefaultMinWork,
                        double thread_min_knot_work_s = KnotLoop::kDefaultMinKnotWork)
      : knots_(static_cast<std::size_t>(knots - 1)),
        gaps_(static_cast<std::size_t>(knots), Traits::Tangent::Zero()),
        finite_(static_cast<std::size_t>(knots - 1), 1),
        loop_(threads, thread_min_work_s, thread_min_knot_work_s),
        done_(new std::atomic<int>[static_cast<std::size_t>(knots - 1)]) {
    for (int t = 0; t < knots - 1; ++t) done_[static_cast<std::size_t>(t)].store(0);
    require(!second_order || Dynamics::kSecondOrderAvailable,
            "DdpSolver: full DDP differentiates the step twice with nested Jets of ",
            Traits::NDX + Traits::NU, " variables; this model has more than ",
            Dynamics::kMaxSecondOrderVariables, " (use ilqr, fddp, boxddp or boxfddp)");
    if (second_order) tensors_.resize(static_cast<std::size_t>(knots - 1));
  }

  // Fx, Fu and the stage's running blocks at knot t, weighted by dt (the problem's step, passed
  // as a value: the caller reads it once); x_next = f(x, u). False on a non-finite value.
  static bool atKnot(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                     double dt, int t, const StateOf<Model>& x, const ControlOf<Model>& u, Knot& d,
                     StateOf<Model>& x_next) {
    Dynamics::firstOrder(problem.model, x, u, dt, x_next, d.Fx, d.Fu);
    if constexpr (StoredBlocks::kCompact) {
      // The terms add into dense blocks on this thread's stack, which stay in its cache; the
      // knot keeps of them what is not zero (KnotCostBlocks says why).
      Blocks L;
      addRunning(stage, t, x, u, dt, L);
      d.L.store(L);
      return finite(d, L);
    } else {
      addRunning(stage, t, x, u, dt, d.L);
      return finite(d, d.L);
    }
  }

  // The terminal blocks at x (terminal terms take u = 0, weight 1). False when not finite.
  static bool atTerminal(const ShootingProblem<Model>& problem, const StateOf<Model>& x,
                         Blocks& out) {
    out.setZero();
    const ControlOf<Model> zero = ControlOf<Model>::Zero();
    for (const auto& term : problem.terminal)
      term->addDerivatives(problem.knots - 1, x, zero, 1.0, out);
    return out.Lx.allFinite() && out.Lxx.allFinite();
  }

  // Every knot along `traj`, and its gaps unless `feasible` (then they are zero).
  bool compute(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
               const TrajectoryOf<Model>& traj, bool feasible) {
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    using Space = typename Traits::StateSpace;
    if (!feasible) gaps_[0] = Space::difference(traj.X[0], problem.x0);
    loop_.run(last, [&](int begin, int end) {
      for (int t = begin; t < end; ++t) computeKnot(problem, stage, dt, traj, feasible, t);
    });
    for (const unsigned char ok : finite_)
      if (!ok) return false;
    if (feasible)
      for (auto& g : gaps_) g.setZero();
    return atTerminal(problem, traj.X[static_cast<std::size_t>(last)], terminal_);
  }

  // compute(), with consume() run on the calling thread while other threads compute the
  // knots, from the last down (knot t by thread 1 + (N - 2 - t) mod (p - 1)): the backward pass
  // follows them instead of waiting for all, through awaitKnot(t). With one such thread
  // (p = 2) the calling thread first computes the lowest kConsumerShare of the knots itself,
  // which the backward pass reaches last. The terminal blocks are done before consume starts. On
  // one thread (the knot loop does not split: KnotLoop) it is compute(), then consume(). Returns
  // compute()'s answer; the derivatives are the same bits either way.
  template <class Consume>
  bool computeBeside(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                     const TrajectoryOf<Model>& traj, bool feasible, const Consume& consume) {
#ifdef _OPENMP
    if (loop_.blocks() >= 2 && !omp_in_parallel())
      return computeOverlapped(problem, stage, traj, feasible, consume);
#endif
    if (!compute(problem, stage, traj, feasible)) return false;
    consume();
    return true;
  }

  // Inside computeBeside's consume(): blocks until knot t's derivatives and the gap fbar_t
  // (knot t-1's; t = N-1: the terminal's) are done; false when that knot's derivatives are not
  // finite or a computing thread failed (the consumer should then stop). Elsewhere: true.
  bool awaitKnot(int t) const {
#ifdef _OPENMP
    if (!overlapping_) return true;
    const int last = static_cast<int>(knots_.size());
    if (t < last && (!done(t) || !finite_[static_cast<std::size_t>(t)])) return false;
    return overlap_feasible_ || t == 0 || done(t - 1);  // fbar_t comes from knot t - 1
#else
    (void)t;
    return true;
#endif
  }

  // Whether the knot loop runs on several threads (after its first, timed run: KnotLoop).
  bool splitsKnots() const { return loop_.blocks() >= 2; }
  // The blocks of knots the loop runs in (0 before its first run, 1 on one thread).
  int knotBlocks() const { return loop_.blocks(); }

  // Knot t's derivatives (the last computation's).
  const Knot& knot(int t) const { return knots_[static_cast<std::size_t>(t)]; }
  // The terminal costs' blocks.
  const Blocks& terminal() const { return terminal_; }
  // The gap fbar_t = f(x_{t-1}, u_{t-1}) (-) x_t (t >= 1; gap(0): x0's).
  const typename Traits::Tangent& gap(int t) const { return gaps_[static_cast<std::size_t>(t)]; }
  // The tensors of full DDP are computed.
  bool secondOrder() const { return !tensors_.empty(); }
  // Knot t's tensor f_zz.
  const typename Dynamics::Tensor& tensor(int t) const {
    return tensors_[static_cast<std::size_t>(t)];
  }
  // sum_t |fbar_t|_1: the feasibility measure of IterationRecord::gap.
  double gapNorm() const {
    double sum = 0.0;
    for (const auto& g : gaps_) sum += g.template lpNorm<1>();
    return sum;
  }

 private:
  // L = the stage's running blocks at knot t (times dt).
  static void addRunning(const CostStageOf<Model>& stage, int t, const StateOf<Model>& x,
                         const ControlOf<Model>& u, double dt, Blocks& L) {
    L.setZero();
    for (std::size_t i = 0; i < stage.running.size(); ++i) {
      const auto& term = stage.running[i];
      if (static_cast<int>(i) == stage.exact_term)
        term->sparsePart()->addSmoothDerivatives(t, x, u, dt, L);
      else
        term->addDerivatives(t, x, u, dt, L);
    }
  }
  static bool finite(const Knot& d, const Blocks& L) {
    return d.Fx.allFinite() && d.Fu.allFinite() && L.Lxx.allFinite() && L.Luu.allFinite() &&
           L.Lx.allFinite() && L.Lu.allFinite();
  }

  // Knot t: writes knots_[t], gaps_[t + 1], tensors_[t] and finite_[t] only.
  void computeKnot(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                   double dt, const TrajectoryOf<Model>& traj, bool feasible, int t) {
    using Space = typename Traits::StateSpace;
    const std::size_t k = static_cast<std::size_t>(t);
    StateOf<Model> x_next;
    finite_[k] = atKnot(problem, stage, dt, t, traj.X[k], traj.U[k], knots_[k], x_next);
    if (!feasible) gaps_[k + 1] = Space::difference(traj.X[k + 1], x_next);
    if constexpr (Dynamics::kSecondOrderAvailable) {
      if (!tensors_.empty())
        Dynamics::secondOrder(problem.model, traj.X[k], traj.U[k], dt, tensors_[k]);
    }
  }

#ifdef _OPENMP
  template <class Consume>
  bool computeOverlapped(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage,
                         const TrajectoryOf<Model>& traj, bool feasible, const Consume& consume) {
    using Space = typename Traits::StateSpace;
    const int last = problem.knots - 1;
    const double dt = problem.dt;
    if (feasible)
      for (auto& g : gaps_) g.setZero();
    else
      gaps_[0] = Space::difference(traj.X[0], problem.x0);
    if (!atTerminal(problem, traj.X[static_cast<std::size_t>(last)], terminal_)) return false;
    // A knot is done in this call when its flag holds this call's number (no reset needed).
    ++calls_;
    failed_.store(false, std::memory_order_relaxed);
    overlap_feasible_ = feasible;
    overlapping_ = true;
    std::exception_ptr failure;
#pragma omp parallel num_threads(loop_.blocks())
    {
      const int id = omp_get_thread_num();
      const int workers = omp_get_num_threads() - 1;
      // Why the lead: a knot's backward step costs about what its derivatives cost (the
      // satellite: 4.0 and 3.3 us on one thread), so one computing thread sets the pace and
      // the backward pass waits on every knot; taking the lowest knots off it first lets it
      // run ahead. Two or more computing threads outpace the backward pass: no lead.
      const int lead = workers == 1 ? static_cast<int>(kConsumerShare * last) : 0;
      try {
        if (workers == 0) {  // OpenMP gave one thread: the knots first, then the consumer
          for (int t = last - 1; t >= 0; --t) markDone(problem, stage, dt, traj, feasible, t);
          consume();
        } else if (id == 0) {
          for (int t = lead - 1; t >= 0; --t) markDone(problem, stage, dt, traj, feasible, t);
          consume();
        } else {
          for (int i = id - 1; i < last - lead; i += workers)
            markDone(problem, stage, dt, traj, feasible, last - 1 - i);
        }
      } catch (...) {
        failed_.store(true, std::memory_order_relaxed);
#pragma omp critical(jetddp_overlap_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    overlapping_ = false;
    if (failure) std::rethrow_exception(failure);
    for (const unsigned char ok : finite_)
      if (!ok) return false;
    return true;
  }

  // The calling thread's share of the knots in computeOverlapped with one computing thread.
  static constexpr double kConsumerShare = 0.12;

  void markDone(const ShootingProblem<Model>& problem, const CostStageOf<Model>& stage, double dt,
                const TrajectoryOf<Model>& traj, bool feasible, int t) {
    computeKnot(problem, stage, dt, traj, feasible, t);
    done_[static_cast<std::size_t>(t)].store(calls_, std::memory_order_release);
  }
  bool done(int t) const {
    for (int spins = 0;
         done_[static_cast<std::size_t>(t)].load(std::memory_order_acquire) != calls_; ++spins) {
      if (failed_.load(std::memory_order_relaxed)) return false;
      spinPause(spins);
    }
    return true;
  }
  // Busy-waits a few thousand rounds (a knot takes microseconds), then yields the core.
  static void spinPause(int spins) {
    if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
#endif

  std::vector<Knot> knots_;
  std::vector<typename Traits::Tangent> gaps_;
  std::vector<typename Dynamics::Tensor> tensors_;
  std::vector<unsigned char> finite_;  // per knot: its derivatives are finite
  KnotLoop loop_;                      // SolverOptions::threads
  // computeBeside: per knot, the number of the call that last computed it; that number.
  std::unique_ptr<std::atomic<int>[]> done_;
  int calls_ = 0;
  std::atomic<bool> failed_{false};  // a thread of the overlapped call threw
  bool overlapping_ = false;         // inside computeBeside's region: awaitKnot waits
  bool overlap_feasible_ = true;     // its trajectory has no gaps
  Blocks terminal_;
};

}  // namespace jetddp
