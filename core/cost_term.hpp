// One additive term of the cost, evaluated per knot, with its derivatives.
//
// The problem's cost is J = sum_t dt * sum_running l_i(t, x_t, u_t) + sum_terminal h_j(x_N).
// A term reports its value and adds weight * (gradient, Hessian) to a CostDerivatives
// block (derivatives with respect to the tangent perturbation dx at dx = 0, and u):
//   Lx (NDX), Lu (NU), Lxx (NDX x NDX), Lux (NU x NDX), Luu (NU x NU).
// Terminal terms are called with u = 0 and must not depend on it.
// kind() says whether the term counts as task cost (state) or control cost, which the
// reports keep apart.
//
//   struct MyTerm : jetddp::CostTerm<4, 4, 1> { ... };   // or costs/autodiff_cost.hpp
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "losses/group_loss.hpp"
#include "losses/kinked_loss.hpp"

namespace jetddp {

enum class CostKind { Task, Control };

template <int NX, int NDX, int NU>
struct CostDerivatives {
  Eigen::Matrix<double, NDX, 1> Lx;
  Eigen::Matrix<double, NU, 1> Lu;
  Eigen::Matrix<double, NDX, NDX> Lxx;
  Eigen::Matrix<double, NU, NDX> Lux;
  Eigen::Matrix<double, NU, NU> Luu;

  void setZero() {
    Lx.setZero();
    Lu.setZero();
    Lxx.setZero();
    Lux.setZero();
    Luu.setZero();
  }
};

template <int NX, int NDX, int NU>
class CostTerm {
 public:
  using State = Eigen::Matrix<double, NX, 1>;
  using Control = Eigen::Matrix<double, NU, 1>;
  using Derivatives = CostDerivatives<NX, NDX, NU>;

  virtual ~CostTerm() = default;

  virtual CostKind kind() const = 0;
  virtual std::string name() const = 0;

  // True when the term can never be negative. When every term is, the line search stops
  // evaluating a trial trajectory as soon as its partial cost already rules it out.
  virtual bool nonNegative() const { return false; }

  // Throws InvalidInput when the term cannot serve a problem with `knots` knots
  // (e.g. too few per-knot references). Called once by ShootingProblem::validate().
  virtual void validate(int knots) const { (void)knots; }

  virtual double value(int knot, const State& x, const Control& u) const = 0;

  // Adds weight * gradient and weight * Hessian to `out`; returns the unweighted value.
  virtual double addDerivatives(int knot, const State& x, const Control& u, double weight,
                                Derivatives& out) const = 0;

  // A kinked control loss to be minimised exactly (losses/kinked_loss.hpp): a term whose
  // cost is  smooth(x, u) + phi(u)  with phi the same at every knot fills `phi` (unweighted)
  // and returns true; the DDP solvers then keep phi exact in their backward-pass subproblem
  // (solvers/kinked_qp.hpp) and take only the smooth part's derivatives, from
  // addSmoothDerivatives. value() and addDerivatives() always include phi.
  virtual bool kinkedPart(KinkedLoss<NU>& phi) const {
    (void)phi;
    return false;
  }
  // A group-sparsity loss sum_g lambda_g ||u_g - c_g|| to be minimised exactly
  // (losses/group_loss.hpp): a term whose cost is smooth(x, u) + G(u) fills `groups`
  // (unweighted) and returns true; the DDP solvers keep G exact in their backward-pass
  // subproblem (solvers/group_qp.hpp) and take the smooth part from addSmoothDerivatives.
  virtual bool groupPart(GroupLoss<NU>& groups) const {
    (void)groups;
    return false;
  }
  // A copy whose sparsity-inducing control loss is smoothed: its kink or quadratic well
  // widened to at least `width` (per control, in control units), its slope far from zero
  // unchanged; nullptr when the term has no such loss. The DDP solvers' smoothing
  // continuation (SolverOptions::smoothing_stages) solves a sequence of these first.
  virtual std::shared_ptr<const CostTerm> smoothed(const Control& width) const {
    (void)width;
    return nullptr;
  }
  // The zero criterion of a sparsity-inducing control loss: a control counts as zero when
  // |u_i - center_i| <= beta_i (the paper's). Fills both and returns true for such a term;
  // the DDP solvers log the support with it (solvers/support_tracker.hpp).
  virtual bool zeroCriterion(Control& beta, Control& center) const {
    (void)beta;
    (void)center;
    return false;
  }
  // The derivatives of the cost without its kinkedPart(); returns the full unweighted value.
  virtual double addSmoothDerivatives(int knot, const State& x, const Control& u, double weight,
                                      Derivatives& out) const {
    return addDerivatives(knot, x, u, weight, out);
  }
};

}  // namespace jetddp
