// Command-line flags of the form --name VALUE, --name=VALUE and --switch.
//
// Flags are declared first (with or without a value); parse() rejects anything else with a
// UsageError that names the flag, so the program can print one line and exit with code 2.
//
//   jetddp::ArgParser args;
//   args.declareValue("--loss");  args.declareSwitch("--json");
//   args.parse(argc, argv, 2);                 // skip program name and sub-command
//   std::string loss = args.value("--loss", "huber");
//   double beta = args.number("--beta", 1e-3); // UsageError on "abc"
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace jetddp {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  void declareValue(const std::string& name) { values_.insert(name); }
  void declareSwitch(const std::string& name) { switches_.insert(name); }
  void parse(int argc, const char* const* argv, int first);

  bool has(const std::string& name) const { return given_.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  // A comma-separated list of numbers ("1e-3" or "1e-3,2e-3").
  std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback) const;

 private:
  std::set<std::string> values_, switches_;
  std::map<std::string, std::string> given_;
};

// The non-empty items of a comma-separated list ("boxfddp,lbfgs" -> {"boxfddp", "lbfgs"}).
std::vector<std::string> splitList(const std::string& text);

// Parses a whole string as a double; UsageError naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);

}  // namespace jetddp
