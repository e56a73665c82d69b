// Cost terms written once as templates and differentiated with Jets.
//
//   AutoDiffResidualCost<F, Space, NU, NR>:  l = sum_i w_i r_i(t, x, u)^2, Gauss-Newton
//       gradient 2 J^T W r and Hessian 2 J^T W J from one Jet pass (J = dr/d(dx, u)).
//   AutoDiffScalarCost<F, Space, NU>:        l = c(t, x, u), exact gradient and Hessian
//       with nested Jets (F must be scalar code, autodiff/nested_jet.hpp).
//
//   struct Height {   // keep x[0] near 1 with a residual
//     template <class T>
//     Eigen::Matrix<T, 1, 1> operator()(int, const Eigen::Matrix<T, 4, 1>& x,
//                                       const Eigen::Matrix<T, 1, 1>&) const {
//       return Eigen::Matrix<T, 1, 1>(x[0] - 1.0);
//     }
//   };
//   auto term = std::make_shared<jetddp::AutoDiffResidualCost<Height, Space, 1, 1>>(
//       Height{}, Eigen::Matrix<double, 1, 1>(10.0), jetddp::CostKind::Task, "height");
#pragma once

#include <Eigen/Core>
#include <string>

#include "autodiff/cost_derivatives.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// l = sum_i w_i r_i(t, x, u)^2 of a templated residual functor (NR rows), Gauss-Newton.
template <class Functor, class Space, int NU, int NR>
class AutoDiffResidualCost : public CostTerm<Space::NX, Space::NDX, NU> {
 public:
  static constexpr int NDX = Space::NDX;      // the state's tangent dimension
  using Base = CostTerm<Space::NX, NDX, NU>;  // the term it is
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;
  using Diff = CostDifferentiator<Space, NU>;  // the Jet passes (autodiff/cost_derivatives.hpp)

  // The functor, its weights w (NR, finite, >= 0: InvalidInput otherwise), the kind and name.
  AutoDiffResidualCost(Functor f, const Eigen::Matrix<double, NR, 1>& weights, CostKind kind,
                       std::string name)
      : f_(std::move(f)), w_(weights), kind_(kind), name_(std::move(name)) {
    for (int i = 0; i < NR; ++i)
      require(std::isfinite(w_[i]) && w_[i] >= 0.0, "AutoDiffResidualCost '", name_, "': weight ",
              i, " must be finite and >= 0, got ", w_[i]);
  }

  // Task or control, as given.
  CostKind kind() const override { return kind_; }
  // The name given (reports and messages).
  std::string name() const override { return name_; }
  bool nonNegative() const override { return true; }  // weights >= 0

  // sum_i w_i r_i^2 at (knot, x, u).
  double value(int knot, const State& x, const Control& u) const override {
    const Eigen::Matrix<double, NR, 1> r = f_(knot, x, u);
    return r.dot(w_.cwiseProduct(r));
  }

  double addDerivatives(int knot, const State& x, const Control& u, double weight,
                        Derivatives& out) const override {
    Eigen::Matrix<double, NR, 1> r;
    Eigen::Matrix<double, NR, Diff::NZ> J;
    Diff::residualJacobian(f_, knot, x, u, r, J);
    const Eigen::Matrix<double, NR, Diff::NZ> WJ = w_.asDiagonal() * J;
    const Eigen::Matrix<double, Diff::NZ, 1> g = 2.0 * weight * WJ.transpose() * r;
    const Eigen::Matrix<double, Diff::NZ, Diff::NZ> H = 2.0 * weight * J.transpose() * WJ;
    out.Lx += g.template head<NDX>();
    out.Lu += g.template tail<NU>();
    out.Lxx += H.template topLeftCorner<NDX, NDX>();
    out.Lux += H.template bottomLeftCorner<NU, NDX>();
    out.Luu += H.template bottomRightCorner<NU, NU>();
    return r.dot(w_.cwiseProduct(r));
  }

 private:
  Functor f_;
  Eigen::Matrix<double, NR, 1> w_;
  CostKind kind_;
  std::string name_;
};

// l = c(t, x, u) of a templated scalar functor, exact Hessian by nested Jets.
template <class Functor, class Space, int NU>
class AutoDiffScalarCost : public CostTerm<Space::NX, Space::NDX, NU> {
 public:
  static constexpr int NDX = Space::NDX;      // the state's tangent dimension
  using Base = CostTerm<Space::NX, NDX, NU>;  // the term it is
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;
  using Diff = CostDifferentiator<Space, NU>;  // the Jet passes (autodiff/cost_derivatives.hpp)

  // The functor, the term's kind and name.
  AutoDiffScalarCost(Functor f, CostKind kind, std::string name)
      : f_(std::move(f)), kind_(kind), name_(std::move(name)) {}

  // Task or control, as given.
  CostKind kind() const override { return kind_; }
  // The name given (reports and messages).
  std::string name() const override { return name_; }

  // c(knot, x, u).
  double value(int knot, const State& x, const Control& u) const override { return f_(knot, x, u); }

  double addDerivatives(int knot, const State& x, const Control& u, double weight,
                        Derivatives& out) const override {
    Eigen::Matrix<double, Diff::NZ, 1> g;
    Eigen::Matrix<double, Diff::NZ, Diff::NZ> H;
    const double v = Diff::scalarHessian(f_, knot, x, u, g, H);
    out.Lx += weight * g.template head<NDX>();
    out.Lu += weight * g.template tail<NU>();
    out.Lxx += weight * H.template topLeftCorner<NDX, NDX>();
    out.Lux += weight * H.template bottomLeftCorner<NU, NDX>();
    out.Luu += weight * H.template bottomRightCorner<NU, NU>();
    return v;
  }

 private:
  Functor f_;
  CostKind kind_;
  std::string name_;
};

}  // namespace jetddp
