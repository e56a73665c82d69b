// A quadrotor: a rigid body lifted by four rotors, with a unit-quaternion attitude.
//
// State (core/rigid_body_state_space.hpp): x = [p, q, v, w] (NX = 13, NDX = 12): position and
// velocity in the world frame (z up), q the body-to-world rotation (qx qy qz qw), w the body
// angular velocity. Control u (NU = 4): rotor thrusts f_1..f_4 in N, rotors in "+" layout at
// (+L, 0, 0), (0, +L, 0), (-L, 0, 0), (0, -L, 0), spinning alternately so that rotor i adds
// the drag torque s_i k f_i about the body z axis, s = (+1, -1, +1, -1).
//   F   = (0, 0, sum f_i)                                    (body frame)
//   tau = (L (f_2 - f_4), L (f_3 - f_1), k (f_1 - f_2 + f_3 - f_4))
//   vdot = R(q) F / m - (0, 0, g),   wdot = I^-1 (tau - w x I w)
// Semi-implicit Euler on the manifold (as the satellite):
//   v+ = v + dt vdot,  w+ = w + dt wdot,  p+ = p + dt v+,  q+ = q * Exp(dt w+).
// Defaults: a 0.5 kg, 0.17 m-arm quadrotor (inertia diag(2.3e-3, 2.3e-3, 4e-3) kg m^2,
// k = 0.016 m); hover thrust m g / 4 = 1.226 N per rotor. NDX + NU = 16: full DDP's nested
// Jets have 16 variables.
// Scalar code for any T (double, Jet, nested Jet), so every solver, full DDP included, works.
//
//   jetddp::Quadrotor quad;
//   Eigen::Matrix<double, 13, 1> x1 = quad.step(x0, Eigen::Vector4d::Constant(quad.hoverThrust()),
//   0.02);
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rigid_body_state_space.hpp"

namespace jetddp {

// The quadrotor of the file header: a rigid body with four rotors.
struct Quadrotor {
  // The rigid body's state.
  static constexpr int NX = 13;
  // The rotor thrusts, N.
  static constexpr int NU = 4;
  // SE(3) with velocities.
  using StateSpace = RigidBodyStateSpace;

  double mass = 0.5;                                // kg
  double arm_length = 0.17;                         // m, rotor to centre
  double drag_torque_coefficient = 0.016;           // m: yaw torque per N of thrust
  double gravity = 9.81;                            // m/s^2
  Eigen::Vector3d inertia{2.3e-3, 2.3e-3, 4.0e-3};  // principal moments, kg m^2

  // Throws InvalidInput naming the culprit.
  void validate() const {
    require(std::isfinite(mass) && mass > 0.0, "quadrotor: mass must be > 0, got ", mass);
    require(std::isfinite(arm_length) && arm_length > 0.0,
            "quadrotor: arm_length must be > 0, got ", arm_length);
    require(std::isfinite(drag_torque_coefficient),
            "quadrotor: drag_torque_coefficient must be finite");
    require(std::isfinite(gravity), "quadrotor: gravity must be finite");
    require(inertia.allFinite() && inertia.minCoeff() > 0.0,
            "quadrotor: inertia moments must be > 0");
  }

  // The per-rotor thrust that holds the quadrotor still against gravity.
  double hoverThrust() const { return mass * gravity / NU; }

  // px .. wz.
  static std::vector<std::string> stateNames() {
    return {"px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"};
  }
  // f1 .. f4.
  static std::vector<std::string> controlNames() { return {"f1", "f2", "f3", "f4"}; }

  // One step of the file header's integration over dt.
  template <class T>
  Eigen::Matrix<T, 13, 1> step(const Eigen::Matrix<T, 13, 1>& x, const Eigen::Matrix<T, 4, 1>& u,
                               double dt) const {
    using Q = RigidBodyStateSpace::Quaternion<T>;
    const T thrust = u[0] + u[1] + u[2] + u[3];
    const T tau[3] = {arm_length * (u[1] - u[3]), arm_length * (u[2] - u[0]),
                      drag_torque_coefficient * (u[0] - u[1] + u[2] - u[3])};
    const Q q{x[3], x[4], x[5], x[6]};
    // World-frame direction of the body z axis: the third column of R(q).
    const T zw[3] = {2.0 * (q.x * q.z + q.w * q.y), 2.0 * (q.y * q.z - q.w * q.x),
                     1.0 - 2.0 * (q.x * q.x + q.y * q.y)};
    const T w[3] = {x[10], x[11], x[12]};
    // Euler's equations with a diagonal inertia: I wdot = tau - w x I w.
    const T wdot[3] = {(tau[0] - (inertia[2] - inertia[1]) * w[1] * w[2]) / inertia[0],
                       (tau[1] - (inertia[0] - inertia[2]) * w[2] * w[0]) / inertia[1],
                       (tau[2] - (inertia[1] - inertia[0]) * w[0] * w[1]) / inertia[2]};
    T dv[3], dw[3];
    for (int k = 0; k < 3; ++k) {
      dv[k] = dt * ((thrust * zw[k]) / mass);
      dw[k] = dt * wdot[k];
    }
    dv[2] = dv[2] - dt * gravity;
    return RigidBodyStateSpace::semiImplicitEuler(x, dv, dw, dt);
  }
};

}  // namespace jetddp
