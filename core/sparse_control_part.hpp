// The sparsity-inducing control loss inside a cost term, as the DDP solvers see it: the one
// hook of CostTerm (sparsePart()) for everything that makes zeros.
//
//   exact part      kinkedPart: a separable kinked loss phi(u) (L1, SmoothL1, Huber shapes;
//                   losses/kinked_loss.hpp), or groupPart: a group lasso G(u)
//                   (losses/group_loss.hpp), unweighted, the same at every knot. The term's
//                   cost is then smooth(x, u) + phi(u) (or + G(u)); the DDP solvers keep phi or
//                   G exact in their step subproblem (solvers/step_subproblem.hpp) and take
//                   the smooth part's derivatives from addSmoothDerivatives.
//   zeroCriterion   a control counts as zero when |u_i - center_i| <= beta_i (the paper's);
//                   the solvers log the support with it (solvers/support_tracker.hpp)
//   smoothed        a copy of the term with the loss's kink or well widened to at least
//                   `width` (per control), its slope far from zero unchanged; nullptr when
//                   nothing widens. The smoothing continuation solves these first
//                   (solvers/smoothing_continuation.hpp).
//
//   class MyCost : public jetddp::CostTerm<4, 4, 1>, public jetddp::SparseControlPart<4, 4, 1> {
//     const SparseControlPart* sparsePart() const override { return this; }  ...
//   };
#pragma once

#include <Eigen/Core>
#include <memory>

#include "core/cost_blocks.hpp"
#include "losses/group_loss.hpp"
#include "losses/kinked_loss.hpp"

namespace jetddp {

template <int NX, int NDX, int NU>
class CostTerm;

// What a sparsity-inducing control loss tells the solvers (the file header).
template <int NX, int NDX, int NU>
class SparseControlPart {
 public:
  // x (NX).
  using State = Eigen::Matrix<double, NX, 1>;
  // u (NU).
  using Control = Eigen::Matrix<double, NU, 1>;
  // The blocks addSmoothDerivatives adds to.
  using Derivatives = CostDerivatives<NX, NDX, NU>;

  virtual ~SparseControlPart() = default;

  // Fills phi (unweighted) and returns true when the loss is kinked and kept exact.
  virtual bool kinkedPart(KinkedLoss<NU>& phi) const {
    (void)phi;
    return false;
  }
  // Fills groups (unweighted) and returns true for a group lasso.
  virtual bool groupPart(GroupLoss<NU>& groups) const {
    (void)groups;
    return false;
  }
  // Fills beta and center: a control counts as zero when |u_i - center_i| <= beta_i.
  virtual bool zeroCriterion(Control& beta, Control& center) const = 0;
  // A copy with the loss widened to `width` (file header), or nullptr.
  virtual std::shared_ptr<const CostTerm<NX, NDX, NU>> smoothed(const Control& width) const {
    (void)width;
    return nullptr;
  }
  // The derivatives of the cost without its exact part; returns the full unweighted value.
  virtual double addSmoothDerivatives(int knot, const State& x, const Control& u, double weight,
                                      Derivatives& out) const = 0;
};

}  // namespace jetddp
