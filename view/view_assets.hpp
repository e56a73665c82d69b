// The viewer's files, compiled into the library (made by cmake/embed_assets.cmake from
// view/assets/ at build time), so that a page can be written with no files beside the program.
//
//   viewerTemplate()  view/assets/viewer.html: the page, with JETDDP_TITLE, JETDDP_DATA,
//                     JETDDP_THREE and JETDDP_VIEWER where its parts go
//   viewerScript()    view/assets/viewer.js
//   threeScript()     view/assets/three.min.js (three.js r187, MIT licence; scripts/vendor_three)
#pragma once

namespace jetddp {

// view/assets/viewer.html (file header).
const char* viewerTemplate();
// view/assets/viewer.js.
const char* viewerScript();
// three.js's module (file header).
const char* threeScript();

}  // namespace jetddp
