// A minimal JSON object writer for the program's summaries (flat objects, arrays of numbers
// or strings; nested values through rawField). Non-finite numbers become null, as JSON has
// no NaN.
//
//   jetddp::JsonWriter w;
//   w.field("status", "converged");  w.field("cost", 0.41);  w.field("iterations", 312);
//   std::string text = w.str();   // {"status": "converged", "cost": 0.41, "iterations": 312}
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace jetddp {

// Writes one JSON object, member by member, in the order of the calls.
class JsonWriter {
 public:
  // A string member (escaped).
  JsonWriter& field(const std::string& key, const std::string& value);
  // A string member from a C string.
  JsonWriter& field(const std::string& key, const char* value);
  // A number to 17 significant digits (null when not finite).
  JsonWriter& field(const std::string& key, double value);
  // An integer member.
  JsonWriter& field(const std::string& key, long long value);
  // An integer member.
  JsonWriter& field(const std::string& key, int value) {
    return field(key, static_cast<long long>(value));
  }
  // A count member.
  JsonWriter& field(const std::string& key, std::size_t value) {
    return field(key, static_cast<long long>(value));
  }
  // true or false.
  JsonWriter& field(const std::string& key, bool value);
  // An array of numbers (each as the double field).
  JsonWriter& field(const std::string& key, const std::vector<double>& values);
  // An array of strings.
  JsonWriter& field(const std::string& key, const std::vector<std::string>& values);
  // A member whose value is JSON text made elsewhere (a nested object or array), as is.
  JsonWriter& rawField(const std::string& key, const std::string& json);
  // The object so far, braces included.
  std::string str() const;

  // `text` as a JSON string literal, quotes and escapes included.
  static std::string quote(const std::string& text);
  // `value` as JSON: 17 significant digits, null when not finite.
  static std::string number(double value);

 private:
  void key(const std::string& name);
  std::ostringstream body_;
  bool first_ = true;
};

}  // namespace jetddp
