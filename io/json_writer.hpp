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

class JsonWriter {
 public:
  JsonWriter& field(const std::string& key, const std::string& value);
  JsonWriter& field(const std::string& key, const char* value);
  JsonWriter& field(const std::string& key, double value);
  JsonWriter& field(const std::string& key, long long value);
  JsonWriter& field(const std::string& key, int value) {
    return field(key, static_cast<long long>(value));
  }
  JsonWriter& field(const std::string& key, std::size_t value) {
    return field(key, static_cast<long long>(value));
  }
  JsonWriter& field(const std::string& key, bool value);
  JsonWriter& field(const std::string& key, const std::vector<double>& values);
  JsonWriter& field(const std::string& key, const std::vector<std::string>& values);
  // A member whose value is JSON text made elsewhere (a nested object or array), as is.
  JsonWriter& rawField(const std::string& key, const std::string& json);
  std::string str() const;

  static std::string quote(const std::string& text);
  static std::string number(double value);

 private:
  void key(const std::string& name);
  std::ostringstream body_;
  bool first_ = true;
};

}  // namespace jetddp
