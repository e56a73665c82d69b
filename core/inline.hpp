// JETDDP_FLATTEN: inline every call inside a function (GCC/Clang `flatten`).
//
// Why: Jet arithmetic is a deep tree of small templated operators; GCC stops inlining them
// part-way and a cart-pole Jacobian then costs several times its arithmetic (TOOLCHAIN.md
// measured 6-7 us vs 0.4-2 us for a 13 x 31 Jacobian). Used on the few hot entry points
// (Jet derivative passes, the backward and forward passes), not sprinkled around.
//
//   JETDDP_FLATTEN static void firstOrder(...);
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define JETDDP_FLATTEN __attribute__((flatten))
#else
#define JETDDP_FLATTEN
#endif
