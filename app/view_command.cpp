#include "app/view_command.hpp"

#include <filesystem>
#include <iostream>
#include <vector>

#include "app/command_runner.hpp"
#include "view/view_page.hpp"

namespace jetddp {

namespace fs = std::filesystem;

namespace {

void declareViewFlags(ArgParser& args) {
  args.declare({"--out", "FILE", "the page to write (also -o FILE)", "RUN_DIR/view.html"});
  args.declare({"--cell", "I", "the cell of a lambda path folder: row I of its path.csv", ""});
  args.declare({"--quiet", "", "no line on stderr", ""});
  args.declare({"--help", "", "this help", ""});
}

// The files the page is made from: the page may not replace one of them.
std::vector<fs::path> inputsOf(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const char* name : {"summary.json", "trajectory.csv", "closed_loop.csv", "scene.json",
                           "iterations.csv", "path.csv"})
    out.push_back(folder / name);
  return out;
}

}  // namespace

std::string viewUsage() {
  ArgParser args;
  declareViewFlags(args);
  return R"(usage: jetddp view RUN_DIR [-o FILE.html] [--cell I]

Writes one self-contained HTML page (three.js inlined: it opens from a file, offline) that plays
the run of RUN_DIR in 3-D: the model as its scene.json describes it (cart and pole, satellite
with a plume at each firing thruster, quadrotor rotors, a URDF tree with its moving joints lit),
a timeline with play/pause, scrubbing and speed, the controls plotted under it with their bounds
and zero band and the current knot marked, which controls are zero now, and the summary.
RUN_DIR is a folder of `jetddp solve --out`, `jetddp mpc --out` (the closed loop) or
`jetddp path --out` (choose the cell with --cell I). A folder without scene.json (a user's model
written without a scene) gets the plots only.

)" + args.help() +
         R"(
Exit code 0 when the page is written, 2 on bad usage or an unreadable run folder (nothing is
written), 1 when the page cannot be written.
)";
}

int runViewCommand(int argc, const char* const* argv, int first) {
  // RUN_DIR is the first word that is neither a flag nor a flag's value; -o is --out.
  std::vector<std::string> words;
  std::string run_dir;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-o") a = "--out";
    if ((a == "--out" || a == "--cell") && i + 1 < argc) {
      words.push_back(a);
      words.push_back(argv[++i]);
    } else if (run_dir.empty() && !a.empty() && a[0] != '-') {
      run_dir = a;
    } else {
      words.push_back(a);
    }
  }
  std::vector<const char*> rest = {argv[0]};
  for (const std::string& w : words) rest.push_back(w.c_str());
  return runCommand(
      "view", declareViewFlags, viewUsage, static_cast<int>(rest.size()), rest.data(), 1,
      [&](const ArgParser& args) {
        if (run_dir.empty()) throw UsageError("expected a run folder: jetddp view RUN_DIR");
        const int cell = args.has("--cell") ? args.integer("--cell", 0, 0, 1000000000) : -1;
        // Everything is read and the page made before the output is touched.
        const ViewRun run = loadRunFolder(run_dir, cell);
        const std::string html = viewPageHtml(run);
        const fs::path out = args.has("--out") ? fs::path(args.value("--out", ""))
                                               : fs::path(run.folder) / "view.html";
        std::error_code error;
        if (fs::exists(out, error)) {
          if (!fs::is_regular_file(out, error))
            throw UsageError(concat("--out ", out.string(),
                                    ": exists and is not a regular file (a directory, device "
                                    "or FIFO)"));
          for (const fs::path& input : inputsOf(fs::path(run.folder)))
            if (fs::exists(input, error) && fs::equivalent(out, input, error))
              throw UsageError(
                  concat("--out ", out.string(), ": is a file of the run folder it shows"));
        }
        if (out.has_parent_path()) makeOutputDirectory(out.parent_path().string());
        writeFileAtomically(out, html);
        if (!args.has("--quiet"))
          std::cerr << "jetddp view: wrote " << out.string() << " (" << (html.size() + 500) / 1000
                    << " kB, " << run.kind << ", " << run.knots() << " knots)\n";
        return 0;
      });
}

}  // namespace jetddp
