#include "core/data_files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/error.hpp"

namespace jetddp {

namespace {

// The running program's path (Linux: /proc/self/exe); "" where it cannot be read.
std::filesystem::path programPath() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe;
}

}  // namespace

std::vector<std::string> dataDirectories() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("JETDDP_DATA_DIR"); env != nullptr && *env != '\0')
    dirs.emplace_back(env);
  const std::filesystem::path exe = programPath();
  if (!exe.empty()) dirs.push_back((exe.parent_path().parent_path() / "share" / "jetddp").string());
  dirs.emplace_back(JETDDP_INSTALL_DATA_DIR);
  dirs.emplace_back(JETDDP_SOURCE_DATA_DIR);
  return dirs;
}

std::string findDataFile(const std::string& relative) {
  std::string tried;
  for (const std::string& dir : dataDirectories()) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / relative;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error))
      return std::filesystem::absolute(candidate, error).lexically_normal().string();
    tried += (tried.empty() ? "" : ", ") + dir;
  }
  throw InvalidInput(concat("data file ", relative, " not found in ", tried,
                            " (set JETDDP_DATA_DIR to the folder holding JetDDP's data)"));
}

}  // namespace jetddp
