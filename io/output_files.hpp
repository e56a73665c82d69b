// Writing result files so that no failed or interrupted run destroys an earlier result, and
// nothing but a run's own results is ever replaced.
//
// writeFilesTogether(files) replaces a set of files (a run folder) all at once:
//   1. every target is checked before anything is written: where a file stands it must be a
//      regular, writable file that is none of this run's inputs (io/input_files.hpp); a
//      directory, device, FIFO or socket in the way, a read-only file or an input is an
//      OutputError naming it. A symlink is followed: its target is replaced, the link stays.
//   2. each file's text goes to a temporary file beside it (NAME.tmp-<pid>), flushed and
//      checked; a failure (a full disk, a file-size limit) removes every temporary file.
//   3. the temporaries are renamed over the targets (rename(2): atomic per file). Should a
//      rename fail, the files already renamed get their earlier contents back (kept as hard
//      links until the set is complete), so the folder is all old or all new.
// writeFileAtomically(path, text) is the same for one file.
//
//   auto dir = jetddp::makeOutputDirectory("runs/cartpole");
//   jetddp::writeFilesTogether({{dir / "trajectory.csv", csv}, {dir / "summary.json", json}});
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace jetddp {

// A file or directory that cannot be written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One file of a set that writeFilesTogether replaces at once.
struct OutputFile {
  std::filesystem::path path;  // where
  std::string text;            // what
};

// Replaces every file of the set, all or none (file header).
void writeFilesTogether(const std::vector<OutputFile>& files);
// Replaces one file atomically (a temporary file renamed over it).
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// The file a result written to `path` replaces: `path` itself, or a symlink's final target.
// OutputError (step 1 above) when something stands there that is not ours to replace.
std::filesystem::path outputTarget(const std::filesystem::path& path);

// Removes the temporary files `target`.tmp-<pid> of processes that no longer run (killed by
// SIGKILL, which no handler sees: nobody will ever finish them). Every writer here calls it.
void removeStaleTemporaries(const std::filesystem::path& target);

// Creates `dir` (and parents) if needed; OutputError naming it when it cannot.
std::filesystem::path makeOutputDirectory(const std::string& dir);

}  // namespace jetddp
