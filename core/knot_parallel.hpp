// Per-knot work on several threads, over a fixed partition of the knots.
//
//   forEachKnotBlock(n, p, body):  body(begin, end) for p contiguous blocks that cover [0, n)
//   once, block b being [b n / p, (b + 1) n / p), each on its own thread;
//   forEachIndexedKnotBlock(n, p, body):  the same as body(b, begin, end), for per-block scratch;
//   KnotLoop: the same for a loop run every iteration, with p chosen from its measured work.
//
// The knots of a DDP iteration are independent in their derivatives (Fx, Fu, the cost blocks
// at (x_t, u_t)) and in their costs: each is computed by one thread, alone, into its own slot,
// and anything summed over knots is summed afterwards, on the calling thread, in knot order.
// So a result does not depend on the number of threads, bitwise. The threads are OpenMP's
// (GCC's libgomp, clang's libomp): its thread pool persists between parallel regions, so a
// region costs a few microseconds and allocates nothing after the first of its size. Without
// OpenMP (a consumer compiling without -fopenmp) every block runs on the calling thread.
//
// Why OpenMP rather than oneTBB (both measured, docs/threads.md): the same partition and speed
// on this work (dozens to thousands of equal knots; no nesting, no load imbalance to steal),
// no extra package (libgomp comes with GCC), and ThreadSanitizer understands clang's libomp
// through its Archer tool (scripts/test_threads), where TBB's own synchronisation needs an
// instrumented TBB build.
//
//   jetddp::KnotLoop loop(options.threads);                 // once, with the buffers
//   loop.run(knots - 1, [&](int begin, int end) {           // every iteration
//     for (int t = begin; t < end; ++t) compute(t);
//   });
#pragma once

#include <algorithm>
#include <chrono>
#include <exception>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace jetddp {

// The largest SolverOptions::threads.
constexpr int kMaxKnotThreads = 1024;

// The cores this process may run on (OpenMP's count, which follows the affinity mask: taskset,
// a container's cpuset); 1 without OpenMP.
inline int knotThreadsAvailable() {
#ifdef _OPENMP
  return std::max(1, omp_get_num_procs());
#else
  return 1;
#endif
}

// SolverOptions::threads as a count: 0 is the cores available.
inline int resolvedKnotThreads(int threads) {
  return threads > 0 ? threads : knotThreadsAvailable();
}

// Runs body(b, begin, end) over [0, n) in `blocks` contiguous blocks b = 0, 1, ... (fewer when n
// is smaller).
template <class Body>
void forEachIndexedKnotBlock(int n, int blocks, const Body& body) {
  blocks = std::max(1, std::min(blocks, n));
#ifdef _OPENMP
  if (blocks > 1 && !omp_in_parallel()) {
    // An exception may not leave a parallel region (std::terminate): the first is kept and
    // rethrown on the calling thread once every block has ended.
    std::exception_ptr failure;
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
    for (int b = 0; b < blocks; ++b) {
      try {
        body(b, static_cast<int>(static_cast<long>(b) * n / blocks),
             static_cast<int>(static_cast<long>(b + 1) * n / blocks));
      } catch (...) {
#pragma omp critical(jetddp_knot_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
    return;
  }
#endif
  body(0, 0, n);
}

// Runs body(begin, end) over [0, n) in `blocks` contiguous blocks (fewer when n is smaller).
template <class Body>
void forEachKnotBlock(int n, int blocks, const Body& body) {
  forEachIndexedKnotBlock(n, blocks, [&](int, int begin, int end) { body(begin, end); });
}

// One loop over the knots, run again and again (each iteration's derivatives): its first run is
// on the calling thread and timed, and later runs use as many threads as that work pays for,
// one per `min_work_s` seconds of it, up to `threads`, and only if each knot took at least
// `min_knot_s`. A region costs a few microseconds (4-5 on a 2-core virtual machine with the
// pool's threads spinning, 20-80 once they sleep): with the default 20 us the cart-pole's 100
// knots of derivatives (12 us in all) stay on one thread, the satellite's 1400 (5-7 ms) use
// every core. Why the per-knot floor: a knot computed on another core is read by the backward
// pass on this one, a few cache-line transfers each, which cheap knots do not repay (measured,
// 2 threads against 1: the cart-pole's 0.055 us knots 1.6x slower per iteration at 1600 to
// 6400 knots, the quadrotor's 0.8 us knots 12-18% slower per solve; the satellite's 3.8 us
// knots 0.68x). 0 for min_work_s splits every loop, whatever its knots. The choice changes
// which thread computes a knot, never what is computed.
class KnotLoop {
 public:
  // s: the default of SolverOptions::thread_min_work_s.
  static constexpr double kDefaultMinWork = 20e-6;
  // s: the default of SolverOptions::thread_min_knot_work_s.
  static constexpr double kDefaultMinKnotWork = 2e-6;

  // threads as SolverOptions::threads (0: the cores available).
  explicit KnotLoop(int threads, double min_work_s = kDefaultMinWork,
                    double min_knot_s = kDefaultMinKnotWork)
      : threads_(resolvedKnotThreads(threads)), min_work_s_(min_work_s), min_knot_s_(min_knot_s) {}

  // body(i) for i = 0 .. n-1, split over the threads when the first run says it pays.
  template <class Body>
  void run(int n, const Body& body) {
    if (blocks_ > 0) return forEachKnotBlock(n, blocks_, body);
    const auto start = std::chrono::steady_clock::now();
    body(0, n);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (min_work_s_ <= 0.0)
      blocks_ = threads_;
    else if (seconds < min_knot_s_ * n)
      blocks_ = 1;
    else
      blocks_ = std::max(1, static_cast<int>(std::min<double>(threads_, seconds / min_work_s_)));
  }
  // Threads of the runs after the first (0 before it).
  int blocks() const { return blocks_; }

 private:
  int threads_;
  double min_work_s_;
  double min_knot_s_;
  int blocks_ = 0;
};

}  // namespace jetddp
