// Errors for bad input at the public API.
//
// JetDDP validates input once, where it enters (problem set-up, file reading, command
// line), and throws jetddp::InvalidInput, a std::invalid_argument, with a message that
// names the culprit and the expected value: "ShootingProblem: x0 has 3 entries, expected 4".
// Hot per-knot loops do not check (they run on validated data).
//
//   jetddp::require(dt > 0.0, "ShootingProblem: dt must be > 0, got ", dt);
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace jetddp {

class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Streams all arguments into one string.
template <class... Args>
std::string concat(Args&&... args) {
  std::ostringstream out;
  (out << ... << std::forward<Args>(args));
  return out.str();
}

// Throws InvalidInput with the concatenated message when `ok` is false. The message is
// only built on failure, so the call is cheap on the good path.
template <class... Args>
void require(bool ok, Args&&... message) {
  if (!ok) throw InvalidInput(concat(std::forward<Args>(message)...));
}

// "1 value" or "1 or 3 values (one per control)": how many values a per-control option takes.
inline std::string perControlCount(int count) {
  return count == 1 ? std::string("1 value") : concat("1 or ", count, " values (one per control)");
}

}  // namespace jetddp
