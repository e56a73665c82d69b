// jetddp: the command-line front door of JetDDP. The commands are app/command_table.cpp's:
//
//   jetddp solve | compare | grid | path | mpc | view [flags]   (jetddp <command> --help)
//   jetddp data [FILE]                                           where the shipped data is found
//   jetddp --help | --version
#include "app/command_table.hpp"

int main(int argc, char** argv) { return jetddp::runProgram(argc, argv); }
