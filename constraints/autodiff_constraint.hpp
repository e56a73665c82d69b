// A constraint written once as a template and differentiated with Jets.
//
//   AutoDiffConstraint<F, Space, NU, NC>:  c = F(t, x, u) in R^NC, equality (c = 0) or
//   inequality (c <= 0); its Jacobians dc/d(dx, u) from one Jet pass through the state space
//   (autodiff/cost_derivatives.hpp), so constraints on manifolds (SE(3), quaternions) need no
//   hand-written derivative.
// The functor has one templated call operator, as for AutoDiffResidualCost:
//   template <class T> Eigen::Matrix<T, NC, 1> operator()(int knot, const Eigen::Matrix<T, NX, 1>&,
//                                                         const Eigen::Matrix<T, NU, 1>&) const;
//
//   struct OutsideSphere {   // r^2 - |p - centre|^2 <= 0: the centre of mass stays outside
//     Eigen::Vector3d centre;  double radius;
//     template <class T>
//     Eigen::Matrix<T, 1, 1> operator()(int, const Eigen::Matrix<T, 13, 1>& x,
//                                       const Eigen::Matrix<T, 6, 1>&) const {
//       const Eigen::Matrix<T, 3, 1> d = x.template head<3>() - centre.cast<T>();
//       return Eigen::Matrix<T, 1, 1>(radius * radius - d.squaredNorm());
//     }
//   };
//   auto keep_out = std::make_shared<jetddp::AutoDiffConstraint<OutsideSphere, Space, 6, 1>>(
//       OutsideSphere{c, 0.5}, jetddp::ConstraintType::Inequality, "keep_out");
#pragma once

#include <string>
#include <utility>

#include "autodiff/cost_derivatives.hpp"
#include "core/constraint_term.hpp"

namespace jetddp {

// The constraint c = Functor(t, x, u) of NC rows, of one type, with Jet Jacobians.
template <class Functor, class Space, int NU, int NC>
class AutoDiffConstraint : public FixedSizeConstraint<Space::NX, Space::NDX, NU, NC> {
 public:
  using Base = FixedSizeConstraint<Space::NX, Space::NDX, NU, NC>;  // sized NC
  using typename Base::Control;                                     // u (NU)
  using typename Base::JacobianU;                                   // dc / du
  using typename Base::JacobianX;                                   // dc / ddx
  using typename Base::Residual;                                    // c (NC)
  using typename Base::State;                                       // x (NX)
  using Diff = CostDifferentiator<Space, NU>;                       // the Jet pass

  // `type` for every row; `name` in messages and reports.
  AutoDiffConstraint(Functor f, ConstraintType type, std::string name)
      : f_(std::move(f)), type_(type), name_(std::move(name)) {}

  std::string name() const override { return name_; }
  ConstraintType type() const override { return type_; }

  Residual value(int knot, const State& x, const Control& u) const override {
    return f_(knot, x, u);
  }

  void jacobian(int knot, const State& x, const Control& u, Residual& c, JacobianX& Cx,
                JacobianU& Cu) const override {
    Eigen::Matrix<double, NC, Diff::NZ> J;
    Diff::residualJacobian(f_, knot, x, u, c, J);
    Cx = J.template leftCols<Space::NDX>();
    Cu = J.template rightCols<NU>();
  }

  // The functor, e.g. to move a keep-out zone between solves.
  Functor& functor() { return f_; }

 private:
  Functor f_;
  ConstraintType type_;
  std::string name_;
};

}  // namespace jetddp
