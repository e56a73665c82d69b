// The program's commands as a table: name, the lines of `jetddp --help` that describe it, and
// the function that runs it. main.cpp dispatches through it and prints its help from it, so a
// new command is one entry here (and its file).
//
//   const jetddp::CommandEntry* c = jetddp::findCommand("solve");
//   return c->run(argc, argv, 2);
#pragma once

#include <string>
#include <vector>

namespace jetddp {

struct CommandEntry {
  const char* name;
  const char* summary;  // for `jetddp --help`; continuation lines start with spaces
  int (*run)(int argc, const char* const* argv, int first);
};

const std::vector<CommandEntry>& commandTable();
// nullptr when `name` is no command.
const CommandEntry* findCommand(const std::string& name);
// `jetddp --help`: the commands of the table with their summaries.
std::string programUsage();

}  // namespace jetddp
