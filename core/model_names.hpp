// Names of a model's state coordinates and controls, for output files and plots.
//
// A model may offer them as (static or const) member functions
//   std::vector<std::string> stateNames() const;     // NX names
//   std::vector<std::string> controlNames() const;   // NU names
// (the cart-pole: p, theta, pdot, thetadot / force). Without them, or when a list has the
// wrong length, the names are x0..x{NX-1} and u0..u{NU-1}.
//
//   std::vector<std::string> names = jetddp::stateNamesOf(problem.model);
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/model_traits.hpp"

namespace jetddp {

namespace detail {
template <class M, class = void>
struct HasStateNames : std::false_type {};
template <class M>
struct HasStateNames<M, std::void_t<decltype(std::declval<const M&>().stateNames())>>
    : std::true_type {};
template <class M, class = void>
struct HasControlNames : std::false_type {};
template <class M>
struct HasControlNames<M, std::void_t<decltype(std::declval<const M&>().controlNames())>>
    : std::true_type {};

inline std::vector<std::string> numberedNames(const char* prefix, int count) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}
}  // namespace detail

// The model's stateNames() when it has NX of them, else x0, x1, ...
template <class Model>
std::vector<std::string> stateNamesOf(const Model& model) {
  constexpr int NX = ModelTraits<Model>::NX;
  if constexpr (detail::HasStateNames<Model>::value) {
    std::vector<std::string> names = model.stateNames();
    if (static_cast<int>(names.size()) == NX) return names;
  }
  return detail::numberedNames("x", NX);
}

// The model's controlNames() when it has NU of them, else u0, u1, ...
template <class Model>
std::vector<std::string> controlNamesOf(const Model& model) {
  constexpr int NU = ModelTraits<Model>::NU;
  if constexpr (detail::HasControlNames<Model>::value) {
    std::vector<std::string> names = model.controlNames();
    if (static_cast<int>(names.size()) == NU) return names;
  }
  return detail::numberedNames("u", NU);
}

}  // namespace jetddp
