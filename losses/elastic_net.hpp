// The elastic net "l1l2": lambda |x| + lambda2 x^2 (Zou and Hastie 2005). Its shape is L1's;
// the quadratic lambda2 x^2 is added by ElementwiseLoss for a loss with kTakesLambda2, and the
// DDP family takes it into Q_uu while the kink stays exact. Smoothed, it is the smooth L1 loss
// (with lambda2 moved into R).
//   jetddp::ElementwiseLoss<1> net(jetddp::LossKind::L1L2, {1e-3}, {0.025}, 1e-6,
//                                  jetddp::CurvatureModel::Exact, {1e-4});
#pragma once

#include "losses/l1.hpp"

namespace jetddp {

// The elastic net of the file header (L1 plus lambda2 u^2).
struct ElasticNetLoss : L1Loss {
  // The name the flags, files and Python use.
  static constexpr const char* kName = "l1l2";
  // It has the second weight lambda2.
  static constexpr bool kTakesLambda2 = true;
};

}  // namespace jetddp
