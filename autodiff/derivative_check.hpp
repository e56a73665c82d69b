// Checks a model's Jet derivatives against central finite differences.
//
// Run it on any new model before trusting a solve:
//   auto check = jetddp::checkDynamicsDerivatives(model, x, u, dt);
//   std::cout << check.report() << "\n";        // "max abs error 3.1e-10, max rel error ..."
//   if (!check.passed(1e-6)) ...
//
// First order: column j of [Fx Fu] against
//   (step(x (+) h e_j, u) (-) step(x (+) -h e_j, u)) / 2h   (dx columns; du columns likewise),
// differences taken through the state space, so manifold models are checked in the tangent
// space the solvers use. Second order: for a co-state lambda, the Hessian of lambda . g from
// addSecondOrder against central differences of lambda^T dg/dz (exact Jet first derivatives
// at perturbed points, in fixed tangent charts: valid on manifolds too). Relative error is |a - b|
// / max(1, |a|, |b|): absolute for small entries.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/error.hpp"

namespace jetddp {

// The worst disagreement between analytic and numeric derivative entries.
struct DerivativeCheck {
  double max_abs_error = 0.0;  // the largest |a - b|
  double max_rel_error = 0.0;  // the largest |a - b| / max(1, |a|, |b|) (inf: a NaN)
  int worst_row = -1;          // where the largest relative error is
  int worst_col = -1;          // (its column)

  // The largest relative error is at most tolerance (a NaN never passes).
  bool passed(double tolerance) const { return max_rel_error <= tolerance; }
  // "max abs error .., max rel error .. at (row, col)".
  std::string report() const {
    return concat("max abs error ", max_abs_error, ", max rel error ", max_rel_error, " at (",
                  worst_row, ", ", worst_col, ")");
  }
  // Takes one entry pair into the maxima.
  void add(int row, int col, double analytic, double numeric) {
    const double abs_error = std::abs(analytic - numeric);
    const double rel_error = abs_error / std::max({1.0, std::abs(analytic), std::abs(numeric)});
    // A NaN in either side must fail the check, not vanish in a max().
    if (!(abs_error <= max_abs_error)) max_abs_error = std::isnan(abs_error) ? NAN : abs_error;
    if (!(rel_error <= max_rel_error)) {
      max_rel_error = std::isnan(rel_error) ? INFINITY : rel_error;
      worst_row = row;
      worst_col = col;
    }
  }
};

// [Fx Fu] of the model at (x, u) against central differences of step h (file header).
template <class Model>
DerivativeCheck checkDynamicsDerivatives(const Model& model,
                                         const typename ModelTraits<Model>::State& x,
                                         const typename ModelTraits<Model>::Control& u, double dt,
                                         double h = 1e-6) {
  using D = DynamicsDerivatives<Model>;
  using Space = typename D::Space;
  typename D::State x_next;
  typename ModelTraits<Model>::MatXX Fx;
  typename ModelTraits<Model>::MatXU Fu;
  D::firstOrder(model, x, u, dt, x_next, Fx, Fu);

  DerivativeCheck check;
  for (int j = 0; j < D::NZ; ++j) {
    typename D::Tangent dx = D::Tangent::Zero();
    typename D::Control du = D::Control::Zero();
    if (j < D::NDX)
      dx[j] = h;
    else
      du[j - D::NDX] = h;
    const typename D::State plus =
        model.step(Space::integrate(x, dx), typename D::Control(u + du), dt);
    const typename D::State minus =
        model.step(Space::integrate(x, typename D::Tangent(-dx)), typename D::Control(u - du), dt);
    const typename D::Tangent numeric =
        (Space::difference(x_next, plus) - Space::difference(x_next, minus)) / (2.0 * h);
    for (int i = 0; i < D::NDX; ++i)
      check.add(i, j, j < D::NDX ? Fx(i, j) : Fu(i, j - D::NDX), numeric[i]);
  }
  return check;
}

// The Jacobian dg/dz of g(z) = step(x (+) z_x, u + z_u) (-) step(x, u) at any z (not only 0),
// in the fixed charts at x and at step(x, u): one Jet pass seeded at z. Its central
// differences in z are the second derivatives that secondOrder claims, on any state space.
template <class Model>
Eigen::Matrix<double, DynamicsDerivatives<Model>::NDX, DynamicsDerivatives<Model>::NZ>
chartJacobian(const Model& model, const typename ModelTraits<Model>::State& x,
              const typename ModelTraits<Model>::Control& u, double dt,
              const Eigen::Matrix<double, DynamicsDerivatives<Model>::NZ, 1>& z) {
  using D = DynamicsDerivatives<Model>;
  using Jet = typename D::Jet;
  const typename D::State x_next = model.step(x, u, dt);
  Eigen::Matrix<Jet, D::NDX, 1> dx;
  for (int i = 0; i < D::NDX; ++i) dx[i] = Jet(z[i], i);
  Eigen::Matrix<Jet, D::NU, 1> uj;
  for (int i = 0; i < D::NU; ++i) uj[i] = Jet(u[i] + z[D::NDX + i], D::NDX + i);
  const Eigen::Matrix<Jet, D::NX, 1> fj = model.step(D::Space::integrate(x, dx), uj, dt);
  const Eigen::Matrix<Jet, D::NDX, 1> g = D::Space::difference(x_next, fj);
  Eigen::Matrix<double, D::NDX, D::NZ> J;
  for (int i = 0; i < D::NDX; ++i) J.row(i) = g[i].v.transpose();
  return J;
}

// Checks addSecondOrder for the co-state `lambda`: the Hessian of lambda . g(z) at z = 0
// against central differences of lambda^T dg/dz (chartJacobian, exact Jet first derivatives).
template <class Model>
DerivativeCheck checkSecondOrderDerivatives(const Model& model,
                                            const typename ModelTraits<Model>::State& x,
                                            const typename ModelTraits<Model>::Control& u,
                                            double dt,
                                            const typename ModelTraits<Model>::Tangent& lambda,
                                            double h = 1e-5) {
  using D = DynamicsDerivatives<Model>;
  using Traits = ModelTraits<Model>;
  using Z = Eigen::Matrix<double, D::NZ, 1>;
  typename Traits::MatXX Hxx = Traits::MatXX::Zero();
  typename Traits::MatUX Hux = Traits::MatUX::Zero();
  typename Traits::MatUU Huu = Traits::MatUU::Zero();
  D::addSecondOrder(model, x, u, dt, lambda, Hxx, Hux, Huu);

  DerivativeCheck check;
  for (int j = 0; j < D::NZ; ++j) {
    const Z step = Z::Unit(j) * h;
    const Z column = (chartJacobian(model, x, u, dt, step).transpose() * lambda -
                      chartJacobian(model, x, u, dt, Z(-step)).transpose() * lambda) /
                     (2 * h);
    for (int i = 0; i < D::NZ; ++i) {
      double analytic;
      if (i < D::NDX)
        analytic = j < D::NDX ? Hxx(i, j) : Hux(j - D::NDX, i);
      else
        analytic = j < D::NDX ? Hux(i - D::NDX, j) : Huu(i - D::NDX, j - D::NDX);
      check.add(i, j, analytic, column[i]);
    }
  }
  return check;
}

}  // namespace jetddp
