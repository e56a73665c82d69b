// Ctrl-C (SIGINT), SIGTERM and SIGHUP as a flag for the lifetime of a scope: the handlers are
// installed by the constructor and the previous ones restored by the destructor, whatever ends
// the scope. Work polls between units (the solvers' callbacks, between grid cells, between
// control cycles): a run stops at the next iteration, removes its temporary files and keeps
// every earlier result, instead of dying by the signal with a temporary file left behind.
//
//   ScopedInterrupt interrupt;
//   while (!interrupt.requested()) ...;
//   throwIfInterrupted();   // Interrupted ("interrupted by SIGTERM") once a signal came
#pragma once

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <string>

namespace jetddp {

// A run stopped by a signal; the program's exit code is 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  // "interrupted by SIGTERM".
  explicit Interrupted(int signal)
      : std::runtime_error(std::string("interrupted by ") + name(signal)), signal_(signal) {}
  // The signal that stopped the run.
  int signal() const { return signal_; }
  // "SIGTERM", "SIGHUP" or "SIGINT (Ctrl-C)".
  static const char* name(int signal) {
    return signal == SIGTERM ? "SIGTERM" : signal == SIGHUP ? "SIGHUP" : "SIGINT (Ctrl-C)";
  }

 private:
  int signal_;
};

// While alive, SIGINT, SIGTERM and SIGHUP set a flag instead of ending the process (the long
// commands check it between solves); the earlier handlers come back at its end.
class ScopedInterrupt {
 public:
  ScopedInterrupt()
      : previous_int_(std::signal(SIGINT, onSignal)),
        previous_term_(std::signal(SIGTERM, onSignal)),
        previous_hup_(std::signal(SIGHUP, onSignal)) {
    flag().store(0);
  }
  ~ScopedInterrupt() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
    std::signal(SIGHUP, previous_hup_);
  }
  ScopedInterrupt(const ScopedInterrupt&) = delete;
  ScopedInterrupt& operator=(const ScopedInterrupt&) = delete;

  // A signal came.
  bool requested() const { return flag().load() != 0; }

  // The signal that came (0: none) while any ScopedInterrupt was alive.
  static int pending() { return flag().load(); }

 private:
  // One flag for the process: a signal handler can reach only static storage.
  static std::atomic<int>& flag() {
    static std::atomic<int> interrupted{0};
    return interrupted;
  }
  static void onSignal(int signal) { flag().store(signal); }

  using Handler = void (*)(int);
  Handler previous_int_, previous_term_, previous_hup_;
};

// Throws Interrupted when a signal came (ScopedInterrupt::pending).
inline void throwIfInterrupted() {
  if (const int signal = ScopedInterrupt::pending()) throw Interrupted(signal);
}

}  // namespace jetddp
