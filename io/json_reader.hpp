// Reading JSON (RFC 8259): the summary.json and scene.json of a run folder, read back by
// `jetddp view` and the library's view functions.
//
// parseJson(text, source) returns a JsonValue tree: null, true/false, numbers (as double,
// parsed by strtod), strings (UTF-8, with \" \\ \/ \b \f \n \r \t and \uXXXX escapes, surrogate
// pairs joined), arrays and objects (members in file order; a repeated key is an error).
// Nesting deeper than kMaxJsonDepth (256) is refused, so a hostile file cannot exhaust the
// stack. Errors are InvalidInput naming the source, line and column:
//   "r/summary.json line 3 column 14: expected ',' or '}' after a member, got 'x'".
//
//   jetddp::JsonValue s = jetddp::readJsonFile("run/summary.json");
//   double cost = s.at("cost").number();
//   for (const auto& name : s.at("control_names").array()) use(name.string());
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "io/input_files.hpp"

namespace jetddp {

// The deepest nesting parseJson accepts.
inline constexpr int kMaxJsonDepth = 256;

// One JSON value: null, a boolean, a number, a string, an array or an object.
class JsonValue {
 public:
  // Which of the six it is.
  enum class Type { Null, Bool, Number, String, Array, Object };

  JsonValue() = default;  // null
  // A boolean value.
  static JsonValue makeBool(bool b);
  // A number.
  static JsonValue makeNumber(double v);
  // A string (UTF-8).
  static JsonValue makeString(std::string s);
  // An array of these items.
  static JsonValue makeArray(std::vector<JsonValue> items);
  // An object of these members, in this order.
  static JsonValue makeObject(std::vector<std::pair<std::string, JsonValue>> members);

  // Which of the six it is.
  Type type() const { return type_; }
  // It is null.
  bool isNull() const { return type_ == Type::Null; }
  // It is a number.
  bool isNumber() const { return type_ == Type::Number; }
  // It is a string.
  bool isString() const { return type_ == Type::String; }
  // It is an array.
  bool isArray() const { return type_ == Type::Array; }
  // It is an object.
  bool isObject() const { return type_ == Type::Object; }

  // The value; InvalidInput naming `what` and the actual type when it is another type.
  bool boolean(const std::string& what = "value") const;
  // The number (as boolean() for another type).
  double number(const std::string& what = "value") const;
  // The string (as boolean() for another type).
  const std::string& string(const std::string& what = "value") const;
  // The array's items (as boolean() for another type).
  const std::vector<JsonValue>& array(const std::string& what = "value") const;
  // The object's members in file order (as boolean() for another type).
  const std::vector<std::pair<std::string, JsonValue>>& members(
      const std::string& what = "value") const;

  // Object member `key`, or nullptr when absent (InvalidInput when this is not an object).
  const JsonValue* find(const std::string& key) const;
  // Object member `key`; InvalidInput "no field 'key'" when absent.
  const JsonValue& at(const std::string& key) const;

 private:
  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

// "null", "a boolean", "a number", "a string", "an array", "an object" (for messages).
const char* to_string(JsonValue::Type type);

// The value of JSON `text`; InvalidInput naming `source`, the line and the column otherwise.
JsonValue parseJson(const std::string& text, const std::string& source);
// Reads a regular file of at most `max_bytes` as a run's input (io/input_files.hpp: a device,
// FIFO or directory is refused before it is opened) and parses it; messages name the path.
JsonValue readJsonFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace jetddp
