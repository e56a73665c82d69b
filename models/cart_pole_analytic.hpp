// Hand-derived Jacobians of the explicit-Euler cart-pole: a reference for tests and
// benchmarks of the Jet derivatives (the library itself always uses Jets).
//
// With A = d xdot / dx and b = d xdot / du (models/cart_pole.hpp):
//   Fx = I + dt A,  Fu = dt b.
//   Eigen::Matrix4d Fx; Eigen::Vector4d Fu;
//   jetddp::cartPoleEulerJacobian(jetddp::CartPole{}, x, u, dt, Fx, Fu);
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "models/cart_pole.hpp"

namespace jetddp {

// Fx and Fu of one explicit-Euler step of the cart-pole at (x, u).
inline void cartPoleEulerJacobian(const CartPole& m, const Eigen::Vector4d& x, double u, double dt,
                                  Eigen::Matrix4d& Fx, Eigen::Vector4d& Fu) {
  const double s = std::sin(x[1]), c = std::cos(x[1]), w = x[3];
  const double mc = m.cart_mass, mp = m.pole_mass, l = m.pole_length, g = m.gravity;
  const double d1 = mc + mp * s * s;
  const double dd1 = 2.0 * mp * s * c;  // d d1 / d theta
  const double n1 = u + mp * s * (l * w * w + g * c);
  const double dn1 = mp * (c * (l * w * w + g * c) - g * s * s);
  const double d2 = l * d1;
  const double dd2 = l * dd1;
  const double n2 = -(l * mp * c * s * w * w + u * c + (mc + mp) * g * s);
  const double dn2 = -(l * mp * (c * c - s * s) * w * w - u * s + (mc + mp) * g * c);

  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  A(2, 1) = (dn1 * d1 - n1 * dd1) / (d1 * d1);
  A(2, 3) = 2.0 * mp * s * l * w / d1;
  A(3, 1) = (dn2 * d2 - n2 * dd2) / (d2 * d2);
  A(3, 3) = -2.0 * l * mp * c * s * w / d2;
  Fx = Eigen::Matrix4d::Identity() + dt * A;
  Fu << 0.0, 0.0, dt / d1, -dt * c / d2;
}

}  // namespace jetddp
