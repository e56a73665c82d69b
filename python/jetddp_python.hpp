// Exposing a user's own C++ model to Python: one ProblemEntry (the same as a built-in problem's
// file in app/problems/) and one call in the user's pybind11 module. The module then offers
// `name(**settings)`, returning a jetddp.Problem that jetddp.solve, jetddp.grid (threads or
// Dask) and jetddp.plot take like a built-in one; the settings are the program's run flags
// (loss, beta, lam, T, dt, umin, umax, max_iter, ...) and the entry's own.
//
//   #include "app/problem_from_factory.hpp"
//   #include "python/jetddp_python.hpp"
//   jetddp::ShootingProblem<Boat> makeBoat(const jetddp::ProblemSettings& s);  // knots, dt, loss
//   jetddp::ProblemEntry boatEntry() {
//     jetddp::FactoryProblem defaults;  defaults.knots = 81;  defaults.dt = 0.05;
//     return jetddp::problemFromFactory<Boat>("boat", "moor a boat", makeBoat, goal, defaults);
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
