// The state of a free rigid body: position, unit quaternion, linear and angular velocity.
//
//   x  = [p (3), q = (qx, qy, qz, qw) (4), v (3), w (3)]          NX  = 13
//   dx = [dp (3), dtheta (3), dv (3), dw (3)]                       NDX = 12
//   integrate(x, dx)   = [p + dp, q * Exp(dtheta), v + dv, w + dw]
//   difference(x0, x1) = [p1 - p0, Log(q0^-1 * q1), v1 - v0, w1 - w0]
// The rotation perturbation is on the right (body frame): Exp(theta) is the unit quaternion
// of the rotation by |theta| about theta / |theta|, Log its inverse, taken on the shorter arc
// (q and -q are the same rotation). integrate(x0, difference(x0, x1)) = x1 (up to the sign
// of q).
// Written as scalar code for any T (double, Jet, nested Jet). Near theta = 0 Exp and Log use
// their Taylor series in |theta|^2, so Jets seeded at dtheta = 0 get exact derivatives
// (sqrt at 0 would give an infinite one): d Log(q0^-1 (q0 Exp(d))) / dd = I at d = 0.
//
//   using Space = jetddp::RigidBodyStateSpace;
//   Eigen::Matrix<double, 13, 1> x1 = Space::integrate(x0, dx);
//   Eigen::Matrix<double, 12, 1> d = Space::difference(x0, x1);   // == dx
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/scalar_value.hpp"

namespace jetddp {

// The rigid body's state manifold R^3 x S^3 x R^3 x R^3 (the file header).
struct RigidBodyStateSpace {
  static constexpr int NX = 13;   // p, q (x y z w), v, w
  static constexpr int NDX = 12;  // dp, dtheta, dv, dw

  // Below this |theta|^2 the series are exact to double precision (terms of theta^6 dropped).
  static constexpr double kSeriesThreshold = 1e-10;

  // A quaternion of any scalar (double or Jets), (x, y, z, w) storage.
  template <class T>
  struct Quaternion {
    T x;  // the vector part ...
    T y;  // (its second component)
    T z;  // (its third)
    T w;  // ... and the scalar part
  };

  // a * b, Hamilton convention, (x, y, z, w) storage.
  template <class A, class B>
  static auto multiply(const Quaternion<A>& a, const Quaternion<B>& b) {
    using T = decltype(a.w * b.w);
    return Quaternion<T>{a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                         a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                         a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                         a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
  }

  // q^-1 of a unit quaternion.
  template <class T>
  static Quaternion<T> conjugate(const Quaternion<T>& q) {
    return Quaternion<T>{-q.x, -q.y, -q.z, q.w};
  }

  // Exp(theta) = [sin(|theta|/2) theta/|theta|, cos(|theta|/2)].
  template <class T>
  static Quaternion<T> exp(const T& tx, const T& ty, const T& tz) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T t2 = tx * tx + ty * ty + tz * tz;
    T s, c;  // s = sin(|t|/2) / |t|, c = cos(|t|/2)
    if (valueOf(t2) < kSeriesThreshold) {
      s = 0.5 - t2 / 48.0;
      c = 1.0 - t2 / 8.0;
    } else {
      const T angle = sqrt(t2);
      s = sin(0.5 * angle) / angle;
      c = cos(0.5 * angle);
    }
    return Quaternion<T>{s * tx, s * ty, s * tz, c};
  }

  // Log(q) = 2 atan2(|v|, w) v / |v| on the shorter arc (w >= 0 after a sign flip).
  template <class T>
  static Eigen::Matrix<T, 3, 1> log(Quaternion<T> q) {
    using std::atan2;
    using std::sqrt;
    if (valueOf(q.w) < 0.0) q = Quaternion<T>{-q.x, -q.y, -q.z, -q.w};
    const T v2 = q.x * q.x + q.y * q.y + q.z * q.z;
    T k;  // theta = k v
    if (valueOf(v2) < kSeriesThreshold) {
      // 2 atan(r / w) / r with r = |v|: 2/w (1 - r^2 / (3 w^2)).
      k = (2.0 - (2.0 / 3.0) * v2 / (q.w * q.w)) / q.w;
    } else {
      const T r = sqrt(v2);
      k = 2.0 * atan2(r, q.w) / r;
    }
    Eigen::Matrix<T, 3, 1> theta;
    theta << k * q.x, k * q.y, k * q.z;
    return theta;
  }

  // x (+) dx.
  template <class S, class T>
  static Eigen::Matrix<T, 13, 1> integrate(const Eigen::Matrix<S, 13, 1>& x,
                                           const Eigen::Matrix<T, 12, 1>& dx) {
    Eigen::Matrix<T, 13, 1> out;
    for (int i = 0; i < 3; ++i) out[i] = dx[i] + x[i];
    const Quaternion<S> q{x[3], x[4], x[5], x[6]};
    const Quaternion<T> r = multiply(q, exp(dx[3], dx[4], dx[5]));
    out[3] = r.x;
    out[4] = r.y;
    out[5] = r.z;
    out[6] = r.w;
    for (int i = 0; i < 6; ++i) out[7 + i] = dx[6 + i] + x[7 + i];
    return out;
  }

  // x1 (-) x0, on the shorter arc.
  template <class S, class T>
  static Eigen::Matrix<T, 12, 1> difference(const Eigen::Matrix<S, 13, 1>& x0,
                                            const Eigen::Matrix<T, 13, 1>& x1) {
    Eigen::Matrix<T, 12, 1> out;
    for (int i = 0; i < 3; ++i) out[i] = x1[i] - x0[i];
    const Quaternion<S> q0{x0[3], x0[4], x0[5], x0[6]};
    const Quaternion<T> q1{x1[3], x1[4], x1[5], x1[6]};
    const Eigen::Matrix<T, 3, 1> theta = log(multiply(conjugate(q0), q1));
    for (int i = 0; i < 3; ++i) out[3 + i] = theta[i];
    for (int i = 0; i < 6; ++i) out[6 + i] = x1[7 + i] - x0[7 + i];
    return out;
  }

  // One step of semi-implicit (symplectic) Euler on the manifold, as the rigid-body models
  // integrate (the satellite, the quadrotor), from the velocity increments dv (world frame)
  // and dw (body frame) of the step:
  //   v+ = v + dv,  w+ = w + dw,  p+ = p + dt v+,  q+ = q * Exp(dt w+).
  template <class T>
  static Eigen::Matrix<T, 13, 1> semiImplicitEuler(const Eigen::Matrix<T, 13, 1>& x,
                                                   const T (&dv)[3], const T (&dw)[3], double dt) {
    Eigen::Matrix<T, 13, 1> next;
    for (int k = 0; k < 3; ++k) {
      next[7 + k] = x[7 + k] + dv[k];
      next[10 + k] = x[10 + k] + dw[k];
      next[k] = x[k] + dt * next[7 + k];
    }
    const Quaternion<T> q{x[3], x[4], x[5], x[6]};
    const Quaternion<T> r = multiply(q, exp(dt * next[10], dt * next[11], dt * next[12]));
    next[3] = r.x;
    next[4] = r.y;
    next[5] = r.z;
    next[6] = r.w;
    return next;
  }

  // |q| of a state, for drift checks.
  static double quaternionNorm(const Eigen::Matrix<double, 13, 1>& x) {
    return x.segment<4>(3).norm();
  }
};

}  // namespace jetddp
