// Derivatives of a model's step, taken with ceres::Jet in the tangent space.
//
// With z = (dx, du), g(z) = step(x (+) dx, u + du, dt) (-) step(x, u, dt)   (NDX)
//   firstOrder:     x_next = step(x, u, dt),  Fx = dg/ddx (NDX x NDX),  Fu = dg/ddu (NDX x NU)
//                   one pass with Jet<double, NDX + NU>: exact, no finite differences.
//   secondOrder:    the tensor H[k] = d^2 g_k / dz^2 (NDX matrices of NZ x NZ), exact, with
//                   nested Jets (autodiff/nested_jet.hpp): the model's step must be scalar
//                   code (rules in that header).
//   contract:       for a co-state lambda (NDX; in DDP the next knot's V_x),
//                   Hxx += sum_k lambda_k H[k]_xx, Hux += ..., Huu += ...: the terms
//                   V'_x . f_xx, f_ux, f_uu that full DDP adds to Q. Kept apart from
//                   secondOrder so a solver computes the tensor once per trajectory and
//                   contracts it in every (re-regularised) backward pass.
//   addSecondOrder: both in one call.
// Sizes are compile-time (fixed Jets). A model with a member
//   void linearize(x, u, dt, x_next, Fx, Fu) const
// supplies its own first-order derivatives (large linear models, where a Jet pass would only
// rediscover constants): firstOrder then calls it. Such models must be Euclidean.
//
//   Model::State xn; Fx_t Fx; Fu_t Fu;
//   jetddp::DynamicsDerivatives<Model>::firstOrder(model, x, u, dt, xn, Fx, Fu);
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <utility>

#include "autodiff/nested_jet.hpp"
#include "core/inline.hpp"
#include "core/model_traits.hpp"

namespace jetddp {

template <class Model, class = void>
struct HasLinearize : std::false_type {};
template <class Model>
struct HasLinearize<Model, std::void_t<decltype(std::declval<const Model&>().linearize(
                               std::declval<const typename ModelTraits<Model>::State&>(),
                               std::declval<const typename ModelTraits<Model>::Control&>(), 0.0,
                               std::declval<typename ModelTraits<Model>::State&>(),
                               std::declval<typename ModelTraits<Model>::MatXX&>(),
                               std::declval<typename ModelTraits<Model>::MatXU&>()))>>
    : std::true_type {};

// The model's step derivatives of the file header (static functions; no state).
template <class Model>
struct DynamicsDerivatives {
  using Traits = ModelTraits<Model>;          // the model's sizes and types
  using Space = typename Traits::StateSpace;  // where (+) and (-) are taken
  static constexpr int NX = Traits::NX;       // state coordinates
  static constexpr int NDX = Traits::NDX;     // tangent dimension
  static constexpr int NU = Traits::NU;       // controls
  static constexpr int NZ = NDX + NU;         // z = (dx, du)
  using State = typename Traits::State;       // x (NX)
  using Tangent = typename Traits::Tangent;   // dx (NDX)
  using Control = typename Traits::Control;   // u (NU)
  using Jet = ceres::Jet<double, NZ>;         // first order in z
  using Jet2 = ceres::Jet<Jet, NZ>;           // second order in z (nested)

  // x_next, Fx and Fu at (x, u): the model's linearize() when it has one, else the Jet pass.
  JETDDP_FLATTEN static void firstOrder(const Model& model, const State& x, const Control& u,
                                        double dt, State& x_next, typename Traits::MatXX& Fx,
                                        typename Traits::MatXU& Fu) {
    if constexpr (HasLinearize<Model>::value) {
      static_assert(NX == NDX, "a model with linearize() must have a Euclidean state");
      model.linearize(x, u, dt, x_next, Fx, Fu);
    } else {
      jetFirstOrder(model, x, u, dt, x_next, Fx, Fu);
    }
  }

  // The Jet pass, also when the model has linearize (the derivative checker compares both).
  JETDDP_FLATTEN static void jetFirstOrder(const Model& model, const State& x, const Control& u,
                                           double dt, State& x_next, typename Traits::MatXX& Fx,
                                           typename Traits::MatXU& Fu) {
    Eigen::Matrix<Jet, NDX, 1> dx;
    for (int i = 0; i < NDX; ++i) dx[i] = Jet(0.0, i);
    Eigen::Matrix<Jet, NU, 1> uj;
    for (int i = 0; i < NU; ++i) uj[i] = Jet(u[i], NDX + i);
    const Eigen::Matrix<Jet, NX, 1> xj = Space::integrate(x, dx);
    const Eigen::Matrix<Jet, NX, 1> fj = model.step(xj, uj, dt);
    for (int i = 0; i < NX; ++i) x_next[i] = fj[i].a;
    // Map the perturbed successor back to the tangent space at x_next.
    const Eigen::Matrix<Jet, NDX, 1> g = Space::difference(x_next, fj);
    for (int i = 0; i < NDX; ++i) {
      Fx.row(i) = g[i].v.template head<NDX>().transpose();
      Fu.row(i) = g[i].v.template tail<NU>().transpose();
    }
  }

  using MatZZ = Eigen::Matrix<double, NZ, NZ>;  // d^2 g_k / dz^2
  using Tensor = std::array<MatZZ, NDX>;        // H[k], k = 0 .. NDX - 1

  // Nested Jets hold (NZ + 1)^2 doubles per scalar: past ~16 variables they neither fit the
  // stack nor pay off, so a solver compiles full DDP (secondOrder) only for small models.
  static constexpr int kMaxSecondOrderVariables = 16;
  static constexpr bool kSecondOrderAvailable = NZ <= kMaxSecondOrderVariables;  // full DDP

  // Forced inlining pays for small nested Jets (cart-pole: NZ = 5) but grows the function
  // with (NZ + 1)^2 doubles per scalar operation: at NZ = 16 (the quadrotor) GCC 12 crashes
  // with an internal compiler error (in gimple_duplicate_bb) on the flattened body. Larger
  // models therefore get the ordinary, compiler-chosen inlining.
  static constexpr int kMaxFlattenedSecondOrder = 8;

  // The tensor H at (x, u), by nested Jets.
  static void secondOrder(const Model& model, const State& x, const Control& u, double dt,
                          Tensor& H) {
    if constexpr (NZ <= kMaxFlattenedSecondOrder) {
      flattenedSecondOrder(model, x, u, dt, H);
    } else {
      secondOrderPass(model, x, u, dt, H);
    }
  }

  // Hxx, Hux, Huu += sum_k lambda_k H[k] (its blocks).
  static void contract(const Tensor& H, const Tangent& lambda, typename Traits::MatXX& Hxx,
                       typename Traits::MatUX& Hux, typename Traits::MatUU& Huu) {
    MatZZ sum = lambda[0] * H[0];
    for (int k = 1; k < NDX; ++k) sum.noalias() += lambda[k] * H[k];
    Hxx += sum.template topLeftCorner<NDX, NDX>();
    Hux += sum.template bottomLeftCorner<NU, NDX>();
    Huu += sum.template bottomRightCorner<NU, NU>();
  }

  // secondOrder and contract in one call.
  static void addSecondOrder(const Model& model, const State& x, const Control& u, double dt,
                             const Tangent& lambda, typename Traits::MatXX& Hxx,
                             typename Traits::MatUX& Hux, typename Traits::MatUU& Huu) {
    Tensor H;
    secondOrder(model, x, u, dt, H);
    contract(H, lambda, Hxx, Hux, Huu);
  }

 private:
  JETDDP_FLATTEN static void flattenedSecondOrder(const Model& model, const State& x,
                                                  const Control& u, double dt, Tensor& H) {
    secondOrderPass(model, x, u, dt, H);
  }

  static void secondOrderPass(const Model& model, const State& x, const Control& u, double dt,
                              Tensor& H) {
    const State x_next = model.step(x, u, dt);
    // Seed each z_i on both levels: inner derivative e_i, outer derivative e_i.
    Eigen::Matrix<Jet2, NDX, 1> dx;
    for (int i = 0; i < NDX; ++i) dx[i] = Jet2(Jet(0.0, i), i);
    Eigen::Matrix<Jet2, NU, 1> uj;
    for (int i = 0; i < NU; ++i) uj[i] = Jet2(Jet(u[i], NDX + i), NDX + i);
    const Eigen::Matrix<Jet2, NX, 1> xj = Space::integrate(x, dx);
    const Eigen::Matrix<Jet2, NX, 1> fj = model.step(xj, uj, dt);
    const Eigen::Matrix<Jet2, NDX, 1> g = Space::difference(x_next, fj);
    for (int k = 0; k < NDX; ++k)
      for (int a = 0; a < NZ; ++a) H[k].row(a) = g[k].v[a].v.transpose();
  }
};

}  // namespace jetddp
