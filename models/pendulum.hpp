// Damped pendulum driven by a torque.
//
// State x = [theta, thetadot] (NX = 2), theta = 0 hangs down; control u = torque (NU = 1), N m.
//   thetadd = -(g / l) sin(theta) - (damping / (m l^2)) thetadot + u / (m l^2)
// Defaults: m = 1 kg, l = 1 m, g = 9.81 m/s^2, damping = 0.1 N m s.
//
//   jetddp::Discretized<jetddp::Pendulum> model{jetddp::Pendulum{}, jetddp::Integrator::RK4};
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace jetddp {

// The damped pendulum of the file header (continuous: step it with jetddp::Discretized).
struct Pendulum {
  static constexpr int NX = 2;  // (theta, thetadot)
  static constexpr int NU = 1;  // the torque at the pivot

  double mass = 1.0;      // kg, at the end of the rod
  double length = 1.0;    // m
  double gravity = 9.81;  // m/s^2
  double damping = 0.1;   // N m s: viscous, at the pivot

  // The state's names, for files and plots.
  static std::vector<std::string> stateNames() { return {"theta", "thetadot"}; }
  // The control's name.
  static std::vector<std::string> controlNames() { return {"torque"}; }

  // xdot = f(x, u), written once for double and Jets.
  template <class T>
  Eigen::Matrix<T, 2, 1> xdot(const Eigen::Matrix<T, 2, 1>& x,
                              const Eigen::Matrix<T, 1, 1>& u) const {
    using std::sin;
    const double inertia = mass * length * length;
    Eigen::Matrix<T, 2, 1> f;
    f[0] = x[1];
    f[1] = -(gravity / length) * sin(x[0]) - (damping / inertia) * x[1] + u[0] / inertia;
    return f;
  }
};

}  // namespace jetddp
