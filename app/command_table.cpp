#include "app/command_table.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "app/compare_command.hpp"
#include "app/grid_command.hpp"
#include "app/mpc_command.hpp"
#include "app/path_command.hpp"
#include "app/solve_command.hpp"
#include "app/view_command.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace jetddp {

namespace {

// jetddp data [FILE]: the folders searched for the shipped data, or where FILE is found.
int runDataCommand(int argc, const char* const* argv, int first) {
  if (argc > first + 1) {
    std::cerr << "jetddp data: takes at most one FILE, got " << argc - first << "\n";
    return 2;
  }
  if (argc == first + 1) {
    try {
      std::cout << findDataFile(argv[first]) << "\n";
    } catch (const InvalidInput& e) {
      std::cerr << "jetddp data: " << e.what() << "\n";
      return 2;
    }
    return 0;
  }
  for (const std::string& dir : dataDirectories()) std::cout << dir << "\n";
  return 0;
}

}  // namespace

const std::vector<CommandEntry>& commandTable() {
  static const std::vector<CommandEntry> table = {
      {"solve",
       "solve a reference problem (cart-pole, pendulum, double integrator,\n"
       "             satellite, valkyrie, quadrotor)",
       runSolveCommand},
      {"compare", "run several solvers (DDP family, NLopt L-BFGS) on the identical problem",
       runCompareCommand},
      {"grid", "solve a (loss, beta, lambda) grid in parallel, one CSV row per cell",
       runGridCommand},
      {"path", "solve along a lambda path, each solve warm-started from the previous one",
       runPathCommand},
      {"mpc",
       "closed-loop simulation: re-solve from the measured state every control step\n"
       "             (cartpole, pendulum, satellite), with model error, noise and a push",
       runMpcCommand},
      {"view",
       "a run folder (solve, mpc, a path cell) as one self-contained HTML page that plays\n"
       "             it in 3-D with its controls, bounds and zeros",
       runViewCommand},
      {"data",
       "the folders searched for the shipped data ($JETDDP_DATA_DIR, the install\n"
       "             prefix, the source tree), or with FILE (e.g. valkyrie/valkyrie.urdf) its "
       "path",
       runDataCommand},
  };
  return table;
}

const CommandEntry* findCommand(const std::string& name) {
  for (const CommandEntry& c : commandTable())
    if (name == c.name) return &c;
  return nullptr;
}

std::string programUsage() {
  std::string out =
      "usage: jetddp <command> [flags]\n\n"
      "Sparsity-inducing optimal control via differential dynamic programming.\n\n"
      "commands:\n";
  for (const CommandEntry& c : commandTable()) {
    std::string name = c.name;
    out += "  " + name + std::string(11 - name.size(), ' ') + c.summary + "\n";
  }
  out +=
      "\n  jetddp <command> --help   flags of a command\n"
      "  jetddp --version          print the version\n";
  return out;
}

namespace {

int dispatch(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "jetddp: missing command (try jetddp solve, or jetddp --help)\n";
      return 2;
    }
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << programUsage();
      return 0;
    }
    if (command == "--version") {
      std::cout << "jetddp " << kVersion << "\n";
      return 0;
    }
    if (const CommandEntry* c = findCommand(command)) return c->run(argc, argv, 2);
    std::cerr << "jetddp: unknown command '" << command << "' (try jetddp --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "jetddp: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int runProgram(int argc, char** argv) {
  // A closed pipe (jetddp solve | head -1) and a file-size limit are write errors to report,
  // not signals to die by.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  const int code = dispatch(argc, argv);
  // Output that was lost (a full disk, a closed pipe) is a failure, whatever the command did.
  std::cout.flush();
  const bool out_lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (out_lost) {
    std::cerr << "jetddp: error: the standard output could not be written (a full disk or a "
                 "closed pipe); its results are lost\n";
    return 1;
  }
  std::cerr.flush();
  if (!std::cerr || std::fflush(stderr) != 0 || std::ferror(stderr)) return 1;
  return code;
}

}  // namespace jetddp
