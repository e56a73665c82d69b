#include "app/grid_file.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/arg_parser.hpp"
#include "app/work_limits.hpp"
#include "core/error.hpp"
#include "core/solver_status.hpp"
#include "io/input_files.hpp"

namespace jetddp {

const char* const kGridHeader =
    "loss,beta,lambda,status,iterations,cost,task_cost,control_cost,zero_controls,"
    "zero_controls_tol,final_state_error,solve_time_s,converged,max_abs_control,bounds_violation,"
    "task_reached";

namespace {

constexpr const char* kPrefix = "# jetddp grid configuration: ";
constexpr std::size_t kFields = 16;

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '%' || c == ';' || c == '\n' || c == '\r') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

std::string unescaped(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%') {
      require(i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
                  std::isxdigit(static_cast<unsigned char>(text[i + 2])),
              "a grid configuration value has a broken %-escape");
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::vector<std::string> fieldsOf(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

bool isNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

bool isCount(const std::string& text) {
  if (text.empty() || text.size() > 10) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

// "" when `line` is a well-formed row, else what is wrong with it.
std::string rowProblem(const std::string& line) {
  const std::vector<std::string> f = fieldsOf(line);
  if (f.size() != kFields) return concat("expected ", kFields, " fields, got ", f.size());
  try {
    parseLossKind(f[0]);
  } catch (const InvalidInput&) {
    return concat("'", f[0], "' is not a loss");
  }
  for (std::size_t i : {1u, 2u, 5u, 6u, 7u, 10u, 11u, 13u, 14u})
    if (!isNumber(f[i])) return concat("field ", i + 1, " '", f[i], "' is not a number");
  if (!isSolverStatusName(f[3])) return concat("'", f[3], "' is not a solver status");
  for (std::size_t i : {4u, 8u, 9u})
    if (!isCount(f[i])) return concat("field ", i + 1, " '", f[i], "' is not a count");
  if (f[12] != "0" && f[12] != "1") return concat("converged must be 0 or 1, got '", f[12], "'");
  if (f[15] != "0" && f[15] != "1" && !f[15].empty())
    return concat("task_reached must be 0, 1 or empty, got '", f[15], "'");
  return "";
}

}  // namespace

void GridConfiguration::add(const std::string& name, const std::string& value) {
  fields_.emplace_back(name, value);
}

std::string GridConfiguration::line() const {
  std::string out = kPrefix;
  for (std::size_t i = 0; i < fields_.size(); ++i)
    out += (i ? "; " : "") + fields_[i].first + "=" + escaped(fields_[i].second);
  return out;
}

GridConfiguration GridConfiguration::parse(const std::string& text) {
  require(text.rfind(kPrefix, 0) == 0, "not a grid configuration line");
  GridConfiguration c;
  std::stringstream rest(text.substr(std::string(kPrefix).size()));
  for (std::string item; std::getline(rest, item, ';');) {
    if (!item.empty() && item[0] == ' ') item.erase(0, 1);
    const auto eq = item.find('=');
    require(eq != std::string::npos && eq > 0, "grid configuration item '", item,
            "' is not name=value");
    // Names are ours (letters, digits, '_', '-'): anything else is not a file we wrote, and
    // would not survive line() unchanged (found by fuzzing: fuzz/regressions/grid_resume/).
    for (char ch : item.substr(0, eq))
      require(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-',
              "grid configuration item '", item, "' has a malformed name");
    c.add(item.substr(0, eq), unescaped(item.substr(eq + 1)));
  }
  return c;
}

std::string GridConfiguration::differences(const GridConfiguration& run) const {
  std::string out;
  const auto find = [](const GridConfiguration& c, const std::string& name) -> const std::string* {
    for (const auto& [n, v] : c.fields_)
      if (n == name) return &v;
    return nullptr;
  };
  const auto note = [&](const std::string& name, const std::string* file, const std::string* now) {
    out += (out.empty() ? "" : "; ") + name + ": file " + (file ? *file : "(not set)") +
           ", this run " + (now ? *now : "(not set)");
  };
  for (const auto& [name, value] : fields_) {
    const std::string* now = find(run, name);
    if (!now || *now != value) note(name, &value, now);
  }
  for (const auto& [name, value] : run.fields_)
    if (!find(*this, name)) note(name, nullptr, &value);
  return out;
}

std::string gridCellKey(LossKind loss, double beta, double lambda) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s,%.17g,%.17g", to_string(loss).c_str(), beta, lambda);
  return buf;
}

std::string gridRow(LossKind loss, double beta, double lambda, const SolveSummary& s) {
  const auto number = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::ostringstream out;
  out << gridCellKey(loss, beta, lambda) << ',' << s.status << ',' << s.iterations << ','
      << number(s.cost) << ',' << number(s.task_cost) << ',' << number(s.control_cost) << ','
      << s.zero_controls << ',' << s.zero_controls_tol << ',' << number(s.final_state_error) << ','
      << number(s.solve_time_s) << ',' << (s.converged ? 1 : 0) << ',' << number(s.max_abs_control)
      << ',' << number(s.bounds_violation) << ','
      << (s.taskJudged() ? (s.taskReached() ? "1" : "0") : "") << '\n';
  return out.str();
}

ResumedGrid readGridForResume(const std::string& path, const GridConfiguration& configuration) {
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, error))) return {};
  // The grid this run rewrites: read, checked and bounded like an input, but not recorded as
  // one (it is the run's own output).
  try {
    return parseGridForResume(readRegularFile(path, kMaxGridFileBytes), path, configuration);
  } catch (const InvalidInput& e) {
    throw InvalidInput(concat("--resume: ", e.what()));
  }
}

ResumedGrid parseGridForResume(const std::string& text, const std::string& path,
                               const GridConfiguration& configuration) {
  ResumedGrid grid;
  if (text.empty()) return grid;

  // Lines with their ends; the last one may lack its '\n' (a write cut short).
  std::vector<std::string> lines;
  bool last_complete = true;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    last_complete = end != std::string::npos;
    std::string line = text.substr(start, (last_complete ? end : text.size()) - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = last_complete ? end + 1 : text.size();
  }
  const auto where = [&](std::size_t i) { return concat("--resume: ", path, " line ", i + 1); };

  if (lines[0].rfind("# jetddp grid configuration:", 0) != 0)
    throw UsageError(concat("--resume: ", path,
                            " has no configuration line (not a jetddp grid file, or one written "
                            "before grids recorded their settings): cannot tell what made it"));
  GridConfiguration file_configuration;
  try {
    file_configuration = GridConfiguration::parse(lines[0]);
  } catch (const InvalidInput& e) {
    throw UsageError(concat(where(0), ": ", e.what()));
  }
  const std::string differences = file_configuration.differences(configuration);
  if (!differences.empty())
    throw UsageError(concat("--resume: ", path, " was made with another configuration (",
                            differences, "); use another --out or the same settings"));
  if (lines.size() < 2 || lines[1] != kGridHeader)
    throw UsageError(concat(where(1), ": expected the grid header '", kGridHeader, "'"));

  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    // A row without its line end was being written when the run stopped: even if it parses,
    // its last number may be cut ("30" as "3"), so it is dropped and solved again.
    if (i + 1 == lines.size() && !last_complete) {
      grid.note = concat(where(i), " was cut short (no line end); its cell is solved again");
      break;
    }
    const std::string problem = line.empty() ? "an empty line" : rowProblem(line);
    if (!problem.empty()) throw UsageError(concat(where(i), ": ", problem));
    const std::vector<std::string> f = fieldsOf(line);
    const std::string key = gridCellKey(parseLossKind(f[0]), std::strtod(f[1].c_str(), nullptr),
                                        std::strtod(f[2].c_str(), nullptr));
    if (!grid.keys.insert(key).second)
      throw UsageError(concat(where(i), ": cell ", key, " appears twice"));
    grid.rows += line + "\n";
  }
  return grid;
}

}  // namespace jetddp
