// One constraint of the problem, c(t, x, u) in R^rows, at the running knots or the terminal one.
//
//   Equality    h(t, x_t, u_t) = 0          Inequality   g(t, x_t, u_t) <= 0    (every row)
//
// A running constraint holds at the knots t = 0 .. N-2 with their controls, a terminal one at
// x_{N-1} (called with u = 0, must not depend on it). Its violation at a knot is the infinity
// norm of |h| or of max(0, g). Derivatives are with respect to the tangent perturbation dx at
// dx = 0 and u, as for costs (core/cost_term.hpp).
//
// The augmented-Lagrangian solver (solvers/augmented_lagrangian.hpp) sees a constraint through
// its penalty, the Powell-Hestenes-Rockafellar function of the residual c with multipliers
// lambda (rows) and penalty rho > 0 (Nocedal & Wright, Numerical Optimization, 2nd ed., 17.4):
//   equality    psi = lambda'c + rho/2 |c|^2
//   inequality  psi = sum_i [ (max(0, lambda_i + rho c_i))^2 - lambda_i^2 ] / (2 rho)
// whose gradient is C' mu with the shifted multipliers mu = lambda + rho c (inequality:
// max(0, .)), the next multiplier estimate; its Gauss-Newton Hessian rho C'AC (A: the rows
// with mu > 0, every row of an equality). ConstraintTerm is that interface, sized at run time;
// FixedSizeConstraint implements it for NC rows known at compile time, so nothing allocates.
//
//   struct Track : jetddp::FixedSizeConstraint<4, 4, 1, 2> { ... };   // or
//   auto limit = jetddp::stateBounds<Space, 1>({0}, Vec1(-0.4), Vec1(0.4), "track");
//   problem.constraints.push_back(limit);          // constraints/state_bounds_constraint.hpp
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/cost_blocks.hpp"

namespace jetddp {

// Equality h = 0 or inequality g <= 0, for every row of a term.
enum class ConstraintType { Equality, Inequality };

// "equality" or "inequality".
inline const char* to_string(ConstraintType type) {
  return type == ConstraintType::Equality ? "equality" : "inequality";
}

// A constraint as the solvers use it: its residual, violation and augmented-Lagrangian penalty
// at one knot; `lambda` points at the knot's `rows()` multipliers.
template <int NX, int NDX, int NU>
class ConstraintTerm {
 public:
  using State = Eigen::Matrix<double, NX, 1>;        // x (NX)
  using Control = Eigen::Matrix<double, NU, 1>;      // u (NU)
  using Derivatives = CostDerivatives<NX, NDX, NU>;  // the cost blocks a penalty adds to

  virtual ~ConstraintTerm() = default;

  // The term's name in messages and reports.
  virtual std::string name() const = 0;
  // Equality or inequality, for all its rows.
  virtual ConstraintType type() const = 0;
  // The number of rows of c.
  virtual int rows() const = 0;
  // Throws InvalidInput when the term cannot serve a problem with `knots` knots.
  virtual void validate(int knots) const { (void)knots; }

  // c(t, x, u) into c[0 .. rows()).
  virtual void residual(int knot, const State& x, const Control& u, double* c) const = 0;
  // c into c[0 .. rows()) and its Jacobians, column-major: Cx (rows x NDX, d c / d dx) and Cu
  // (rows x NU) (the NLopt solver's constraint gradients).
  virtual void residualJacobian(int knot, const State& x, const Control& u, double* c, double* Cx,
                                double* Cu) const = 0;
  // The infinity norm of |h| (equality) or max(0, g) (inequality) at the knot.
  virtual double violation(int knot, const State& x, const Control& u) const = 0;
  // psi(c; lambda, rho) at the knot.
  virtual double penalty(int knot, const State& x, const Control& u, const double* lambda,
                         double rho) const = 0;
  // Adds weight * (gradient, Gauss-Newton Hessian) of psi to `out`; returns psi.
  virtual double addPenaltyDerivatives(int knot, const State& x, const Control& u,
                                       const double* lambda, double rho, double weight,
                                       Derivatives& out) const = 0;
  // lambda <- mu = lambda + rho c (inequality: max(0, lambda + rho c)), the first-order
  // multiplier update of the method.
  virtual void updateMultipliers(int knot, const State& x, const Control& u, double* lambda,
                                 double rho) const = 0;
};

// A constraint of NC rows: write value() and jacobian(); the penalty, its derivatives and the
// multiplier update follow, on fixed-size Eigen objects (no allocation).
template <int NX, int NDX, int NU, int NC>
class FixedSizeConstraint : public ConstraintTerm<NX, NDX, NU> {
 public:
  using Base = ConstraintTerm<NX, NDX, NU>;          // the interface implemented
  using typename Base::Control;                      // u (NU)
  using typename Base::Derivatives;                  // the cost blocks a penalty adds to
  using typename Base::State;                        // x (NX)
  using Residual = Eigen::Matrix<double, NC, 1>;     // c (NC)
  using JacobianX = Eigen::Matrix<double, NC, NDX>;  // dc / ddx
  using JacobianU = Eigen::Matrix<double, NC, NU>;   // dc / du

  // c(t, x, u).
  virtual Residual value(int knot, const State& x, const Control& u) const = 0;
  // c and its Jacobians dc/ddx (NC x NDX) and dc/du (NC x NU).
  virtual void jacobian(int knot, const State& x, const Control& u, Residual& c, JacobianX& Cx,
                        JacobianU& Cu) const = 0;

  // NC.
  int rows() const override { return NC; }

  // value() into c[0 .. NC).
  void residual(int knot, const State& x, const Control& u, double* c) const override {
    Eigen::Map<Residual> out(c);
    out = value(knot, x, u);
  }

  // jacobian() into the column-major buffers of ConstraintTerm::residualJacobian.
  void residualJacobian(int knot, const State& x, const Control& u, double* c, double* Cx,
                        double* Cu) const override {
    Residual r;
    JacobianX jx;
    JacobianU ju;
    jacobian(knot, x, u, r, jx, ju);
    Eigen::Map<Residual>(c, NC) = r;
    Eigen::Map<JacobianX>(Cx, NC, NDX) = jx;
    Eigen::Map<JacobianU>(Cu, NC, NU) = ju;
  }

  // |c|_inf (equality) or max(0, max_i c_i) (inequality); NaN when c holds a NaN.
  double violation(int knot, const State& x, const Control& u) const override {
    const Residual c = value(knot, x, u);
    if (c.hasNaN()) return NAN;  // a NaN residual is never "satisfied"
    return this->type() == ConstraintType::Equality ? c.cwiseAbs().maxCoeff()
                                                    : std::max(0.0, c.maxCoeff());
  }

  // psi(c; lambda, rho) of the header.
  double penalty(int knot, const State& x, const Control& u, const double* lambda,
                 double rho) const override {
    return penaltyOf(value(knot, x, u), Eigen::Map<const Residual>(lambda), rho);
  }

  // weight * (C' mu, rho C'AC) into `out`; returns psi.
  double addPenaltyDerivatives(int knot, const State& x, const Control& u, const double* lambda,
                               double rho, double weight, Derivatives& out) const override {
    Residual c;
    JacobianX Cx;
    JacobianU Cu;
    jacobian(knot, x, u, c, Cx, Cu);
    const Eigen::Map<const Residual> l(lambda);
    const Residual mu = shifted(c, l, rho);
    // The rows of an inequality whose shifted multiplier is 0 contribute neither slope nor
    // curvature: psi is flat there (its constant -lambda^2 / 2 rho).
    Residual active;
    for (int i = 0; i < NC; ++i)
      active[i] = this->type() == ConstraintType::Equality || mu[i] > 0.0 ? weight * rho : 0.0;
    // Coefficient-based products: GCC 12 misreads Eigen's row-major matrix-vector kernel at
    // the fixed sizes of a large term (76 rows of Valkyrie's joint limits) as an overflowing loop.
    const Residual weighted = weight * mu;
    out.Lx.noalias() += Cx.transpose().lazyProduct(weighted);
    out.Lu.noalias() += Cu.transpose().lazyProduct(weighted);
    out.Lxx.noalias() += Cx.transpose() * active.asDiagonal() * Cx;
    out.Lux.noalias() += Cu.transpose() * active.asDiagonal() * Cx;
    out.Luu.noalias() += Cu.transpose() * active.asDiagonal() * Cu;
    return penaltyOf(c, l, rho);
  }

  // lambda <- mu (shifted()).
  void updateMultipliers(int knot, const State& x, const Control& u, double* lambda,
                         double rho) const override {
    Eigen::Map<Residual> l(lambda);
    l = shifted(value(knot, x, u), l, rho);
  }

 private:
  // mu = lambda + rho c, clipped at 0 for an inequality (lambda: a Map of the knot's ones).
  template <class Multipliers>
  Residual shifted(const Residual& c, const Multipliers& lambda, double rho) const {
    Residual mu = lambda + rho * c;
    if (this->type() == ConstraintType::Inequality) mu = mu.cwiseMax(0.0);
    return mu;
  }

  double penaltyOf(const Residual& c, const Eigen::Map<const Residual>& lambda, double rho) const {
    if (this->type() == ConstraintType::Equality)
      return lambda.dot(c) + 0.5 * rho * c.squaredNorm();
    // (mu^2 - lambda^2) / (2 rho): continuous with a continuous slope where mu reaches 0.
    return (shifted(c, lambda, rho).squaredNorm() - lambda.squaredNorm()) / (2.0 * rho);
  }
};

}  // namespace jetddp
