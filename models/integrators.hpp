// Turning continuous dynamics xdot = f(x, u) into the discrete step the solvers use.
//
//   ExplicitEuler:      x+ = x + dt f(x, u)
//   SemiImplicitEuler:  x = [q; v] with qdot = v (NX even):  v+ = v + dt a(x, u),  q+ = q + dt v+
//                       (symplectic: no energy drift on mechanical systems)
//   RK4:                classic fourth order, x+ = x + dt/6 (k1 + 2 k2 + 2 k3 + k4)
//
// A continuous model is a struct with NX, NU and
//   template <class T> Eigen::Matrix<T, NX, 1> xdot(const Eigen::Matrix<T, NX, 1>& x,
//                                                   const Eigen::Matrix<T, NU, 1>& u) const;
// Discretized<M> is then a step model (core/model_traits.hpp):
//   jetddp::Discretized<jetddp::CartPole> m{jetddp::CartPole{}, jetddp::Integrator::ExplicitEuler};
//   Eigen::Vector4d x1 = m.step(x0, u0, 0.01);
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/nested_jet.hpp"
#include "core/error.hpp"
#include "core/model_names.hpp"
#include "core/state_space.hpp"

namespace jetddp {

// How a continuous model is stepped (the file header has each scheme).
enum class Integrator { ExplicitEuler, SemiImplicitEuler, RK4 };

// "euler", "semi-implicit-euler", "rk4" (the flags' names).
inline std::string to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::ExplicitEuler: return "euler";
    case Integrator::SemiImplicitEuler: return "semi-implicit-euler";
    case Integrator::RK4: return "rk4";
  }
  return "unknown";
}

// The integrator named `name`; InvalidInput listing the names otherwise.
inline Integrator parseIntegrator(const std::string& name) {
  for (Integrator i : {Integrator::ExplicitEuler, Integrator::SemiImplicitEuler, Integrator::RK4})
    if (to_string(i) == name) return i;
  throw InvalidInput(
      concat("unknown integrator '", name, "': expected euler, semi-implicit-euler or rk4"));
}

// A continuous model (xdot(x, u)) as the step model the solvers take.
template <class Continuous>
struct Discretized {
  static constexpr int NX = Continuous::NX;  // its state
  static constexpr int NU = Continuous::NU;  // its controls
  using StateSpace = EuclideanSpace<NX>;     // continuous models live on R^NX

  Continuous model;                                   // the model stepped
  Integrator integrator = Integrator::ExplicitEuler;  // how

  // The continuous model's names, when it has them (core/model_names.hpp).
  std::vector<std::string> stateNames() const { return stateNamesOf(model); }
  // The same for the controls.
  std::vector<std::string> controlNames() const { return controlNamesOf(model); }

  // x_{t+1} from x_t over dt, for double and (nested) Jets.
  template <class T>
  Eigen::Matrix<T, NX, 1> step(const Eigen::Matrix<T, NX, 1>& x, const Eigen::Matrix<T, NU, 1>& u,
                               double dt) const {
    switch (integrator) {
      case Integrator::SemiImplicitEuler: return semiImplicitEuler(x, u, dt);
      case Integrator::RK4: return rk4(x, u, dt);
      case Integrator::ExplicitEuler: break;
    }
    return axpy(x, dt, model.xdot(x, u));
  }

 private:
  // x + h k, elementwise (nested Jets do not mix with double in Eigen expressions).
  template <class T>
  static Eigen::Matrix<T, NX, 1> axpy(const Eigen::Matrix<T, NX, 1>& x, double h,
                                      const Eigen::Matrix<T, NX, 1>& k) {
    Eigen::Matrix<T, NX, 1> out;
    for (int i = 0; i < NX; ++i) out[i] = x[i] + h * k[i];
    return out;
  }

  template <class T>
  Eigen::Matrix<T, NX, 1> semiImplicitEuler(const Eigen::Matrix<T, NX, 1>& x,
                                            const Eigen::Matrix<T, NU, 1>& u, double dt) const {
    static_assert(NX % 2 == 0, "semi-implicit Euler needs x = [q; v] with as many q as v");
    constexpr int NQ = NX / 2;
    const Eigen::Matrix<T, NX, 1> f = model.xdot(x, u);
    Eigen::Matrix<T, NX, 1> out;
    for (int i = 0; i < NQ; ++i) {
      out[NQ + i] = x[NQ + i] + dt * f[NQ + i];
      out[i] = x[i] + dt * out[NQ + i];
    }
    return out;
  }

  template <class T>
  Eigen::Matrix<T, NX, 1> rk4(const Eigen::Matrix<T, NX, 1>& x, const Eigen::Matrix<T, NU, 1>& u,
                              double dt) const {
    const Eigen::Matrix<T, NX, 1> k1 = model.xdot(x, u);
    const Eigen::Matrix<T, NX, 1> k2 = model.xdot(axpy(x, 0.5 * dt, k1), u);
    const Eigen::Matrix<T, NX, 1> k3 = model.xdot(axpy(x, 0.5 * dt, k2), u);
    const Eigen::Matrix<T, NX, 1> k4 = model.xdot(axpy(x, dt, k3), u);
    Eigen::Matrix<T, NX, 1> out;
    for (int i = 0; i < NX; ++i)
      out[i] = x[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return out;
  }
};

}  // namespace jetddp
