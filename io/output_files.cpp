#include "io/output_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <system_error>

namespace jetddp {

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary =
      path.string() + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file.good()) throw OutputError("cannot write " + path.string());
    file << text;
    file.flush();
    if (!file.good()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw OutputError("error while writing " + path.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError("cannot write " + path.string() + ": " + ec.message());
  }
}

std::filesystem::path makeOutputDirectory(const std::string& dir) {
  const std::filesystem::path path(dir);
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw OutputError("cannot create output directory " + dir + ": " + ec.message());
  if (!std::filesystem::is_directory(path, ec))
    throw OutputError("cannot create output directory " + dir + ": not a directory");
  return path;
}

}  // namespace jetddp
