// Second-order Jets (Jet<Jet<double, M>, N>) that mix with plain doubles.
//
// DDP's second-order dynamics terms need Hessians of the model's step. JetDDP gets them
// exactly, without finite differences, by evaluating the same templated step on nested
// Jets: the inner Jet carries d/dz, the outer Jet differentiates that again, so
// h.v[i].v[j] = d^2 h / dz_i dz_j.
//
// Ceres 2.1 defines Jet<T,N> op T, so for nested Jets only Jet<double,M> mixes in, not
// double: `2.0 * x` and `x + 1.0` would not compile. The overloads below add exactly that
// (found by argument-dependent lookup in namespace ceres). Two rules for model authors:
//   1. Write constants as plain doubles inside expressions (`9.81 * sin(th)`), or as
//      jetddp::constant<T>(9.81) where a T-valued variable is needed. `T(9.81)` works for
//      double and first-order Jets only (nested Jets have no constructor from double).
//   2. Use scalar code (element access, + - * /, sin, cos, exp, sqrt away from 0, ...):
//      Eigen's matrix products and decompositions do not compile on nested Jets.
// Models that break these rules still work with every Gauss-Newton solver (iLQR, FDDP);
// only full DDP instantiates them on nested Jets.
//
//   using J2 = ceres::Jet<ceres::Jet<double, 2>, 2>;
//   J2 x(ceres::Jet<double, 2>(0.3, 0), 0);
//   J2 y = 3.0 * x * x + 1.0;        // y.v[0].v[0] == 6
#pragma once

#include <ceres/jet.h>

#include "core/scalar_value.hpp"

namespace ceres {

// A Jet of Jets: second derivatives in N variables (M = N for a Hessian).
template <int M, int N>
using NestedJet = Jet<Jet<double, M>, N>;

// A nested Jet and a double (Ceres defines Jet-and-scalar only one level deep).
template <int M, int N>
inline NestedJet<M, N> operator+(const NestedJet<M, N>& f, double s) {
  return NestedJet<M, N>(f.a + s, f.v);
}
// A double and a nested Jet.
template <int M, int N>
inline NestedJet<M, N> operator+(double s, const NestedJet<M, N>& f) {
  return NestedJet<M, N>(f.a + s, f.v);
}
// A nested Jet and a double (Ceres defines Jet-and-scalar only one level deep).
template <int M, int N>
inline NestedJet<M, N> operator-(const NestedJet<M, N>& f, double s) {
  return NestedJet<M, N>(f.a - s, f.v);
}
// A double and a nested Jet.
template <int M, int N>
inline NestedJet<M, N> operator-(double s, const NestedJet<M, N>& f) {
  return NestedJet<M, N>(s - f.a, -f.v);
}
// A nested Jet and a double (Ceres defines Jet-and-scalar only one level deep).
template <int M, int N>
inline NestedJet<M, N> operator*(const NestedJet<M, N>& f, double s) {
  return NestedJet<M, N>(f.a * s, f.v * s);
}
// A double and a nested Jet.
template <int M, int N>
inline NestedJet<M, N> operator*(double s, const NestedJet<M, N>& f) {
  return NestedJet<M, N>(f.a * s, f.v * s);
}
// A nested Jet and a double (Ceres defines Jet-and-scalar only one level deep).
template <int M, int N>
inline NestedJet<M, N> operator/(const NestedJet<M, N>& f, double s) {
  const double inverse = 1.0 / s;
  return NestedJet<M, N>(f.a * inverse, f.v * inverse);
}
// A double and a nested Jet.
template <int M, int N>
inline NestedJet<M, N> operator/(double s, const NestedJet<M, N>& g) {
  // d(s/g) = -s/g^2 dg, with the inner Jet carrying its own derivative.
  const Jet<double, M> minus_s_over_g2 = -s / (g.a * g.a);
  return NestedJet<M, N>(s / g.a, g.v * minus_s_over_g2);
}

}  // namespace ceres

namespace jetddp {

// constant<T>(v): the value v as a T with zero derivatives, for T = double, Jet, or nested Jet.
template <class T>
struct ConstantOf {
  // v as a T (double).
  static T make(double v) { return T(v); }
};
// A Jet's constant: the inner constant, zero derivatives (recursively for nested Jets).
template <class Inner, int N>
struct ConstantOf<ceres::Jet<Inner, N>> {
  // v with zero derivatives at every level.
  static ceres::Jet<Inner, N> make(double v) {
    return ceres::Jet<Inner, N>(ConstantOf<Inner>::make(v));
  }
};
// ConstantOf<T>::make(v).
template <class T>
T constant(double v) {
  return ConstantOf<T>::make(v);
}

}  // namespace jetddp
