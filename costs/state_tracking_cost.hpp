// Quadratic tracking of per-knot state references, on the state's manifold.
//
//   l(t, x) = r^T W r,   r = difference(x*_t, x)   (NDX),   W = diag(weights) >= 0
//   (no factor 1/2, docs/problems.md, section 1). Gradient 2 J^T W r, Hessian 2 J^T W J
//   (Gauss-Newton; exact on vector spaces), with J = dr/ddx from one Jet pass through the state
//   space.
// References: one state for every knot, or one per knot (N of them, for tracking).
// Used as a running term (weight Q, multiplied by dt by the problem) or a terminal one (Qf).
// setReference() moves a reference in place (receding-horizon tracking).
//
//   auto goal = std::make_shared<jetddp::StateTrackingCost<Space, 1>>(
//       Eigen::Vector4d(0, M_PI, 0, 0), Eigen::Vector4d::Constant(100.0));
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/cost_derivatives.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// Tracking of state references on the manifold (the file header has the cost).
template <class Space, int NU>
class StateTrackingCost : public CostTerm<Space::NX, Space::NDX, NU> {
 public:
  // The state's coordinates.
  static constexpr int NX = Space::NX;
  // Its tangent dimension.
  static constexpr int NDX = Space::NDX;
  // The term it is.
  using Base = CostTerm<NX, NDX, NU>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;
  // The diagonal of W (NDX).
  using Weights = Eigen::Matrix<double, NDX, 1>;

  // One reference for every knot.
  StateTrackingCost(const State& reference, const Weights& weights)
      : StateTrackingCost(std::vector<State>{reference}, weights) {}

  // One reference per knot.
  StateTrackingCost(std::vector<State> references, const Weights& weights)
      : references_(std::move(references)), weights_(weights) {
    require(!references_.empty(), "StateTrackingCost: needs at least one reference state");
    for (std::size_t t = 0; t < references_.size(); ++t)
      require(references_[t].allFinite(), "StateTrackingCost: reference at knot ", t,
              " is not finite");
    for (int i = 0; i < NDX; ++i)
      require(std::isfinite(weights_[i]) && weights_[i] >= 0.0, "StateTrackingCost: weight ", i,
              " must be finite and >= 0, got ", weights_[i]);
  }

  CostKind kind() const override { return CostKind::Task; }
  bool nonNegative() const override { return true; }  // W >= 0
  std::string name() const override { return "state_tracking"; }

  void validate(int knots) const override {
    require(references_.size() == 1 || references_.size() == static_cast<std::size_t>(knots),
            "StateTrackingCost: has ", references_.size(), " references, expected 1 or ", knots,
            " (one per knot)");
  }

  // The reference at knot `knot` (the one reference when there is one).
  const State& reference(int knot) const {
    return references_.size() == 1 ? references_[0] : references_[static_cast<std::size_t>(knot)];
  }
  // 1 (a goal) or one per knot (a tracked reference).
  int referenceCount() const { return static_cast<int>(references_.size()); }

  // Replaces reference `index` (0 .. referenceCount() - 1) in place, allocating nothing: a
  // receding-horizon loop moves the window of a longer reference every cycle. The problem
  // holds its terms by shared pointer, so a caller that kept a (non-const) pointer to this
  // term changes the reference of every solver built on that problem.
  void setReference(int index, const State& reference) {
    require(index >= 0 && index < referenceCount(), "StateTrackingCost::setReference: index ",
            index, " outside 0..", referenceCount() - 1);
    require(reference.allFinite(), "StateTrackingCost::setReference: reference ", index,
            " is not finite");
    references_[static_cast<std::size_t>(index)] = reference;
  }

  double value(int knot, const State& x, const Control&) const override {
    const Eigen::Matrix<double, NDX, 1> r = Space::difference(reference(knot), x);
    return r.dot(weights_.cwiseProduct(r));
  }

  double addDerivatives(int knot, const State& x, const Control&, double weight,
                        Derivatives& out) const override {
    using Jet = ceres::Jet<double, NDX>;
    Eigen::Matrix<Jet, NDX, 1> dx;
    for (int i = 0; i < NDX; ++i) dx[i] = Jet(0.0, i);
    const Eigen::Matrix<Jet, NDX, 1> rj =
        Space::difference(reference(knot), Space::integrate(x, dx));
    Eigen::Matrix<double, NDX, 1> r;
    Eigen::Matrix<double, NDX, NDX> J;
    for (int i = 0; i < NDX; ++i) {
      r[i] = rj[i].a;
      J.row(i) = rj[i].v.transpose();
    }
    const Eigen::Matrix<double, NDX, NDX> WJ = weights_.asDiagonal() * J;
    out.Lx.noalias() += (2.0 * weight) * WJ.transpose() * r;
    out.Lxx.noalias() += (2.0 * weight) * J.transpose() * WJ;
    return r.dot(weights_.cwiseProduct(r));
  }

 private:
  std::vector<State> references_;
  Weights weights_;
};

}  // namespace jetddp
