// Reading a run's input files as the operating system has them, and remembering which they are.
//
// readInputFile(path, max_bytes) returns the bytes of `path` when it is a regular file (a
// symlink is followed to its target) of at most `max_bytes`; anything else is InvalidInput
// naming the path before the file is opened: a directory, a device (/dev/zero would be read
// forever), a FIFO (opening one with no writer blocks forever), a socket, or a file larger than
// the cap. The read itself stops at max_bytes + 1 bytes, so a file that grows while it is read
// (or a /proc file that reports size 0) is bounded too.
//
// Every file read this way is recorded (device, inode and modification time, so a hard link or
// a path spelled differently is the same file, and a new file on a reused inode is not):
// isRunInput(path) tells the output writers (io/output_files.hpp) that a result must never replace
// it (`grid --urdf s.urdf --out s.urdf`).
//
//   const std::string xml = jetddp::readInputFile("robot.urdf");          // 16 MiB cap
//   const std::string big = jetddp::readInputFile("grid.csv", 256 << 20);
#pragma once

#include <cstddef>
#include <string>

namespace jetddp {

// The default cap of an input file: far above every shipped file (Valkyrie's URDF is 0.1 MB,
// the satellite reference 0.2 MB) and far below what would exhaust memory.
constexpr std::size_t kMaxInputFileBytes = std::size_t(64) << 20;

// The bytes of the regular file at path, recorded as a run input (file header); InvalidInput naming
// it otherwise.
std::string readInputFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

// The same checks and bounded read, without recording the file as an input: for a run's own
// earlier result that it will replace (grid --resume reads the grid it rewrites).
std::string readRegularFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

// What a file of type `mode` (stat's st_mode) is, for messages: "a directory", "a device",
// "a FIFO", "a socket", or "an unusual file".
const char* fileKindOf(unsigned mode);

// The name of the input `path` is (the path it was read as), or "" when this process has not
// read it through readInputFile. A path that does not exist is no input.
std::string runInputAt(const std::string& path);

}  // namespace jetddp
