// The initial guess of a run (--init), parsed once: the problem's controls rolled out from
// x0, x0 held at every knot, x0 interpolated to the goal on the manifold, or a trajectory.csv
// of an earlier run (FDDP and BoxFDDP keep a guess's states and close the gaps).
//
//   InitChoice g = InitChoice::parse("hold");   // UsageError unless a choice or a regular file
//   g.kind == InitChoice::Hold;  g.name();  // "hold", or the file's path
#pragma once

#include <filesystem>
#include <string>

#include "app/arg_parser.hpp"
#include "core/error.hpp"

namespace jetddp {

// The initial guess of --init: rollout, hold, interpolate or a trajectory.csv.
struct InitChoice {
  // Which guess.
  enum Kind { Rollout, Hold, Interpolate, File };
  Kind kind = Rollout;  // (rollout: the problem's controls rolled out from x0)
  std::string file;     // File only

  // The guess has states of its own (FDDP keeps them and closes the gaps).
  bool keepsStates() const { return kind != Rollout; }
  // As --init spells it (the file's path for File).
  std::string name() const {
    switch (kind) {
      case Rollout: return "rollout";
      case Hold: return "hold";
      case Interpolate: return "interpolate";
      case File: return file;
    }
    return "rollout";
  }

  // --init's value; UsageError naming a path that is not a regular file.
  static InitChoice parse(const std::string& text) {
    if (text == "rollout") return {Rollout, ""};
    if (text == "hold") return {Hold, ""};
    if (text == "interpolate") return {Interpolate, ""};
    std::error_code error;
    const auto status = std::filesystem::status(text, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
      throw UsageError("--init: '" + text +
                       "' is a directory, device or FIFO, not a regular file (a trajectory.csv)");
    if (!std::filesystem::is_regular_file(status))
      throw UsageError("--init: '" + text +
                       "' is neither rollout, hold, interpolate nor an existing trajectory.csv");
    return {File, text};
  }
};

}  // namespace jetddp
