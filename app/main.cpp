// jetddp: the command-line front door of JetDDP.
//
//   jetddp solve [flags]     solve a reference problem (jetddp solve --help)
//   jetddp compare [flags]   several solvers on one problem (jetddp compare --help)
//   jetddp grid [flags]      a (loss, beta, lambda) grid of solves (jetddp grid --help)
//   jetddp path [flags]      a warm-started lambda path (jetddp path --help)
//   jetddp data [FILE]       where the shipped data is looked for / found
//   jetddp --help | --version
#include <exception>
#include <iostream>
#include <string>

#include "app/compare_command.hpp"
#include "app/grid_command.hpp"
#include "app/mpc_command.hpp"
#include "app/path_command.hpp"
#include "app/solve_command.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"

namespace {

const char* kUsage = R"(usage: jetddp <command> [flags]

Sparsity-inducing optimal control via differential dynamic programming.

commands:
  solve      solve a reference problem (cart-pole, pendulum, double integrator,
             satellite, valkyrie, quadrotor)
  compare    run several solvers (DDP family, NLopt L-BFGS) on the identical problem
  grid       solve a (loss, beta, lambda) grid in parallel, one CSV row per cell
  path       solve along a lambda path, each solve warm-started from the previous one
  mpc        closed-loop simulation: re-solve from the measured state every control step
             (cartpole, pendulum, satellite), with model error, noise and a push
  data       the folders searched for the shipped data ($JETDDP_DATA_DIR, the install
             prefix, the source tree), or with FILE (e.g. valkyrie/valkyrie.urdf) its path

  jetddp <command> --help   flags of a command
  jetddp --version          print the version
)";

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "jetddp: missing command (try jetddp solve, or jetddp --help)\n";
      return 2;
    }
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "--version") {
      std::cout << "jetddp " << JETDDP_VERSION << "\n";
      return 0;
    }
    if (command == "solve") return jetddp::runSolveCommand(argc, argv, 2);
    if (command == "compare") return jetddp::runCompareCommand(argc, argv, 2);
    if (command == "grid") return jetddp::runGridCommand(argc, argv, 2);
    if (command == "path") return jetddp::runPathCommand(argc, argv, 2);
    if (command == "mpc") return jetddp::runMpcCommand(argc, argv, 2);
    if (command == "data") {
      if (argc > 3) {
        std::cerr << "jetddp data: takes at most one FILE, got " << argc - 2 << "\n";
        return 2;
      }
      if (argc == 3) {
        try {
          std::cout << jetddp::findDataFile(argv[2]) << "\n";
        } catch (const jetddp::InvalidInput& e) {
          std::cerr << "jetddp data: " << e.what() << "\n";
          return 2;
        }
        return 0;
      }
      for (const std::string& dir : jetddp::dataDirectories()) std::cout << dir << "\n";
      return 0;
    }
    std::cerr << "jetddp: unknown command '" << command << "' (try jetddp --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "jetddp: error: " << e.what() << "\n";
    return 1;
  }
}
