// Command-line flags of the form --name VALUE, --name=VALUE and --switch, declared once with
// their help text and default, so that parsing and the help come from one declaration.
//
// parse() rejects undeclared flags, a flag given twice, a switch given a value and a value
// flag followed by another flag instead of its value, each with a UsageError that names the
// flag, so the program can print one line and exit with code 2. Numbers are read whole
// (strtod), finite, and checked against a Range naming the flag. help() formats the declared
// flags in order.
//
//   jetddp::ArgParser args;
//   args.declare({"--loss", "L", "control loss", "huber"});
//   args.declare({"--json", "", "JSON on stdout", ""});       // no meta: a switch
//   args.parse(argc, argv, 2);                                 // skip program and command
//   std::string loss = args.value("--loss", "huber");
//   double beta = args.number("--beta", 1e-3, jetddp::positive()); // UsageError on "abc", 0
//   int knots = args.integer("--T", 200, 2, 100000);
#pragma once

#include <cmath>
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

// The values a numeric flag accepts: finite, within [low, high] ((low, high] when low_open).
struct Range {
  double low = -HUGE_VAL;  // the least value ...
  double high = HUGE_VAL;  // ... and the largest
  bool low_open = false;   // low itself excluded
  // "finite and > 0", "in [0, 1e+09]", "finite".
  std::string describe() const;
  // v is finite and within the range.
  bool contains(double v) const;
};
// Finite and > 0.
inline Range positive() { return {0.0, HUGE_VAL, true}; }
// Finite and >= 0.
inline Range nonNegative() { return {0.0, HUGE_VAL, false}; }

// One flag as declared: its name, its value's placeholder, its help and default.
struct FlagSpec {
  std::string name;      // "--reg-init"
  std::string meta;      // "R" for a value; "" for a switch
  std::string help;      // what it does
  std::string fallback;  // the default, as shown in the help ("" for none)
  // May be given more than once: the values are joined with commas, in order
  // ("--obstacle 1,0,1,0.2 --obstacle 0,1,1,0.2" reads as "1,0,1,0.2,0,1,1,0.2").
  bool repeatable = false;
};

// The flags of a command: declared, parsed, read back with checks (file header).
class ArgParser {
 public:
  // A flag declared twice keeps its first declaration.
  void declare(const FlagSpec& flag);
  // argv[first ..]; UsageError naming an unknown flag, a missing value or a repeat.
  void parse(int argc, const char* const* argv, int first);

  // The flag was given.
  bool has(const std::string& name) const { return given_.count(name) > 0; }
  // Its value as given, or fallback.
  std::string value(const std::string& name, const std::string& fallback) const;
  // UsageError "--dt must be finite and > 0, got '0'" outside the range (default: finite).
  double number(const std::string& name, double fallback, const Range& range = Range()) const;
  // UsageError "--T must be an integer in [2, 100000], got '-5'" otherwise.
  int integer(const std::string& name, int fallback, int low, int high) const;
  // A comma-separated list of numbers ("1e-3" or "1e-3,2e-3"), each within `range`.
  std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback,
                              const Range& range = Range()) const;
  // The flags given on the command line, in name order.
  std::vector<std::string> givenFlags() const;

  // The declared flags, one block each: "  --name META   help (default ...)", wrapped.
  std::string help() const;

 private:
  std::vector<FlagSpec> flags_;
  std::set<std::string> values_, switches_, repeatable_;
  std::map<std::string, std::string> given_;
};

// The non-empty items of a comma-separated list ("boxfddp,lbfgs" -> {"boxfddp", "lbfgs"}).
std::vector<std::string> splitList(const std::string& text);

// Parses a whole string as a double; UsageError naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);

}  // namespace jetddp
