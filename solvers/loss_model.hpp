// How the DDP family models a kinked control loss (SparseControlPart::kinkedPart: L1, SmoothL1,
// Huber) in its backward pass: "auto", "exact", "taylor".
//
//   exact   the loss is kept exact in the subproblem (solvers/kinked_qp.hpp): controls at the
//           kink stay exactly 0.0; the step's model is exact across the kink and the wells
//   taylor  its second-order Taylor model with the Hessian floor (the paper's method)
//   auto    exact for the L1 kinks (width 0: the Taylor model of |u| is flat, only the floor
//           holds Q_uu positive definite); for SmoothL1 and Huber exact in the last stage of
//           a smoothing continuation (SolverOptions::smoothing_stages > 0), taylor otherwise
//           and in the smoothing stages. Measured on the cart-pole swing-up
//           (docs/sparse_convergence.md): from zero controls their exact subproblem converges
//           in ~100 iterations but to a local minimum 35-50% above the best known; inside the
//           smoothing stages it also lands higher (1-5%); in the last stage, started in the
//           right basin, it converges in fewer iterations than the Taylor model.
//
//   jetddp::LossModel m = jetddp::parseLossModel("exact");
#pragma once

#include <string>

#include "core/error.hpp"

namespace jetddp {

// How a kinked loss enters the backward pass (file header).
enum class LossModel { Auto, Exact, Taylor };

// auto, exact or taylor.
inline std::string to_string(LossModel model) {
  switch (model) {
    case LossModel::Auto: return "auto";
    case LossModel::Exact: return "exact";
    case LossModel::Taylor: return "taylor";
  }
  return "unknown";
}

// The model named name; InvalidInput listing the names otherwise.
inline LossModel parseLossModel(const std::string& name) {
  for (LossModel m : {LossModel::Auto, LossModel::Exact, LossModel::Taylor})
    if (to_string(m) == name) return m;
  throw InvalidInput(
      concat("unknown loss model '", name, "': expected one of auto, exact, taylor"));
}

}  // namespace jetddp
