// The derivative blocks of a cost at one knot, with respect to the tangent perturbation dx at
// dx = 0 and the control u:  Lx (NDX), Lu (NU), Lxx (NDX x NDX), Lux (NU x NDX), Luu (NU x NU).
//
//   jetddp::CostDerivatives<4, 4, 1> L;  L.setZero();  term.addDerivatives(t, x, u, dt, L);
#pragma once

#include <Eigen/Core>

namespace jetddp {

// The derivative blocks a cost term adds to (the file header).
template <int NX, int NDX, int NU>
struct CostDerivatives {
  Eigen::Matrix<double, NDX, 1> Lx;     // dl/ddx
  Eigen::Matrix<double, NU, 1> Lu;      // dl/du
  Eigen::Matrix<double, NDX, NDX> Lxx;  // d2l/ddx2
  Eigen::Matrix<double, NU, NDX> Lux;   // d2l/du ddx
  Eigen::Matrix<double, NU, NU> Luu;    // d2l/du2

  // All blocks zero.
  void setZero() {
    Lx.setZero();
    Lu.setZero();
    Lxx.setZero();
    Lux.setZero();
    Luu.setZero();
  }
};

}  // namespace jetddp
