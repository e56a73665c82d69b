#include "app/arg_parser.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace jetddp {

double parseNumber(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw UsageError(what + ": '" + text + "' is not a number");
  return v;
}

std::string Range::describe() const {
  const auto text = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  if (low == -HUGE_VAL && high == HUGE_VAL) return "finite";
  if (high == HUGE_VAL) return std::string("finite and ") + (low_open ? "> " : ">= ") + text(low);
  if (low == -HUGE_VAL) return "finite and <= " + text(high);
  return "in " + std::string(low_open ? "(" : "[") + text(low) + ", " + text(high) + "]";
}

bool Range::contains(double v) const {
  return std::isfinite(v) && (low_open ? v > low : v >= low) && v <= high;
}

void ArgParser::declare(const FlagSpec& flag) {
  if (values_.count(flag.name) || switches_.count(flag.name)) return;
  flags_.push_back(flag);
  (flag.meta.empty() ? switches_ : values_).insert(flag.name);
  if (flag.repeatable) repeatable_.insert(flag.name);
}

std::vector<std::string> ArgParser::givenFlags() const {
  std::vector<std::string> names;
  for (const auto& [name, value] : given_) names.push_back(name);
  return names;
}

std::string ArgParser::help() const {
  constexpr std::size_t kColumn = 21, kWidth = 96;
  std::string out;
  for (const FlagSpec& f : flags_) {
    std::string head = "  " + f.name + (f.meta.empty() ? "" : " " + f.meta);
    std::string text = f.help + (f.fallback.empty() ? "" : " (default " + f.fallback + ")") +
                       (f.repeatable ? " (repeatable)" : "");
    // Greedy word wrap of the text into the column right of the flag.
    std::vector<std::string> lines(1);
    std::stringstream words(text);
    for (std::string word; words >> word;) {
      if (!lines.back().empty() && kColumn + lines.back().size() + 1 + word.size() > kWidth)
        lines.emplace_back();
      lines.back() += (lines.back().empty() ? "" : " ") + word;
    }
    if (head.size() + 1 > kColumn) {
      out += head + "\n";
      head.clear();
    }
    for (const std::string& line : lines) {
      head.resize(kColumn, ' ');
      out += head + line + "\n";
      head.clear();
    }
  }
  return out;
}

void ArgParser::parse(int argc, const char* const* argv, int first) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    std::string inline_value;
    bool has_inline = false;
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_inline = true;
    }
    const bool known = switches_.count(arg) || values_.count(arg);
    const bool again = known && given_.count(arg) > 0;
    if (again && !repeatable_.count(arg)) throw UsageError("flag " + arg + " is given twice");
    // A repeatable flag's values are joined with commas (FlagSpec::repeatable).
    const auto store = [&](const std::string& value) {
      given_[arg] = again ? given_[arg] + "," + value : value;
    };
    if (switches_.count(arg)) {
      if (has_inline) throw UsageError("flag " + arg + " takes no value");
      given_[arg] = "";
    } else if (values_.count(arg)) {
      if (has_inline) {
        store(inline_value);
      } else {
        if (i + 1 >= argc) throw UsageError("flag " + arg + " needs a value");
        const std::string next = argv[i + 1];
        // "--beta --lambda 3": the value is missing, not "--lambda" (negative numbers such as
        // "-1" are values).
        if (next.rfind("--", 0) == 0)
          throw UsageError("flag " + arg + " needs a value, got the flag " + next);
        store(argv[++i]);
      }
    } else {
      throw UsageError(arg.rfind("-", 0) == 0 ? "unknown flag '" + arg + "'"
                                              : "unexpected argument '" + arg + "'");
    }
  }
}

std::string ArgParser::value(const std::string& name, const std::string& fallback) const {
  const auto it = given_.find(name);
  return it == given_.end() ? fallback : it->second;
}

double ArgParser::number(const std::string& name, double fallback, const Range& range) const {
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  const double v = parseNumber(it->second, name);
  if (!range.contains(v))
    throw UsageError(name + " must be " + range.describe() + ", got '" + it->second + "'");
  return v;
}

int ArgParser::integer(const std::string& name, int fallback, int low, int high) const {
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  const double v = parseNumber(it->second, name);
  // Range first: casting a double outside int's range is undefined behaviour.
  if (!(v >= low && v <= high) || v != std::floor(v))
    throw UsageError(name + " must be an integer in [" + std::to_string(low) + ", " +
                     std::to_string(high) + "], got '" + it->second + "'");
  return static_cast<int>(v);
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<double> ArgParser::numbers(const std::string& name, const std::vector<double>& fallback,
                                       const Range& range) const {
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  std::vector<double> out;
  std::stringstream ss(it->second);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const double v = parseNumber(item, name);
    if (!range.contains(v))
      throw UsageError(name + ": values must be " + range.describe() + ", got '" + item + "'");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(name + ": needs at least one number");
  return out;
}

}  // namespace jetddp
