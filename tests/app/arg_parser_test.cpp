// ArgParser: every malformed command line is a UsageError naming the flag; values are read
// whole, finite and within their range (no cast of an out-of-range double to int).
#include "app/arg_parser.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <string>
#include <vector>

namespace jetddp {
namespace {

ArgParser parsed(std::vector<const char*> argv) {
  ArgParser args;
  args.declare({"--beta", "B", "shape", "1e-3"});
  args.declare({"--T", "N", "knots", "200"});
  args.declare({"--json", "", "switch", ""});
  argv.insert(argv.begin(), "prog");
  args.parse(static_cast<int>(argv.size()), argv.data(), 1);
  return args;
}

std::string parseError(std::vector<const char*> argv) {
  try {
    parsed(std::move(argv));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgParser, ReadsValuesSwitchesAndNegativeNumbers) {
  const ArgParser a = parsed({"--beta", "-0.5", "--T=30", "--json"});
  EXPECT_EQ(a.number("--beta", 1.0), -0.5);
  EXPECT_EQ(a.integer("--T", 200, 2, 1000), 30);
  EXPECT_TRUE(a.has("--json"));
  EXPECT_EQ(parsed({}).integer("--T", 200, 2, 1000), 200);  // the fallback is not checked
  EXPECT_EQ(a.givenFlags(), (std::vector<std::string>{"--T", "--beta", "--json"}));
}

TEST(ArgParser, RepeatableFlagsJoinTheirValuesInOrder) {
  ArgParser args;
  args.declare({"--obstacle", "X,Y,Z,R", "a sphere", "", true});
  args.declare({"--T", "N", "knots", "200"});
  const std::vector<const char*> argv = {"prog", "--obstacle", "1,0,1,0.2",
                                         "--T",  "5",          "--obstacle=0,1,1,0.3"};
  args.parse(static_cast<int>(argv.size()), argv.data(), 1);
  EXPECT_EQ(args.numbers("--obstacle", {}), (std::vector<double>{1, 0, 1, 0.2, 0, 1, 1, 0.3}));
  EXPECT_NE(args.help().find("(repeatable)"), std::string::npos);
  const std::vector<const char*> twice = {"prog", "--T", "5", "--T", "6"};
  EXPECT_THROW(args.parse(static_cast<int>(twice.size()), twice.data(), 1), UsageError);
}

TEST(ArgParser, RefusesMalformedCommandLines) {
  EXPECT_EQ(parseError({"--gamma", "1"}), "unknown flag '--gamma'");
  EXPECT_EQ(parseError({"3"}), "unexpected argument '3'");
  EXPECT_EQ(parseError({"--beta"}), "flag --beta needs a value");
  EXPECT_EQ(parseError({"--beta", "--T", "3"}), "flag --beta needs a value, got the flag --T");
  EXPECT_EQ(parseError({"--json=1"}), "flag --json takes no value");
  EXPECT_EQ(parseError({"--T", "3", "--T", "4"}), "flag --T is given twice");
  EXPECT_EQ(parseError({"--json", "--json"}), "flag --json is given twice");
}

std::string valueError(const char* flag, const char* value, const Range& range) {
  try {
    parsed({flag, value}).number(flag, 0.0, range);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgParser, NumbersAreWholeFiniteAndInRange) {
  EXPECT_EQ(valueError("--beta", "abc", Range()), "--beta: 'abc' is not a number");
  EXPECT_EQ(valueError("--beta", "1e-3x", Range()), "--beta: '1e-3x' is not a number");
  EXPECT_EQ(valueError("--beta", "", Range()), "--beta: '' is not a number");
  EXPECT_EQ(valueError("--beta", "1e999", Range()), "--beta: '1e999' is not a number");
  EXPECT_EQ(valueError("--beta", "nan", Range()), "--beta must be finite, got 'nan'");
  EXPECT_EQ(valueError("--beta", "inf", nonNegative()),
            "--beta must be finite and >= 0, got 'inf'");
  EXPECT_EQ(valueError("--beta", "0", positive()), "--beta must be finite and > 0, got '0'");
  EXPECT_EQ(valueError("--beta", "2", {0.0, 1.0}), "--beta must be in [0, 1], got '2'");
  EXPECT_EQ(valueError("--beta", "1", {0.0, 1.0}), "");
  EXPECT_EQ(valueError("--beta", "0", {0.0, 1.0, true}), "--beta must be in (0, 1], got '0'");
}

std::string integerError(const char* value) {
  try {
    parsed({"--T", value}).integer("--T", 0, 2, 100000);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgParser, IntegersAreCheckedBeforeTheCast) {
  for (const char* bad :
       {"1.5", "1e10", "-5", "1", "100001", "2147483648", "-2147483649", "nan", "inf", "1e308"})
    EXPECT_EQ(integerError(bad),
              std::string("--T must be an integer in [2, 100000], got '") + bad + "'")
        << bad;
  EXPECT_EQ(integerError("2e3"), "");
  EXPECT_EQ(parsed({"--T", "2147483647"}).integer("--T", 0, 0, INT_MAX), INT_MAX);
}

TEST(ArgParser, ListsCheckEveryItem) {
  const ArgParser a = parsed({"--beta", "1e-3,2e-3"});
  EXPECT_EQ(a.numbers("--beta", {}, positive()), (std::vector<double>{1e-3, 2e-3}));
  try {
    parsed({"--beta", "1,0"}).numbers("--beta", {}, positive());
    ADD_FAILURE() << "accepted 0";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--beta: values must be finite and > 0, got '0'");
  }
  EXPECT_THROW(parsed({"--beta", ","}).numbers("--beta", {}), UsageError);
  EXPECT_EQ(splitList("a,,b,"), (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace jetddp
