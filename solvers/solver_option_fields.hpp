// Every numeric and on/off field of SolverOptions by name, for the program's --solver-options
// and Python's solver_options=: a field needs no flag of its own to be set.
//
//   forEachSolverOption(f)   f(name, &SolverOptions::member) for each field (int, double, bool)
//   setSolverOption(o, "line_search_steps", "20")   // InvalidInput on an unknown name or value
//   setSolverOptions(o, "armijo_fraction=0.2,line_search_steps=20")
// The values are checked by SolverOptions::validate() when a solver is made.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// f(name, member) for each settable field (the file header).
template <class F>
void forEachSolverOption(F&& f) {
  f("max_iterations", &SolverOptions::max_iterations);
  f("gradient_tolerance", &SolverOptions::gradient_tolerance);
  f("cost_tolerance", &SolverOptions::cost_tolerance);
  f("stationarity_tolerance", &SolverOptions::stationarity_tolerance);
  f("stationarity_absolute", &SolverOptions::stationarity_absolute);
  f("stationarity_from_zero_controls", &SolverOptions::stationarity_from_zero_controls);
  f("reg_init", &SolverOptions::reg_init);
  f("reg_min", &SolverOptions::reg_min);
  f("reg_max", &SolverOptions::reg_max);
  f("reg_factor", &SolverOptions::reg_factor);
  f("step_decrease_threshold", &SolverOptions::step_decrease_threshold);
  f("line_search_steps", &SolverOptions::line_search_steps);
  f("armijo_fraction", &SolverOptions::armijo_fraction);
  f("negative_step_factor", &SolverOptions::negative_step_factor);
  f("smoothing_stages", &SolverOptions::smoothing_stages);
  f("smoothing_ratio", &SolverOptions::smoothing_ratio);
  f("smoothing_width", &SolverOptions::smoothing_width);
  f("smoothing_tolerance", &SolverOptions::smoothing_tolerance);
  f("smoothing_stage_iterations", &SolverOptions::smoothing_stage_iterations);
  f("smoothing_always", &SolverOptions::smoothing_always);
  f("steps_within_pieces", &SolverOptions::steps_within_pieces);
  f("one_sided_breakpoints", &SolverOptions::one_sided_breakpoints);
  f("settle_support", &SolverOptions::settle_support);
  f("settle_iterations", &SolverOptions::settle_iterations);
  f("settle_fraction", &SolverOptions::settle_fraction);
  f("settle_min_step", &SolverOptions::settle_min_step);
  f("polish_support", &SolverOptions::polish_support);
  f("polish_steps", &SolverOptions::polish_steps);
  f("clamp_controls", &SolverOptions::clamp_controls);
  f("max_time_s", &SolverOptions::max_time_s);
  f("threads", &SolverOptions::threads);
  f("thread_min_work_s", &SolverOptions::thread_min_work_s);
  f("thread_min_knot_work_s", &SolverOptions::thread_min_knot_work_s);
  f("interleave_max_ratio", &SolverOptions::interleave_max_ratio);
}

// "max_iterations, gradient_tolerance, ...": the names, for messages and help.
inline std::string solverOptionNames() {
  std::string out;
  forEachSolverOption(
      [&](const char* name, auto) { out += (out.empty() ? "" : ", ") + std::string(name); });
  return out;
}

// Sets the field named name from text; InvalidInput naming the field and value otherwise.
inline void setSolverOption(SolverOptions& options, const std::string& name,
                            const std::string& value) {
  bool found = false;
  forEachSolverOption([&](const char* field_name, auto member) {
    if (found || name != field_name) return;
    found = true;
    using Value = std::decay_t<decltype(options.*member)>;
    const std::string where = concat("solver option ", name, "=", value);
    if constexpr (std::is_same_v<Value, bool>) {
      require(value == "1" || value == "0" || value == "true" || value == "false", where,
              ": expected 1, 0, true or false");
      options.*member = value == "1" || value == "true";
    } else {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(value.c_str(), &end);
      require(!value.empty() && end == value.c_str() + value.size() && errno == 0 && !std::isnan(v),
              where, ": not a number");
      if constexpr (std::is_same_v<Value, int>) {
        require(v == std::floor(v) && std::abs(v) <= 2e9, where, ": expected an integer");
        options.*member = static_cast<int>(v);
      } else {
        options.*member = v;
      }
    }
  });
  require(found, "unknown solver option '", name, "': expected one of ", solverOptionNames());
}

// NAME=VALUE pairs separated by commas.
inline void setSolverOptions(SolverOptions& options, const std::string& assignments) {
  std::stringstream ss(assignments);
  for (std::string item; std::getline(ss, item, ',');) {
    const std::size_t eq = item.find('=');
    require(eq != std::string::npos && eq > 0, "solver option '", item, "': expected NAME=VALUE");
    setSolverOption(options, item.substr(0, eq), item.substr(eq + 1));
  }
}

}  // namespace jetddp
