#include "app/command_table.hpp"

#include <iostream>

#include "app/compare_command.hpp"
#include "app/grid_command.hpp"
#include "app/mpc_command.hpp"
#include "app/path_command.hpp"
#include "app/solve_command.hpp"
#include "app/view_command.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"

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

}  // namespace jetddp
