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
// addSecondOrder against central differences of lambda^T [Fx Fu] (exact Jet first
// derivatives). Relative error is |a - b| / max(1, |a|, |b|): absolute for small entries.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "autodiff/dynamics_derivatives.hpp"
#include "core/error.hpp"

namespace jetddp {

struct DerivativeCheck {
  double max_abs_error = 0.0;
  double max_rel_error = 0.0;
  int worst_row = -1;
  int worst_col = -1;

  bool passed(double tolerance) const { return max_rel_error <= tolerance; }
  std::string report() const {
    return concat("max abs error ", max_abs_error, ", max rel error ", max_rel_error,
                  " at (", worst_row, ", ", worst_col, ")");
  }
  void add(int row, int col, double analytic, double numeric) {
    const double abs_error = std::abs(analytic - numeric);
    const double rel_error =
        abs_error / std::max({1.0, std::abs(analytic), std::abs(numeric)});
    // A NaN in either side must fail the check, not vanish in a max().
    if (!(abs_error <= max_abs_error)) max_abs_error = std::isnan(abs_error) ? NAN : abs_error;
    if (!(rel_error <= max_rel_error)) {
      max_rel_error = std::isnan(rel_error) ? INFINITY : rel_error;
      worst_row = row;
      worst_col = col;
    }
  }
};

template <class Model>
DerivativeCheck checkDynamicsDerivatives(const Model& model,
                                         const typename ModelTraits<Model>::State& x,
                                         const typename ModelTraits<Model>::Control& u,
                                         double dt, double h = 1e-6) {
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
    if (j < D::NDX) dx[j] = h; else du[j - D::NDX] = h;
    const typename D::State plus = model.step(Space::integrate(x, dx), typename D::Control(u + du), dt);
    const typename D::State minus =
        model.step(Space::integrate(x, typename D::Tangent(-dx)), typename D::Control(u - du), dt);
    const typename D::Tangent numeric =
        (Space::difference(x_next, plus) - Space::difference(x_next, minus)) / (2.0 * h);
    for (int i = 0; i < D::NDX; ++i)
      check.add(i, j, j < D::NDX ? Fx(i, j) : Fu(i, j - D::NDX), numeric[i]);
  }
  return check;
}

// Checks addSecondOrder for the co-state `lambda` (Euclidean state spaces: the Jacobian of
// the first-order terms is then the second derivative the contraction claims).
template <class Model>
DerivativeCheck checkSecondOrderDerivatives(const Model& model,
                                            const typename ModelTraits<Model>::State& x,
                                            const typename ModelTraits<Model>::Control& u,
                                            double dt,
                                            const typename ModelTraits<Model>::Tangent& lambda,
                                            double h = 1e-5) {
  using D = DynamicsDerivatives<Model>;
  using Traits = ModelTraits<Model>;
  typename Traits::MatXX Hxx = Traits::MatXX::Zero();
  typename Traits::MatUX Hux = Traits::MatUX::Zero();
  typename Traits::MatUU Huu = Traits::MatUU::Zero();
  D::addSecondOrder(model, x, u, dt, lambda, Hxx, Hux, Huu);

  // gradient(z) = [Fx Fu]^T lambda at z; its central difference is the Hessian column.
  auto gradient = [&](const typename Traits::State& xs, const typename Traits::Control& us) {
    typename Traits::State xn;
    typename Traits::MatXX Fx;
    typename Traits::MatXU Fu;
    D::firstOrder(model, xs, us, dt, xn, Fx, Fu);
    Eigen::Matrix<double, D::NZ, 1> grad;
    grad.template head<D::NDX>() = Fx.transpose() * lambda;
    grad.template tail<D::NU>() = Fu.transpose() * lambda;
    return grad;
  };
  DerivativeCheck check;
  for (int j = 0; j < D::NZ; ++j) {
    typename Traits::State xp = x, xm = x;
    typename Traits::Control up = u, um = u;
    if (j < D::NDX) {
      xp[j] += h;
      xm[j] -= h;
    } else {
      up[j - D::NDX] += h;
      um[j - D::NDX] -= h;
    }
    const Eigen::Matrix<double, D::NZ, 1> column = (gradient(xp, up) - gradient(xm, um)) / (2 * h);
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
