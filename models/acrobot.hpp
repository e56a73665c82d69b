// Acrobot: a two-link pendulum driven at the elbow only (Spong 1995; underactuated.mit.edu).
//
// State x = [q1, q2, q1dot, q2dot] (NX = 4): q1 the shoulder angle from hanging down, q2 the
// elbow angle relative to the first link; control u = elbow torque (NU = 1), N m.
//   M(q) qdd = tau_g(q) + (0, u) - h(q, qd)
//   M = [[I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2), I2 + m2 (lc2^2 + l1 lc2 c2)],
//        [I2 + m2 (lc2^2 + l1 lc2 c2),                            I2 + m2 lc2^2]]
//   h = (-m2 l1 lc2 s2 (2 q1dot q2dot + q2dot^2), m2 l1 lc2 s2 q1dot^2)
//   tau_g = (-(m1 lc1 + m2 l1) g s1 - m2 lc2 g s12, -m2 lc2 g s12)
// with s2 = sin q2, c2 = cos q2, s12 = sin(q1 + q2); I1, I2 about the links' centres.
// Defaults: 1 kg, 1 m links, centres at mid-length, I = m l^2 / 12, g = 9.81. Upright is
// q = (pi, 0). Scalar code (full DDP works); continuous, so use jetddp::Discretized.
//
//   jetddp::Discretized<jetddp::Acrobot> model{jetddp::Acrobot{}, jetddp::Integrator::RK4};
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace jetddp {

// The acrobot of the file header (continuous: step it with jetddp::Discretized).
struct Acrobot {
  static constexpr int NX = 4;  // (q1, q2, q1dot, q2dot)
  static constexpr int NU = 1;  // the elbow torque

  double m1 = 1.0;         // kg, the first link
  double m2 = 1.0;         // kg, the second
  double l1 = 1.0;         // m, first link (the second's length enters through lc2, I2)
  double lc1 = 0.5;        // m, pivot to the first link's centre of mass
  double lc2 = 0.5;        // m, elbow to the second's
  double I1 = 1.0 / 12.0;  // kg m^2, the first link about its centre
  double I2 = 1.0 / 12.0;  // kg m^2, the second
  double gravity = 9.81;   // m/s^2

  // The state's names, for files and plots.
  static std::vector<std::string> stateNames() { return {"q1", "q2", "q1dot", "q2dot"}; }
  // The control's name.
  static std::vector<std::string> controlNames() { return {"elbow_torque"}; }

  // xdot = f(x, u), written once for double and Jets.
  template <class T>
  Eigen::Matrix<T, 4, 1> xdot(const Eigen::Matrix<T, 4, 1>& x,
                              const Eigen::Matrix<T, 1, 1>& u) const {
    using std::cos;
    using std::sin;
    const T s1 = sin(x[0]), s2 = sin(x[1]), c2 = cos(x[1]), s12 = sin(x[0] + x[1]);
    const T m11 = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
    const T m12 = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    const double m22 = I2 + m2 * lc2 * lc2;
    const T h1 = -(m2 * l1 * lc2) * s2 * (2.0 * x[2] * x[3] + x[3] * x[3]);
    const T h2 = (m2 * l1 * lc2) * s2 * x[2] * x[2];
    const T g1 = -((m1 * lc1 + m2 * l1) * gravity) * s1 - (m2 * lc2 * gravity) * s12;
    const T g2 = -(m2 * lc2 * gravity) * s12;
    const T r1 = g1 - h1, r2 = g2 + u[0] - h2;
    const T det = m11 * m22 - m12 * m12;  // > 0: M is positive definite
    Eigen::Matrix<T, 4, 1> f;
    f[0] = x[2];
    f[1] = x[3];
    f[2] = (m22 * r1 - m12 * r2) / det;
    f[3] = (m11 * r2 - m12 * r1) / det;
    return f;
  }
};

}  // namespace jetddp
