// `jetddp view`: a run folder as one self-contained HTML page that plays it in a browser.
//
//   jetddp view RUN_DIR [-o FILE.html] [--cell I]
// RUN_DIR: a folder of `jetddp solve --out`, `jetddp mpc --out` or `jetddp path --out` (then
// --cell I chooses row I of path.csv). Writes FILE.html (default RUN_DIR/view.html, for a path
// cell RUN_DIR/cells/<I>/view.html); the page needs no network (view/view_page.hpp). Exit code
// 0 when written, 2 on bad usage or an unreadable run folder (nothing written), 1 when the page
// cannot be written.
#pragma once

#include <string>

namespace jetddp {

// jetddp view with argv[first ..]; the exit code.
int runViewCommand(int argc, const char* const* argv, int first);
// Its help text.
std::string viewUsage();

}  // namespace jetddp
