// Writing result files so that no failed or interrupted run destroys an earlier result.
//
// writeFileAtomically(path, text) writes `text` to a temporary file beside `path`
// (path + ".tmp-<pid>"), flushes it, then renames it over `path` (rename(2) is atomic on one
// file system): a reader sees the old file or the complete new one, never a partial one.
// Errors are OutputError naming the path (the program's exit code 1, not a usage error).
//
//   auto dir = jetddp::makeOutputDirectory("runs/cartpole");
//   jetddp::writeFileAtomically(dir / "summary.json", json);
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace jetddp {

// A file or directory that cannot be written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// Creates `dir` (and parents) if needed; OutputError naming it when it cannot.
std::filesystem::path makeOutputDirectory(const std::string& dir);

}  // namespace jetddp
