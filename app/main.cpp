// jetddp: the command-line front door of JetDDP. The commands are app/command_table.cpp's:
//
//   jetddp solve | compare | grid | path | mpc [flags]   (jetddp <command> --help)
//   jetddp data [FILE]                                    where the shipped data is found
//   jetddp --help | --version
#include <exception>
#include <iostream>
#include <string>

#include "app/command_table.hpp"

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "jetddp: missing command (try jetddp solve, or jetddp --help)\n";
      return 2;
    }
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << jetddp::programUsage();
      return 0;
    }
    if (command == "--version") {
      std::cout << "jetddp " << JETDDP_VERSION << "\n";
      return 0;
    }
    if (const jetddp::CommandEntry* c = jetddp::findCommand(command)) return c->run(argc, argv, 2);
    std::cerr << "jetddp: unknown command '" << command << "' (try jetddp --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "jetddp: error: " << e.what() << "\n";
    return 1;
  }
}
