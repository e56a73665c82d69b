// The benchmarks' own `--threads N` flag (SolverOptions::threads), taken out of argv before
// Google Benchmark reads the rest.
//
//   int main(int argc, char** argv) {
//     g_threads = takeThreadsFlag(argc, argv, 0);
//     benchmark::Initialize(&argc, argv);
#pragma once

#include <cstdlib>
#include <cstring>

// N of `--threads N` (the last one given), or `fallback`; argv keeps the other arguments.
inline int takeThreadsFlag(int& argc, char** argv, int fallback) {
  int threads = fallback, kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
      continue;
    }
    argv[kept++] = argv[i];
  }
  argc = kept;
  return threads;
}
