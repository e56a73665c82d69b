// One additive term of the cost, evaluated per knot, with its derivatives.
//
// The problem's cost is J = sum_t dt * sum_running l_i(t, x_t, u_t) + sum_terminal h_j(x_N).
// A term reports its value and adds weight * (gradient, Hessian) to a CostDerivatives
// block (derivatives with respect to the tangent perturbation dx at dx = 0, and u):
//   Lx (NDX), Lu (NU), Lxx (NDX x NDX), Lux (NU x NDX), Luu (NU x NU).
// Terminal terms are called with u = 0 and must not depend on it.
// kind() says whether the term counts as task cost (state) or control cost, which the
// reports keep apart; sparsePart() what a sparsity-inducing control loss in it tells the
// solvers.
//
//   struct MyTerm : jetddp::CostTerm<4, 4, 1> { ... };   // or costs/autodiff_cost.hpp
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/cost_blocks.hpp"
#include "core/sparse_control_part.hpp"

namespace jetddp {

// Which part of the cost a term reports to: the task (states) or the control effort.
enum class CostKind { Task, Control };

// One additive term of the cost (the file header has the contract).
template <int NX, int NDX, int NU>
class CostTerm {
 public:
  using State = Eigen::Matrix<double, NX, 1>;        // x (NX)
  using Control = Eigen::Matrix<double, NU, 1>;      // u (NU)
  using Derivatives = CostDerivatives<NX, NDX, NU>;  // the blocks addDerivatives() adds to

  virtual ~CostTerm() = default;

  // Task or control (the reports' split of J).
  virtual CostKind kind() const = 0;
  // A short name for reports and messages ("control_loss", "tracking").
  virtual std::string name() const = 0;

  // True when the term can never be negative. When every term is, the line search stops
  // evaluating a trial trajectory as soon as its partial cost already rules it out.
  virtual bool nonNegative() const { return false; }

  // Throws InvalidInput when the term cannot serve a problem with `knots` knots
  // (e.g. too few per-knot references). Called once by ShootingProblem::validate().
  virtual void validate(int knots) const { (void)knots; }

  // l(knot, x, u), unweighted (the problem multiplies running terms by dt).
  virtual double value(int knot, const State& x, const Control& u) const = 0;

  // Adds weight * gradient and weight * Hessian to `out`; returns the unweighted value.
  virtual double addDerivatives(int knot, const State& x, const Control& u, double weight,
                                Derivatives& out) const = 0;

  // The term's sparsity-inducing control loss, as the DDP solvers see it (its exact part,
  // zero criterion, smoothed copy and smooth derivatives: core/sparse_control_part.hpp), or
  // nullptr for a term without one. value() and addDerivatives() always include that loss.
  virtual const SparseControlPart<NX, NDX, NU>* sparsePart() const { return nullptr; }
};

}  // namespace jetddp
