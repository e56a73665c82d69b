// A state to reach exactly, as an equality constraint of NDX rows on the state's manifold:
//
//   h(x) = difference(goal, x) = 0          (NDX rows: x (-) goal in the tangent space)
//
// Used as a terminal constraint (the goal of a swing-up as a constraint instead of a terminal
// penalty) or a running one (a state to hold). Derivatives by Jets through the state space
// (constraints/autodiff_constraint.hpp); quaternion states are compared on the shorter arc.
//
//   problem.terminal_constraints.push_back(
//       jetddp::stateEquality<Space, 1>(Eigen::Vector4d(0, M_PI, 0, 0), "goal"));
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/autodiff_constraint.hpp"
#include "core/error.hpp"

namespace jetddp {

// The residual of stateEquality(): difference(goal, x).
template <class Space, int NU>
struct StateEqualityResidual {
  Eigen::Matrix<double, Space::NX, 1> goal;  // the state to reach

  // difference(goal, x), NDX rows.

  template <class T>
  Eigen::Matrix<T, Space::NDX, 1> operator()(int, const Eigen::Matrix<T, Space::NX, 1>& x,
                                             const Eigen::Matrix<T, NU, 1>&) const {
    const Eigen::Matrix<T, Space::NX, 1> g = goal.template cast<T>();
    return Space::difference(g, x);
  }
};

// x = goal as an equality constraint; throws InvalidInput for a goal that is not finite.
template <class Space, int NU>
std::shared_ptr<const ConstraintTerm<Space::NX, Space::NDX, NU>> stateEquality(
    const Eigen::Matrix<double, Space::NX, 1>& goal, const std::string& name) {
  for (int i = 0; i < Space::NX; ++i)
    require(std::isfinite(goal[i]), "stateEquality '", name, "': goal[", i, "] is not finite (",
            goal[i], ")");
  using Residual = StateEqualityResidual<Space, NU>;
  return std::make_shared<AutoDiffConstraint<Residual, Space, NU, Space::NDX>>(
      Residual{goal}, ConstraintType::Equality, name);
}

}  // namespace jetddp
