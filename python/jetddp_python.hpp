// Exposing a user's own C++ model to Python: one ProblemEntry (the same as a built-in problem's
// file in app/problems/) and one call in the user's pybind11 module. The module then offers
// `name(**settings)`, returning a jetddp.Problem that jetddp.solve, jetddp.grid (threads or
// Dask) and jetddp.plot take like a built-in one; the settings are the program's run flags
// (loss, beta, lam, T, dt, umin, umax, max_iter, ...) and the entry's own.
//
//   #include "python/jetddp_python.hpp"
//   jetddp::ProblemEntry boatEntry() {
//     jetddp::ProblemEntry e;
//     e.name = "boat";
//     e.description = "moor a boat";
//     e.defaults = [](jetddp::LossKind loss) { ...; return jetddp::defaultsOf(s, o, lo, hi); };
//     e.prepare = [](const jetddp::ArgParser&, const jetddp::RunSettings& run) {
//       BoatSettings s;  jetddp::takeRunSettings(s, run);
//       return jetddp::preparedProblem(makeBoatMooring(s), goal, run, jetddp::NoExtras{});
//     };
//     return e;
//   }
//   PYBIND11_MODULE(my_models, m) { jetddp::python::exposeProblem(m, boatEntry()); }
//
//   >>> import jetddp, my_models
//   >>> jetddp.solve(my_models.boat(lam=0.1)).cost
//
// Build it with jetddp_add_python_model(target source...) from find_package(jetddp COMPONENTS
// python) against an installed JetDDP (links jetddp::program), or jetddp_add_python_module in
// this tree (python/CMakeLists.txt); the same compiler as the jetddp module (the problem type is
// shared between the two). The full example: examples/python_model/.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "app/run_solver.hpp"
#include "python/problem_handle.hpp"

namespace jetddp::python {

// Adds the function `pythonName(entry.name)(**settings) -> jetddp.Problem` to `m`. Imports
// jetddp (which registers ProblemHandle); its factory keeps the function picklable by name,
// so that Dask workers rebuild the problem from (function, settings).
inline void exposeProblem(pybind11::module_& m, ProblemEntry entry) {
  const std::string name = pythonName(entry.name);
  pybind11::module_ jetddp = pybind11::module_::import("jetddp");
  m.attr(name.c_str()) =
      jetddp.attr("problem_factory")(ProblemHandle{std::move(entry)}, m.attr("__name__"), name);
}

}  // namespace jetddp::python
