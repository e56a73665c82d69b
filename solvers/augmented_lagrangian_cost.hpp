// A constraint's augmented-Lagrangian penalty as a cost term, the form in which the DDP solvers
// see a constraint (solvers/augmented_lagrangian.hpp builds one per constraint):
//
//   running   l(t, x, u) = psi(c(t, x, u); lambda_t, rho) / dt    (the problem multiplies by
//             dt, so the sum over the knots is sum_t psi: a multiplier is the constraint's own,
//             independent of the time step)
//   terminal  h(x) = psi(c(x); lambda_{N-1}, rho)
//
// psi is the Powell-Hestenes-Rockafellar penalty of core/constraint_term.hpp. The multipliers
// (rows per knot, knot-major) and the penalty live in a ConstraintMultipliers that the outer
// loop updates between inner solves; the term reads them when it is evaluated, so one inner
// solver (its buffers, its stages) serves every outer iteration.
//
//   auto state = std::make_shared<jetddp::ConstraintMultipliers>(knots, limit->rows(), 1.0);
//   problem.running.push_back(std::make_shared<jetddp::AugmentedLagrangianCost<4, 4, 1>>(
//       limit, state, 1.0 / problem.dt));
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/constraint_term.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// One constraint term's multipliers, lambda (rows at every knot, knot-major: lambda[t * rows +
// i]), and its penalty rho > 0.
struct ConstraintMultipliers {
  // Zero multipliers at every knot, penalty rho_.
  ConstraintMultipliers(int knots, int rows_, double rho_)
      : rows(rows_), rho(rho_), lambda(static_cast<std::size_t>(knots * rows_), 0.0) {}

  int rows;                    // the constraint's rows
  double rho;                  // the penalty
  std::vector<double> lambda;  // knots * rows, knot-major

  // The knot's rows of lambda.
  double* at(int knot) { return lambda.data() + static_cast<std::size_t>(knot * rows); }
  // The knot's rows of lambda, read-only.
  const double* at(int knot) const { return lambda.data() + static_cast<std::size_t>(knot * rows); }
};

// The penalty of one constraint, lambda and rho read from its ConstraintMultipliers.
template <int NX, int NDX, int NU>
class AugmentedLagrangianCost : public CostTerm<NX, NDX, NU> {
 public:
  using Base = CostTerm<NX, NDX, NU>;              // a cost term to the inner solver
  using typename Base::Control;                    // u (NU)
  using typename Base::Derivatives;                // its cost blocks
  using typename Base::State;                      // x (NX)
  using Constraint = ConstraintTerm<NX, NDX, NU>;  // the constraint it prices

  // `scale`: 1 / dt for a running constraint, 1 for a terminal one.
  AugmentedLagrangianCost(std::shared_ptr<const Constraint> constraint,
                          std::shared_ptr<const ConstraintMultipliers> multipliers, double scale)
      : constraint_(std::move(constraint)), multipliers_(std::move(multipliers)), scale_(scale) {
    require(constraint_ != nullptr && multipliers_ != nullptr,
            "AugmentedLagrangianCost: needs a constraint and its multipliers");
    require(std::isfinite(scale_) && scale_ > 0.0,
            "AugmentedLagrangianCost: the scale must be finite and > 0, got ", scale_);
  }

  // The penalty is neither task nor control cost; the reports price the problem's own terms.
  CostKind kind() const override { return CostKind::Task; }
  // "augmented_lagrangian:" and the constraint's name.
  std::string name() const override { return "augmented_lagrangian:" + constraint_->name(); }

  // scale * psi at the knot.
  double value(int knot, const State& x, const Control& u) const override {
    return scale_ * constraint_->penalty(knot, x, u, multipliers_->at(knot), multipliers_->rho);
  }

  double addDerivatives(int knot, const State& x, const Control& u, double weight,
                        Derivatives& out) const override {
    return scale_ * constraint_->addPenaltyDerivatives(knot, x, u, multipliers_->at(knot),
                                                       multipliers_->rho, weight * scale_, out);
  }

 private:
  std::shared_ptr<const Constraint> constraint_;
  std::shared_ptr<const ConstraintMultipliers> multipliers_;
  double scale_;
};

}  // namespace jetddp
