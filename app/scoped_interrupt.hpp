// Ctrl-C (SIGINT) as a flag for the lifetime of a scope: the handler is installed by the
// constructor and the previous one restored by the destructor, whatever ends the scope.
// Work polls requested() between units (the solvers' callbacks, between grid cells).
//
//   ScopedInterrupt interrupt;
//   while (!interrupt.requested()) ...;
#pragma once

#include <atomic>
#include <csignal>

namespace jetddp {

class ScopedInterrupt {
 public:
  ScopedInterrupt() : previous_(std::signal(SIGINT, onSignal)) { flag().store(false); }
  ~ScopedInterrupt() { std::signal(SIGINT, previous_); }
  ScopedInterrupt(const ScopedInterrupt&) = delete;
  ScopedInterrupt& operator=(const ScopedInterrupt&) = delete;

  bool requested() const { return flag().load(); }

 private:
  // One flag for the process: a signal handler can reach only static storage.
  static std::atomic<bool>& flag() {
    static std::atomic<bool> interrupted{false};
    return interrupted;
  }
  static void onSignal(int) { flag().store(true); }

  using Handler = void (*)(int);
  Handler previous_;
};

}  // namespace jetddp
