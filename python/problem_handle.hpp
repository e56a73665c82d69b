// A problem entry (app/problem_registry.hpp) as a Python object: what the module's solve(),
// solve_cell() and check() take, for a built-in problem and a user's own model alike.
//
// Defined once here and registered by the jetddp module (python/module.cpp); a user's module
// (python/jetddp_python.hpp) hands its own entries over as the same type, which pybind11 shares
// between modules built with the same pybind11 and compiler.
//
//   ProblemHandle h{findProblem("cartpole")};
//   pythonName(h.entry.name);   // "double-integrator" -> "double_integrator"
#pragma once

#include <algorithm>
#include <string>

#include "app/problem_registry.hpp"

namespace jetddp::python {

// A problem entry as the Python object jetddp's functions take.
struct ProblemHandle {
  ProblemEntry entry;  // a built-in problem's or a user's model's
};

// The name of the factory function: a problem name with '-' as '_'.
inline std::string pythonName(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace jetddp::python
