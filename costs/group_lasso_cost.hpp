// The group lasso on the controls, as one cost term: named groups of controls that act as
// units (thrusters that fire together, the joints of a limb), each paying its Euclidean norm:
//
//   c(u) = sum_g lambda_g ||u_g - c_g||_2          (controls in no group pay nothing here)
//   dc/du_g = lambda_g v / ||v||,  v = u_g - c_g   (0 at v = 0: the minimum-norm subgradient)
//   d2c/du_g2 = lambda_g / max(||v||, floor) (I - v^ v^T)   (at v = 0: lambda_g / floor I)
// The DDP solvers minimise it exactly (groupPart: whole groups exactly at c_g, the block
// soft-threshold of solvers/group_qp.hpp); the derivatives above serve the Taylor model
// (SolverOptions::loss_model = taylor) and NLopt. Kind: control cost.
//
//   auto c = std::make_shared<jetddp::GroupLassoCost<13, 12, 18>>(
//       std::vector<std::vector<int>>{{0, 1}, {2, 10}}, std::vector<double>{1.0, 0.5});
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/cost_term.hpp"
#include "core/error.hpp"

namespace jetddp {

// The group lasso of the file header, one term.
template <int NX, int NDX, int NU>
class GroupLassoCost : public CostTerm<NX, NDX, NU>, public SparseControlPart<NX, NDX, NU> {
 public:
  // The term it is.
  using Base = CostTerm<NX, NDX, NU>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;

  // `groups`: disjoint lists of control indices; `weights`: one lambda_g >= 0 per group, or one
  // for all; `center`: c (default 0); `floor`: the smallest norm in the Taylor curvature.
  GroupLassoCost(const std::vector<std::vector<int>>& groups, const std::vector<double>& weights,
                 const Control& center = Control::Zero(), double floor = 1e-3) {
    require(!groups.empty() && static_cast<int>(groups.size()) <= NU, "GroupLassoCost: needs 1 to ",
            NU, " groups, got ", groups.size());
    require(weights.size() == 1 || weights.size() == groups.size(), "GroupLassoCost: expected ",
            groups.size(), " weights (or one), got ", weights.size());
    require(std::isfinite(floor) && floor > 0.0, "GroupLassoCost: floor must be > 0, got ", floor);
    loss_.center = center;
    loss_.num_groups = static_cast<int>(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double w = weights.size() == 1 ? weights[0] : weights[g];
      require(std::isfinite(w) && w >= 0.0, "GroupLassoCost: weight of group ", g,
              " must be finite and >= 0, got ", w);
      require(!groups[g].empty(), "GroupLassoCost: group ", g, " is empty");
      loss_.weight[static_cast<int>(g)] = w;
      for (int i : groups[g]) {
        require(i >= 0 && i < NU, "GroupLassoCost: control ", i, " of group ", g,
                " is not one of the ", NU, " controls");
        require(loss_.group[i] < 0, "GroupLassoCost: control ", i, " is in two groups");
        loss_.group[i] = static_cast<int>(g);
      }
    }
    for (int i = 0; i < NU; ++i)
      require(std::isfinite(center[i]), "GroupLassoCost: center[", i, "] must be finite");
    floor_ = floor;
  }

  CostKind kind() const override { return CostKind::Control; }
  bool nonNegative() const override { return true; }
  std::string name() const override { return "control_group_lasso"; }
  // Its groups, weights and centres.
  const GroupLoss<NU>& loss() const { return loss_; }

  double value(int, const State&, const Control& u) const override { return loss_.value(u); }

  double addDerivatives(int, const State&, const Control& u, double weight,
                        Derivatives& out) const override {
    const Control norms = loss_.groupNorms(u);
    for (int i = 0; i < NU; ++i) {
      const int g = loss_.group[i];
      if (g < 0) continue;
      const double n = norms[g], w = weight * loss_.weight[g];
      const double vi = u[i] - loss_.center[i];
      if (n > 0.0) out.Lu[i] += w * vi / n;
      const double scale = w / std::max(n, floor_);
      for (int j = 0; j < NU; ++j) {
        if (loss_.group[j] != g) continue;
        const double vj = u[j] - loss_.center[j];
        out.Luu(i, j) += scale * ((i == j ? 1.0 : 0.0) - (n > 0.0 ? vi * vj / (n * n) : 0.0));
      }
    }
    return loss_.value(u);
  }

  const SparseControlPart<NX, NDX, NU>* sparsePart() const override { return this; }
  bool groupPart(GroupLoss<NU>& groups) const override {
    groups = loss_;
    return true;
  }
  double addSmoothDerivatives(int, const State&, const Control& u, double,
                              Derivatives&) const override {
    return loss_.value(u);  // no smooth part
  }
  // Zeros are exact: a control counts as zero at its group's centre.
  bool zeroCriterion(Control& beta, Control& center) const override {
    beta.setZero();
    center = loss_.center;
    return true;
  }

 private:
  GroupLoss<NU> loss_;
  double floor_ = 1e-3;
};

}  // namespace jetddp
