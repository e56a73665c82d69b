// The run viewer's page: one self-contained HTML file that plays a run in the browser
// (`jetddp view RUN_DIR`, Python's jetddp.view, or a user's model from C++).
//
// The page inlines three.js (view/assets/three.min.js, MIT licence), the viewer
// (view/assets/viewer.js) and the run: the summary as JSON, the scene description (scene.json;
// none: plots only) and the trajectory as base64 float32 arrays (states knot-major, knots x nx;
// controls knots x nu, NaN where a knot has none), times as float64. It needs no network and
// no server: open it from a file. A 1400-knot satellite run is about 0.9 MB.
//
// Run folders it reads (loadRunFolder):
//   solve      summary.json + trajectory.csv (t, states, controls) [+ scene.json]
//   mpc        summary.json + closed_loop.csv (t, states, controls, iterations, solve_time_s,
//              status) [+ scene.json]
//   path       path.csv + cells/<i>/ (each a solve folder): choose the cell with `cell`
// Errors (InvalidInput) name the file and what is wrong: "r/trajectory.csv: no column 'theta'",
// "p: a lambda path folder: choose a cell with --cell 0..4".
//
//   jetddp::ViewRun run = jetddp::loadRunFolder("runs/satellite");
//   jetddp::writeViewPage("runs/satellite/view.html", run);
//   // a user's model, straight from a solve:
//   jetddp::writeViewPage("unicycle.html", jetddp::viewRunOf(summary, problem, traj, scene));
//   // or its whole run folder, scene.json and view.html included:
//   jetddp::writeRunFolder("runs/unicycle", summary, problem, traj, result.history, scene);
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/model_names.hpp"
#include "core/trajectory.hpp"
#include "io/output_files.hpp"
#include "io/run_folder.hpp"
#include "io/run_summary.hpp"
#include "view/scene.hpp"

namespace jetddp {

// One run as jetddp view plays it: its summary, scene and trajectory.
struct ViewRun {
  std::string kind = "solve";  // solve, mpc or path-cell
  std::string label;           // what the run is (the folder), for the page's title
  std::string folder;          // the folder read (a path cell's own folder); empty: in memory
  std::string summary_json;    // the summary, JSON text
  std::string scene_json;      // the scene, JSON text, or empty: no 3-D view
  int nx = 0;                  // states per knot
  int nu = 0;                  // controls per knot
  std::vector<double> t;       // knots
  std::vector<double> X;       // knots x nx, knot-major
  std::vector<double> U;       // knots x nu, knot-major; NaN where a knot has no control

  // The knots played.
  int knots() const { return static_cast<int>(t.size()); }
  // InvalidInput when the sizes disagree or the scene reads states or controls that are not
  // there.
  void validate() const;
};

// Reads a solve, mpc or path folder (a path folder needs `cell` >= 0, its row in path.csv).
ViewRun loadRunFolder(const std::string& dir, int cell = -1);

// The page's HTML text.
std::string viewPageHtml(const ViewRun& run);

// Writes the page through a temporary file renamed when complete (io/output_files.hpp).
void writeViewPage(const std::string& html_path, const ViewRun& run);

// A run from a solve in memory: summary, the problem (for dt and names), its trajectory.
template <class Problem>
ViewRun viewRunOf(const SolveSummary& summary, const Problem& problem,
                  const Trajectory<Problem::NX, Problem::NU>& traj, const Scene& scene) {
  constexpr int NX = Problem::NX, NU = Problem::NU;
  ViewRun run;
  run.label = summary.problem;
  run.summary_json = summaryJson(summary);
  scene.validate(NX, NU);
  run.scene_json = sceneJson(scene);
  run.nx = NX;
  run.nu = NU;
  const int knots = static_cast<int>(traj.X.size());
  for (int k = 0; k < knots; ++k) {
    run.t.push_back(k * problem.dt);
    for (int i = 0; i < NX; ++i) run.X.push_back(traj.X[static_cast<std::size_t>(k)][i]);
    for (int i = 0; i < NU; ++i)
      run.U.push_back(k < static_cast<int>(traj.U.size())
                          ? traj.U[static_cast<std::size_t>(k)][i]
                          : std::numeric_limits<double>::quiet_NaN());
  }
  return run;
}

// writeRunFolder (io/run_folder.hpp) with the model's scene: also DIR/scene.json (what
// `jetddp view DIR` draws) and DIR/view.html (the page, made now). The scene is checked and
// the page made before the first file is replaced.
template <class Problem>
void writeRunFolder(const std::string& dir, const SolveSummary& summary, const Problem& problem,
                    const Trajectory<Problem::NX, Problem::NU>& traj,
                    const std::vector<IterationRecord>& history, const Scene& scene) {
  ViewRun run = viewRunOf(summary, problem, traj, scene);
  run.label = dir;
  std::vector<OutputFile> files = runFolderFiles(dir, summary, problem, traj, history);
  files.push_back({std::filesystem::path(dir) / "scene.json", run.scene_json});
  files.push_back({std::filesystem::path(dir) / "view.html", viewPageHtml(run)});
  makeOutputDirectory(dir);
  writeFilesTogether(files);
}

}  // namespace jetddp
