// Double integrator over the NQ generalised coordinates of a kinematic tree: q_dd = u.
//
// State x = [q (NQ), qd (NQ)] (NX = 2 NQ), control u = joint accelerations (NU = NQ),
// explicit Euler (docs/problems.md, section 6):
//   q+ = q + dt qd,   qd+ = qd + dt u
// Linear, so its Jacobians are constant:
//   Fx = [[I, dt I], [0, I]],   Fu = [[0], [dt I]]
// and `linearize` gives them directly: a Jet<double, 3 NQ> pass (114 variables for the
// 38-DoF Valkyrie) would cost hundreds of microseconds per knot to rediscover them.
// autodiff/dynamics_derivatives.hpp uses linearize when a model has one; the derivative
// checker still compares it with finite differences of `step`.
//
//   jetddp::JointSpaceDoubleIntegrator<38> model;
//   Eigen::Matrix<double, 76, 1> x1 = model.step(x0, u0, 0.1);
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace jetddp {

// q'' = u on NQ coordinates, stepped exactly (the file header).
template <int NQ>
struct JointSpaceDoubleIntegrator {
  static_assert(NQ > 0, "JointSpaceDoubleIntegrator needs at least one coordinate");
  // (q, qd).
  static constexpr int NX = 2 * NQ;
  // qdd.
  static constexpr int NU = NQ;
  // x.
  using State = Eigen::Matrix<double, NX, 1>;
  // u.
  using Control = Eigen::Matrix<double, NU, 1>;

  // Names of the NQ coordinates (e.g. the tree's joints); empty: q0.., for output files.
  std::vector<std::string> coordinate_names;

  // q_<name>.., qd_<name>.. and qdd_<name>.. (the accelerations).
  std::vector<std::string> stateNames() const {
    std::vector<std::string> names;
    for (const char* prefix : {"q_", "qd_"})
      for (int i = 0; i < NQ; ++i) names.push_back(prefix + coordinateName(i));
    return names;
  }
  // qdd_<name>.. (see stateNames).
  std::vector<std::string> controlNames() const {
    std::vector<std::string> names;
    for (int i = 0; i < NQ; ++i) names.push_back("qdd_" + coordinateName(i));
    return names;
  }

  // The exact step over dt.
  template <class T>
  Eigen::Matrix<T, NX, 1> step(const Eigen::Matrix<T, NX, 1>& x, const Eigen::Matrix<T, NU, 1>& u,
                               double dt) const {
    Eigen::Matrix<T, NX, 1> out;
    for (int i = 0; i < NQ; ++i) {
      out[i] = x[i] + dt * x[NQ + i];
      out[NQ + i] = x[NQ + i] + dt * u[i];
    }
    return out;
  }

  // x_next, Fx and Fu of the step (constants: no Jet pass needed).
  void linearize(const State& x, const Control& u, double dt, State& x_next,
                 Eigen::Matrix<double, NX, NX>& Fx, Eigen::Matrix<double, NX, NU>& Fu) const {
    x_next = step(x, u, dt);
    Fx.setIdentity();
    Fx.template topRightCorner<NQ, NQ>().diagonal().setConstant(dt);
    Fu.setZero();
    Fu.template bottomRows<NQ>().diagonal().setConstant(dt);
  }

 private:
  std::string coordinateName(int i) const {
    return static_cast<int>(coordinate_names.size()) == NQ ? coordinate_names[i]
                                                           : std::to_string(i);
  }
};

}  // namespace jetddp
