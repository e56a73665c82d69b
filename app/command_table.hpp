// The program's commands as a table: name, the lines of `jetddp --help` that describe it, and
// the function that runs it. runProgram dispatches through it and prints its help from it, so
// a new command is one entry here (and its file).
//
//   const jetddp::CommandEntry* c = jetddp::findCommand("solve");
//   return c->run(argc, argv, 2);
#pragma once

#include <string>
#include <vector>

namespace jetddp {

// One command of the program.
struct CommandEntry {
  const char* name;     // what follows `jetddp`: "solve", "compare", ...
  const char* summary;  // for `jetddp --help`; continuation lines start with spaces
  int (*run)(int argc, const char* const* argv, int first);  // argv[first..]: its flags
};

// Every command, in the order of `jetddp --help`.
const std::vector<CommandEntry>& commandTable();
// nullptr when `name` is no command.
const CommandEntry* findCommand(const std::string& name);
// `jetddp --help`: the commands of the table with their summaries.
std::string programUsage();

// The whole program: `argv[1]` names the command (or --help, --version), the rest are its
// flags; returns the exit code. The program's main() is this call, and so is the main() of a
// user's own program over the problems it registers (app/problem_from_factory.hpp):
//
//   int main(int argc, char** argv) {
//     jetddp::registerProblem(armEntry());
//     return jetddp::runProgram(argc, argv);    // arm solve --problem arm --loss l1 ...
//   }
// A closed pipe and a file-size limit become write errors (SIGPIPE, SIGXFSZ ignored); output
// that could not be written makes the exit code 1.
int runProgram(int argc, char** argv);

}  // namespace jetddp
