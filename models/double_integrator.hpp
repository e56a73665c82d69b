// D-dimensional double integrator: a point mass pushed by a force per axis.
//
// State x = [q (D), v (D)] (NX = 2D); control u = acceleration (NU = D).
//   qdot = v,  vdot = u
// Linear, so explicit Euler gives x+ = A x + B u exactly and DDP's second-order terms vanish:
// the model behind the LQR tests.
//
//   jetddp::Discretized<jetddp::DoubleIntegrator<2>> model{{}, jetddp::Integrator::ExplicitEuler};
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace jetddp {

// D point masses' axes: q'' = u per axis (continuous: step it with jetddp::Discretized).
template <int D>
struct DoubleIntegrator {
  static_assert(D > 0, "DoubleIntegrator needs at least one axis");
  // (q, v) per axis.
  static constexpr int NX = 2 * D;
  // The accelerations.
  static constexpr int NU = D;

  // q0.., v0.. and a0.. (acceleration per axis).
  static std::vector<std::string> stateNames() {
    std::vector<std::string> names;
    for (const char* prefix : {"q", "v"})
      for (int i = 0; i < D; ++i) names.push_back(prefix + std::to_string(i));
    return names;
  }
  // a0, a1, ...
  static std::vector<std::string> controlNames() {
    std::vector<std::string> names;
    for (int i = 0; i < D; ++i) names.push_back("a" + std::to_string(i));
    return names;
  }

  // (v, u).
  template <class T>
  Eigen::Matrix<T, 2 * D, 1> xdot(const Eigen::Matrix<T, 2 * D, 1>& x,
                                  const Eigen::Matrix<T, D, 1>& u) const {
    Eigen::Matrix<T, 2 * D, 1> f;
    for (int i = 0; i < D; ++i) {
      f[i] = x[D + i];
      f[D + i] = u[i];
    }
    return f;
  }
};

}  // namespace jetddp
