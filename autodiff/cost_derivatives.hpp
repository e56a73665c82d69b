// Jet derivatives of user-written templated costs, in the tangent space of the state.
//
// With z = (dx, u'):  x(z) = x (+) dx,  evaluated at dx = 0, u' = u.
//   residualJacobian:  r(knot, x(z), u') in R^NR  ->  r (NR) and J = dr/dz (NR x (NDX+NU))
//                      one pass with Jet<double, NDX + NU>
//   scalarHessian:     c(knot, x(z), u') in R     ->  value, gradient (NDX+NU) and the exact
//                      Hessian ((NDX+NU)^2) with nested Jets (scalar code only; see
//                      autodiff/nested_jet.hpp)
// The functor has one templated call operator:
//   template <class T> Eigen::Matrix<T, NR, 1> operator()(int knot, const Eigen::Matrix<T, NX, 1>&
//   x,
//                                                       const Eigen::Matrix<T, NU, 1>& u) const;
//   (or returning T for scalarHessian)
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>

#include "autodiff/nested_jet.hpp"

namespace jetddp {

// The Jet passes of cost terms through the state space (file header).
template <class Space, int NU>
struct CostDifferentiator {
  static constexpr int NX = Space::NX;    // state coordinates
  static constexpr int NDX = Space::NDX;  // tangent dimension
  static constexpr int NZ = NDX + NU;     // z = (dx, du)
  using Jet = ceres::Jet<double, NZ>;     // first order in z
  using Jet2 = ceres::Jet<Jet, NZ>;       // second order in z (nested)

  // r and J = dr/dz of a residual functor at (knot, x, u).
  template <class Functor, int NR>
  static void residualJacobian(const Functor& f, int knot, const Eigen::Matrix<double, NX, 1>& x,
                               const Eigen::Matrix<double, NU, 1>& u,
                               Eigen::Matrix<double, NR, 1>& r, Eigen::Matrix<double, NR, NZ>& J) {
    Eigen::Matrix<Jet, NDX, 1> dx;
    for (int i = 0; i < NDX; ++i) dx[i] = Jet(0.0, i);
    Eigen::Matrix<Jet, NU, 1> uj;
    for (int i = 0; i < NU; ++i) uj[i] = Jet(u[i], NDX + i);
    const Eigen::Matrix<Jet, NR, 1> rj = f(knot, Space::integrate(x, dx), uj);
    for (int i = 0; i < NR; ++i) {
      r[i] = rj[i].a;
      J.row(i) = rj[i].v.transpose();
    }
  }

  // The value, gradient and exact Hessian in z of a scalar functor at (knot, x, u).
  template <class Functor>
  static double scalarHessian(const Functor& f, int knot, const Eigen::Matrix<double, NX, 1>& x,
                              const Eigen::Matrix<double, NU, 1>& u,
                              Eigen::Matrix<double, NZ, 1>& gradient,
                              Eigen::Matrix<double, NZ, NZ>& hessian) {
    Eigen::Matrix<Jet2, NDX, 1> dx;
    for (int i = 0; i < NDX; ++i) dx[i] = Jet2(Jet(0.0, i), i);
    Eigen::Matrix<Jet2, NU, 1> uj;
    for (int i = 0; i < NU; ++i) uj[i] = Jet2(Jet(u[i], NDX + i), NDX + i);
    const Jet2 c = f(knot, Space::integrate(x, dx), uj);
    for (int i = 0; i < NZ; ++i) {
      gradient[i] = c.a.v[i];
      for (int j = 0; j < NZ; ++j) hessian(i, j) = c.v[i].v[j];
    }
    return c.a.a;
  }
};

}  // namespace jetddp
