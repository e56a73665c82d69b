// Cart-pole on a frictionless track (docs/problems.md, section 4; underactuated.mit.edu
// derivation).
//
// State x = [p, theta, pdot, thetadot] (NX = 4); theta = 0 hangs down, pi is upright.
// Control u = horizontal force on the cart (NU = 1), in N.
//   pdd     = (u + mp s (l thd^2 + g c)) / (mc + mp s^2)
//   thetadd = -(l mp c s thd^2 + u c + (mc + mp) g s) / (l mc + l mp s^2)
// with s = sin(theta), c = cos(theta). Defaults: mc = mp = 1 kg, l = 1 m, g = 9.81 m/s^2.
// Written once as a template: double for values, Jets for derivatives (also nested Jets,
// so full DDP can use it).
//
//   jetddp::Discretized<jetddp::CartPole> model{jetddp::CartPole{},
//   jetddp::Integrator::ExplicitEuler};
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace jetddp {

// The cart-pole of the file header (continuous: step it with jetddp::Discretized).
struct CartPole {
  static constexpr int NX = 4;  // (p, theta, pdot, thetadot)
  static constexpr int NU = 1;  // the force on the cart

  double cart_mass = 1.0;    // kg
  double pole_mass = 1.0;    // kg, at the pole's tip
  double pole_length = 1.0;  // m
  double gravity = 9.81;     // m/s^2

  // The state's names, for files and plots.
  static std::vector<std::string> stateNames() { return {"p", "theta", "pdot", "thetadot"}; }
  // The control's name.
  static std::vector<std::string> controlNames() { return {"force"}; }

  // xdot = f(x, u), written once for double and Jets.
  template <class T>
  Eigen::Matrix<T, 4, 1> xdot(const Eigen::Matrix<T, 4, 1>& x,
                              const Eigen::Matrix<T, 1, 1>& u) const {
    using std::cos;
    using std::sin;
    const T s = sin(x[1]);
    const T c = cos(x[1]);
    const T thd2 = x[3] * x[3];
    const T mass = cart_mass + pole_mass * s * s;
    Eigen::Matrix<T, 4, 1> f;
    f[0] = x[2];
    f[1] = x[3];
    f[2] = (u[0] + pole_mass * s * (pole_length * thd2 + gravity * c)) / mass;
    f[3] = -(pole_length * pole_mass * c * s * thd2 + u[0] * c +
             (cart_mass + pole_mass) * gravity * s) /
           (pole_length * mass);
    return f;
  }
};

}  // namespace jetddp
