// State spaces: how states are perturbed and compared.
//
// A state x has NX coordinates; its tangent space has NDX dimensions (NDX = NX for a
// vector space, NDX = NX - 1 for a unit quaternion block). Every solver works on tangent
// vectors:
//   integrate(x, dx)     = x (+) dx          (NX)    exponential map / plain addition
//   difference(x0, x1)   = x1 (-) x0         (NDX)   so that integrate(x0, difference(x0, x1)) = x1
// Derivatives of dynamics and costs are taken with respect to dx at dx = 0, so a state
// space only has to provide these two maps, written once for any scalar type (double or
// ceres::Jet). The scalar type of the result is that of the second argument, so a
// double state can be perturbed by a Jet tangent vector.
//
//   using Space = jetddp::EuclideanSpace<4>;
//   Eigen::Vector4d x1 = Space::integrate(x0, dx);
//   Eigen::Vector4d d = Space::difference(x0, x1);   // == dx
#pragma once

#include <Eigen/Core>

namespace jetddp {

// R^N: x (+) dx = x + dx, x1 (-) x0 = x1 - x0.
template <int N>
struct EuclideanSpace {
  static_assert(N > 0, "EuclideanSpace needs a positive dimension");
  // Coordinates.
  static constexpr int NX = N;
  // Tangent dimension (the same).
  static constexpr int NDX = N;

  // Element loops rather than Eigen expressions: nested Jets (used for DDP's second-order
  // terms) support scalar arithmetic but not Eigen's mixed-type expression templates.
  template <class S, class T>
  static Eigen::Matrix<T, N, 1> integrate(const Eigen::Matrix<S, N, 1>& x,
                                          const Eigen::Matrix<T, N, 1>& dx) {
    Eigen::Matrix<T, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = dx[i] + x[i];
    return out;
  }

  template <class S, class T>
  // x1 - x0.
  static Eigen::Matrix<T, N, 1> difference(const Eigen::Matrix<S, N, 1>& x0,
                                           const Eigen::Matrix<T, N, 1>& x1) {
    Eigen::Matrix<T, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = x1[i] - x0[i];
    return out;
  }
};

}  // namespace jetddp
