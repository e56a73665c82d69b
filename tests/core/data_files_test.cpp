// Finding the shipped data: $JETDDP_DATA_DIR first, then the install prefix and the source
// tree, independent of the working directory; a missing file names itself and every place tried.
#include "core/data_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/support/error_of.hpp"

namespace jetddp {
namespace {

TEST(DataFiles, ShippedFilesAreFoundFromAnyWorkingDirectory) {
  ::unsetenv("JETDDP_DATA_DIR");
  const std::filesystem::path before = std::filesystem::current_path();
  for (const char* dir : {"/", "/tmp"}) {
    std::filesystem::current_path(dir);
    for (const char* file :
         {"valkyrie/valkyrie.urdf", "valkyrie/valkyrie.srdf", "satellite/satellite.urdf",
          "satellite/com_tracking_reference.csv", "robots/branch_robot.urdf"}) {
      const std::string found = findDataFile(file);
      EXPECT_TRUE(std::filesystem::path(found).is_absolute()) << found;
      EXPECT_TRUE(std::filesystem::is_regular_file(found)) << found;
    }
  }
  std::filesystem::current_path(before);
}

TEST(DataFiles, EnvironmentVariableComesFirst) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_data_files_test";
  std::filesystem::create_directories(dir / "valkyrie");
  std::ofstream(dir / "valkyrie" / "valkyrie.urdf") << "<robot name='mine'/>";
  ::setenv("JETDDP_DATA_DIR", dir.c_str(), 1);
  EXPECT_EQ(findDataFile("valkyrie/valkyrie.urdf"), (dir / "valkyrie" / "valkyrie.urdf").string());
  EXPECT_EQ(dataDirectories().front(), dir.string());
  // Files it does not hold still come from the other places.
  EXPECT_NE(findDataFile("robots/branch_robot.urdf").find("branch_robot.urdf"), std::string::npos);
  ::unsetenv("JETDDP_DATA_DIR");
  std::filesystem::remove_all(dir);
}

TEST(DataFiles, MissingFileNamesItselfAndThePlacesTried) {
  ::unsetenv("JETDDP_DATA_DIR");
  const std::string message = errorOf([] { findDataFile("nothing/here.urdf"); });
  EXPECT_EQ(message.rfind("data file nothing/here.urdf not found in ", 0), 0u) << message;
  EXPECT_NE(message.find(std::string(JETDDP_TEST_DATA_DIR)), std::string::npos) << message;
  EXPECT_NE(message.find("JETDDP_DATA_DIR"), std::string::npos) << message;
}

}  // namespace
}  // namespace jetddp
