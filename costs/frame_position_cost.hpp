// Position of a link of a kinematic tree at chosen knots (a reach target).
//
//   c(t, x) = w |p_link(q) - p*|^2    for t in `knots` (all knots when empty), else 0
// x = [q (NQ), qd (NQ)]; derivatives by Gauss-Newton (costs/gauss_newton_block.hpp) with the
// link's Jacobian from chunked Jets over its chain's coordinates (autodiff/sparse_jacobian.hpp).
// Typically a terminal term ("the palm at the target at the last knot"). Kind: task cost.
//
//   auto palm = std::make_shared<jetddp::FramePositionCost<38>>(tree, "rightPalm",
//                                                               Eigen::Vector3d(0.5, 0.2, 0.9),
//                                                               1e3);
//   problem.terminal.push_back(palm);
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "autodiff/sparse_jacobian.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "costs/gauss_newton_block.hpp"
#include "models/kinematic_tree.hpp"

namespace jetddp {

// A link's position at a target (the file header has the cost).
template <int NQ>
class FramePositionCost : public CostTerm<2 * NQ, 2 * NQ, NQ> {
 public:
  // The term it is.
  using Base = CostTerm<2 * NQ, 2 * NQ, NQ>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;

  // The tree, the link (InvalidInput naming an unknown one), the target p* (m), w, the knots.
  FramePositionCost(std::shared_ptr<const KinematicTree> tree, const std::string& link,
                    const Eigen::Vector3d& target, double weight, std::vector<int> knots = {})
      : tree_(std::move(tree)), target_(target), weight_(weight), knots_(std::move(knots)) {
    require(tree_ != nullptr, "FramePositionCost: no kinematic tree");
    require(tree_->coordinates() == NQ, "FramePositionCost: the tree has ", tree_->coordinates(),
            " coordinates, expected ", NQ);
    link_ = tree_->linkIndex(link);
    active_ = tree_->chainCoordinates(link_);
    require(target_.allFinite(), "FramePositionCost: target of '", link, "' is not finite");
    require(std::isfinite(weight_) && weight_ >= 0.0,
            "FramePositionCost: weight must be finite and >= 0, got ", weight_);
  }

  CostKind kind() const override { return CostKind::Task; }
  bool nonNegative() const override { return true; }
  std::string name() const override { return "frame_position_" + tree_->linkName(link_); }
  // The tree.
  const KinematicTree& tree() const { return *tree_; }
  // The link's index in the tree.
  int link() const { return link_; }
  // p*.
  const Eigen::Vector3d& target() const { return target_; }

  void validate(int knots) const override {
    for (int k : knots_)
      require(k >= 0 && k < knots, "FramePositionCost: knot ", k, " is outside 0..", knots - 1);
  }

  // Distance of the link from the target at q.
  double distance(const State& x) const {
    return (tree_->linkPose(link_, x.data()).p - target_).norm();
  }

  double value(int knot, const State& x, const Control&) const override {
    if (!active(knot)) return 0.0;
    return weight_ * (tree_->linkPose(link_, x.data()).p - target_).squaredNorm();
  }

  double addDerivatives(int knot, const State& x, const Control&, double weight,
                        Derivatives& out) const override {
    if (!active(knot)) return 0.0;
    const Eigen::Matrix<double, NQ, 1> q = x.template head<NQ>();
    Eigen::Vector3d p;
    Eigen::Matrix<double, 3, NQ> J;
    sparseJacobian<3, NQ>([this](const auto* qq) { return tree_->linkPose(link_, qq).p; }, q,
                          active_, p, J);
    const Eigen::Vector3d r = p - target_;
    addGaussNewton<3, NQ>(J, r, active_, weight * weight_, out.Lx, out.Lxx);
    return weight_ * r.squaredNorm();
  }

 private:
  bool active(int knot) const {
    return knots_.empty() || std::find(knots_.begin(), knots_.end(), knot) != knots_.end();
  }

  std::shared_ptr<const KinematicTree> tree_;
  int link_ = 0;
  std::vector<int> active_;
  Eigen::Vector3d target_;
  double weight_;
  std::vector<int> knots_;
};

}  // namespace jetddp
