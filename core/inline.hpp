// JETDDP_FLATTEN: inline every call inside a function (GCC/Clang `flatten`).
//
// Why: Jet arithmetic is a deep tree of small templated operators; GCC stops inlining them
// part-way and a Jacobian then costs several times its arithmetic (measured with GCC 12: a rigid
// body's 13 x 31 Jacobian by Jet<31>, about 6-7 us at -O2 and 0.4-2 us with -march=native and
// `flatten`). Used on the few hot entry points (Jet derivative passes, the backward and forward
// passes), not sprinkled around.
//
//   JETDDP_FLATTEN static void firstOrder(...);
#pragma once

#if defined(__GNUC__) || defined(__clang__)
// Inline every call inside the function it marks (the file header says why).
#define JETDDP_FLATTEN __attribute__((flatten))
#else
// Without GCC or Clang: nothing.
#define JETDDP_FLATTEN
#endif

// JETDDP_NOINLINE: never inline this function (GCC/Clang `noinline`; `flatten` respects it).
//
// Why: the compiler contracts a * b + c into one fused multiply-add, or not, depending on the
// code a function is inlined into; two loops that run the same per-knot work (on one thread
// and on several) get the same bits only if both call the one compiled copy.
#if defined(__GNUC__) || defined(__clang__)
// Never inline the function it marks (see above).
#define JETDDP_NOINLINE __attribute__((noinline))
#else
// Without GCC or Clang: nothing.
#define JETDDP_NOINLINE
#endif
