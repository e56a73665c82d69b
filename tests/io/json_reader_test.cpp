// parseJson: RFC 8259 values read exactly, every malformed input refused with line and column,
// nesting bounded; readJsonFile refuses what is not a regular file.
#include "io/json_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace jetddp {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseJson(text, "x.json");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReader, ReadsEveryKindOfValue) {
  const JsonValue v = parseJson(
      " {\"a\": [1, -2.5e3, 0, 1e-320], \"b\": {\"c\": true, \"d\": false, \"e\": null},\n"
      "  \"s\": \"q\\\"\\\\\\/\\b\\f\\n\\r\\t\\u00e9\\ud83d\\ude00\"} ",
      "x.json");
  ASSERT_TRUE(v.isObject());
  const auto& a = v.at("a").array();
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].number(), 1.0);
  EXPECT_EQ(a[1].number(), -2500.0);
  EXPECT_EQ(a[2].number(), 0.0);
  EXPECT_GT(a[3].number(), 0.0);  // a subnormal is a value, not an error
  EXPECT_TRUE(v.at("b").at("c").boolean());
  EXPECT_FALSE(v.at("b").at("d").boolean());
  EXPECT_TRUE(v.at("b").at("e").isNull());
  EXPECT_EQ(v.at("s").string(), "q\"\\/\b\f\n\r\t\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_EQ(v.find("none"), nullptr);
  // Members keep the file's order.
  EXPECT_EQ(v.members()[0].first, "a");
  EXPECT_EQ(v.members()[2].first, "s");
}

TEST(JsonReader, NumbersRoundTripTheWritersDigits) {
  // summary.json writes %.17g: reading it back gives the same double.
  for (double x : {0.1, 1.0 / 3.0, 11.890080973729047, 2.2817574386289584e-05, -1e300}) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x);
    EXPECT_EQ(parseJson(text, "x").number(), x) << text;
  }
}

TEST(JsonReader, MalformedInputNamesLineAndColumn) {
  EXPECT_EQ(errorOf("{\"a\": 1,\n \"b\" 2}"),
            "x.json line 2 column 6: expected ':' after the member name, got '2'");
  EXPECT_EQ(errorOf("[1, 2"),
            "x.json line 1 column 6: expected ',' or ']' after an item, got "
            "'the end'");
  EXPECT_EQ(errorOf(""), "x.json line 1 column 1: expected a value, got the end");
  EXPECT_EQ(errorOf("{\"a\": 1, \"a\": 2}"),
            "x.json line 1 column 13: the member 'a' appears twice");
  EXPECT_EQ(errorOf("[1] x"), "x.json line 1 column 5: expected the end of the document, got 'x'");
  EXPECT_EQ(errorOf("\"abc"), "x.json line 1 column 5: the string is not closed");
  EXPECT_EQ(errorOf("\"a\tb\""), "x.json line 1 column 3: a control character in a string");
  EXPECT_EQ(errorOf("\"\\x\""), "x.json line 1 column 3: unknown escape '\\x' in a string");
  EXPECT_EQ(errorOf("\"\\ud800\""), "x.json line 1 column 8: a lone UTF-16 surrogate in a string");
  EXPECT_EQ(errorOf("\"\\u12g4\""),
            "x.json line 1 column 6: expected 4 hex digits after \\u, got 'g'");
  // Numbers as the grammar has them, not as strtod would take them.
  EXPECT_EQ(errorOf("01"), "x.json line 1 column 2: expected the end of the document, got '1'");
  EXPECT_EQ(errorOf("1."), "x.json line 1 column 3: expected a digit after '.', got 'the end'");
  EXPECT_EQ(errorOf("-"), "x.json line 1 column 2: expected a digit, got 'the end'");
  EXPECT_EQ(errorOf("1e"),
            "x.json line 1 column 3: expected a digit in the exponent, got 'the end'");
  EXPECT_EQ(errorOf("NaN"), "x.json line 1 column 1: expected a value, got 'N'");
  EXPECT_EQ(errorOf("inf"), "x.json line 1 column 1: expected a value, got 'i'");
  EXPECT_EQ(errorOf("0x10"), "x.json line 1 column 2: expected the end of the document, got 'x'");
  EXPECT_EQ(errorOf("1e999"), "x.json line 1 column 1: the number 1e999 is out of range");
  EXPECT_EQ(errorOf("tru"), "x.json line 1 column 1: expected a value, got 't'");
}

TEST(JsonReader, DeepNestingIsRefusedNotACrash) {
  EXPECT_NO_THROW(
      parseJson(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']'), "x"));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(errorOf(deep), "x.json line 1 column 258: nested deeper than 256 levels");
}

TEST(JsonReader, TypeErrorsNameTheField) {
  const JsonValue v = parseJson("{\"n\": \"text\"}", "x.json");
  try {
    v.at("n").number("summary.n");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "summary.n: expected a number, got a string");
  }
  try {
    v.at("missing");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "no field 'missing'");
  }
}

TEST(JsonReader, FilesThatAreNotRegularAreRefusedBeforeReading) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_json_reader_test";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(readJsonFile(dir.string()), InvalidInput);  // a directory
  EXPECT_THROW(readJsonFile("/dev/zero"), InvalidInput);   // a device: never read
  EXPECT_THROW(readJsonFile((dir / "none.json").string()), InvalidInput);
  std::ofstream(dir / "big.json") << "[" << std::string(200, ' ') << "]";
  EXPECT_EQ(readJsonFile((dir / "big.json").string()).array().size(), 0u);
  try {
    readJsonFile((dir / "big.json").string(), 100);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("202 bytes, more than the 100"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jetddp
