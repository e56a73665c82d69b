// What every command of the program does around its own work: declare its flags, parse them,
// answer --help, and turn errors into the program's exit codes (usage errors and invalid
// values: 2 and one line on stderr; unwritable output: 1).
//
//   int runSolveCommand(int argc, const char* const* argv, int first) {
//     return runCommand("solve", declareSolveFlags, solveUsage, argc, argv, first,
//                       [&](const ArgParser& args) { ...; return 0; });
//   }
#pragma once

#include <iostream>
#include <string>

#include "app/arg_parser.hpp"
#include "core/error.hpp"
#include "io/output_files.hpp"

namespace jetddp {

// Runs a command's body and turns its errors into the program's exit codes: usage errors
// and invalid values (the library's validation of the user's input) give 2 and one line on
// stderr, unwritable output gives 1; otherwise the body's own code.
template <class Body>
int reportingErrors(const char* command, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << " (see jetddp " << command
              << " --help)\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << "\n";
    return 1;
  } catch (const InvalidInput& e) {
    std::cerr << "jetddp " << command << ": " << e.what() << " (see jetddp " << command
              << " --help)\n";
    return 2;
  }
}

// The whole preamble: flags declared by `declare`, parsed from argv[first..], --help printed
// from `usage`, then body(args); every error reported as reportingErrors does.
template <class Declare, class Usage, class Body>
int runCommand(const char* command, Declare&& declare, Usage&& usage, int argc,
               const char* const* argv, int first, Body&& body) {
  return reportingErrors(command, [&] {
    ArgParser args;
    declare(args);
    args.parse(argc, argv, first);
    if (args.has("--help")) {
      std::cout << usage();
      return 0;
    }
    return body(static_cast<const ArgParser&>(args));
  });
}

}  // namespace jetddp
