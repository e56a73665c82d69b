// What JetDDP needs from a discrete-time model, and the sizes it derives from it.
//
// A model is a struct with its sizes and one templated step function:
//
//   struct MyModel {
//     static constexpr int NX = 2, NU = 1;            // state coordinates, controls
//     using StateSpace = jetddp::EuclideanSpace<2>;   // optional; this is the default
//     template <class T>
//     Eigen::Matrix<T, 2, 1> step(const Eigen::Matrix<T, 2, 1>& x,
//                                 const Eigen::Matrix<T, 1, 1>& u, double dt) const;
//   };
//
// x_{t+1} = step(x_t, u_t, dt). T is double for values, ceres::Jet for derivatives.
// Optionally a Euclidean model may also define
//   void linearize(x, u, dt, x_next, Fx, Fu) const;
// to supply its Jacobians directly (large linear models, e.g. the 76-state joint-space double
// integrator); the solvers then skip the Jet pass (autodiff/dynamics_derivatives.hpp).
// Continuous models (xdot(x, u)) become step models with jetddp::Discretized
// (models/integrators.hpp). ModelTraits<M> gives NX, NDX (tangent size), NU and the
// fixed-size vector and matrix types the solvers use.
#pragma once

#include <Eigen/Core>
#include <type_traits>

#include "core/state_space.hpp"
#include "core/trajectory.hpp"

namespace jetddp {

namespace detail {
template <class M, class = void>
struct StateSpaceOf {
  using type = EuclideanSpace<M::NX>;
};
template <class M>
struct StateSpaceOf<M, std::void_t<typename M::StateSpace>> {
  using type = typename M::StateSpace;
};
}  // namespace detail

// What the solvers read off a model: its sizes, state space and fixed-size types.
template <class Model>
struct ModelTraits {
  // Model::StateSpace, or EuclideanSpace<NX> when the model names none.
  using StateSpace = typename detail::StateSpaceOf<Model>::type;
  static constexpr int NX = Model::NX;         // state coordinates
  static constexpr int NU = Model::NU;         // controls (at least 1)
  static constexpr int NDX = StateSpace::NDX;  // tangent dimension (NX on a vector space)
  static_assert(StateSpace::NX == NX, "the model's StateSpace::NX must equal Model::NX");
  static_assert(NU > 0, "a model needs at least one control");

  using State = Eigen::Matrix<double, NX, 1>;     // x
  using Tangent = Eigen::Matrix<double, NDX, 1>;  // dx, a perturbation of x
  using Control = Eigen::Matrix<double, NU, 1>;   // u
  using MatXX = Eigen::Matrix<double, NDX, NDX>;  // e.g. Fx, V_xx
  using MatXU = Eigen::Matrix<double, NDX, NU>;   // e.g. Fu
  using MatUX = Eigen::Matrix<double, NU, NDX>;   // e.g. K, Q_ux
  using MatUU = Eigen::Matrix<double, NU, NU>;    // e.g. Q_uu
};

// A model's vectors without the traits struct, for code templated on the model:
//   jetddp::StateOf<Model> x;  jetddp::TangentOf<Model> dx;  jetddp::ControlOf<Model> u;
template <class Model>
using StateOf = typename ModelTraits<Model>::State;
// dx of the model.
template <class Model>
using TangentOf = typename ModelTraits<Model>::Tangent;
// u of the model.
template <class Model>
using ControlOf = typename ModelTraits<Model>::Control;
// N states and N - 1 controls of the model.
template <class Model>
using TrajectoryOf = Trajectory<ModelTraits<Model>::NX, ModelTraits<Model>::NU>;

}  // namespace jetddp
