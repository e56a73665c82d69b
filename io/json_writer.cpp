#include "io/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace jetddp {

std::string JsonWriter::quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonWriter::number(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

void JsonWriter::key(const std::string& name) {
  body_ << (first_ ? "" : ",\n  ") << quote(name) << ": ";
  first_ = false;
}

JsonWriter& JsonWriter::field(const std::string& k, const std::string& value) {
  key(k);
  body_ << quote(value);
  return *this;
}
JsonWriter& JsonWriter::field(const std::string& k, const char* value) {
  return field(k, std::string(value));
}
JsonWriter& JsonWriter::field(const std::string& k, double value) {
  key(k);
  body_ << number(value);
  return *this;
}
JsonWriter& JsonWriter::field(const std::string& k, long long value) {
  key(k);
  body_ << value;
  return *this;
}
JsonWriter& JsonWriter::field(const std::string& k, bool value) {
  key(k);
  body_ << (value ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::field(const std::string& k, const std::vector<double>& values) {
  key(k);
  body_ << "[";
  for (std::size_t i = 0; i < values.size(); ++i) body_ << (i ? ", " : "") << number(values[i]);
  body_ << "]";
  return *this;
}
JsonWriter& JsonWriter::field(const std::string& k, const std::vector<std::string>& values) {
  key(k);
  body_ << "[";
  for (std::size_t i = 0; i < values.size(); ++i) body_ << (i ? ", " : "") << quote(values[i]);
  body_ << "]";
  return *this;
}

JsonWriter& JsonWriter::rawField(const std::string& k, const std::string& json) {
  key(k);
  body_ << json;
  return *this;
}

std::string JsonWriter::str() const { return "{\n  " + body_.str() + "\n}"; }

}  // namespace jetddp
