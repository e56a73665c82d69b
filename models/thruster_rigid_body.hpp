// A free-floating rigid body driven by NT thrusters (no gravity): the satellite of the paper.
//
// State (core/rigid_body_state_space.hpp): x = [p, q, v, w], p and v in the world frame, q the
// body-to-world rotation (qx qy qz qw), w the body angular velocity. Control u (NT): thrust of
// each thruster in N (>= 0 when the bounds say so). Thruster i sits at r_i (body frame) and
// pushes along its unit direction d_i (body frame; the -z axis of its URDF frame).
//   F = sum_i u_i d_i,   tau = sum_i u_i (r_i x d_i)                  (body frame)
//   vdot = R(q) F / m,   wdot = I^-1 (tau - w x I w),   pdot = v,   qdot = q * (0, w / 2)
// Discretised with semi-implicit (symplectic) Euler on the manifold, as the paper does:
//   v+ = v + dt vdot,  w+ = w + dt wdot,  p+ = p + dt v+,  q+ = q * Exp(dt w+).
// Written once as scalar code for any T: Jets give the tangent-space Jacobians.
//
//   jetddp::ThrusterRigidBody<2> body;
//   body.mass = 10;  body.inertia = Eigen::Vector3d(1, 2, 3).asDiagonal();
//   body.thrusters = {{{0, 0, -1}, {0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}}};
//   Eigen::Matrix<double, 13, 1> x1 = body.step(x0, u, 0.1);
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rigid_body_state_space.hpp"

namespace jetddp {

// One thruster: where it sits on the body and where it pushes.
struct Thruster {
  Eigen::Vector3d position;   // in the body frame, m
  Eigen::Vector3d direction;  // unit push direction in the body frame
  std::string name = {};      // for output files (e.g. "bot_0"); empty: "thruster<i>"
};

// A rigid body pushed by NT one-sided thrusters (the file header).
template <int NT>
struct ThrusterRigidBody {
  // The rigid body's state.
  static constexpr int NX = 13;
  // One thrust per thruster, N.
  static constexpr int NU = NT;
  // SE(3) with velocities.
  using StateSpace = RigidBodyStateSpace;

  double mass = 1.0;                                      // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // kg m^2, body frame, SPD
  std::array<Thruster, NT> thrusters;                     // in control order

  // px .. wz.
  static std::vector<std::string> stateNames() {
    return {"px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"};
  }
  // The thrusters' names.
  std::vector<std::string> controlNames() const {
    std::vector<std::string> names;
    for (int i = 0; i < NT; ++i)
      names.push_back(thrusters[i].name.empty() ? "thruster" + std::to_string(i)
                                                : thrusters[i].name);
    return names;
  }

  // Throws InvalidInput naming the culprit: mass > 0, inertia symmetric positive definite,
  // unit thrust directions.
  void validate() const {
    require(std::isfinite(mass) && mass > 0.0, "rigid body: mass must be > 0, got ", mass);
    require((inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * inertia.norm(),
            "rigid body: inertia is not symmetric");
    Eigen::LLT<Eigen::Matrix3d> llt(inertia);
    require(llt.info() == Eigen::Success && inertia.allFinite(),
            "rigid body: inertia is not positive definite");
    for (int i = 0; i < NT; ++i)
      require(
          std::abs(thrusters[i].direction.norm() - 1.0) < 1e-9 && thrusters[i].position.allFinite(),
          "rigid body: thruster ", i, " needs a finite position and a unit direction");
  }

  // One step of the file header's integration over dt.
  template <class T>
  Eigen::Matrix<T, 13, 1> step(const Eigen::Matrix<T, 13, 1>& x, const Eigen::Matrix<T, NT, 1>& u,
                               double dt) const {
    using Q = RigidBodyStateSpace::Quaternion<T>;
    // Body-frame force and torque.
    T f[3] = {u[0] * 0.0, u[0] * 0.0, u[0] * 0.0};
    T tau[3] = {f[0], f[0], f[0]};
    for (int i = 0; i < NT; ++i) {
      const Eigen::Vector3d& d = thrusters[i].direction;
      const Eigen::Vector3d m = thrusters[i].position.cross(d);
      for (int k = 0; k < 3; ++k) {
        f[k] += d[k] * u[i];
        tau[k] += m[k] * u[i];
      }
    }
    const Q q{x[3], x[4], x[5], x[6]};
    // World force R(q) f = f + 2 w (qv x f) + 2 qv x (qv x f).
    const T t[3] = {2.0 * (q.y * f[2] - q.z * f[1]), 2.0 * (q.z * f[0] - q.x * f[2]),
                    2.0 * (q.x * f[1] - q.y * f[0])};
    const T fw[3] = {f[0] + q.w * t[0] + (q.y * t[2] - q.z * t[1]),
                     f[1] + q.w * t[1] + (q.z * t[0] - q.x * t[2]),
                     f[2] + q.w * t[2] + (q.x * t[1] - q.y * t[0])};
    // Euler's equations in the body frame: I wdot = tau - w x I w.
    const T w[3] = {x[10], x[11], x[12]};
    T Iw[3], rhs[3];
    for (int r = 0; r < 3; ++r)
      Iw[r] = inertia(r, 0) * w[0] + inertia(r, 1) * w[1] + inertia(r, 2) * w[2];
    rhs[0] = tau[0] - (w[1] * Iw[2] - w[2] * Iw[1]);
    rhs[1] = tau[1] - (w[2] * Iw[0] - w[0] * Iw[2]);
    rhs[2] = tau[2] - (w[0] * Iw[1] - w[1] * Iw[0]);
    const Eigen::Matrix3d inverse_inertia = inertia.inverse();

    T dv[3], dw[3];
    for (int k = 0; k < 3; ++k) {
      dv[k] = (dt / mass) * fw[k];
      dw[k] = dt * (inverse_inertia(k, 0) * rhs[0] + inverse_inertia(k, 1) * rhs[1] +
                    inverse_inertia(k, 2) * rhs[2]);
    }
    return RigidBodyStateSpace::semiImplicitEuler(x, dv, dw, dt);
  }
};

}  // namespace jetddp
