// Where JetDDP finds the data files of its built-in problems (robot descriptions, tracking
// references; the repository's data/ folder, installed as <prefix>/share/jetddp).
//
// Search order, first existing file wins:
//   1. $JETDDP_DATA_DIR (a user's own copy or an unusual install),
//   2. <directory of the running program>/../share/jetddp (an installed, relocated prefix),
//   3. the install prefix this library was configured with (CMAKE_INSTALL_PREFIX),
//   4. the data/ folder of the source tree this library was built from.
// None of these depends on the working directory.
//
//   std::string urdf = jetddp::findDataFile("valkyrie/valkyrie.urdf");  // absolute path
//   // throws InvalidInput listing every directory tried when the file is nowhere
#pragma once

#include <string>
#include <vector>

namespace jetddp {

// The directories searched, in order (those that do not exist included).
std::vector<std::string> dataDirectories();

// The first existing `relative` path under dataDirectories(); InvalidInput naming the file
// and the directories tried otherwise.
std::string findDataFile(const std::string& relative);

}  // namespace jetddp
