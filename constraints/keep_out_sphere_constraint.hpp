// A sphere that a point of the state may not enter, as one inequality row:
//
//   g(x) = r^2 - |p(x) - c|^2 <= 0,     p(x) = x[k .. k+2]  (a position stored in the state)
//
// The squared form has no square root (whose derivative is infinite at the centre) and the
// same zero set; its violation is in m^2 (2 r times the depth inside, near the surface).
// Derivatives by Jets through the state space (constraints/autodiff_constraint.hpp). Used for a
// satellite's centre of mass (k = 0 of the rigid body's [p, q, v, w]) or a quadrotor's obstacles.
//
//   problem.constraints.push_back(jetddp::keepOutSphere<Space, 4>(0, {1, 0, 0.5}, 0.2,
//   "obstacle"));
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>

#include "constraints/autodiff_constraint.hpp"
#include "core/error.hpp"

namespace jetddp {

// The residual of keepOutSphere(): r^2 - |x[k .. k+2] - c|^2.
template <int NX, int NU>
struct KeepOutSphereResidual {
  int position;            // k: the first of the position's three coordinates in x
  Eigen::Vector3d centre;  // c, m
  double radius;           // r, m

  // The row r^2 - |x[k .. k+2] - c|^2.

  template <class T>
  Eigen::Matrix<T, 1, 1> operator()(int, const Eigen::Matrix<T, NX, 1>& x,
                                    const Eigen::Matrix<T, NU, 1>&) const {
    const Eigen::Matrix<T, 3, 1> d = x.template segment<3>(position) - centre.cast<T>();
    return Eigen::Matrix<T, 1, 1>(radius * radius - d.squaredNorm());
  }
};

// The sphere (centre, radius) that x[position .. position+2] must stay out of; throws
// InvalidInput naming the bad value.
template <class Space, int NU>
std::shared_ptr<const ConstraintTerm<Space::NX, Space::NDX, NU>> keepOutSphere(
    int position, const Eigen::Vector3d& centre, double radius, const std::string& name) {
  require(position >= 0 && position + 3 <= Space::NX, "keepOutSphere '", name, "': position index ",
          position, " leaves no 3 coordinates in a state of ", Space::NX);
  require(centre.allFinite(), "keepOutSphere '", name, "': the centre is not finite");
  require(std::isfinite(radius) && radius > 0.0, "keepOutSphere '", name,
          "': the radius must be finite and > 0, got ", radius);
  using Residual = KeepOutSphereResidual<Space::NX, NU>;
  return std::make_shared<AutoDiffConstraint<Residual, Space, NU, 1>>(
      Residual{position, centre, radius}, ConstraintType::Inequality, name);
}

}  // namespace jetddp
