// Bounds on state coordinates, lo_i <= x[k_i] <= hi_i, as one inequality constraint of 2 NB rows:
//
//   g = [ x[k_1] - hi_1, ..., x[k_NB] - hi_NB,  lo_1 - x[k_1], ..., lo_NB - x[k_NB] ] <= 0
//
// k_i index the state vector (NX coordinates: a cart's position, a joint angle); an infinite
// bound is no bound (its row is -inf <= 0, never active, no slope). The coordinates of a
// manifold state are bounded as they are stored (derivatives by Jets through the state space);
// on a vector space the Jacobian is written out. Used as a running constraint (knots 0 .. N-2)
// or a terminal one.
//
//   auto track = jetddp::stateBounds<Space, 1, 1>({0}, Vec1(-0.4), Vec1(0.4), "track_limit");
//   problem.constraints.push_back(track);
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "autodiff/cost_derivatives.hpp"
#include "core/constraint_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// The residual of stateBounds(): the 2 NB rows above, for a state of NX coordinates.
template <int NX, int NU, int NB>
struct StateBoundsResidual {
  std::array<int, NB> index;           // k_i
  Eigen::Matrix<double, NB, 1> lower;  // lo_i (-inf: none)
  Eigen::Matrix<double, NB, 1> upper;  // hi_i (+inf: none)

  // The 2 NB rows of the header.

  template <class T>
  Eigen::Matrix<T, 2 * NB, 1> operator()(int, const Eigen::Matrix<T, NX, 1>& x,
                                         const Eigen::Matrix<T, NU, 1>&) const {
    Eigen::Matrix<T, 2 * NB, 1> g;
    for (int i = 0; i < NB; ++i) {
      const T& xi = x[index[static_cast<std::size_t>(i)]];
      // An infinite bound gives a constant row (-inf): Jets would carry inf * 0 = NaN slopes.
      g[i] = std::isfinite(upper[i]) ? T(xi - upper[i]) : T(-INFINITY);
      g[NB + i] = std::isfinite(lower[i]) ? T(lower[i] - xi) : T(-INFINITY);
    }
    return g;
  }
};

// lo <= x[index] <= hi as an inequality constraint of 2 NB rows. On a vector space (NX == NDX)
// its Jacobian is the +-1 selection, written out; on a manifold it comes from Jets through
// integrate (a stored quaternion coordinate moves with the rotation perturbation).
template <class Space, int NU, int NB>
class StateBoundsConstraint : public FixedSizeConstraint<Space::NX, Space::NDX, NU, 2 * NB> {
 public:
  using Base = FixedSizeConstraint<Space::NX, Space::NDX, NU, 2 * NB>;  // sized 2 NB
  using typename Base::Control;                                         // u (NU)
  using typename Base::JacobianU;                                       // dg / du (zero)
  using typename Base::JacobianX;                                       // dg / ddx
  using typename Base::Residual;                                        // g (2 NB)
  using typename Base::State;                                           // x (NX)
  using Rows = StateBoundsResidual<Space::NX, NU, NB>;                  // the bounds

  // The bounds as given (stateBounds() checks them).
  StateBoundsConstraint(Rows rows, std::string name)
      : rows_(std::move(rows)), name_(std::move(name)) {}

  std::string name() const override { return name_; }
  ConstraintType type() const override { return ConstraintType::Inequality; }
  Residual value(int knot, const State& x, const Control& u) const override {
    return rows_(knot, x, u);
  }
  void jacobian(int knot, const State& x, const Control& u, Residual& c, JacobianX& Cx,
                JacobianU& Cu) const override {
    if constexpr (Space::NX == Space::NDX) {
      c = rows_(knot, x, u);
      Cx.setZero();
      Cu.setZero();
      for (int i = 0; i < NB; ++i) {
        const int k = rows_.index[static_cast<std::size_t>(i)];
        if (std::isfinite(rows_.upper[i])) Cx(i, k) = 1.0;
        if (std::isfinite(rows_.lower[i])) Cx(NB + i, k) = -1.0;
      }
    } else {
      Eigen::Matrix<double, 2 * NB, Space::NDX + NU> J;
      CostDifferentiator<Space, NU>::residualJacobian(rows_, knot, x, u, c, J);
      Cx = J.template leftCols<Space::NDX>();
      Cu = J.template rightCols<NU>();
    }
  }

 private:
  Rows rows_;
  std::string name_;
};

// lo <= x[index] <= hi as an inequality constraint; throws InvalidInput naming the bad entry.
template <class Space, int NU, int NB>
std::shared_ptr<const ConstraintTerm<Space::NX, Space::NDX, NU>> stateBounds(
    const std::array<int, NB>& index, const Eigen::Matrix<double, NB, 1>& lower,
    const Eigen::Matrix<double, NB, 1>& upper, const std::string& name) {
  for (int i = 0; i < NB; ++i) {
    const int k = index[static_cast<std::size_t>(i)];
    require(k >= 0 && k < Space::NX, "stateBounds '", name, "': state index ", k,
            " is outside 0 .. ", Space::NX - 1);
    require(!std::isnan(lower[i]) && !std::isnan(upper[i]), "stateBounds '", name,
            "': bound of state ", k, " is NaN");
    require(lower[i] <= upper[i], "stateBounds '", name, "': lower bound of state ", k,
            " is greater than its upper bound: ", lower[i], " > ", upper[i]);
  }
  using Rows = StateBoundsResidual<Space::NX, NU, NB>;
  return std::make_shared<StateBoundsConstraint<Space, NU, NB>>(Rows{index, lower, upper}, name);
}

}  // namespace jetddp
