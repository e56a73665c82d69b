// Checks a constraint's Jacobians against central finite differences, through the state space
// (as checkDynamicsDerivatives does for models: autodiff/derivative_check.hpp).
//
// Column j of [Cx Cu] against (c(x (+) h e_j, u) - c(x (+) -h e_j, u)) / 2h (dx columns; du
// columns likewise); relative error |a - b| / max(1, |a|, |b|). Run it on a new constraint
// before trusting a constrained solve:
//   auto check = jetddp::checkConstraintDerivatives<Space>(*keep_out, 0, x, u);
//   if (!check.passed(1e-6)) std::cerr << check.report() << "\n";
#pragma once

#include <vector>

#include "autodiff/derivative_check.hpp"
#include "core/constraint_term.hpp"

namespace jetddp {

// The check of `constraint` at (knot, x, u) with step h.
template <class Space, int NU>
DerivativeCheck checkConstraintDerivatives(
    const ConstraintTerm<Space::NX, Space::NDX, NU>& constraint, int knot,
    const Eigen::Matrix<double, Space::NX, 1>& x, const Eigen::Matrix<double, NU, 1>& u,
    double h = 1e-6) {
  constexpr int NDX = Space::NDX;
  const int rows = constraint.rows();
  const std::size_t r = static_cast<std::size_t>(rows);
  std::vector<double> c(r), Cx(r * NDX), Cu(r * NU), plus(r), minus(r);
  constraint.residualJacobian(knot, x, u, c.data(), Cx.data(), Cu.data());
  DerivativeCheck check;
  for (int j = 0; j < NDX + NU; ++j) {
    Eigen::Matrix<double, NDX, 1> dx = Eigen::Matrix<double, NDX, 1>::Zero();
    Eigen::Matrix<double, NU, 1> du = Eigen::Matrix<double, NU, 1>::Zero();
    (j < NDX ? dx[j] : du[j - NDX]) = h;
    constraint.residual(knot, Space::integrate(x, dx), Eigen::Matrix<double, NU, 1>(u + du),
                        plus.data());
    constraint.residual(knot, Space::integrate(x, Eigen::Matrix<double, NDX, 1>(-dx)),
                        Eigen::Matrix<double, NU, 1>(u - du), minus.data());
    for (int i = 0; i < rows; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      // Column-major Jacobians (ConstraintTerm::residualJacobian).
      const double analytic = j < NDX ? Cx[k + r * static_cast<std::size_t>(j)]
                                      : Cu[k + r * static_cast<std::size_t>(j - NDX)];
      check.add(i, j, analytic, (plus[k] - minus[k]) / (2.0 * h));
    }
  }
  return check;
}

}  // namespace jetddp
